"""Tests of sidecrash.crashtest.fetch and ``sidecrash fetch``: NHTSA tests by number.

Every download comes from a loopback HTTP server (stdlib ``http.server`` in a thread, bound to
127.0.0.1 only, at most :data:`MAX_REQUESTS` requests, :data:`TIMEOUT_S` per connection)
serving SYNTHETIC bundles written by :mod:`nhtsa_synthetic` to the documented layout (test
numbers 99xxx, titles say SYNTHETIC).  No test touches the internet.
"""
from __future__ import annotations

import contextlib
import io
import re
import socket
import threading
import zipfile
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest

from sidecrash import cli, crashtest
from sidecrash.crashtest import fetch
from sidecrash.errors import InputError

import nhtsa_synthetic as syn

#: Bounds of the loopback server.
MAX_REQUESTS, TIMEOUT_S = 40, 10.0


class _State:
    """What the server serves and what it saw."""

    def __init__(self):
        self.lock = threading.Lock()
        self.routes: dict[str, bytes] = {}
        self.drop_first: dict[str, int] = {}  # path -> bytes sent before dropping (once)
        self.ranges = True
        self.requests: list[tuple[str, str | None]] = []
        self.bytes_sent = 0


class _Handler(BaseHTTPRequestHandler):
    timeout = TIMEOUT_S

    def log_message(self, *args):  # keep the test output clean
        pass

    def do_GET(self):  # noqa: N802 - http.server API
        state: _State = self.server.state
        with state.lock:
            state.requests.append((self.path, self.headers.get("Range")))
            too_many = len(state.requests) > MAX_REQUESTS
            data = state.routes.get(self.path)
            drop = state.drop_first.pop(self.path, None)
        if too_many:
            self.send_error(503, "request budget of the test server used up")
            return
        if data is None:
            self.send_error(404)
            return
        start = 0
        wanted = self.headers.get("Range")
        if wanted and state.ranges:
            start = int(re.match(r"^bytes=(\d+)-$", wanted).group(1))
            if start >= len(data):
                self.send_response(416)
                self.send_header("Content-Range", f"bytes */{len(data)}")
                self.send_header("Content-Length", "0")
                self.end_headers()
                return
            self.send_response(206)
            self.send_header("Content-Range", f"bytes {start}-{len(data) - 1}/{len(data)}")
        else:
            self.send_response(200)
        body = data[start:]
        self.send_header("Content-Type", "application/zip")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        if drop is not None:  # send part of the body, then cut the connection
            self.wfile.write(body[:drop])
            self.wfile.flush()
            with state.lock:
                state.bytes_sent += drop
            self.close_connection = True
            with contextlib.suppress(OSError):
                self.connection.shutdown(socket.SHUT_RDWR)
            return
        self.wfile.write(body)
        with state.lock:
            state.bytes_sent += len(body)


@pytest.fixture()
def server():
    """A loopback HTTP server on 127.0.0.1 (random free port); yields (base URL, state)."""
    httpd = ThreadingHTTPServer(("127.0.0.1", 0), _Handler)
    httpd.daemon_threads = True
    httpd.state = _State()
    thread = threading.Thread(target=httpd.serve_forever, kwargs={"poll_interval": 0.05},
                              daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}", httpd.state
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(TIMEOUT_S)


def _route(test_no: int, fmt: str) -> str:
    return fetch.bundle_url(test_no, fmt, "http://x").removeprefix("http://x")


def _serve(state: _State, data: bytes, test_no: int = syn.TEST_NO, fmt: str = "ev5") -> None:
    state.routes[_route(test_no, fmt)] = data


def _quiet() -> fetch.Progress:
    return fetch.Progress(stream=io.StringIO(), bar=False)


def _fetch(base, cache, test_no=syn.TEST_NO, fmt="ev5", **kwargs):
    kwargs.setdefault("progress", _quiet())
    kwargs.setdefault("retry_wait_s", 0.0)
    kwargs.setdefault("timeout_s", TIMEOUT_S)
    return fetch.fetch_test(test_no, fmt, cache=cache, base=base, **kwargs)


