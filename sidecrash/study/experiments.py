"""Crash tests beside the model (the ``experiments`` section; the paper's Figs. 18-19, Table 5).

This is the "Experiments" section of the former ``sidecrash/study.py``, unchanged but for its
imports: it is moved into :mod:`sidecrash.crashtest` on another branch, whose version replaces
this file at the merge.

:func:`check_experiments` checks the list of tests (``{nhtsa: path, options: {...}}`` for an
NHTSA download read by :func:`sidecrash.experiment.metrics_from_test`, ``{nhtsa_test: N,
format: ev5|uds|iso, options: {...}}`` for a test by number in the cache of
:mod:`sidecrash.fetch`, fetched when ``experiments.fetch`` is true, ``{table: path}`` for a
table of already-derived metrics read by :func:`sidecrash.experiment.metrics_table`; relative
paths resolved against the working directory); :func:`experiments_table` derives one row per
test under the simulation summary's column names (``results/experiments.parquet``).
"""
from __future__ import annotations

import logging
import math
import traceback
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ..atomic import atomic_write_parquet
from ..columns import ERROR_COLUMN, NOTES_COLUMN, STATUS_COLUMN, STATUS_FAILED, STATUS_OK
from ..errors import InputError
from ..params import load_parameter_set
from ..schema import finite_number, require_keys

__all__ = [
    "DEFAULT_EXPERIMENTS",
    "EXPERIMENT_COLUMNS",
    "EXPERIMENT_METRICS",
    "EXPERIMENT_OPTIONS",
    "ExperimentEntry",
    "check_experiments",
    "experiment_input_files",
    "experiments_table",
    "write_experiments",
]

log = logging.getLogger(__name__)


def _finite(name: str, value: Any) -> float:
    return finite_number(name, value)


def _positive(name: str, value: Any) -> float:
    return finite_number(name, value, positive=True)


# --------------------------------------------------------------------------------------------
# Experiments: crash tests beside the model (Figs. 18-19, Table 5)
# --------------------------------------------------------------------------------------------

#: Defaults of the ``experiments`` configuration section (the same as the workflow schema's).
DEFAULT_EXPERIMENTS: dict[str, Any] = {
    "tests": [],
    "allow_failed_tests": False,
    "min_tests_fit": 5,
    "mass_class_tolerance_kg": 250.0,
    "fetch": False,
}

#: Keys of a test entry naming its input: an NHTSA download, an NHTSA test by number (in the
#: cache of :mod:`sidecrash.fetch`) or a table of derived metrics.
EXPERIMENT_INPUTS = ("nhtsa", "nhtsa_test", "table")

#: Entry kinds read by :func:`sidecrash.experiment.metrics_from_test`.
NHTSA_KINDS = ("nhtsa", "nhtsa_test")

#: Bundle format of an ``nhtsa_test`` entry without ``format``.
DEFAULT_TEST_FORMAT = "ev5"

#: Options of an ``nhtsa`` entry: keyword arguments of
#: :func:`sidecrash.experiment.metrics_from_test`.
EXPERIMENT_OPTIONS = ("params", "seat", "side", "crush", "crash3", "elastic_fraction", "crush_centre_u_m",
                      "t_end_s", "kinematics_channels", "assume_es2re")

#: Keys of an ``options.crush`` profile mapping (depths in mm or m, one of the two).
CRUSH_PROFILE_KEYS = ("crush_mm", "crush_m", "width_m", "centre_u_m", "source")

#: Leading columns of the experiments table: the row number, the config entry and the row
#: within it, the input kind and path (as configured), status, error and provenance.
EXPERIMENT_COLUMNS = ("experiment", "entry", "row", "input_kind", "input_path", STATUS_COLUMN, ERROR_COLUMN, "source")

#: Metric columns every experiments table has (NaN where a test does not give them); the names
#: of the simulation summary.
EXPERIMENT_METRICS = (
    "struck_mass_kg", "E_SI_kJ", "E_KB0_kJ", "E_KB_END_kJ", "W_DB_kJ", "delta_v_B_kmh", "t_END_s", "HIC36",
    "rib_deflection_mm", "P_head_AIS2", "P_head_AIS3", "P_head_AIS4", "P_torso_AIS3", "P_torso_AIS4",
    "P_joint_AIS3", "P_joint_AIS4",
)

