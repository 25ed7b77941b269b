"""Many collisions at once: ``sidecrash.simulate_many(scenarios, processes=None)``.

Each scenario is simulated by :func:`sidecrash.simulation.simulate` (or the ``simulate``
function given); one that raises (any exception) is recorded as a row with ``status =
"failed"`` and the error text, without spoiling the others (the vocabulary of the study's
chunk tables, :mod:`sidecrash.study`). The scenarios are spread
over a pool of worker processes in contiguous blocks and the rows come back in the order of the
input, whatever the number of processes, so the table does not depend on the machine.

Each row carries its inputs twice: as ``scenario_json`` (the whole scenario, canonical JSON,
which re-simulates the row) and as plain columns (:data:`INPUT_COLUMNS`: speeds, the masses the
run used, impact offset and angle, road friction) beside it, so a table can be filtered and
plotted without parsing JSON. A batch of at least :data:`PROGRESS_MIN_SCENARIOS` scenarios
reports its progress (:class:`sidecrash.progress.Progress`: a bar on a terminal, log lines
elsewhere).
"""
from __future__ import annotations

import contextlib
import logging
import math
import multiprocessing
import os
import traceback
from collections.abc import Callable, Iterable, Mapping
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import pandas as pd

from .scenario import Scenario, canonical_json, text_id
from .simulation import simulate as simulate_one
from .columns import ERROR_COLUMN, ID_COLUMN, SCENARIO_COLUMN, STATUS_COLUMN, STATUS_FAILED, STATUS_OK

__all__ = ["simulate_many", "INPUT_COLUMNS", "PROGRESS_MIN_SCENARIOS", "scenario_inputs"]

#: Input columns of every row: column -> (scenario section, key). A null mass is the parameter
#: set's, and the column holds the mass the run used [km/h, kg, m, deg, -].
INPUT_KEYS: dict[str, tuple[str, str]] = {
    "striking_speed_kmh": ("striking", "speed_kmh"),
    "striking_mass_kg": ("striking", "mass_kg"),
    "struck_speed_kmh": ("struck", "speed_kmh"),
    "struck_mass_kg": ("struck", "mass_kg"),
    "offset_m": ("impact", "offset_m"),
    "angle_deg": ("impact", "angle_deg"),
    "road_friction": ("road", "friction"),
}

#: The input columns, in order (after ``scenario_json``).
INPUT_COLUMNS: tuple[str, ...] = tuple(INPUT_KEYS)

#: A batch of at least this many scenarios reports its progress (by default) [-].
PROGRESS_MIN_SCENARIOS = 50

log = logging.getLogger(__name__)

#: Blocks of scenarios handed to each worker process per pool (more blocks balance the load
#: of uneven scenarios, fewer save inter-process traffic) [-].
_BLOCKS_PER_PROCESS = 4


def scenario_inputs(scenario: Scenario) -> dict[str, float]:
    """The :data:`INPUT_COLUMNS` of a scenario: its values, a null mass replaced by the parameter
    set's (the mass the run uses) [km/h, kg, m, deg, -]."""
    from .params import load_parameter_set

    out, cars = {}, None
    for column, (section, key) in INPUT_KEYS.items():
        value = scenario[section].get(key)
        if value is None and key == "mass_kg":
            cars = cars if cars is not None else load_parameter_set(scenario["params"])["vehicles"]
            value = cars[section]["mass_kg"]
        out[column] = float(value) if value is not None else math.nan
    return out


def _one(item: Any, i: int, keep_timeseries: bool, simulate: Callable[..., Any], identify: bool = True):
    """Check and simulate one scenario (in a worker).

    Returns
    -------
    tuple
        (scenario id, canonical JSON, inputs, summary, error, time series): id, JSON and inputs
        None when the item is not a valid scenario (id and JSON None too without ``identify``),
        summary None and the error text when it fails.
    """
    ident = text = inputs = None
    try:
        if isinstance(item, Scenario):
            scenario = item
        elif isinstance(item, Mapping):
            scenario = Scenario.from_dict(item)
        else:
            raise TypeError(f"scenario {i}: a Scenario or a mapping, not {type(item).__name__}")
        if identify:
            text = canonical_json(scenario.to_dict())
            ident = text_id(text)  # scenario_id(data), from the text already written
        inputs = scenario_inputs(scenario)
        result = simulate(scenario)
    except Exception as exc:  # noqa: BLE001 - any failure is recorded with the scenario
        log.warning("scenario %s failed: %s: %s\n%s", i, type(exc).__name__, exc, traceback.format_exc())
        return ident, text, inputs, None, f"{type(exc).__name__}: {exc}", None
    summary = {key: float(value) for key, value in result.summary.items()}
    return ident, text, inputs, summary, None, result.timeseries if keep_timeseries else None


def _block(items: list[tuple[int, Any]], keep_timeseries: bool, simulate: Callable[..., Any], progress=None,
           identify: bool = True):
    out = []
    for i, item in items:
        out.append(_one(item, i, keep_timeseries, simulate, identify))
        if progress is not None:
            progress.update()
    return out