def _closed_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def _cache_files(cache: Path) -> list[Path]:
    return sorted(p for p in cache.rglob("*")) if cache.exists() else []


# =============================================================================================
# Addresses and names
# =============================================================================================


def test_bundle_addresses_follow_the_documented_pattern():
    # Reference sect. 1.1: .../compress/ev/vehdb/v00000/v0NN00/v0NNNN.zip, UDS / ISO suffixes.
    assert fetch.bundle_url(7201, "ev5") == \
        "https://nrd-static.nhtsa.dot.gov/compress/ev/vehdb/v00000/v07200/v07201.zip"
    assert fetch.bundle_url(7201, "uds") == \
        "https://nrd-static.nhtsa.dot.gov/compress/uds/vehdb/v00000/v07200/v07201UDS.zip"
    assert fetch.bundle_url(7201, "iso") == \
        "https://nrd-static.nhtsa.dot.gov/compress/iso/vehdb/v00000/v07200/v07201ISO.zip"
    assert fetch.bundle_url(5146, "ev5", "http://127.0.0.1:1/") == \
        "http://127.0.0.1:1/compress/ev/vehdb/v00000/v05100/v05146.zip"
    assert fetch.bundle_url(10146, "ev5").endswith("/v10000/v10100/v10146.zip")


def test_base_address_from_environment(monkeypatch):
    monkeypatch.setenv(fetch.BASE_URL_ENV, "http://127.0.0.1:8/mirror")
    assert fetch.bundle_url(5146).startswith("http://127.0.0.1:8/mirror/compress/ev/")
    assert fetch.bundle_url(5146, base="http://127.0.0.1:9").startswith("http://127.0.0.1:9/")
    monkeypatch.setenv(fetch.BASE_URL_ENV, "ftp://example")
    with pytest.raises(InputError, match=fetch.BASE_URL_ENV):
        fetch.bundle_url(5146)


def test_cache_folder_layout(tmp_path, monkeypatch):
    assert fetch.test_folder(5146, "ev5", tmp_path) == tmp_path / "ev5" / "v05146"
    monkeypatch.setenv(fetch.CACHE_ENV, str(tmp_path / "c"))
    assert fetch.test_folder("v05161", "iso") == tmp_path / "c" / "iso" / "v05161"


@pytest.mark.parametrize("number, expected", [(5146, 5146), ("5146", 5146), ("05146", 5146),
                                              ("v05146", 5146), (" 99146 ", 99146)])
def test_test_numbers_accepted(number, expected):
    assert fetch.parse_test_number(number) == expected


@pytest.mark.parametrize("number", ["51a6", "-5146", "123456", "0", "", "5146.0", 5146.0,
                                    True, None, 0, 100000])
def test_bad_test_number_is_one_clear_error(number):
    with pytest.raises(InputError) as info:
        fetch.parse_test_number(number)
    assert "an NHTSA test number 1..99999" in str(info.value)


def test_bad_format_is_one_clear_error():
    with pytest.raises(InputError, match="one of: ev5"):
        fetch.check_format("pdf")


# =============================================================================================
# Downloads from the loopback server
# =============================================================================================


def test_complete_ev5_download_is_verified_unpacked_and_cached(server, tmp_path):
    base, state = server
    _serve(state, syn.bundle(tmp_path))
    cache = tmp_path / "cache"
    log = io.StringIO()
    folder = _fetch(base, cache, progress=fetch.Progress(stream=log, bar=False))
    assert folder == cache / "ev5" / f"v{syn.TEST_NO}"
    test = crashtest.read_test(folder)
    assert (test.test_no, test.format, len(test.curve_numbers)) == (syn.TEST_NO, "EV5", 10)
    assert (folder / f"v{syn.TEST_NO}.EV5").is_file()
    # Nothing else left in the cache: no part file, no temporary folder.
    assert [p.relative_to(cache).parts[:2] for p in _cache_files(cache)
            if p.parent == folder.parent] == [("ev5", f"v{syn.TEST_NO}")]
    assert "complete" in log.getvalue()
    # A second call uses the cache and does not ask the server again.
    n_requests = len(state.requests)
    assert _fetch(base, cache) == folder
    assert len(state.requests) == n_requests