#: Text column of the caveats of a row.


@dataclass(frozen=True)
class ExperimentEntry:
    """A checked entry of ``experiments.tests``.

    Attributes
    ----------
    index : int
        Position in the list.
    kind : str
        ``nhtsa``, ``nhtsa_test`` or ``table``.
    path : str
        The path as configured (``nhtsa_test``: the test number and format, ``5146 (ev5)``;
        its cache folder is ``resolved``).
    resolved : Path
        The path resolved against the working directory.
    options : dict
        Keyword arguments for :func:`sidecrash.experiment.metrics_from_test` (``nhtsa`` and
        ``nhtsa_test``).
    test_no : int or None
        NHTSA test number (``nhtsa_test`` only).
    fmt : str or None
        Bundle format ``ev5``, ``uds`` or ``iso`` (``nhtsa_test`` only).
    """

    index: int
    kind: str
    path: str
    resolved: Path
    options: dict[str, Any]
    test_no: int | None = None
    fmt: str | None = None


def _resolve_path(path: str, cwd: str | Path | None) -> Path:
    p = Path(path).expanduser()
    return p if p.is_absolute() else Path(cwd if cwd is not None else Path.cwd()) / p


def _experiment_options(name: str, value: Any) -> dict[str, Any]:
    """Check the options of an nhtsa entry and turn them into metrics_from_test arguments."""
    from .. import experiment

    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise InputError(name, value, "a mapping of options: " + ", ".join(EXPERIMENT_OPTIONS))
    unknown = sorted(str(k) for k in set(value) - set(EXPERIMENT_OPTIONS))
    if unknown:
        raise InputError(f"{name}.{unknown[0]}", value[unknown[0]], "one of the options: " + ", ".join(EXPERIMENT_OPTIONS))
    out: dict[str, Any] = {}
    for key, item in value.items():
        where = f"{name}.{key}"
        if key == "params":
            if not isinstance(item, str) or not item:
                raise InputError(where, item, "a bundled parameter-set name or a YAML file")
            try:
                load_parameter_set(item)
            except InputError as exc:
                raise InputError(where, exc.value, exc.allowed) from None
            out[key] = item
        elif key == "seat":
            if isinstance(item, bool) or not isinstance(item, (str, int)):
                raise InputError(where, item, "a seat code such as '01' (driver)")
            out[key] = item
        elif key == "side":
            if item not in (None, "left", "right"):
                raise InputError(where, item, "left, right or null (from the test)")
            out[key] = item
        elif key == "crush":
            out[key] = _crush_option(where, item)
        elif key == "crash3":
            if item is None:
                out[key] = None
                continue
            if not isinstance(item, Mapping):
                raise InputError(where, item, "a mapping with A_N_per_m, B_N_per_m2 and optionally G_N, source")
            try:
                out[key] = experiment._crash3_from(dict(item))
            except InputError as exc:
                field = exc.field.split(".", 1)[1] if exc.field.startswith("crash3.") else ""
                raise InputError(f"{where}.{field}" if field else where, exc.value, exc.allowed) from None
        elif key == "elastic_fraction":
            if item is None:
                out[key] = None
                continue
            number = _finite(where, item)
            if not 0.0 <= number < 1.0:
                raise InputError(where, item, "a number 0 <= e < 1, or null for the parameter set's")
            out[key] = number
        elif key == "t_end_s":
            out[key] = None if item is None else _positive(where, item)
        elif key == "crush_centre_u_m":
            out[key] = _finite(where, item)
        elif key == "kinematics_channels":
            if item is not None and (not isinstance(item, (list, tuple)) or not item
                                     or any(isinstance(c, bool) or not isinstance(c, int) or c < 1 for c in item)):
                raise InputError(where, item, "a non-empty list of curve numbers (integers >= 1), or null")
            out[key] = None if item is None else [int(c) for c in item]
        else:  # assume_es2re
            if not isinstance(item, bool):
                raise InputError(where, item, "true or false")
            out[key] = item
    return out