def simulate_many(scenarios: Iterable[Scenario | Mapping[str, Any]], processes: int | None = None,
                  keep_timeseries: bool = False, simulate: Callable[..., Any] = simulate_one,
                  progress: bool | None = None, identify: bool = True):
    """Simulate many scenarios; one row of summary per scenario, in the input order.

    Parameters
    ----------
    scenarios : iterable of Scenario or mapping
        The scenarios (a mapping is read by :meth:`Scenario.from_dict`).
    processes : int or None
        Worker processes: None uses ``os.cpu_count()``, 1 runs in this process. Never more than
        there are scenarios.
    keep_timeseries : bool
        Also return each scenario's time series.
    simulate : callable
        Simulates one scenario (default :func:`sidecrash.simulation.simulate`); with several
        processes it must be picklable (a module-level function).
    progress : bool or None
        Report progress (:class:`sidecrash.progress.Progress`, ``simulate_many`` in its lines):
        None (default) for batches of at least :data:`PROGRESS_MIN_SCENARIOS` scenarios.
    identify : bool
        Write each row's ``scenario_id`` and ``scenario_json`` (default). False leaves them
        empty (None) and saves the canonical JSON's dump, about 0.5 ms a collision: for a
        caller that keeps its own record of the scenarios (the uncertainty design's rows).

    Returns
    -------
    pandas.DataFrame
        Columns ``scenario_id`` (:func:`sidecrash.scenario.scenario_id`), ``status`` (``"ok"`` or
        ``"failed"``), ``error`` (the exception's type and text, None when ok),
        ``scenario_json`` (canonical JSON: ``Scenario.from_dict(json.loads(...))`` re-simulates
        the row), the :data:`INPUT_COLUMNS` (NaN where the item was no valid scenario), then the summary of :func:`sidecrash.simulation.simulate` sorted by name (NaN where
        failed). With ``keep_timeseries``: ``(table, frames)``, ``frames`` a list of the time
        series DataFrames (None where failed).

    Raises
    ------
    InputError
        ``processes`` not an integer >= 1 (or None).
    """
    from .errors import InputError

    if processes is None:
        processes = os.cpu_count() or 1
    if isinstance(processes, bool) or not isinstance(processes, int) or processes < 1:
        raise InputError("processes", processes, "an integer >= 1 or None (all cores)")
    from .progress import Progress

    items = list(enumerate(scenarios))
    processes = max(1, min(processes, len(items)))
    show = len(items) >= PROGRESS_MIN_SCENARIOS if progress is None else bool(progress)
    with (Progress("simulate_many", total=len(items), unit="scenarios") if show else contextlib.nullcontext()) as bar:
        results = _run(items, processes, keep_timeseries, simulate, bar, identify)
    return _table(results, keep_timeseries)


def _run(items, processes: int, keep_timeseries: bool, simulate: Callable[..., Any], bar,
         identify: bool = True) -> list[tuple]:
    """The results of :func:`_one` for every item, in order (in this process or a pool)."""
    if processes == 1:
        results = _block(items, keep_timeseries, simulate, bar, identify)
    else:
        n_blocks = min(len(items), processes * _BLOCKS_PER_PROCESS)
        size = math.ceil(len(items) / n_blocks)
        blocks = [items[k:k + size] for k in range(0, len(items), size)]
        # fork: the workers inherit the imported modules and the loaded kernel.
        context = multiprocessing.get_context("fork" if "fork" in multiprocessing.get_all_start_methods() else None)
        results = []
        with ProcessPoolExecutor(max_workers=processes, mp_context=context) as pool:
            for block in pool.map(_block, blocks, [keep_timeseries] * len(blocks), [simulate] * len(blocks),
                                  [None] * len(blocks), [identify] * len(blocks)):
                results.extend(block)
                if bar is not None:
                    bar.update(len(block))
    return results


def _table(results: list[tuple], keep_timeseries: bool):
    """The rows of :func:`simulate_many` from the results of :func:`_one`."""
    records, frames = [], []
    for ident, text, inputs, summary, error, frame in results:
        status = STATUS_OK if summary is not None else STATUS_FAILED
        record = {ID_COLUMN: ident, SCENARIO_COLUMN: text, STATUS_COLUMN: status, ERROR_COLUMN: error}
        record.update(inputs if inputs is not None else dict.fromkeys(INPUT_COLUMNS, math.nan))
        if summary is not None:
            record.update(summary)
        records.append(record)
        frames.append(frame)
    table = pd.DataFrame.from_records(records)
    leading = [ID_COLUMN, STATUS_COLUMN, ERROR_COLUMN, SCENARIO_COLUMN]
    for col in leading:
        if col not in table:  # no scenarios at all
            table[col] = pd.Series([None] * len(table), dtype=object)
    for col in INPUT_COLUMNS:
        if col not in table:
            table[col] = pd.Series([], dtype="float64")
    leading += list(INPUT_COLUMNS)
    rest = sorted(c for c in table.columns if c not in leading)
    table = table[[*leading, *rest]].copy()
    table[ERROR_COLUMN] = table[ERROR_COLUMN].astype(object).where(table[STATUS_COLUMN] == STATUS_FAILED, None)
    numeric = [*INPUT_COLUMNS, *rest]
    table[numeric] = table[numeric].astype("float64")
    return (table, frames) if keep_timeseries else table