def test_iso_bundle_top_folder_is_stripped_and_read_as_mme(server, tmp_path):
    base, state = server
    _serve(state, syn.bundle(tmp_path, "iso"), fmt="iso")
    folder = _fetch(base, tmp_path / "cache", fmt="iso")
    assert (folder / f"{syn.TEST_NO}.mme").is_file()
    assert (folder / "Channel" / f"{syn.TEST_NO}.chn").is_file()
    test = crashtest.read_test(folder)
    assert (test.test_no, test.format) == (syn.TEST_NO, "ISO-MME")


def test_only_the_test_folder_of_the_zip_is_unpacked(server, tmp_path):
    # EV5 files one folder down, plus an unrelated folder beside them.
    base, state = server
    work = tmp_path / "SYNTHETIC_nested"
    syn.write_ev5(work / f"v{syn.TEST_NO}")
    (work / "__MACOSX").mkdir()
    (work / "__MACOSX" / "SYNTHETIC_junk").write_text("x")
    _serve(state, syn.zip_folder(work))
    folder = _fetch(base, tmp_path / "cache")
    assert (folder / f"v{syn.TEST_NO}.EV5").is_file()
    assert not (folder / "__MACOSX").exists()
    assert len(list(folder.iterdir())) == 1 + len(syn.channels())


def test_uds_bundle(server, tmp_path):
    from uds_synthetic import UDS_TEST_NO, uds_rib, write_synthetic_uds

    base, state = server
    work = tmp_path / "SYNTHETIC_uds"
    work.mkdir()
    write_synthetic_uds(work / f"v{UDS_TEST_NO}_001SYNTHETIC.uds", uds_rib(30.0))
    _serve(state, syn.zip_folder(work), UDS_TEST_NO, "uds")
    folder = _fetch(base, tmp_path / "cache", UDS_TEST_NO, "uds")
    assert folder.name == f"v{UDS_TEST_NO}"
    assert crashtest.read_test(folder).format == "UDS-1992"


def test_broken_download_resumes_on_the_next_call(server, tmp_path):
    base, state = server
    data = syn.bundle(tmp_path)
    _serve(state, data)
    half = len(data) // 2
    state.drop_first[_route(syn.TEST_NO, "ev5")] = half
    cache = tmp_path / "cache"
    with pytest.raises(fetch.FetchError) as info:
        _fetch(base, cache, retries=0)
    message = str(info.value)
    assert "run again to resume" in message and "\n" not in message
    part = cache / "ev5" / f"v{syn.TEST_NO}.zip.part"
    kept = part.stat().st_size
    assert 0 < kept <= half
    assert not (cache / "ev5" / f"v{syn.TEST_NO}").exists()  # no partial test folder
    folder = _fetch(base, cache, retries=0)
    assert crashtest.read_test(folder).test_no == syn.TEST_NO
    assert state.requests[-1][1] == f"bytes={kept}-"  # resumed with a Range request
    assert state.bytes_sent < len(data) + half  # the first half was not sent again
    assert not part.exists()


def test_retry_resumes_within_one_call(server, tmp_path):
    base, state = server
    data = syn.bundle(tmp_path)
    _serve(state, data)
    state.drop_first[_route(syn.TEST_NO, "ev5")] = len(data) // 3
    log = io.StringIO()
    folder = _fetch(base, tmp_path / "cache", retries=1,
                    progress=fetch.Progress(stream=log, bar=False))
    assert folder.is_dir()
    assert [r[1] is not None for r in state.requests] == [False, True]
    assert "interrupted" in log.getvalue() and "resuming at" in log.getvalue()


