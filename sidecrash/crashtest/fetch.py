"""NHTSA crash tests by number: download, verify and unpack the test bundles into a cache.

Addresses (reference ``CrashTestFormats`` in ``docs/references.md``, sect. 1.1 [S6]).  The API's
``URL.URL_EV5`` / ``URL_UDS`` / ``URL_ISO`` fields point to zips under
``https://nrd-static.nhtsa.dot.gov/compress/<ev|uds|iso>/vehdb/``, in two folder levels named
after the test number rounded down to 10000 and to 100, each as ``v`` plus 5 digits::

    <base>/compress/ev/vehdb/v00000/v07200/v07201.zip         EV5 ASCII X-Y
    <base>/compress/uds/vehdb/v00000/v07200/v07201UDS.zip     UDS-1992
    <base>/compress/iso/vehdb/v00000/v07200/v07201ISO.zip     ISO-MME

The rounding rule is read off the reference's examples (``v00000/v07200/v07201``, and the
per-channel UDS address ``.../v00000/v07200/v07201/v07201_001aa0.uds``) [inferred for other
numbers].  The base address is :data:`DEFAULT_BASE_URL`, or the environment variable
:data:`BASE_URL_ENV`, or the ``base_url`` argument (in that order of precedence, last wins).

Cache.  A test is unpacked into ``<cache>/<format>/v<5-digit test>/`` (for example
``~/.cache/sidecrash/nhtsa/ev5/v05146/``), the folder that :func:`sidecrash.crashtest.read_test`
reads.  The cache root is the ``cache`` argument, else the environment variable
:data:`CACHE_ENV`, else ``$XDG_CACHE_HOME/sidecrash/nhtsa`` (default ``~/.cache/...``): outside
the repository, so that downloaded NHTSA data never end up in it.

Steps of :func:`fetch_test`, each one a clear :class:`FetchError` (an
:class:`~sidecrash.errors.InputError`: the command line prints one line and exits with status
2) when it fails:

1. download to ``<cache>/<format>/v05146.zip.part``, resuming a broken transfer with an HTTP
   ``Range`` request (``206 Partial Content``; a server that ignores the range and answers
   ``200`` is downloaded from the start); an interrupted transfer is retried ``retries``
   times and otherwise left in place for the next call to resume;
2. verify the zip: complete (end-of-central-directory record present), every member's CRC-32
   correct, no member outside the archive's folder, and the expected test inside (EV5:
   ``v05146.EV5``; UDS: ``*.uds`` files; ISO: ``05146.mme``), then read with
   :func:`sidecrash.crashtest.read_test` and its test number checked; a bad zip is deleted;
3. unpack into a temporary sibling folder and rename it into place (atomic: the test folder is
   either absent or complete).  The folder of the test's key file in the zip
   (``05146/05146.mme``: ``05146/``) becomes the test folder; files outside it are not
   unpacked.  Downloads into one cache folder are serialised with a lock on it (POSIX).
"""
from __future__ import annotations

import contextlib
import http.client
import os
import re
import shutil
import sys
import tempfile
import time
import urllib.error
import urllib.request
import zipfile
import zlib
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from types import MappingProxyType
from typing import IO, Any

from ..errors import InputError
from ..schema import validate
from .read import read_test

try:  # POSIX advisory locks; elsewhere downloads are not serialised
    import fcntl
except ImportError:  # pragma: no cover - Windows
    fcntl = None

__all__ = [
    "OPTIONS_SCHEMA",
    "FetchError",
    "FORMATS",
    "DEFAULT_BASE_URL",
    "BASE_URL_ENV",
    "CACHE_ENV",
    "parse_test_number",
    "check_format",
    "bundle_url",
    "default_cache",
    "test_folder",
    "fetch_test",
    "find_or_fetch",
    "verify_bundle",
    "Progress",
]

