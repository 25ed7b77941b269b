"""The parameter study of the paper's section 2.4: a grid of collisions, run in chunks, gathered.

The grid crosses the striking car's speed [km/h] and mass [kg] (ranges with steps), a list of
struck-car masses [kg] and optional lists of impact offset [m], impact angle [deg] and road
friction [-]. A point is kept when the striking car's kinetic energy
``E_imp = 0.5 m_A v_A^2`` [kJ] lies within the configured bounds (the paper: 30-350 kJ; see
docs/calibration.md, "The two readings of the grid": the bounds filter the speed x mass grid, and
which car's mass varies is a configuration choice - here the striking car's range and the
struck car's list).

Every kept point is a full :class:`~sidecrash.scenario.Scenario`; its id is a short hash of the
scenario's canonical JSON, so it does not depend on the grid it belongs to, on the chunking, or
on the run. The points are sorted by their axis values and cut into chunks of ``chunk_size``;
:func:`run_chunk` simulates one chunk, recording a scenario that raises (any exception) as a
row with ``status = "failed"`` and the error text, without spoiling the others. :func:`gather`
joins the chunks into one table, one row per scenario, with the inputs and the full summary.

Configuration (the ``study`` section of the workflow's config; the JSON schema in
``workflow/schemas/config.schema.yaml`` documents the same keys with the same defaults as
:data:`DEFAULT_STUDY`):

``base_scenario``
    Nested overrides of :data:`sidecrash.scenario.DEFAULT_SCENARIO` applied to every point
    (not the keys set by the axes).
``striking_speed_kmh``, ``striking_mass_kg``
    ``{min, max, step}`` ranges [km/h], [kg].
``struck_mass_kg``
    List of struck-car masses [kg]; ``null`` stands for the parameter set's value.
``impact_energy_kJ``
    ``{min, max}`` bounds of ``0.5 m_A v_A^2`` [kJ], inclusive.
``offset_m``, ``angle_deg``, ``road_friction``
    Lists of values of ``impact.offset_m`` [m], ``impact.angle_deg`` [deg], ``road.friction`` [-].
``chunk_size``
    Scenarios per chunk (one Snakemake job each).
``timeseries``
    Keep the per-scenario time histories (a partitioned Parquet dataset).

Crash tests beside the model (the ``experiments`` section) are checked and derived by
:mod:`sidecrash.crashtest.experiments` (``results/experiments.parquet``);
:func:`energy_balance_comparison` sets each test's E_SI, E_KB* and W_DB beside the model's at
the same E_SI (the paper's Table 5).
"""
from __future__ import annotations

import copy
import hashlib
import json
import logging
import math
import os
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

import sidecrash

from .columns import (CHUNK_COLUMN, ERROR_COLUMN, ID_COLUMN, IMPACT_ENERGY_kJ, SCENARIO_COLUMN,
                      STATUS_COLUMN, STATUS_FAILED, STATUS_OK)
from .atomic import atomic_write_json, atomic_write_parquet, atomic_write_text
from .energy import translational_energy_kJ
from .errors import InputError
from .limits import NO_COLLISION, collision_happened
from .params import load_parameter_set
from .schema import finite_number, require_keys
from .scenario import DEFAULT_SCENARIO, Scenario
from .crashtest.experiments import DEFAULT_EXPERIMENTS

__all__ = [
    "DEFAULT_STUDY",
    "AXES",
    "AXIS_COLUMNS",
    "INPUT_COLUMNS",
    "STATUS_OK",
    "STATUS_FAILED",
    "ChunkResult",
    "scenario_id",
    "canonical_json",
    "impact_energy_kJ",
    "build_grid",
    "n_chunks",
    "chunk_label",
    "write_grid",
    "read_grid",
    "run_chunk",
    "write_chunk",
    "gather",
    "write_simulations",
    "read_chunk",
    "damaged_chunks",
    "quarantine",
    "checksum_path",
    "read_timeseries",
    "example_scenario",
    "simulate_example",
    "write_example",
    "ENERGY_BALANCE_COLUMNS",
    "energy_balance_comparison",
    "write_energy_balance_comparison",
]

log = logging.getLogger(__name__)

#: Defaults of the ``study`` configuration section (the same as the workflow schema's).
DEFAULT_STUDY: dict[str, Any] = {
    "base_scenario": {},
    "striking_speed_kmh": {"min": 30.0, "max": 60.0, "step": 5.0},
    "striking_mass_kg": {"min": 1000.0, "max": 3500.0, "step": 250.0},
    "struck_mass_kg": [None],
    "impact_energy_kJ": {"min": 30.0, "max": 350.0},
    "offset_m": [DEFAULT_SCENARIO["impact"]["offset_m"]],
    "angle_deg": [DEFAULT_SCENARIO["impact"]["angle_deg"]],
    "road_friction": [DEFAULT_SCENARIO["road"]["friction"]],
    "chunk_size": 8,
    "timeseries": False,
}

#: Grid axes: result column -> (config key, scenario section, scenario key).
AXES: dict[str, tuple[str, str, str]] = {
    "striking_speed_kmh": ("striking_speed_kmh", "striking", "speed_kmh"),
    "striking_mass_kg": ("striking_mass_kg", "striking", "mass_kg"),
    "struck_mass_kg": ("struck_mass_kg", "struck", "mass_kg"),
    "offset_m": ("offset_m", "impact", "offset_m"),
    "angle_deg": ("angle_deg", "impact", "angle_deg"),
    "road_friction": ("road_friction", "road", "friction"),
}