def _crush_option(where: str, item: Any) -> Any:
    from .. import experiment

    if item is None or item == "test":
        return item
    if not isinstance(item, Mapping):
        raise InputError(where, item, "null, 'test' (the test's DPD1..DPD6 over LENCNT) or a profile mapping "
                                      "{crush_mm | crush_m, width_m, centre_u_m, source}")
    unknown = sorted(str(k) for k in set(item) - set(CRUSH_PROFILE_KEYS))
    if unknown:
        raise InputError(f"{where}.{unknown[0]}", item[unknown[0]], "one of the keys: " + ", ".join(CRUSH_PROFILE_KEYS))
    depths = [k for k in ("crush_mm", "crush_m") if k in item]
    if len(depths) != 1 or "width_m" not in item:
        raise InputError(where, dict(item), "exactly one of crush_mm [mm] or crush_m [m] (C1 foremost), and width_m [m]")
    values = item[depths[0]]
    if not isinstance(values, (list, tuple)):
        raise InputError(f"{where}.{depths[0]}", values, "a list of crush depths")
    centre = item.get("centre_u_m", 0.0)
    source = str(item.get("source", "experiments config"))
    try:
        if depths[0] == "crush_mm":
            return experiment.CrushProfile.from_mm(values, item["width_m"], centre, source)
        return experiment.CrushProfile(tuple(values), item["width_m"], centre, source)
    except InputError as exc:
        raise InputError(f"{where}.{exc.field}", exc.value, exc.allowed) from None