#: Ranges of the transfer options of :func:`fetch_test` (retries [-], waits and timeout [s]);
#: the command line checks its ``--retries`` and ``--timeout-s`` against the same entries.
OPTIONS_SCHEMA = MappingProxyType({
    "type": "object",
    "properties": {
        "retries": {"type": "integer", "minimum": 0, "x-allowed": "an integer >= 0"},
        "retry_wait_s": {"type": "number", "minimum": 0, "x-allowed": "a time >= 0 [s]"},
        "timeout_s": {"type": "number", "exclusiveMinimum": 0, "x-allowed": "a time > 0 [s]"},
    },
})

#: Default base address of the NHTSA bundle server (reference sect. 1.1).
DEFAULT_BASE_URL = "https://nrd-static.nhtsa.dot.gov"

#: Environment variable overriding :data:`DEFAULT_BASE_URL`.
BASE_URL_ENV = "SIDECRASH_NHTSA_BASE_URL"

#: Environment variable naming the cache root.
CACHE_ENV = "SIDECRASH_NHTSA_CACHE"

#: Largest NHTSA test number that fits the 5-digit names [-].
MAX_TEST_NUMBER = 99_999

#: Test numbers: digits, optionally after a ``v`` (``5146``, ``05146``, ``v05146``).
_TEST_NUMBER_RE = re.compile(r"^[vV]?(\d{1,5})$")

#: Folder sizes of the two address levels (test number rounded down to these) [-].
ADDRESS_LEVELS = (10_000, 100)


@dataclass(frozen=True)
class BundleFormat:
    """Address and contents of one bundle format.

    Attributes
    ----------
    folder : str
        Folder below ``<base>/compress/`` (``ev``, ``uds``, ``iso``).
    suffix : str
        Appended to ``v<test>`` in the zip name (``""``, ``UDS``, ``ISO``).
    description : str
        What the bundle holds.
    """

    folder: str
    suffix: str
    description: str


#: Bundle formats by the name used on the command line and in the study config.
FORMATS = MappingProxyType({
    "ev5": BundleFormat("ev", "", "EV5 ASCII X-Y (v<test>.EV5 and v<test>.NNN signal files)"),
    "uds": BundleFormat("uds", "UDS", "UDS-1992 binary (*.uds, one channel per file)"),
    "iso": BundleFormat("iso", "ISO", "ISO-MME (<test>.mme, Channel/<test>.chn and .NNN)"),
})

#: Bytes read per network read [bytes].
CHUNK_BYTES = 64 * 1024

#: Default network timeout per connection and read [s].
DEFAULT_TIMEOUT_S = 60.0

#: Default extra attempts after an interrupted transfer (each resumes) [-].
DEFAULT_RETRIES = 3

#: Default pause before a retry [s].
DEFAULT_RETRY_WAIT_S = 2.0

#: Progress lines when stderr is not a terminal: at most one per this interval [s].
PROGRESS_INTERVAL_S = 5.0

#: Width of the terminal progress bar [characters].
BAR_WIDTH = 30

#: Bytes per megabyte in progress output [bytes].
BYTES_PER_MB = 1.0e6

#: HTTP status codes handled.
HTTP_OK, HTTP_PARTIAL, HTTP_RANGE_NOT_SATISFIABLE, HTTP_NOT_FOUND = 200, 206, 416, 404

_CONTENT_RANGE_RE = re.compile(r"^bytes\s+(\d+)-(\d+)/(\d+|\*)$")
_CONTENT_RANGE_UNSATISFIED_RE = re.compile(r"^bytes\s+\*/(\d+)$")

#: Sent with every request.
USER_AGENT = "sidecrash-fetch/0.1 (research pipeline; NHTSA tests by number)"

PART_SUFFIX = ".part"


class FetchError(InputError):
    """A test could not be fetched: one message naming the test, the value and what is needed."""


# ---------------------------------------------------------------------------------------------
# Names and addresses
# ---------------------------------------------------------------------------------------------