#: Axis columns in sort order (the grid is sorted by these, first column slowest).
AXIS_COLUMNS: tuple[str, ...] = tuple(AXES)

#: Column of the striking car's kinetic energy [kJ] (the grid's energy axis).
ENERGY_COLUMN = IMPACT_ENERGY_kJ

#: Input columns of the grid and of every result row, in order.
INPUT_COLUMNS: tuple[str, ...] = (ID_COLUMN, CHUNK_COLUMN, *AXIS_COLUMNS, ENERGY_COLUMN)

#: Hex digits of the SHA-256 of the canonical JSON kept as the scenario id (48 bits).
ID_HEX_DIGITS = 12

#: Decimals kept of a range value ``min + i step`` (removes float noise that would change ids).
GRID_DECIMALS = 9

#: Slack (in steps) so that ``max`` is included when ``(max - min) / step`` is integral up to
#: rounding [-].
STEP_SLACK = 1.0e-9

#: Digits of the zero-padded chunk label in file names (``chunk=0003``).
CHUNK_DIGITS = 4

#: Version of the grid file layout.
GRID_FILE_VERSION = 1

#: Largest number of values on one axis and of points in the whole grid [-]: a guard against
#: a step typed in the wrong unit (each point is a simulation of about a second).
MAX_GRID_POINTS = 100_000

_RANGE_KEYS = ("min", "max", "step")
_BOUND_KEYS = ("min", "max")


@dataclass
class ChunkResult:
    """Result of :func:`run_chunk`.

    Attributes
    ----------
    summary : pandas.DataFrame
        One row per scenario of the chunk: :data:`INPUT_COLUMNS`, ``status``, ``error``,
        ``scenario_json`` and the summary of :func:`sidecrash.simulate` (NaN where failed).
    timeseries : pandas.DataFrame or None
        The time histories of the successful scenarios, stacked, with a leading
        ``scenario_id`` column (None unless requested).
    """

    summary: pd.DataFrame
    timeseries: pd.DataFrame | None


class NoCollision(RuntimeError):
    """A scenario whose cars never touched (recorded as a failed scenario with this reason)."""


# --------------------------------------------------------------------------------------------
# Configuration
# --------------------------------------------------------------------------------------------


def _finite(name: str, value: Any) -> float:
    return finite_number(name, value)


def _positive(name: str, value: Any) -> float:
    return finite_number(name, value, positive=True)


def _mapping(name: str, value: Any, keys: Sequence[str]) -> Mapping[str, Any]:
    if not isinstance(value, Mapping) or set(value) != set(keys):
        raise InputError(name, value, "a mapping with exactly the keys: " + ", ".join(keys))
    return value


def _range(name: str, value: Any) -> list[float]:
    """Values ``min, min + step, ...`` up to ``max`` of a ``{min, max, step}`` mapping."""
    spec = _mapping(name, value, _RANGE_KEYS)
    lo = _positive(f"{name}.min", spec["min"])
    hi = _positive(f"{name}.max", spec["max"])
    step = _positive(f"{name}.step", spec["step"])
    if hi < lo:
        raise InputError(f"{name}.max", spec["max"], f"a number >= {name}.min = {lo:g}")
    count = int(math.floor((hi - lo) / step + STEP_SLACK)) + 1
    if count > MAX_GRID_POINTS:
        raise InputError(f"{name}.step", spec["step"],
                         f"a step giving at most {MAX_GRID_POINTS} values from {lo:g} to {hi:g} (this gives {count})")
    return [round(lo + i * step, GRID_DECIMALS) for i in range(count)]


def _value_list(name: str, value: Any, allow_null: bool = False) -> list[Any]:
    if not isinstance(value, (list, tuple)) or len(value) == 0:
        raise InputError(name, value, "a non-empty list of numbers" + (" or nulls" if allow_null else ""))
    out = []
    for k, item in enumerate(value):
        if item is None and allow_null:
            out.append(None)
        else:
            out.append(_finite(f"{name}[{k}]", item))
    return out


def _base_scenario(value: Any) -> dict[str, Any]:
    name = "study.base_scenario"
    if not isinstance(value, Mapping):
        raise InputError(name, value, "a mapping of scenario overrides")
    for column, (config_key, section, key) in AXES.items():
        if isinstance(value.get(section), Mapping) and key in value[section]:
            raise InputError(f"{name}.{section}.{key}", value[section][key],
                             f"no value here: it is set by the grid axis study.{config_key}")
    try:
        scenario = Scenario.from_dict(value)
    except InputError as exc:
        raise InputError(f"{name}.{exc.field}", exc.value, exc.allowed) from None
    if not scenario["occupant"]["enabled"]:
        raise InputError(f"{name}.occupant.enabled", False, "true (the risk fit needs the dummy's injury risks)")
    return scenario.to_dict()


# --------------------------------------------------------------------------------------------
# Grid
# --------------------------------------------------------------------------------------------