def test_server_without_range_support_restarts_from_zero(server, tmp_path):
    base, state = server
    data = syn.bundle(tmp_path)
    _serve(state, data)
    state.ranges = False
    state.drop_first[_route(syn.TEST_NO, "ev5")] = len(data) // 2
    cache = tmp_path / "cache"
    with pytest.raises(fetch.FetchError):
        _fetch(base, cache, retries=0)
    folder = _fetch(base, cache, retries=0)  # answered 200: part file rewritten from byte 0
    assert crashtest.read_test(folder).test_no == syn.TEST_NO


def test_complete_part_file_is_used_on_range_not_satisfiable(server, tmp_path):
    base, state = server
    data = syn.bundle(tmp_path)
    _serve(state, data)
    cache = tmp_path / "cache"
    (cache / "ev5").mkdir(parents=True)
    (cache / "ev5" / f"v{syn.TEST_NO}.zip.part").write_bytes(data)  # killed after the body
    folder = _fetch(base, cache)
    assert folder.is_dir() and state.requests[-1][1] == f"bytes={len(data)}-"


def _assert_nothing_placed(cache: Path) -> None:
    assert not any(p.name.startswith(f"v{syn.TEST_NO}") or p.name.endswith(".tmp")
                   for p in _cache_files(cache))