def parse_test_number(value: Any, field: str = "test number") -> int:
    """NHTSA test number from ``5146``, ``"5146"``, ``"05146"`` or ``"v05146"``.

    Raises
    ------
    InputError
        Anything else (booleans, floats, signs, more than 5 digits, 0).
    """
    allowed = (f"an NHTSA test number 1..{MAX_TEST_NUMBER} (digits, optionally zero-padded "
               "or after a 'v': 5146, 05146, v05146)")
    number = None
    if isinstance(value, int) and not isinstance(value, bool):
        number = value
    elif isinstance(value, str) and _TEST_NUMBER_RE.match(value.strip()):
        number = int(_TEST_NUMBER_RE.match(value.strip()).group(1))
    if number is None or not 1 <= number <= MAX_TEST_NUMBER:
        raise InputError(field, value, allowed)
    return number


def check_format(value: Any, field: str = "format") -> str:
    """Bundle format name (``ev5``, ``uds``, ``iso``; case-insensitive)."""
    if isinstance(value, str) and value.strip().lower() in FORMATS:
        return value.strip().lower()
    raise InputError(field, value, "one of: " + ", ".join(
        f"{name} ({fmt.description})" for name, fmt in FORMATS.items()))


def stem(test_no: int) -> str:
    """``v`` plus the 5-digit zero-padded test number (``v05146``)."""
    return f"v{test_no:05d}"


def base_url(value: str | None = None) -> str:
    """The base address: ``value``, else ``$SIDECRASH_NHTSA_BASE_URL``, else the default."""
    chosen = value if value is not None else os.environ.get(BASE_URL_ENV) or DEFAULT_BASE_URL
    if not isinstance(chosen, str) or not re.match(r"^https?://[^/\s]+", chosen):
        where = "--base-url" if value is not None else BASE_URL_ENV
        raise InputError(where, chosen, "an http:// or https:// address such as "
                                        f"{DEFAULT_BASE_URL}")
    return chosen.rstrip("/")


def bundle_name(test_no: int, fmt: str) -> str:
    """File name of a bundle (``v05146.zip``, ``v05146UDS.zip``, ``v05146ISO.zip``)."""
    return f"{stem(test_no)}{FORMATS[fmt].suffix}.zip"