def canonical_json(data: Mapping[str, Any]) -> str:
    """Canonical JSON of a scenario mapping: sorted keys, no spaces, shortest float repr."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False, default=str)


def scenario_id(scenario: Scenario | Mapping[str, Any]) -> str:
    """Stable id of a scenario: the first hex digits of the SHA-256 of its canonical JSON.

    Parameters
    ----------
    scenario : Scenario or mapping
        A scenario or its (complete) data.

    Returns
    -------
    str
        :data:`ID_HEX_DIGITS` lowercase hex digits.
    """
    data = scenario.to_dict() if isinstance(scenario, Scenario) else scenario
    return _hash(canonical_json(data))


def _hash(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:ID_HEX_DIGITS]


def impact_energy_kJ(mass_kg: float, speed_kmh: float) -> float:
    """Kinetic energy ``0.5 m v^2`` of the striking car [kJ] from its mass [kg] and speed [km/h]."""
    return translational_energy_kJ(mass_kg, speed_kmh)


def build_grid(config: Mapping[str, Any]) -> pd.DataFrame:
    """Build the study grid: every kept point as a scenario with a stable id and a chunk.

    Parameters
    ----------
    config : Mapping
        The ``study`` configuration section with every key of :data:`DEFAULT_STUDY`.

    Returns
    -------
    pandas.DataFrame
        One row per kept point, sorted by :data:`AXIS_COLUMNS`: :data:`INPUT_COLUMNS`
        (speed [km/h], masses [kg], offset [m], angle [deg], friction [-], impact energy [kJ])
        and ``scenario_json``.

    Raises
    ------
    InputError
        A missing, unknown or bad key (named in the message), or bounds that keep no point.
    """
    cfg = require_keys("study", config, DEFAULT_STUDY)
    base = _base_scenario(cfg["base_scenario"])
    speeds = _range("study.striking_speed_kmh", cfg["striking_speed_kmh"])
    masses = _range("study.striking_mass_kg", cfg["striking_mass_kg"])
    struck_listed = _value_list("study.struck_mass_kg", cfg["struck_mass_kg"], allow_null=True)
    for k, mass in enumerate(struck_listed):
        if mass is not None and not mass > 0:
            raise InputError(f"study.struck_mass_kg[{k}]", mass, "a number > 0 or null")
    try:
        params = load_parameter_set(base["params"])
    except InputError as exc:
        raise InputError(f"study.base_scenario.{exc.field}", exc.value, exc.allowed) from None
    default_struck = float(params["vehicles"]["struck"]["mass_kg"])
    struck = [default_struck if m is None else m for m in struck_listed]
    offsets = _value_list("study.offset_m", cfg["offset_m"])
    angles = _value_list("study.angle_deg", cfg["angle_deg"])
    frictions = _value_list("study.road_friction", cfg["road_friction"])
    total = len(speeds) * len(masses) * len(struck) * len(offsets) * len(angles) * len(frictions)
    if total > MAX_GRID_POINTS:
        raise InputError("study", f"{total} grid points before the energy filter",
                         f"at most {MAX_GRID_POINTS} (use larger steps or shorter lists)")
    bounds = _mapping("study.impact_energy_kJ", cfg["impact_energy_kJ"], _BOUND_KEYS)
    e_min = _finite("study.impact_energy_kJ.min", bounds["min"])
    e_max = _finite("study.impact_energy_kJ.max", bounds["max"])
    if e_max < e_min:
        raise InputError("study.impact_energy_kJ.max", bounds["max"], f"a number >= study.impact_energy_kJ.min = {e_min:g}")
    chunk_size = cfg["chunk_size"]
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, int) or chunk_size < 1:
        raise InputError("study.chunk_size", chunk_size, "an integer >= 1")
    if not isinstance(cfg["timeseries"], bool):
        raise InputError("study.timeseries", cfg["timeseries"], "true or false")

    axis_values = {
        "striking_speed_kmh": speeds, "striking_mass_kg": masses, "struck_mass_kg": struck,
        "offset_m": offsets, "angle_deg": angles, "road_friction": frictions,
    }
    axis_values = {column: sorted(set(values)) for column, values in axis_values.items()}
    grid = pd.MultiIndex.from_product([axis_values[c] for c in AXIS_COLUMNS], names=list(AXIS_COLUMNS)).to_frame(index=False)
    energy = impact_energy_kJ(grid["striking_mass_kg"].to_numpy(), grid["striking_speed_kmh"].to_numpy())
    keep = (energy >= e_min) & (energy <= e_max)
    if not keep.any():
        raise InputError("study.impact_energy_kJ", dict(bounds),
                         f"bounds that keep at least one point (the grid spans {energy.min():.4g}-{energy.max():.4g} kJ)")
    grid = grid.loc[keep].reset_index(drop=True)
    grid[ENERGY_COLUMN] = energy[keep]

    ids, texts = [], []
    for row in grid.itertuples(index=False):
        data = copy.deepcopy(base)
        for column, (_, section, key) in AXES.items():
            data[section][key] = float(getattr(row, column))
        try:
            scenario = Scenario.from_dict(data)
        except InputError as exc:
            raise InputError(f"study (grid point {dict(row._asdict())}): {exc.field}", exc.value, exc.allowed) from None
        text = canonical_json(scenario.to_dict())
        texts.append(text)
        ids.append(_hash(text))
    if len(set(ids)) != len(ids):  # pragma: no cover - 48-bit collision
        raise InputError("study", "grid", "grid points with distinct scenario ids (hash collision)")
    grid[ID_COLUMN] = ids
    grid[CHUNK_COLUMN] = np.arange(len(grid)) // chunk_size
    grid[SCENARIO_COLUMN] = texts
    return grid[[*INPUT_COLUMNS, SCENARIO_COLUMN]]


def n_chunks(grid: pd.DataFrame) -> int:
    """Number of chunks of a grid from :func:`build_grid` [-]."""
    return int(grid[CHUNK_COLUMN].max()) + 1


def chunk_label(chunk: int) -> str:
    """Zero-padded label of a chunk index for file names (``3 -> "0003"``)."""
    return f"{int(chunk):0{CHUNK_DIGITS}d}"


def write_grid(grid: pd.DataFrame, path: str | Path) -> Path:
    """Write a grid to JSON atomically (byte-stable for equal grids).

    Parameters
    ----------
    grid : pandas.DataFrame
        From :func:`build_grid`.
    path : str or Path
        Destination ``.json`` file.
    """
    records = grid.to_dict(orient="records")
    data = {"version": GRID_FILE_VERSION, "n_chunks": n_chunks(grid), "columns": list(grid.columns), "scenarios": records}
    return atomic_write_json(path, data)


def read_grid(path: str | Path) -> pd.DataFrame:
    """Read a grid written by :func:`write_grid`."""
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as exc:
        raise InputError(str(path), None, f"a readable grid file written by sidecrash.study.write_grid ({exc})") from None
    if not isinstance(data, Mapping) or data.get("version") != GRID_FILE_VERSION or not {"scenarios", "columns"} <= set(data):
        raise InputError(str(path), None, f"a grid file of version {GRID_FILE_VERSION}")
    return pd.DataFrame.from_records(data["scenarios"], columns=data["columns"])


# --------------------------------------------------------------------------------------------
# Chunks
# --------------------------------------------------------------------------------------------


def _inputs(row: Mapping[str, Any]) -> dict[str, Any]:
    out = {column: row[column] for column in INPUT_COLUMNS}
    out[ID_COLUMN] = str(out[ID_COLUMN])
    out[CHUNK_COLUMN] = int(out[CHUNK_COLUMN])
    for column in (*AXIS_COLUMNS, ENERGY_COLUMN):
        out[column] = float(out[column])
    return out


def _scenario_of(row: Mapping[str, Any]) -> Any:
    """The scenario mapping of a grid row (its JSON text as it is when that does not parse, so
    that the row is recorded as failed)."""
    try:
        return json.loads(row[SCENARIO_COLUMN])
    except (TypeError, ValueError):
        return row[SCENARIO_COLUMN]


def run_chunk(grid: pd.DataFrame, chunk: int, keep_timeseries: bool = False) -> ChunkResult:
    """Simulate the scenarios of one chunk; a scenario that raises is recorded, not fatal.

    Parameters
    ----------
    grid : pandas.DataFrame
        From :func:`build_grid` or :func:`read_grid`.
    chunk : int
        Chunk index (0-based).
    keep_timeseries : bool
        Also return the stacked time histories of the successful scenarios.

    Returns
    -------
    ChunkResult

    Raises
    ------
    InputError
        A chunk index that the grid does not have.
    """
    rows = grid.loc[grid[CHUNK_COLUMN] == int(chunk)]
    if rows.empty:
        raise InputError("chunk", chunk, f"a chunk index 0..{n_chunks(grid) - 1}")
    from .batch import simulate_many

    rows = rows.to_dict(orient="records")
    started = time.perf_counter()
    result = simulate_many([_scenario_of(row) for row in rows], processes=1, keep_timeseries=keep_timeseries)
    table, frames = result if keep_timeseries else (result, [None] * len(rows))
    log.info("%d scenarios in %.2f s", len(rows), time.perf_counter() - started)
    summary_columns = [c for c in table.columns if c not in (ID_COLUMN, STATUS_COLUMN, ERROR_COLUMN, SCENARIO_COLUMN)]
    records, histories = [], []
    for done, (row, result, frame) in enumerate(zip(rows, table.to_dict(orient="records"), frames), start=1):
        record = _inputs(row)
        record[STATUS_COLUMN] = result[STATUS_COLUMN]
        record[ERROR_COLUMN] = result[ERROR_COLUMN]
        if result[STATUS_COLUMN] == STATUS_OK and not collision_happened(result):
            record[STATUS_COLUMN] = STATUS_FAILED
            record[ERROR_COLUMN] = f"{NoCollision.__name__}: {NO_COLLISION}"
        if record[STATUS_COLUMN] == STATUS_OK:
            record.update({key: result[key] for key in summary_columns})
            if keep_timeseries:
                frame = frame.copy()
                frame.insert(0, ID_COLUMN, record[ID_COLUMN])
                histories.append(frame)
            log.info("scenario %s ok (%d/%d of chunk %d)", record[ID_COLUMN], done, len(rows), int(chunk))
        else:
            log.warning("scenario %s failed: %s", record[ID_COLUMN], record[ERROR_COLUMN])
        record[SCENARIO_COLUMN] = row[SCENARIO_COLUMN]
        records.append(record)
    summary = _order_columns(pd.DataFrame.from_records(records))
    timeseries = None
    if keep_timeseries:
        timeseries = pd.concat(histories, ignore_index=True) if histories else pd.DataFrame({ID_COLUMN: pd.Series([], dtype=object)})
    return ChunkResult(summary, timeseries)


def _order_columns(frame: pd.DataFrame) -> pd.DataFrame:
    """Inputs, status, error, scenario JSON, then the summary columns sorted by name."""
    leading = [*INPUT_COLUMNS, STATUS_COLUMN, ERROR_COLUMN, SCENARIO_COLUMN]
    rest = sorted(c for c in frame.columns if c not in leading)
    frame = frame[[*leading, *rest]].copy()
    frame[rest] = frame[rest].astype("float64")
    frame[ERROR_COLUMN] = frame[ERROR_COLUMN].astype(object).where(frame[STATUS_COLUMN] == STATUS_FAILED, None)
    return frame


def write_chunk(grid_path: str | Path, chunk: int | str, summary_path: str | Path,
                timeseries_path: str | Path | None = None, metadata: Mapping[str, str] | None = None) -> ChunkResult:
    """Run one chunk of a grid file and write its summary (and time histories) atomically.

    Parameters
    ----------
    grid_path : str or Path
        Grid file from :func:`write_grid`.
    chunk : int or str
        Chunk index (``"0003"`` is accepted).
    summary_path : str or Path
        Parquet file of the chunk's rows.
    timeseries_path : str or Path, optional
        Parquet file of the chunk's time histories (None: not kept).
    metadata : Mapping, optional
        Parquet key-value metadata of both files (:func:`sidecrash.provenance.parquet_metadata`).
    """
    grid = read_grid(grid_path)
    result = run_chunk(grid, int(chunk), keep_timeseries=timeseries_path is not None)
    checksum_path(summary_path).unlink(missing_ok=True)  # never an old checksum beside new files
    if timeseries_path is not None:
        atomic_write_parquet(timeseries_path, result.timeseries, metadata)
    atomic_write_parquet(summary_path, result.summary, metadata)
    files = [Path(summary_path)] + ([Path(timeseries_path)] if timeseries_path is not None else [])
    atomic_write_text(checksum_path(summary_path), "".join(f"{_sha256(f)}  {f.name}\n" for f in files))
    return result


# --------------------------------------------------------------------------------------------
# Damaged chunks: checksums, validation on gather, quarantine
# --------------------------------------------------------------------------------------------

#: Suffix of a chunk's checksum file (``chunk_0003.parquet.sha256``, sha256sum format: one
#: ``<hex digest>  <file name>`` line for the summary table and one for its time histories).
CHECKSUM_SUFFIX = ".sha256"

#: Folder (beside ``results/chunks``) that damaged chunk files are moved to, so that the next
#: run rebuilds them; nothing there is read again.
DAMAGED_FOLDER = "damaged"

#: Columns every chunk table has, whatever its scenarios gave.
CHUNK_COLUMNS = (*INPUT_COLUMNS, STATUS_COLUMN, ERROR_COLUMN, SCENARIO_COLUMN)

#: Bytes read at a time when hashing a file.
_HASH_BLOCK_BYTES = 1 << 20


def checksum_path(summary_path: str | Path) -> Path:
    """The checksum file of a chunk's summary table (written by :func:`write_chunk`)."""
    return Path(str(summary_path) + CHECKSUM_SUFFIX)


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(_HASH_BLOCK_BYTES), b""):
            digest.update(block)
    return digest.hexdigest()