def check_experiments(config: Mapping[str, Any], cwd: str | Path | None = None,
                      read_tables: bool = True) -> list[ExperimentEntry]:
    """Check the ``experiments`` section and return its test entries.

    Parameters
    ----------
    config : Mapping
        The ``experiments`` section, every key of :data:`DEFAULT_EXPERIMENTS`: ``tests`` (a
        list of entries ``{nhtsa: path, options: {...}}``, ``{nhtsa_test: N, format: ev5,
        options: {...}}`` or ``{table: path}``), ``min_tests_fit`` (integer >=
        :data:`sidecrash.riskfit.MIN_FIT_POINTS`), ``mass_class_tolerance_kg`` [kg] (> 0) and
        ``fetch`` (true: an ``nhtsa_test`` missing from the cache is fetched when the table is
        derived; false: it must be in the cache).
    cwd : str or Path, optional
        Folder that relative paths are resolved against (default: the working directory).
    read_tables : bool
        Also read every metrics table (:func:`sidecrash.experiment.metrics_table`), so that a bad
        table stops the run before any job starts. NHTSA downloads are only checked to exist.

    Returns
    -------
    list of ExperimentEntry

    Raises
    ------
    InputError
        Named ``experiments.<key>`` or ``experiments.tests[k].<key>``: an unknown or missing
        key, an entry with not exactly one of ``nhtsa``, ``nhtsa_test`` and ``table``, a path that
        does not exist, a bad test number or format, a test missing from the cache without
        ``fetch``, options on a table entry, a bad option value, or a bad metrics table
        (file:line: column).
    """
    from .. import experiment, fetch
    from ..analysis import riskfit

    config = require_keys("experiments", config, DEFAULT_EXPERIMENTS)
    minimum = config["min_tests_fit"]
    if isinstance(minimum, bool) or not isinstance(minimum, int) or minimum < riskfit.MIN_FIT_POINTS:
        raise InputError("experiments.min_tests_fit", minimum, f"an integer >= {riskfit.MIN_FIT_POINTS} (two coefficients and one "
                                                               "degree of freedom)")
    _positive("experiments.mass_class_tolerance_kg", config["mass_class_tolerance_kg"])
    if not isinstance(config["allow_failed_tests"], bool):
        raise InputError("experiments.allow_failed_tests", config["allow_failed_tests"], "true or false")
    if not isinstance(config["fetch"], bool):
        raise InputError("experiments.fetch", config["fetch"], "true or false")
    tests = config["tests"]
    if not isinstance(tests, (list, tuple)):
        raise InputError("experiments.tests", tests, "a list of test entries ({nhtsa: path} or {table: path}); [] for none")
    entries = []
    for k, item in enumerate(tests):
        name = f"experiments.tests[{k}]"
        if not isinstance(item, Mapping):
            raise InputError(name, item, "a mapping {nhtsa: path, options: {...}} or {table: path}")
        allowed = (*EXPERIMENT_INPUTS, "options", "format")
        extra = sorted(str(key) for key in set(item) - set(allowed))
        if extra:
            raise InputError(f"{name}.{extra[0]}", item[extra[0]], "one of the keys: " + ", ".join(allowed))
        kinds = [key for key in EXPERIMENT_INPUTS if key in item]
        if len(kinds) != 1:
            raise InputError(name, dict(item), "exactly one of nhtsa (an NHTSA download: folder, .EV5, UDS or ISO-MME "
                                               "file), nhtsa_test (an NHTSA test number, read from the cache) or "
                                               "table (a CSV/YAML table of derived metrics with a source column)")
        kind = kinds[0]
        if "format" in item and kind != "nhtsa_test":
            raise InputError(f"{name}.format", item["format"], "only with nhtsa_test (a path's format follows from "
                                                               "its files)")
        if kind == "nhtsa_test":
            number = fetch.parse_test_number(item[kind], f"{name}.nhtsa_test")
            fmt = fetch.check_format(item.get("format", DEFAULT_TEST_FORMAT), f"{name}.format")
            folder = fetch.test_folder(number, fmt)
            if not folder.is_dir() and not config["fetch"]:
                raise InputError(f"{name}.nhtsa_test", item[kind],
                                 f"a test in the cache ({folder} does not exist): fetch it with `sidecrash fetch nhtsa "
                                 f"{number} --format {fmt}`, or set experiments.fetch: true")
            options = _experiment_options(f"{name}.options", item.get("options"))
            entries.append(ExperimentEntry(k, kind, f"{number} ({fmt})", folder, options, number, fmt))
            continue
        path = item[kind]
        if not isinstance(path, str) or not path.strip():
            raise InputError(f"{name}.{kind}", path, "a path (relative paths: to the working directory)")
        resolved = _resolve_path(path, cwd)
        if kind == "nhtsa":
            if not resolved.exists():
                raise InputError(f"{name}.nhtsa", path, f"an existing NHTSA download (folder, .EV5 or UDS file); "
                                                        f"{resolved} does not exist")
            options = _experiment_options(f"{name}.options", item.get("options"))
        else:
            if item.get("options"):
                raise InputError(f"{name}.options", item["options"], "no options for a table entry (the metrics are "
                                                                     "already derived)")
            if not resolved.is_file():
                raise InputError(f"{name}.table", path, f"an existing metrics table (.csv, .yaml, .yml); {resolved} "
                                                        "is not a file")
            if resolved.suffix.lower() not in experiment.TABLE_SUFFIXES:
                raise InputError(f"{name}.table", path, "a file ending in " + ", ".join(experiment.TABLE_SUFFIXES))
            if read_tables:
                try:
                    experiment.metrics_table(resolved)
                except InputError as exc:
                    raise InputError(f"{name}.table: {exc.field}", exc.value, exc.allowed) from None
            options = {}
        entries.append(ExperimentEntry(k, kind, path, resolved, options))
    return entries


def experiment_input_files(config: Mapping[str, Any], cwd: str | Path | None = None) -> list[str]:
    """Files and folders the experiments table is derived from (inputs of the workflow rule).

    The configured paths (as given, so that Snakemake resolves relative ones against its working
    directory like the library does) and parameter-set files named in options.
    """
    entries = check_experiments(config, cwd, read_tables=False)
    files = []
    for entry in entries:
        if entry.kind == "nhtsa_test":
            if entry.resolved.is_dir():  # one still to be fetched is not an input yet
                files.append(str(entry.resolved))
        else:
            files.append(str(entry.resolved) if entry.path.startswith("~") else entry.path)
        params = entry.options.get("params")
        if isinstance(params, str) and Path(params).suffix in {".yaml", ".yml"}:
            files.append(params)
    return list(dict.fromkeys(files))