def bundle_url(test_no: int, fmt: str = "ev5", base: str | None = None) -> str:
    """Address of a test's bundle (module docstring; reference sect. 1.1).

    Parameters
    ----------
    test_no : int
        NHTSA test number.
    fmt : {"ev5", "uds", "iso"}
        Bundle format.
    base : str, optional
        Base address (default :func:`base_url`).
    """
    number = parse_test_number(test_no)
    fmt = check_format(fmt)
    thousands, hundreds = ((number // size) * size for size in ADDRESS_LEVELS)
    return (f"{base_url(base)}/compress/{FORMATS[fmt].folder}/vehdb/{stem(thousands)}/"
            f"{stem(hundreds)}/{bundle_name(number, fmt)}")


def default_cache() -> Path:
    """Cache root: ``$SIDECRASH_NHTSA_CACHE``, else ``$XDG_CACHE_HOME/sidecrash/nhtsa``, else
    ``~/.cache/sidecrash/nhtsa``."""
    if os.environ.get(CACHE_ENV):
        return Path(os.environ[CACHE_ENV]).expanduser()
    root = os.environ.get("XDG_CACHE_HOME") or str(Path("~/.cache").expanduser())
    return Path(root) / "sidecrash" / "nhtsa"


def test_folder(test_no: int, fmt: str = "ev5", cache: str | os.PathLike | None = None) -> Path:
    """Folder a test is (or would be) unpacked into: ``<cache>/<format>/v05146``."""
    root = Path(cache).expanduser() if cache is not None else default_cache()
    return root / check_format(fmt) / stem(parse_test_number(test_no))


test_folder.__test__ = False  # a helper, not a pytest test


# ---------------------------------------------------------------------------------------------
# Progress
# ---------------------------------------------------------------------------------------------


class Progress:
    """Download progress on a stream: a bar on a terminal, periodic lines otherwise.

    Parameters
    ----------
    stream : file-like, optional
        Where to write (default ``sys.stderr``).
    bar : bool, optional
        Draw a bar (default: whether ``stream`` is a terminal).
    interval_s : float
        Least time between two progress lines without a bar [s].
    clock : callable
        Monotonic clock [s] (replaceable in tests).
    """

    def __init__(self, stream: IO[str] | None = None, *, bar: bool | None = None,
                 interval_s: float = PROGRESS_INTERVAL_S, clock=time.monotonic):
        self.stream = sys.stderr if stream is None else stream
        if bar is None:
            isatty = getattr(self.stream, "isatty", None)
            bar = bool(isatty and isatty())
        self.bar = bar
        self.interval_s = interval_s
        self.clock = clock
        self._name = ""
        self._total: int | None = None
        self._done = 0
        self._last = -float("inf")

    def _text(self) -> str:
        done_mb = self._done / BYTES_PER_MB
        if self._total:
            share = self._done / self._total
            return f"{done_mb:.1f} of {self._total / BYTES_PER_MB:.1f} MB ({100 * share:.0f} %)"
        return f"{done_mb:.1f} MB"

    def _write(self, text: str) -> None:
        self.stream.write(text)
        self.stream.flush()

    def start(self, name: str, total: int | None, done: int = 0) -> None:
        """A transfer of ``name`` begins with ``done`` of ``total`` bytes already present."""
        self._name, self._total, self._done = name, total, done
        self._last = -float("inf")
        if done:
            self._write(f"{name}: resuming at {done / BYTES_PER_MB:.1f} MB\n")
        self.update(0)

    def update(self, n_bytes: int) -> None:
        """``n_bytes`` more bytes arrived."""
        self._done += n_bytes
        if self.bar:
            if self._total:
                filled = int(BAR_WIDTH * min(self._done / self._total, 1.0))
                bar = "#" * filled + "." * (BAR_WIDTH - filled)
                self._write(f"\r{self._name} [{bar}] {self._text()}")
            else:
                self._write(f"\r{self._name} {self._text()}")
            return
        now = self.clock()
        if now - self._last >= self.interval_s:
            self._last = now
            self._write(f"{self._name}: {self._text()}\n")

    def finish(self, message: str) -> None:
        """The transfer ended (``message``: complete, interrupted ...)."""
        if self.bar:
            self._write("\n")
        self._write(f"{self._name}: {self._text()}, {message}\n")


# ---------------------------------------------------------------------------------------------
# Download with resume
# ---------------------------------------------------------------------------------------------


class _Interrupted(Exception):
    """The transfer broke off; the part file holds what arrived."""


def _field(test_no: int, fmt: str) -> str:
    return f"NHTSA test {test_no} ({fmt})"


def _open(url: str, offset: int, timeout_s: float):
    headers = {"User-Agent": USER_AGENT}
    if offset:
        headers["Range"] = f"bytes={offset}-"
    return urllib.request.urlopen(urllib.request.Request(url, headers=headers),
                                  timeout=timeout_s)


def _download(url: str, part: Path, *, field: str, progress: Progress,
              timeout_s: float) -> None:
    """Download ``url`` into ``part``, resuming from its current size.

    Raises
    ------
    _Interrupted
        The connection broke off after some bytes (``part`` keeps them).
    FetchError
        No connection, an HTTP error, or a server answer that cannot be used.
    """
    offset = part.stat().st_size if part.exists() else 0
    try:
        response = _open(url, offset, timeout_s)
    except urllib.error.HTTPError as exc:
        if exc.code == HTTP_RANGE_NOT_SATISFIABLE and offset:
            found = _CONTENT_RANGE_UNSATISFIED_RE.match(exc.headers.get("Content-Range", ""))
            exc.close()
            if found and int(found.group(1)) == offset:
                return  # the part file is already complete
            part.unlink()  # larger than the file on the server: start again
            return _download(url, part, field=field, progress=progress, timeout_s=timeout_s)
        exc.close()
        if exc.code == HTTP_NOT_FOUND:
            raise FetchError(field, url, "an address that exists (HTTP 404 Not Found: no such "
                                         "test in this format on the server)") from None
        raise FetchError(field, url, f"a successful download (HTTP {exc.code} "
                                     f"{exc.reason})") from None
    except (urllib.error.URLError, OSError, http.client.HTTPException) as exc:
        reason = getattr(exc, "reason", exc)
        raise FetchError(field, url, f"a reachable server ({reason}); check the network "
                                     f"connection, or set --base-url / {BASE_URL_ENV}") from None
    with response:
        status = response.status
        if status == HTTP_PARTIAL:
            found = _CONTENT_RANGE_RE.match(response.headers.get("Content-Range", ""))
            if not found or int(found.group(1)) != offset:
                part.unlink()  # unusable for resuming: the next call starts again
                raise FetchError(field, url, f"a resumed download starting at byte {offset} "
                                             "(the server sent Content-Range "
                                             f"{response.headers.get('Content-Range')!r})")
            total = None if found.group(3) == "*" else int(found.group(3))
            mode = "ab"
        elif status == HTTP_OK:
            length = response.headers.get("Content-Length")
            total = int(length) if length and length.isdigit() else None
            offset, mode = 0, "wb"  # no range support: start from the beginning
        else:
            raise FetchError(field, url, f"HTTP 200 or 206 (got {status})")
        progress.start(part.name.removesuffix(PART_SUFFIX), total, offset)
        received = offset
        try:
            with part.open(mode) as out:
                while True:
                    chunk = response.read(CHUNK_BYTES)
                    if not chunk:
                        break
                    out.write(chunk)
                    received += len(chunk)
                    progress.update(len(chunk))
        except (OSError, http.client.HTTPException) as exc:  # reset, timeout, short read
            progress.finish("interrupted")
            raise _Interrupted(f"{type(exc).__name__} after {received} bytes") from None
        if total is not None and received < total:
            progress.finish("interrupted")
            raise _Interrupted(f"connection closed after {received} of {total} bytes")
        progress.finish("complete")


@contextlib.contextmanager
def _locked(folder: Path) -> Iterator[None]:
    """Create ``folder`` if needed and hold an exclusive advisory lock on it (POSIX).

    The lock is taken on the folder itself, so no lock file is left behind; folders created
    here are removed again if they are still empty at the end (nothing fetched).
    """
    created = []
    for parent in reversed((folder, *folder.parents)):
        if not parent.exists():
            created.append(parent)
    folder.mkdir(parents=True, exist_ok=True)
    fd = os.open(folder, os.O_RDONLY) if fcntl is not None else None
    try:
        if fd is not None:
            fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        if fd is not None:
            fcntl.flock(fd, fcntl.LOCK_UN)
            os.close(fd)
        for path in reversed(created):
            with contextlib.suppress(OSError):
                path.rmdir()  # only succeeds while empty


# ---------------------------------------------------------------------------------------------
# Verification and unpacking
# ---------------------------------------------------------------------------------------------


def _member_parts(info: zipfile.ZipInfo) -> tuple[str, ...] | None:
    """Path parts of a member; None for a name that would leave the target folder."""
    name = info.filename.replace("\\", "/")
    pure = PurePosixPath(name)
    if pure.is_absolute() or re.match(r"^[A-Za-z]:", name) or ".." in pure.parts:
        return None
    return tuple(p for p in pure.parts if p not in ("", "."))


def _expected_files(test_no: int, fmt: str) -> str:
    return {"ev5": f"{stem(test_no)}.EV5",
            "uds": "*.uds files (UDS-1992)",
            "iso": f"{test_no:05d}.mme with Channel/{test_no:05d}.chn"}[fmt]


#: Suffix of the file that names the test in a bundle, per format.
_KEY_SUFFIXES = MappingProxyType({"ev5": ".ev5", "uds": ".uds", "iso": ".mme"})


def _test_root(names: list[tuple[str, ...]], test_no: int, fmt: str) -> tuple[str, ...] | None:
    """Folder of the test's key file inside the zip (``()`` = top level), None if absent.

    The key file is ``v<test>.EV5`` (EV5), ``<test>.mme`` (ISO) or the first ``*.uds`` (UDS);
    only the files below its folder are unpacked, without that folder.
    """
    if fmt == "ev5":
        wanted = {f"{stem(test_no)}.ev5"}
    elif fmt == "iso":
        wanted = {f"{test_no:05d}.mme", f"{stem(test_no)}.mme"}
    else:
        wanted = None
    for parts in sorted(names):
        name = parts[-1].lower()
        if (name in wanted) if wanted is not None else name.endswith(".uds"):
            return parts[:-1]
    return None


def verify_bundle(path: str | os.PathLike, test_no: int, fmt: str = "ev5",
                  name: str | None = None) -> list[str]:
    """Check a downloaded bundle: a complete zip, CRCs correct, safe names, the expected test.

    Parameters
    ----------
    path : str or PathLike
        The zip file.
    test_no : int
        NHTSA test number it must hold.
    fmt : {"ev5", "uds", "iso"}
        Bundle format.
    name : str, optional
        Name of the bundle in messages (default: the file name).

    Returns
    -------
    list of str
        Member names (files only).

    Raises
    ------
    FetchError
        Not a zip / truncated (no end-of-central-directory record), a CRC mismatch or
        unreadable member (corrupt), a name outside the archive, no file of the expected test.
    """
    path = Path(path)
    field = f"{_field(test_no, fmt)}: bundle {name or path.name}"
    try:
        archive = zipfile.ZipFile(path)
    except zipfile.BadZipFile as exc:
        raise FetchError(field, f"{path.stat().st_size} bytes ({exc})",
                         "a complete zip archive (truncated or not a zip)") from None
    with archive:
        members = []
        for info in archive.infolist():
            parts = _member_parts(info)
            if parts is None:
                raise FetchError(field, info.filename, "member names inside the archive's "
                                                       "folder (no absolute paths, no '..')")
            members.append((info, parts))
        try:
            bad = archive.testzip()
        except (zipfile.BadZipFile, zlib.error, OSError, EOFError, NotImplementedError,
                ValueError) as exc:
            raise FetchError(field, f"unreadable member data ({exc})",
                             "a zip whose members all decompress (corrupt download)") from None
        if bad is not None:
            raise FetchError(field, f"CRC-32 mismatch in {bad}",
                             "a zip whose members all match their CRC-32 (corrupt download)")
        files = [parts for info, parts in members if not info.is_dir()]
        if _test_root(files, test_no, fmt) is None:
            key = [p for p in files if p[-1].lower().endswith(_KEY_SUFFIXES[fmt])] or files
            shown = ", ".join("/".join(p) for p in key[:5]) or "no files"
            raise FetchError(field, shown + (" ..." if len(key) > 5 else ""),
                             f"a bundle of test {test_no} holding {_expected_files(test_no, fmt)}")
        return ["/".join(p) for p in files]


def _extract(archive: zipfile.ZipFile, target: Path, test_no: int, fmt: str) -> None:
    """Extract the files below the test's folder in the zip (:func:`_test_root`) into
    ``target``."""
    members = [(info, _member_parts(info)) for info in archive.infolist() if not info.is_dir()]
    root = _test_root([parts for _, parts in members], test_no, fmt)
    for info, parts in members:
        if parts[:len(root)] != root:
            continue  # outside the test's folder (e.g. __MACOSX/)
        destination = target.joinpath(*parts[len(root):])
        destination.parent.mkdir(parents=True, exist_ok=True)
        with archive.open(info) as source, destination.open("wb") as out:
            shutil.copyfileobj(source, out)


def _check_test_number(folder: Path, test_no: int, fmt: str) -> None:
    """Read the unpacked test and check that it is test ``test_no``."""
    field = f"{_field(test_no, fmt)}: unpacked bundle"
    try:
        test = read_test(folder)
    except InputError as exc:
        raise FetchError(field, str(exc), f"a readable {FORMATS[fmt].description}") from None
    if test.test_no != test_no:
        raise FetchError(field, f"test {test.test_no} ({test.source})",
                         f"the files of test {test_no} (the bundle holds another test)")


def _unpack(zip_path: Path, folder: Path, test_no: int, fmt: str) -> None:
    """Unpack into a temporary sibling, check the test number, rename into place."""
    tmp = Path(tempfile.mkdtemp(prefix=f".{folder.name}.", suffix=".tmp", dir=folder.parent))
    try:
        with zipfile.ZipFile(zip_path) as archive:
            _extract(archive, tmp, test_no, fmt)
        _check_test_number(tmp, test_no, fmt)
        os.chmod(tmp, 0o777 & ~_umask())
        try:
            os.rename(tmp, folder)
        except OSError:
            if not folder.is_dir():
                raise
            shutil.rmtree(tmp)  # another process placed the same test meanwhile
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


# ---------------------------------------------------------------------------------------------
# Entry point
# ---------------------------------------------------------------------------------------------


def fetch_test(test_no: Any, fmt: str = "ev5", *, cache: str | os.PathLike | None = None,
               base: str | None = None, progress: Progress | None = None,
               retries: int = DEFAULT_RETRIES, retry_wait_s: float = DEFAULT_RETRY_WAIT_S,
               timeout_s: float = DEFAULT_TIMEOUT_S) -> Path:
    """Make sure one NHTSA test is in the cache; download, verify and unpack it if not.

    Parameters
    ----------
    test_no : int or str
        NHTSA test number (:func:`parse_test_number`).
    fmt : {"ev5", "uds", "iso"}
        Bundle format.
    cache : str or PathLike, optional
        Cache root (default :func:`default_cache`).
    base : str, optional
        Base address of the server (default :func:`base_url`).
    progress : Progress, optional
        Progress output (default: on stderr).
    retries : int
        Extra attempts after an interrupted transfer, each resuming where the last stopped [-].
    retry_wait_s : float
        Pause before each retry [s].
    timeout_s : float
        Network timeout of the connection and of each read [s].

    Returns
    -------
    Path
        The test folder ``<cache>/<format>/v05146`` (already there: returned unchanged).

    Raises
    ------
    FetchError
        One message: no connection, HTTP error, transfer still interrupted after the retries
        (the part file is kept for the next call), a truncated or corrupt zip or a bundle of
        another test (the download is deleted).  Nothing is placed in the cache then.
    """
    number = parse_test_number(test_no)
    fmt = check_format(fmt)
    validate({"retries": retries, "retry_wait_s": retry_wait_s, "timeout_s": timeout_s}, OPTIONS_SCHEMA, "")
    folder = test_folder(number, fmt, cache)
    if folder.is_dir():
        return folder
    url = bundle_url(number, fmt, base)
    progress = Progress() if progress is None else progress
    field = _field(number, fmt)
    part = folder.parent / (bundle_name(number, fmt) + PART_SUFFIX)
    with _locked(folder.parent):
        if folder.is_dir():  # fetched by another process while we waited
            return folder
        attempt = 0
        while True:
            try:
                _download(url, part, field=field, progress=progress, timeout_s=timeout_s)
                break
            except _Interrupted as exc:
                if attempt >= int(retries):
                    size = part.stat().st_size if part.exists() else 0
                    raise FetchError(field, url, f"a complete download ({exc}; {size} bytes kept "
                                                 f"in {part}: run again to resume)") from None
                attempt += 1
                time.sleep(retry_wait_s)
        try:
            verify_bundle(part, number, fmt, name=bundle_name(number, fmt))
            _unpack(part, folder, number, fmt)
        except FetchError as exc:
            part.unlink(missing_ok=True)
            raise FetchError(exc.field, exc.value, exc.allowed + " (download deleted)") from None
        part.unlink(missing_ok=True)
    return folder


def find_or_fetch(test_no: Any, fmt: str = "ev5", *, fetch: bool = False,
                  cache: str | os.PathLike | None = None, **kwargs) -> Path:
    """The cached folder of a test; fetched first when absent and ``fetch`` is true.

    Raises
    ------
    InputError
        The test is not in the cache and ``fetch`` is false (naming the command that fetches
        it), or the fetch fails (:func:`fetch_test`).
    """
    number = parse_test_number(test_no)
    folder = test_folder(number, fmt, cache)
    if folder.is_dir():
        return folder
    if not fetch:
        raise InputError(_field(number, fmt), str(folder),
                         f"a test in the cache (fetch it with `sidecrash fetch nhtsa {number} "
                         f"--format {check_format(fmt)}`, or allow fetching)")
    return fetch_test(number, fmt, cache=cache, **kwargs)