def _checksum_problem(summary_path: Path, siblings: Sequence[Path] = ()) -> str | None:
    """Why the chunk's files do not match its checksum file (None: they match, or there is no
    checksum file to compare with)."""
    sums = checksum_path(summary_path)
    if not sums.exists():
        return None
    try:
        lines = sums.read_text(encoding="utf-8").splitlines()
        expected = dict(reversed(line.split("  ", 1)) for line in lines if "  " in line)
    except (OSError, UnicodeDecodeError, ValueError):
        return f"its checksum file {sums} is unreadable"
    for path in (summary_path, *siblings):
        name = path.name
        if name not in expected:
            continue
        if not path.exists():
            return f"{path} is missing"
        if _sha256(path) != expected[name]:
            return f"{path} does not match its checksum in {sums}"
    return None


def read_chunk(grid: pd.DataFrame, path: str | Path, chunk: int | None = None) -> pd.DataFrame:
    """Read one chunk table and check it against the grid.

    Checks the checksum file (if present), that the file is readable Parquet with the columns
    :data:`CHUNK_COLUMNS`, and that its rows are exactly the grid scenarios of its chunk (of
    ``chunk``, when given: a chunk file holding another chunk's rows is refused too).

    Raises
    ------
    InputError
        Naming the chunk file and what is wrong with it.
    """
    import pyarrow as pa
    import pyarrow.parquet as pq

    path = Path(path)
    allowed = "a chunk table written by simulate_chunk (delete it, or rerun: damaged chunks are rebuilt)"
    problem = _checksum_problem(path)
    if problem is not None:
        raise InputError(str(path), problem, allowed)
    try:
        frame = pq.read_table(path).to_pandas()
    except (OSError, pa.ArrowException, ValueError) as exc:
        raise InputError(str(path), f"unreadable Parquet ({type(exc).__name__}: {str(exc)[:120]})", allowed) from None
    missing = [c for c in CHUNK_COLUMNS if c not in frame.columns]
    if missing:
        raise InputError(str(path), f"no column {missing[0]}", allowed)
    chunks = sorted(set(frame[CHUNK_COLUMN].tolist()))
    if len(chunks) != 1 or (chunk is not None and chunks != [int(chunk)]):
        raise InputError(str(path), f"rows of chunks {chunks[:5]}",
                         "the rows of one chunk" + ("" if chunk is None else f", chunk {int(chunk)}"))
    expected = grid.loc[grid[CHUNK_COLUMN] == chunks[0], ID_COLUMN].tolist()
    if sorted(frame[ID_COLUMN].tolist()) != sorted(expected):
        raise InputError(str(path), f"{len(frame)} rows", f"the {len(expected)} scenarios of chunk {chunks[0]} "
                         "in grid.json, once each (a chunk of an older grid: rerun to rebuild it)")
    return frame


