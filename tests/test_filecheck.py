"""sidecrash.filecheck: paths checked before anything is read or written (issue 24 item 4)."""
from __future__ import annotations

import os

import pytest

from sidecrash import filecheck
from sidecrash.errors import InputError


@pytest.mark.parametrize("text, needle", [
    ("", "empty"), ("  ", "empty"), ("a\x00b", "NUL"), ("n" * 256, "at most 255 bytes"),
    ("/".join(["d" * 100] * 41), "at most 4095 bytes"), ("\u00e9" * 128, "at most 255 bytes"),  # 256 bytes of UTF-8
])
def test_path_text(text, needle):
    with pytest.raises(InputError, match=needle):
        filecheck.check_path_text(text, "--out")


def test_path_text_at_the_limits_passes():
    assert filecheck.check_path_text("n" * filecheck.MAX_NAME_BYTES, "--out").name == "n" * 255


def test_input_file_kinds(tmp_path):
    regular = tmp_path / "f.yaml"
    regular.write_text("{}")
    assert filecheck.check_input_file(regular, "x") == regular
    link = tmp_path / "link.yaml"
    os.symlink(regular, link)
    assert filecheck.check_input_file(link, "x") == link  # links to files are followed
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    dangling = tmp_path / "dangling"
    os.symlink(tmp_path / "gone", dangling)
    for path, needle in ((fifo, "FIFO"), ("/dev/null", "character device"), (tmp_path, "not a folder"),
                         (dangling, "dangling symbolic link"), (tmp_path / "none", "an existing file")):
        with pytest.raises(InputError, match=needle):
            filecheck.check_input_file(path, "x")
    with pytest.raises(InputError, match="make it first"):
        filecheck.check_input_file(tmp_path / "none", "x", allowed="make it first")


def test_open_regular_does_not_block_on_a_fifo(tmp_path):
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    with pytest.raises(InputError, match="FIFO"):  # O_NONBLOCK: returns at once without a writer
        with filecheck.open_regular(fifo, "x"):
            pass
    regular = tmp_path / "f"
    regular.write_bytes(b"abc")
    with filecheck.open_regular(regular, "x") as handle:
        assert handle.read() == b"abc"


def test_output_folder_probe_leaves_nothing(tmp_path):
    assert filecheck.check_output_folder(tmp_path / "a" / "b", "--out", ["s.json"]) == tmp_path / "a" / "b"
    assert list(tmp_path.iterdir()) == []
    (tmp_path / "c").mkdir()
    filecheck.check_output_folder(tmp_path / "c", "--out")
    assert list((tmp_path / "c").iterdir()) == []


@pytest.mark.parametrize("make, needle", [
    (lambda t: "/proc/sidecrash/x", "can be written"),
    (lambda t: (t / "file").write_text("x") and t / "file" / "sub", "is a file"),
    (lambda t: os.symlink(t / "gone", t / "l") or t / "l", "dangling symbolic link"),
    (lambda t: (t / "o" / "s.json").mkdir(parents=True) or t / "o", "s.json"),
    (lambda t: os.symlink(t, t / "lnk") or (t / "o2").mkdir() or os.symlink(t, t / "o2" / "s.json") or t / "o2",
     "link to a folder"),
])
def test_output_folder_refusals(tmp_path, make, needle):
    with pytest.raises(InputError, match=needle):
        filecheck.check_output_folder(make(tmp_path), "--out", ["s.json"])


def test_output_file(tmp_path):
    assert filecheck.check_output_file(tmp_path / "new" / "t.csv", "--out") == tmp_path / "new" / "t.csv"
    assert not (tmp_path / "new").exists()
    for path, needle in ((tmp_path, "folder"), (tmp_path / "..", "a file name"), ("/dev/null", "character device"),
                         ("/proc/x/t.csv", "can be written")):
        with pytest.raises(InputError, match=needle):
            filecheck.check_output_file(path, "--out")


def test_check_arguments_names_the_option(tmp_path):
    fifo = tmp_path / "p.yaml"
    os.mkfifo(fifo)
    with pytest.raises(InputError, match="^--params: "):
        filecheck.check_arguments({"params": str(fifo)})
    with pytest.raises(InputError, match="^scenario: "):
        filecheck.check_arguments({"scenario": fifo}, {"scenario": "scenario"})
    with pytest.raises(InputError, match="NUL"):
        filecheck.check_arguments({"set": ["a=b\x00"]})
    filecheck.check_arguments({"params": "sedan-2001", "esi": [1.0], "out": tmp_path / "new"})


@pytest.mark.parametrize("prefix, csv, md", [
    ("results/validation", "results/validation.csv", "results/validation.md"),
    ("results/v1.2", "results/v1.2.csv", "results/v1.2.md"),  # a dot in the prefix is kept
    ("results/validation.csv", "results/validation.csv", "results/validation.md"),  # the ending is replaced
    ("fit.md", "fit.csv", "fit.md"),
])
def test_prefixed(prefix, csv, md):
    assert str(filecheck.prefixed(prefix, ".csv")) == csv
    assert str(filecheck.prefixed(prefix, ".md")) == md
