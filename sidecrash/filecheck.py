"""Paths given by a user, checked before anything is read, simulated or written.

Every operating-system problem with a path becomes one :class:`~sidecrash.errors.InputError`
naming the option, the path and what is allowed, before the work starts:

* :func:`check_path_text`: the text of a path (not empty, no NUL byte, each name at most
  :data:`MAX_NAME_BYTES` and the whole at most :data:`MAX_PATH_BYTES`, POSIX ``NAME_MAX`` and
  ``PATH_MAX``);
* :func:`check_input_file`: an existing regular file; a FIFO, device or socket is refused
  *before it is opened* (opening a FIFO without a writer blocks for ever, ``/dev/zero`` never
  ends), and so is a dangling symbolic link or a folder;
* :func:`open_regular`: opens a file without blocking and checks on the open descriptor that it
  is a regular file (no window between the check and the open);
* :func:`check_output_folder` and :func:`check_output_file`: a place that can be written, probed
  by creating and removing a temporary entry in the nearest existing folder (so a read-only file
  system, ``/proc``, a folder without write permission or a dangling link are found before a
  simulation runs, and nothing stays behind); the files a command will write must not be
  folders.
"""
from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import IO, Any

from .errors import InputError

__all__ = [
    "MAX_NAME_BYTES",
    "MAX_PATH_BYTES",
    "check_path_text",
    "check_input_file",
    "open_regular",
    "check_output_folder",
    "prefixed",
    "check_output_file",
    "check_arguments",
    "path_argument",
]

#: Longest file or folder name [bytes of UTF-8] (POSIX NAME_MAX on Linux).
MAX_NAME_BYTES = 255

#: Longest path [bytes of UTF-8] (PATH_MAX on Linux, with its terminating NUL).
MAX_PATH_BYTES = 4095