def quarantine(paths: Sequence[str | Path], folder: str | Path | None = None) -> list[Path]:
    """Move damaged files (and a chunk's checksum file) into ``folder`` (default:
    :data:`DAMAGED_FOLDER` beside their own folder, ``results/damaged`` for the chunks),
    replacing older copies there; returns the new paths."""
    moved = []
    for path in map(Path, paths):
        for item in (path, checksum_path(path)):
            if item.exists():
                target = (Path(folder) if folder is not None else item.parent.parent / DAMAGED_FOLDER) / item.name
                target.parent.mkdir(parents=True, exist_ok=True)
                os.replace(item, target)
                moved.append(target)
    return moved


def damaged_chunks(grid: pd.DataFrame, summary_paths: Sequence[str | Path],
                   timeseries_paths: Sequence[str | Path] = ()) -> dict[Path, str]:
    """The existing chunk files that are damaged, with the reason (missing files are not
    damaged: the workflow simply builds them). ``summary_paths[k]`` is the table of chunk k.

    ``timeseries_paths`` are the time-history parts in the same order as ``summary_paths``
    (or empty): a part that does not match the chunk's checksum file, or is no readable
    Parquet, marks its chunk as damaged too.
    """
    import pyarrow as pa
    import pyarrow.parquet as pq

    out: dict[Path, str] = {}
    parts = list(map(Path, timeseries_paths)) or [None] * len(summary_paths)
    for chunk, (summary, part) in enumerate(zip(map(Path, summary_paths), parts)):
        if not summary.exists():
            continue
        try:
            problem = _checksum_problem(summary, [part] if part is not None else [])
            if problem is None:
                read_chunk(grid, summary, chunk)
                if part is not None and part.exists():
                    pq.read_metadata(part)
        except InputError as exc:
            problem = str(exc.value)
        except (OSError, pa.ArrowException, ValueError) as exc:
            problem = f"{part}: unreadable Parquet ({type(exc).__name__})"
        if problem is not None:
            out[summary] = problem
    return out


