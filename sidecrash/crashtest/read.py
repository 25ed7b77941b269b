"""One entry point for every crash-test format: :func:`read_test` picks the reader by the files.

EV5 ASCII X-Y (:mod:`sidecrash.crashtest.ev5`), UDS-1992 (:mod:`sidecrash.crashtest.uds`) and
ISO-MME (:mod:`sidecrash.crashtest.isomme`) all give the same
:class:`~sidecrash.crashtest.model.CrashTest` (reference ``CrashTestFormats``).
"""
from __future__ import annotations

import os
from pathlib import Path

from ..errors import InputError
from . import isomme
from .ev5 import EV5_SUFFIX, read_ev5
from .model import CrashTest
from .uds import UDS_SUFFIX, is_uds_file, read_uds

__all__ = ["read_test"]


def read_test(path) -> CrashTest:
    """Read one NHTSA test.

    Parameters
    ----------
    path : str or PathLike
        One of: a folder holding ``v<test>.EV5`` and its signal files; the ``.EV5`` file
        itself; a UDS-1992 file (``*.uds``, or any file starting with the ``UDS-1992`` tag);
        a folder of UDS-1992 files of one test (used when the folder has no ``.EV5``); an
        ISO-MME ``<test>.mme`` file or its folder (read by :func:`sidecrash.crashtest.isomme.read_mme`).

    Returns
    -------
    CrashTest
        Metadata tables; channels are read on demand by :meth:`CrashTest.channel`.

    Raises
    ------
    InputError
        One error naming the file and line (EV5) or record / byte offset (UDS) and field.
    """
    target = Path(path) if isinstance(path, (str, os.PathLike)) else None
    if target is None or not (target.is_dir() or target.is_file()):
        problem = ("path", path if target is None else str(target),
                   "an existing folder, .EV5 file, UDS-1992 file or ISO-MME .mme file")
    elif isomme.is_mme(target):
        return isomme.read_mme(target)
    elif target.is_dir():
        entries = sorted(p for p in target.iterdir() if p.is_file())
        ev5 = [p for p in entries if p.suffix.lower() == EV5_SUFFIX]
        uds = [p for p in entries if p.suffix.lower() == UDS_SUFFIX]
        if len(ev5) == 1:
            return read_ev5(ev5[0])
        if uds and not ev5:
            return read_uds(uds, target)
        problem = ((f"{target}: EV5 file", ", ".join(p.name for p in ev5), "exactly one v<test>.EV5 file per folder")
                   if ev5 else (f"{target}", "no .EV5 or .uds file",
                                "a folder with v<test>.EV5 (EV5 ASCII X-Y) or UDS-1992 *.uds files"))
    elif target.suffix.lower() == EV5_SUFFIX:
        return read_ev5(target)
    elif is_uds_file(target):
        return read_uds([target], target)
    else:
        problem = (f"{target}", "unrecognised file", "a v<test>.EV5 file, a UDS-1992 file or a folder of them")
    raise InputError(*problem)