def _experiment_record(entry: ExperimentEntry, row: int, metrics: Mapping[str, Any] | None,
                       error: str | None) -> dict[str, Any]:
    record: dict[str, Any] = {"entry": entry.index, "row": row, "input_kind": entry.kind, "input_path": entry.path}
    if metrics is not None:
        record.update(metrics)
    record[STATUS_COLUMN] = STATUS_OK if error is None else STATUS_FAILED
    record[ERROR_COLUMN] = error
    record.setdefault("source", f"{entry.kind} {entry.path}")
    return record


def _fill_energy(record: dict[str, Any]) -> None:
    """E_SI = E_KB_END - E_KB0 + W_DB (eq. 2) where a table gives the parts but not E_SI."""
    def finite(key):
        value = record.get(key)
        return isinstance(value, (int, float)) and math.isfinite(value)

    if not finite("E_SI_kJ") and finite("E_KB_END_kJ") and finite("W_DB_kJ"):
        e_kb0 = record["E_KB0_kJ"] if finite("E_KB0_kJ") else 0.0
        record["E_SI_kJ"] = record["E_KB_END_kJ"] - e_kb0 + record["W_DB_kJ"]
        note = "E_SI_kJ = E_KB_END_kJ - E_KB0_kJ + W_DB_kJ (eq. 2) computed from the table's values" + (
            "" if finite("E_KB0_kJ") else " with E_KB0_kJ = 0 (not given: struck car taken at rest)")
        record[NOTES_COLUMN] = "; ".join(n for n in (record.get(NOTES_COLUMN) or "", note) if n)


def experiments_table(tests: Sequence[Mapping[str, Any]], cwd: str | Path | None = None,
                      fetch: bool = False) -> pd.DataFrame:
    """Derive the metrics of every configured crash test into one table.

    Parameters
    ----------
    tests : sequence of mappings
        The ``experiments.tests`` entries (see :func:`check_experiments`): ``{nhtsa: path,
        options: {...}}`` and ``{nhtsa_test: N, format: ..., options: {...}}`` are one test,
        read by :func:`sidecrash.experiment.metrics_from_test` with the options as keyword
        arguments; ``{table: path}`` gives one row per table row
        (:func:`sidecrash.experiment.metrics_table`).
    cwd : str or Path, optional
        Folder that relative paths are resolved against (default: the working directory).
    fetch : bool
        Fetch an ``nhtsa_test`` that is not in the cache (:func:`sidecrash.fetch.fetch_test`;
        the ``experiments.fetch`` setting). A test that cannot be fetched stops the run with
        one :class:`InputError` naming the entry (it is not recorded as a failed row, so a
        rerun tries again).

    Returns
    -------
    pandas.DataFrame
        :data:`EXPERIMENT_COLUMNS` (``experiment`` 0.., ``entry`` the config index, ``row`` the
        row within a table, ``input_kind``, ``input_path``, ``status`` ok/failed, ``error``,
        ``source``), then :data:`EXPERIMENT_METRICS` (the simulation summary's names; NaN where
        a test does not give them), then the other columns of the tests sorted by name (numbers
        float64, text str). An NHTSA test that cannot be derived is a ``failed`` row with the
        error text (the others are kept). Where a table gives E_KB_END_kJ and W_DB_kJ but not
        E_SI_kJ, E_SI follows from eq. 2 (noted in ``notes``).
    """
    from .. import experiment
    from .. import fetch as fetching

    config = dict(DEFAULT_EXPERIMENTS, tests=list(tests), fetch=bool(fetch))
    entries = check_experiments(config, cwd, read_tables=False)
    records = []
    for entry in entries:
        if entry.kind == "nhtsa_test" and not entry.resolved.is_dir():
            try:
                fetching.fetch_test(entry.test_no, entry.fmt)
            except InputError as exc:
                raise InputError(f"experiments.tests[{entry.index}].nhtsa_test: {exc.field}", exc.value,
                                 exc.allowed) from None
            log.info("experiments.tests[%d]: fetched NHTSA test %d (%s) into %s", entry.index, entry.test_no,
                     entry.fmt, entry.resolved)
        if entry.kind in NHTSA_KINDS:
            try:
                metrics = experiment.metrics_from_test(entry.resolved, **entry.options)
            except Exception as exc:  # noqa: BLE001 - a test that fails is recorded, not fatal
                error = f"{type(exc).__name__}: {exc}"
                log.warning("experiments.tests[%d] %s failed: %s\n%s", entry.index, entry.path, error, traceback.format_exc())
                records.append(_experiment_record(entry, 0, None, error))
            else:
                records.append(_experiment_record(entry, 0, metrics, None))
                log.info("experiments.tests[%d] %s: %s, E_SI = %.4g kJ", entry.index, entry.path,
                         metrics.get("source"), metrics.get("E_SI_kJ", float("nan")))
        else:
            table = experiment.metrics_table(entry.resolved)
            for row, values in enumerate(table.to_dict(orient="records")):
                record = _experiment_record(entry, row, values, None)
                _fill_energy(record)
                records.append(record)
            log.info("experiments.tests[%d] %s: %d rows", entry.index, entry.path, len(table))
    return _order_experiment_columns(pd.DataFrame.from_records(records))