def gather(grid: pd.DataFrame, chunks: Sequence[pd.DataFrame]) -> pd.DataFrame:
    """Join chunk tables into one table, one row per grid scenario, in grid order.

    Parameters
    ----------
    grid : pandas.DataFrame
        The grid the chunks were run from.
    chunks : sequence of pandas.DataFrame
        The ``summary`` tables of :func:`run_chunk`.

    Returns
    -------
    pandas.DataFrame
        Sorted by :data:`AXIS_COLUMNS` (the grid order); columns as in :class:`ChunkResult`.

    Raises
    ------
    InputError
        Scenarios missing, repeated or not in the grid.
    """
    frame = pd.concat(list(chunks), ignore_index=True)
    expected = set(grid[ID_COLUMN])
    found = frame[ID_COLUMN].tolist()
    if len(found) != len(set(found)) or set(found) != expected:
        missing = sorted(expected - set(found))
        extra = sorted(set(found) - expected)
        raise InputError("chunks", {"missing": missing[:5], "not_in_grid": extra[:5], "rows": len(found)},
                         f"exactly the {len(expected)} scenarios of the grid, once each")
    order = {sid: k for k, sid in enumerate(grid[ID_COLUMN])}
    frame = frame.iloc[np.argsort(frame[ID_COLUMN].map(order).to_numpy(), kind="stable")].reset_index(drop=True)
    return _order_columns(frame)


def write_simulations(grid_path: str | Path, chunk_paths: Sequence[str | Path], output: str | Path,
                      metadata: Mapping[str, str] | None = None) -> pd.DataFrame:
    """Gather chunk Parquet files into ``simulations.parquet`` (atomic, byte-stable; ``metadata``:
    its Parquet key-value metadata, :func:`sidecrash.provenance.parquet_metadata`).

    Every chunk is checked first (:func:`read_chunk`); a damaged one is moved aside
    (:func:`quarantine`) so that the next run rebuilds it, and named in the error. Nothing is
    written then, and the previous output is not touched.
    """
    grid = read_grid(grid_path)
    tables = []
    for path in chunk_paths:
        try:
            tables.append(read_chunk(grid, path))
        except InputError as exc:
            moved = quarantine([path])
            where = f" (moved to {moved[0].parent}; the next run rebuilds it)" if moved else ""
            raise InputError(exc.field, exc.value, exc.allowed + where) from None
    frame = gather(grid, tables)
    n_failed = int((frame[STATUS_COLUMN] == STATUS_FAILED).sum())
    log.info("%d scenarios, %d failed", len(frame), n_failed)
    atomic_write_parquet(output, frame, metadata)
    return frame


def read_timeseries(root: str | Path, scenario: str | None = None) -> pd.DataFrame:
    """Read the time-history dataset (``results/timeseries/chunk=NNNN/part-0.parquet``).

    Parameters
    ----------
    root : str or Path
        The dataset folder.
    scenario : str, optional
        Keep only this scenario id.

    Returns
    -------
    pandas.DataFrame
        ``scenario_id``, the time-history columns (see :func:`sidecrash.simulate`) and ``chunk``.
    """
    import pyarrow as pa
    import pyarrow.dataset as ds

    base = ds.dataset(str(root), format="parquet", partitioning="hive")
    # A chunk whose scenarios all failed has no time-history columns: unify the parts' schemas.
    schemas = [fragment.physical_schema for fragment in base.get_fragments()]
    schema = pa.unify_schemas([*schemas, pa.schema([base.schema.field(CHUNK_COLUMN)])], promote_options="permissive")
    dataset = ds.dataset(str(root), format="parquet", partitioning="hive", schema=schema)
    filt = None if scenario is None else ds.field(ID_COLUMN) == scenario
    return dataset.to_table(filter=filt).to_pandas()