_KINDS = ((stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISCHR, "a character device"),
          (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"), (stat.S_ISDIR, "a folder"))


def _kind(mode: int) -> str:
    for test, name in _KINDS:
        if test(mode):
            return name
    return "not a regular file"


def check_path_text(path: str | os.PathLike, field: str) -> Path:
    """``path`` as a :class:`~pathlib.Path` if its text can name a file.

    Raises
    ------
    InputError
        An empty path, a NUL byte, a name longer than :data:`MAX_NAME_BYTES` or a path longer
        than :data:`MAX_PATH_BYTES` bytes.
    """
    text = os.fspath(path)
    if isinstance(text, bytes):
        text = os.fsdecode(text)
    if text == "" or text.strip() == "":
        raise InputError(field, text, "a path (an empty one would mean the working folder)")
    if "\x00" in text:
        raise InputError(field, text, "a path without NUL bytes")
    raw = os.fsencode(text)
    if len(raw) > MAX_PATH_BYTES:
        raise InputError(field, text, f"a path of at most {MAX_PATH_BYTES} bytes")
    longest = max((len(part) for part in raw.split(b"/")), default=0)
    if longest > MAX_NAME_BYTES:
        raise InputError(field, text, f"file and folder names of at most {MAX_NAME_BYTES} bytes "
                                      f"(one has {longest})")
    return Path(text)


def _stat_problem(path: Path) -> str | None:
    """Why ``path`` cannot be read as a file (None: it is an existing regular file)."""
    try:
        info = os.stat(path)
    except FileNotFoundError:
        if os.path.lexists(path):
            return f"an existing file (this is a dangling symbolic link to {os.readlink(path)})"
        return "an existing file"
    except OSError as exc:
        return f"a file that can be reached ({exc.strerror or exc})"
    if not stat.S_ISREG(info.st_mode):
        kind = _kind(info.st_mode)
        if kind == "a folder":
            return "a file, not a folder"
        return f"a regular file (this is {kind}: special files are refused, they can block or never end)"
    return None


def check_input_file(path: str | os.PathLike, field: str, allowed: str | None = None) -> Path:
    """``path`` as a Path if it is an existing regular file (links followed).

    Parameters
    ----------
    allowed : str, optional
        Replaces the message's text for a missing file (how to make it).

    Raises
    ------
    InputError
        :func:`check_path_text`, a missing file (or a dangling link), a folder, a FIFO, device or
        socket, a path that cannot be reached.
    """
    path = check_path_text(path, field)
    problem = _stat_problem(path)
    if problem is not None:
        if allowed is not None and problem == "an existing file":
            problem = allowed
        raise InputError(field, str(path), problem)
    return path


@contextlib.contextmanager
def open_regular(path: str | os.PathLike, field: str) -> Iterator[IO[bytes]]:
    """Open ``path`` for reading in binary mode, refusing anything but a regular file.

    The file is opened with ``O_NONBLOCK`` (a FIFO without a writer does not block) and its
    type checked on the open descriptor; then blocking mode is restored.

    Raises
    ------
    InputError
        As :func:`check_input_file`.
    """
    path = check_path_text(path, field)
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError:
        raise InputError(field, str(path), _stat_problem(path) or "a readable file") from None
    try:
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            kind = _kind(mode)
            raise InputError(field, str(path), "a file, not a folder" if kind == "a folder" else
                             f"a regular file (this is {kind}: special files are refused)")
        if hasattr(os, "set_blocking"):
            os.set_blocking(fd, True)
        handle = os.fdopen(fd, "rb")
    except BaseException:
        os.close(fd)
        raise
    with handle:
        yield handle


def _nearest_existing(path: Path) -> Path:
    for candidate in (path, *path.parents):
        if os.path.lexists(candidate):
            return candidate
    return Path(".")


def _probe_folder(folder: Path, field: str, shown: Path) -> None:
    """Create and remove a temporary folder in ``folder`` (the write test)."""
    try:
        os.rmdir(tempfile.mkdtemp(prefix=".sidecrash-probe.", dir=folder))
    except OSError as exc:
        raise InputError(field, str(shown), f"a folder that can be written ({folder}: "
                                            f"{exc.strerror or exc})") from None


def check_output_folder(path: str | os.PathLike, field: str, names: Iterable[str] = ()) -> Path:
    """``path`` as a Path if a folder can be created there (or is there) and ``names`` written in it.

    Nothing is left behind: the write test creates and removes a temporary folder.

    Raises
    ------
    InputError
        :func:`check_path_text`; a file, a dangling link or a special file at ``path`` or one of
        its parents; a place that cannot be written (read-only, ``/proc``, permissions); a folder
        (or special file) where one of ``names`` goes.
    """
    path = check_path_text(path, field)
    existing = _nearest_existing(path)
    if os.path.islink(existing) and not os.path.exists(existing):
        raise InputError(field, str(path), f"a folder path ({existing} is a dangling symbolic link "
                                           f"to {os.readlink(existing)})")
    try:
        info = os.stat(existing)
    except OSError as exc:
        raise InputError(field, str(path), f"a folder that can be reached ({exc.strerror or exc})") from None
    if not stat.S_ISDIR(info.st_mode):
        what = "a folder (created if missing), not an existing file" if existing == path else (
            f"a folder path; {existing} is {'a file' if stat.S_ISREG(info.st_mode) else _kind(info.st_mode)}")
        raise InputError(field, str(path), what)
    _probe_folder(existing, field, path)
    for name in names:
        target = path / name
        try:
            mode = os.lstat(target).st_mode
        except FileNotFoundError:
            continue
        except OSError as exc:
            raise InputError(field, str(path), f"a folder where {name} can be written ({exc.strerror or exc})") from None
        if not (stat.S_ISREG(mode) or stat.S_ISLNK(mode)):
            raise InputError(field, str(path), f"a folder where {name} can be written ({target} is {_kind(mode)})")
        if stat.S_ISLNK(mode) and os.path.isdir(target):
            raise InputError(field, str(path), f"a folder where {name} can be written ({target} is a link to a folder)")
    return path


def check_output_file(path: str | os.PathLike, field: str) -> Path:
    """``path`` as a Path if a file can be written there (its folder created if missing).

    Raises
    ------
    InputError
        As :func:`check_output_folder` for its folder, or ``path`` a folder or special file.
    """
    path = check_path_text(path, field)
    if path.name in ("", ".", ".."):
        raise InputError(field, str(path), "a file name, not a folder")
    check_output_folder(path.parent, field)
    try:
        mode = os.lstat(path).st_mode
    except FileNotFoundError:
        return path
    except OSError as exc:
        raise InputError(field, str(path), f"a file that can be written ({exc.strerror or exc})") from None
    if stat.S_ISLNK(mode) and os.path.isdir(path):
        raise InputError(field, str(path), "a file, not a link to a folder")
    if not (stat.S_ISREG(mode) or stat.S_ISLNK(mode)):
        raise InputError(field, str(path), f"a file that can be written (this is {_kind(mode)})")
    return path


#: The endings a command writes after an output prefix.
PREFIX_SUFFIXES = (".csv", ".md")


def prefixed(prefix: str | os.PathLike, suffix: str) -> Path:
    """The file ``prefix`` + ``suffix`` of an output prefix (``--out results/v1.2`` gives
    ``results/v1.2.csv``: a dot in the prefix is kept). A prefix that already ends in one of
    :data:`PREFIX_SUFFIXES` has that ending replaced (``--out results/validation.csv`` gives
    ``results/validation.csv`` and ``results/validation.md``)."""
    prefix = Path(prefix)
    if prefix.suffix in PREFIX_SUFFIXES:
        prefix = prefix.with_suffix("")
    return prefix.with_name(prefix.name + suffix)


def path_argument(text: str) -> Path:
    """``type=`` of a path option: refuses an empty path (``Path("")`` would be the working
    folder) as a usage error, exit status 2."""
    import argparse

    if text.strip() == "":
        raise argparse.ArgumentTypeError("an empty path (it would mean the working folder); give a path")
    return Path(text)


def _special(path_text: str) -> str | None:
    """The kind of special file at ``path_text`` (None: absent, a file, a folder or unreadable)."""
    try:
        mode = os.stat(path_text).st_mode
    except (OSError, ValueError):
        return None
    if stat.S_ISREG(mode) or stat.S_ISDIR(mode):
        return None
    return _kind(mode)


def check_arguments(values: dict[str, Any], names: dict[str, str] | None = None) -> None:
    """Checks common to every command's arguments (``vars(args)``), before its handler runs.

    Every text or path argument: no NUL byte (no operating system can take it); every path
    argument and every text argument naming an existing file: not a FIFO, device or socket
    (reading one can block for ever or never end).

    Parameters
    ----------
    values : dict
        Argument name -> value.
    names : dict, optional
        Argument name -> how messages name it (``--out``, ``scenario``); default ``--name``.

    Raises
    ------
    InputError
        Named after the argument.
    """
    for name, value in values.items():
        items = value if isinstance(value, (list, tuple)) else [value]
        flag = (names or {}).get(name, "--" + name.replace("_", "-"))
        for item in items:
            if not isinstance(item, (str, os.PathLike)):
                continue
            text = os.fspath(item)
            if not isinstance(text, str):
                continue
            if "\x00" in text:
                raise InputError(flag, text, "a value without NUL bytes")
            if isinstance(item, os.PathLike) or os.sep in text or text.endswith((".yaml", ".yml", ".csv")):
                kind = _special(text)
                if kind is not None:
                    raise InputError(flag, text, f"a regular file or folder (this is {kind}: special "
                                                 "files are refused, they can block or never end)")