def _order_experiment_columns(frame: pd.DataFrame) -> pd.DataFrame:
    from .. import experiment

    frame = frame.copy()
    frame.insert(0, "experiment", np.arange(len(frame), dtype="int64"))
    for column in (*EXPERIMENT_COLUMNS, *EXPERIMENT_METRICS, NOTES_COLUMN):
        if column not in frame.columns:
            frame[column] = pd.Series([None] * len(frame), dtype=object) if column in (ERROR_COLUMN,) else (
                "" if column in ("source", NOTES_COLUMN, "input_kind", "input_path", STATUS_COLUMN) else np.nan)
    leading = [*EXPERIMENT_COLUMNS, *EXPERIMENT_METRICS]
    rest = sorted(c for c in frame.columns if c not in leading)
    frame = frame[[*leading, *rest]]
    text = {"source", "input_kind", "input_path", STATUS_COLUMN, *experiment.TEXT_COLUMNS}
    for column in frame.columns:
        if column in ("experiment", "entry", "row"):
            frame[column] = frame[column].astype("int64")
        elif column == ERROR_COLUMN:
            frame[column] = frame[column].astype(object).where(frame[STATUS_COLUMN] == STATUS_FAILED, None)
        elif column in text:
            frame[column] = frame[column].where(frame[column].notna(), "").astype(str)
        else:
            frame[column] = pd.to_numeric(frame[column], errors="coerce").astype("float64")
    return frame.reset_index(drop=True)


def write_experiments(tests: Sequence[Mapping[str, Any]], output: str | Path,
                      cwd: str | Path | None = None, allow_failed: bool = False, fetch: bool = False,
                      metadata: Mapping[str, str] | None = None) -> pd.DataFrame:
    """Derive :func:`experiments_table` (fetching missing tests with ``fetch``) and write it as
    Parquet (atomic, byte-stable; ``metadata``: its Parquet key-value metadata).

    Parameters
    ----------
    allow_failed : bool
        Write the table even when a test cannot be derived (its row has ``status`` failed);
        False (the config's ``experiments.allow_failed_tests`` default): such a test is an
        :class:`InputError` naming it, and nothing is written.
    fetch : bool
        Download ``nhtsa_test`` entries missing from the cache (``experiments.fetch``).
    """
    frame = experiments_table(tests, cwd, fetch=fetch)
    failed = frame.loc[frame[STATUS_COLUMN] == STATUS_FAILED]
    if len(failed) and not allow_failed:
        first = failed.iloc[0]
        raise InputError(f"experiments.tests[{int(first['entry'])}] ({first['input_path']})", first[ERROR_COLUMN],
                         f"a test that can be derived ({len(failed)} of {len(frame)} cannot), or "
                         "experiments.allow_failed_tests: true to record it as failed")
    n_failed = len(failed)
    log.info("%d experiments, %d failed, %d with E_SI", len(frame), n_failed, int(np.isfinite(frame["E_SI_kJ"]).sum()))
    atomic_write_parquet(output, frame, metadata)
    return frame