# --------------------------------------------------------------------------------------------
# The example collision
# --------------------------------------------------------------------------------------------


def example_scenario(overrides: Mapping[str, Any] | None = None) -> Scenario:
    """The example collision: the default scenario with nested ``overrides``.

    The default scenario is the paper's example: the striking car of 1532 kg at 48 km/h into
    the middle of the standing struck car's left side.

    Raises
    ------
    InputError
        A bad override, named ``example.scenario.<section>.<key>``.
    """
    if not isinstance(overrides, (Mapping, type(None))):
        raise InputError("example.scenario", overrides, "a mapping of scenario overrides")
    try:
        return Scenario.from_dict(dict(overrides or {}))
    except InputError as exc:
        raise InputError(f"example.scenario.{exc.field}", exc.value, exc.allowed) from None


def simulate_example(overrides: Mapping[str, Any] | None = None) -> sidecrash.SimulationResult:
    """Simulate the example collision (:func:`example_scenario`)."""
    return sidecrash.simulate(example_scenario(overrides))


def write_example(overrides: Mapping[str, Any] | None, timeseries_path: str | Path, summary_path: str | Path,
                  metadata: Mapping[str, str] | None = None) -> None:
    """Simulate the example collision and write its time histories (Parquet) and summary (JSON).

    The JSON holds ``scenario`` (the full scenario data), ``scenario_id`` and ``summary``;
    ``metadata`` is the Parquet file's key-value metadata.
    """
    result = simulate_example(overrides)
    data = result.scenario.to_dict()
    atomic_write_parquet(timeseries_path, result.timeseries, metadata)
    atomic_write_json(summary_path, {"scenario": data, ID_COLUMN: scenario_id(data),
                                     "zone_names": list(result.zone_names), "summary": result.summary})


# --------------------------------------------------------------------------------------------
# Energy balance: crash tests against the model at the same E_SI (the paper's Table 5)
# --------------------------------------------------------------------------------------------

#: Columns of the energy-balance comparison, in order.
ENERGY_BALANCE_COLUMNS = (
    "experiment", "source", "struck_mass_kg", "E_SI_kJ", "E_KB_star_kJ", "W_DB_kJ", "W_DA_kJ", "W_DAB_kJ",
    "model_struck_mass_kg", "model_n_scenarios", "model_E_SI_min_kJ", "model_E_SI_max_kJ",
    "model_E_KB_star_kJ", "model_W_DB_kJ", "model_W_DA_kJ", "model_W_DAB_kJ",
    "diff_E_KB_star_kJ", "diff_W_DB_kJ", "diff_W_DAB_kJ", "method", "notes",
)

#: How the model's values are found (the ``method`` column).
ENERGY_BALANCE_METHOD = (
    "model values linearly interpolated in E_SI between the study's successful scenarios of the "
    "struck-car mass class (the study's struck mass nearest to the test's, within "
    "experiments.mass_class_tolerance_kg), sorted by E_SI, scenarios of equal E_SI averaged; no "
    "extrapolation; the other grid axes (striking mass and speed, offset, angle, friction) are not matched"
)


