"""Where a study configuration writes: one folder per configuration.

The ``output`` section of the workflow's config has one key, ``name``: the results of a config
go to ``results/<name>/`` and its figures and report to ``reports/<name>/``. The default study
(``config/config.yaml``, name ``study``) and the CI grid (``config/ci.yaml``, name ``ci``)
therefore never write each other's files; only ``reports/study/figures/`` is committed.
"""
from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .errors import InputError
from .studyconfig import section_defaults

__all__ = ["DEFAULT_OUTPUT", "NAME_PATTERN", "StudyDirs", "study_dirs", "DEFAULT_STUDY_NAME"]

#: Name of the default study's folders (config/config.yaml).
DEFAULT_STUDY_NAME = "study"

#: Defaults of the ``output`` configuration section, read from the workflow config schema.
DEFAULT_OUTPUT: dict[str, Any] = section_defaults("output")

#: Allowed folder names: a letter or digit, then letters, digits, ``.``, ``_`` or ``-``.
NAME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9._-]*$"

#: Top-level folders of results and of reports (relative to the working directory).
RESULTS_ROOT, REPORTS_ROOT = "results", "reports"


@dataclass(frozen=True)
class StudyDirs:
    """Output folders of one configuration (relative paths, POSIX separators)."""

    name: str
    results: str
    reports: str

    @property
    def figures(self) -> str:
        """Folder of the figures."""
        return f"{self.reports}/figures"

    @property
    def report(self) -> str:
        """The HTML report."""
        return f"{self.reports}/report.html"

    def result(self, relative: str) -> str:
        """A file in the results folder."""
        return f"{self.results}/{relative}"

    def figure(self, name: str, suffix: str = "png") -> str:
        """A figure file."""
        return f"{self.figures}/{name}.{suffix}"


def study_dirs(output: Mapping[str, Any] | None) -> StudyDirs:
    """The folders of a config's ``output`` section (``{"name": ...}``; None: the defaults).

    Raises
    ------
    InputError
        A name that is not a plain folder name (:data:`NAME_PATTERN`).
    """
    name = (output or {}).get("name", DEFAULT_OUTPUT["name"])
    if not isinstance(name, str) or not re.match(NAME_PATTERN, name) or name in {".", ".."}:
        raise InputError("output.name", name, "a folder name of letters, digits, '.', '_' or '-' (e.g. study, ci)")
    return StudyDirs(name, str(Path(RESULTS_ROOT, name).as_posix()), str(Path(REPORTS_ROOT, name).as_posix()))