def test_truncated_zip_is_refused_and_deleted(server, tmp_path):
    base, state = server
    data = syn.bundle(tmp_path)
    _serve(state, data[: len(data) * 2 // 3])  # served completely, but the zip is cut short
    cache = tmp_path / "cache"
    with pytest.raises(fetch.FetchError) as info:
        _fetch(base, cache)
    assert "a complete zip archive" in str(info.value)
    assert "download deleted" in str(info.value)
    _assert_nothing_placed(cache)


def test_corrupt_zip_is_refused_by_its_crc(server, tmp_path):
    base, state = server
    _serve(state, syn.corrupt(syn.bundle(tmp_path)))
    cache = tmp_path / "cache"
    with pytest.raises(fetch.FetchError) as info:
        _fetch(base, cache)
    assert "corrupt download" in str(info.value)
    _assert_nothing_placed(cache)


def test_bundle_of_another_test_is_refused(server, tmp_path):
    base, state = server
    _serve(state, syn.bundle(tmp_path, inner_test_no=syn.OTHER_TEST_NO))
    cache = tmp_path / "cache"
    with pytest.raises(fetch.FetchError) as info:
        _fetch(base, cache)
    message = str(info.value)
    assert f"v{syn.OTHER_TEST_NO}.EV5" in message
    assert f"a bundle of test {syn.TEST_NO} holding v{syn.TEST_NO}.EV5" in message
    _assert_nothing_placed(cache)


def test_bundle_whose_content_is_another_test_is_refused(server, tmp_path):
    # Right file names, but the EV5 header says another test number.
    base, state = server
    work = tmp_path / "SYNTHETIC_renamed"
    ev5 = syn.write_ev5(work, syn.OTHER_TEST_NO)
    for path in work.iterdir():
        path.rename(work / path.name.replace(str(syn.OTHER_TEST_NO), str(syn.TEST_NO)))
    assert ev5.name != f"v{syn.TEST_NO}.EV5"
    _serve(state, syn.zip_folder(work))
    cache = tmp_path / "cache"
    with pytest.raises(fetch.FetchError) as info:
        _fetch(base, cache)
    assert f"test {syn.OTHER_TEST_NO}" in str(info.value)
    _assert_nothing_placed(cache)


def test_member_outside_the_archive_is_refused(server, tmp_path):
    base, state = server
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as archive:
        archive.writestr(f"v{syn.TEST_NO}.EV5", "# SYNTHETIC\n")
        archive.writestr("../SYNTHETIC_escape.txt", "x")
    _serve(state, buffer.getvalue())
    with pytest.raises(fetch.FetchError, match="no '..'"):
        _fetch(base, tmp_path / "cache")
    assert not (tmp_path / "SYNTHETIC_escape.txt").exists()


def test_no_network_is_one_clear_error(tmp_path):
    cache = tmp_path / "cache"
    with pytest.raises(fetch.FetchError) as info:
        _fetch(f"http://127.0.0.1:{_closed_port()}", cache)
    message = str(info.value)
    assert "a reachable server" in message and fetch.BASE_URL_ENV in message
    assert not cache.exists()  # no empty folders left either


def test_unknown_test_on_the_server(server, tmp_path):
    base, _ = server
    with pytest.raises(fetch.FetchError, match="HTTP 404"):
        _fetch(base, tmp_path / "cache")


# =============================================================================================
# Progress
# =============================================================================================


def test_progress_lines_without_a_terminal():
    log = io.StringIO()
    ticks = iter([0.0, 1.0, 6.0, 7.0])
    progress = fetch.Progress(stream=log, bar=False, interval_s=5.0, clock=lambda: next(ticks))
    progress.start("v99146.zip", 4_000_000)
    progress.update(1_000_000)  # 1 s after the first line: no line
    progress.update(1_000_000)  # 6 s: a line
    progress.finish("complete")
    lines = log.getvalue().splitlines()
    assert lines == ["v99146.zip: 0.0 of 4.0 MB (0 %)", "v99146.zip: 2.0 of 4.0 MB (50 %)",
                     "v99146.zip: 2.0 of 4.0 MB (50 %), complete"]


def test_progress_bar_on_a_terminal():
    log = io.StringIO()
    progress = fetch.Progress(stream=log, bar=True)
    progress.start("v99146.zip", 1000)
    progress.update(500)
    assert f"[{'#' * (fetch.BAR_WIDTH // 2)}{'.' * (fetch.BAR_WIDTH // 2)}] " in log.getvalue()


# =============================================================================================
# Command line
# =============================================================================================


def test_cli_fetches_several_tests(server, tmp_path, capsys):
    base, state = server
    _serve(state, syn.bundle(tmp_path), syn.TEST_NO)
    _serve(state, syn.bundle(tmp_path, test_no=syn.OTHER_TEST_NO), syn.OTHER_TEST_NO)
    cache = tmp_path / "cache"
    status = cli.main(["fetch", "nhtsa", str(syn.TEST_NO), f"v{syn.OTHER_TEST_NO}",
                       "--format", "ev5", "--cache", str(cache), "--base-url", base])
    out = capsys.readouterr()
    assert status == 0
    assert out.out.splitlines() == [
        f"{syn.TEST_NO}\tev5\t{cache / 'ev5' / f'v{syn.TEST_NO}'}\tfetched",
        f"{syn.OTHER_TEST_NO}\tev5\t{cache / 'ev5' / f'v{syn.OTHER_TEST_NO}'}\tfetched"]
    assert "complete" in out.err  # progress on stderr


@pytest.mark.parametrize("args, expected", [
    (["51a6"], "test number 1: got '51a6'"),
    ([str(syn.TEST_NO), "123456"], "test number 2: got '123456'"),
    ([str(syn.TEST_NO), "--base-url", "127.0.0.1"], "--base-url: got '127.0.0.1'"),
    ([str(syn.TEST_NO), "--format", "pdf"], "invalid choice: 'pdf'"),
])
def test_cli_bad_input_exits_2_before_any_download(tmp_path, capsys, args, expected):
    cache = tmp_path / "cache"
    try:
        status = cli.main(["fetch", "nhtsa", *args, "--cache", str(cache)])
    except SystemExit as exc:  # argparse usage errors
        status = exc.code
    err = capsys.readouterr().err
    assert status == 2
    assert expected in err and len(err.strip().splitlines()) == 1
    assert "Traceback" not in err
    assert not cache.exists()


def test_cli_without_network_exits_2(tmp_path, capsys):
    cache = tmp_path / "cache"
    status = cli.main(["fetch", "nhtsa", "5146", "--cache", str(cache), "--base-url",
                       f"http://127.0.0.1:{_closed_port()}", "--retries", "0"])
    err = capsys.readouterr().err
    assert status == 2
    assert err.startswith("sidecrash fetch: error: NHTSA test 5146 (ev5):")
    assert len(err.strip().splitlines()) == 1
    assert not cache.exists()