def energy_balance_comparison(simulations: pd.DataFrame, experiments: pd.DataFrame,
                              mass_class_tolerance_kg: float = DEFAULT_EXPERIMENTS["mass_class_tolerance_kg"]) -> pd.DataFrame:
    """The paper's Table 5: each crash test's energy balance beside the model's at the same E_SI.

    For every test: the test's E_SI, E_KB*(t_END) =
    E_KB_END - E_KB0 (E_KB0 = 0 when not given, noted), W_DB and, where the test gives W_DA_kJ,
    W_DA and W_DAB = W_DA + W_DB; and the model's E_KB*, W_DB, W_DA and W_DAB at that E_SI,
    interpolated as :data:`ENERGY_BALANCE_METHOD` says. ``diff_*`` are model minus test [kJ].

    Parameters
    ----------
    simulations : pandas.DataFrame
        The study table (``status``, ``struck_mass_kg``, ``E_SI_kJ``, ``E_KB0_kJ``,
        ``E_KB_END_kJ``, ``W_DB_kJ``, ``W_DA_kJ``).
    experiments : pandas.DataFrame
        From :func:`experiments_table`.
    mass_class_tolerance_kg : float
        Largest difference between a test's struck mass and the study's struck mass of its
        class [kg]; a test without a struck mass takes the study's only struck mass.

    Returns
    -------
    pandas.DataFrame
        :data:`ENERGY_BALANCE_COLUMNS`, one row per test (energies in kJ, masses in kg); model
        columns NaN with a note where no class or E_SI range covers the test; a test that could
        not be derived (``status`` failed) is a row of NaN whose note gives the error.
    """
    tolerance = _positive("experiments.mass_class_tolerance_kg", mass_class_tolerance_kg)
    ok = simulations.loc[simulations[STATUS_COLUMN] == STATUS_OK] if STATUS_COLUMN in simulations else simulations
    classes = {}
    for mass, rows in ok.groupby("struck_mass_kg", sort=True):
        e_kb = (rows["E_KB_END_kJ"] - rows["E_KB0_kJ"]).to_numpy(dtype=float)
        table = pd.DataFrame({"E_SI": rows["E_SI_kJ"].to_numpy(dtype=float), "E_KB": e_kb,
                              "W_DB": rows["W_DB_kJ"].to_numpy(dtype=float), "W_DA": rows["W_DA_kJ"].to_numpy(dtype=float)})
        table = table.loc[np.isfinite(table.to_numpy()).all(axis=1)].groupby("E_SI", sort=True).mean().reset_index()
        if not table.empty:
            classes[float(mass)] = table
    masses = np.array(sorted(classes), dtype=float)
    records = []
    nan = float("nan")
    for test in experiments.to_dict(orient="records"):
        if test.get(STATUS_COLUMN, STATUS_OK) != STATUS_OK:
            record = {column: nan for column in ENERGY_BALANCE_COLUMNS}
            record.update(experiment=int(test["experiment"]), source=str(test.get("source", "")), model_n_scenarios=0,
                          method=ENERGY_BALANCE_METHOD, notes=f"test not derived: {test.get(ERROR_COLUMN)}")
            records.append(record)
            continue
        e_si = float(test.get("E_SI_kJ", nan))
        notes = []
        e_kb0 = float(test.get("E_KB0_kJ", nan))
        if not math.isfinite(e_kb0):
            notes.append("E_KB0_kJ not given: struck car taken at rest")
            e_kb0 = 0.0
        e_kb = float(test.get("E_KB_END_kJ", nan)) - e_kb0
        w_db = float(test.get("W_DB_kJ", nan))
        w_da = float(test.get("W_DA_kJ", nan)) if "W_DA_kJ" in test else nan
        mass = float(test.get("struck_mass_kg", nan))
        record = {"experiment": int(test["experiment"]), "source": str(test.get("source", "")), "struck_mass_kg": mass,
                  "E_SI_kJ": e_si, "E_KB_star_kJ": e_kb, "W_DB_kJ": w_db, "W_DA_kJ": w_da, "W_DAB_kJ": w_da + w_db,
                  "model_struck_mass_kg": nan, "model_n_scenarios": 0, "model_E_SI_min_kJ": nan, "model_E_SI_max_kJ": nan,
                  "model_E_KB_star_kJ": nan, "model_W_DB_kJ": nan, "model_W_DA_kJ": nan, "model_W_DAB_kJ": nan,
                  "method": ENERGY_BALANCE_METHOD}
        chosen = None
        if masses.size == 0:
            notes.append("no successful study scenario")
        elif math.isfinite(mass):
            nearest = float(masses[np.argmin(np.abs(masses - mass))])
            if abs(nearest - mass) <= tolerance:
                chosen = nearest
            else:
                notes.append(f"struck mass {mass:g} kg is more than {tolerance:g} kg from the study's struck masses "
                             + ", ".join(f"{m:g}" for m in masses) + " kg: no mass class")
        elif masses.size == 1:
            chosen = float(masses[0])
            notes.append(f"struck mass not given: the study's {chosen:g} kg taken")
        else:
            notes.append("struck mass not given and the study has several: no mass class")
        if chosen is not None:
            table = classes[chosen]
            lo, hi = float(table["E_SI"].iloc[0]), float(table["E_SI"].iloc[-1])
            record.update(model_struck_mass_kg=chosen, model_n_scenarios=int(len(table)), model_E_SI_min_kJ=lo,
                          model_E_SI_max_kJ=hi)
            if not math.isfinite(e_si):
                notes.append("no E_SI for this test: no model values")
            elif not lo <= e_si <= hi:
                notes.append(f"E_SI {e_si:.4g} kJ outside the study's {lo:.4g}-{hi:.4g} kJ for struck mass "
                             f"{chosen:g} kg: not extrapolated")
            else:
                values = {key: float(np.interp(e_si, table["E_SI"], table[key])) for key in ("E_KB", "W_DB", "W_DA")}
                record.update(model_E_KB_star_kJ=values["E_KB"], model_W_DB_kJ=values["W_DB"],
                              model_W_DA_kJ=values["W_DA"], model_W_DAB_kJ=values["W_DA"] + values["W_DB"])
        record["diff_E_KB_star_kJ"] = record["model_E_KB_star_kJ"] - e_kb
        record["diff_W_DB_kJ"] = record["model_W_DB_kJ"] - w_db
        record["diff_W_DAB_kJ"] = record["model_W_DAB_kJ"] - record["W_DAB_kJ"]
        if not math.isfinite(w_da):
            notes.append("W_DA not given by the test: W_DAB not compared")
        record["notes"] = "; ".join(notes)
        records.append(record)
    frame = pd.DataFrame.from_records(records, columns=list(ENERGY_BALANCE_COLUMNS))
    frame = frame.astype({"experiment": "int64", "model_n_scenarios": "int64", "source": str, "method": str, "notes": str})
    numeric = [c for c in ENERGY_BALANCE_COLUMNS if c not in ("experiment", "model_n_scenarios", "source", "method", "notes")]
    frame[numeric] = frame[numeric].astype("float64")
    return frame


def write_energy_balance_comparison(simulations_path: str | Path, experiments_path: str | Path,
                                    mass_class_tolerance_kg: float, output: str | Path) -> pd.DataFrame:
    """Compute :func:`energy_balance_comparison` from the study files and write it as CSV (atomic)."""
    from .atomic import atomic_write_csv

    frame = energy_balance_comparison(pd.read_parquet(simulations_path), pd.read_parquet(experiments_path),
                                      mass_class_tolerance_kg)
    log.info("%d tests compared, %d with model values", len(frame), int(np.isfinite(frame["model_E_KB_star_kJ"]).sum()))
    atomic_write_csv(output, frame)
    return frame
