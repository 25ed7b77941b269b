"""What a study config costs, checked before the grid and the workflow's DAG are built.

The config schema gives every key a range, but a config of keys each within its range can
still ask for more than a run can hold: a million jobs, a chunk whose time histories fill the
memory, a wall time no cluster grants. :func:`check_budget` derives those sizes from the config
alone (no grid is built, no scenario simulated) and refuses a config whose

* numbers are not finite (NaN or infinity, which a schema's bounds let pass: every comparison
  with NaN is false), named by their key;
* jobs (the study's chunks, the uncertainty design's chunks and the other rules) exceed
  :data:`MAX_JOBS`;
* tables (the grid, the uncertainty design) exceed :data:`MAX_TABLE_ROWS` rows;
* jobs would need more memory than :data:`MAX_JOB_MEMORY_MB`, or a longer wall time than
  :data:`MAX_JOB_RUNTIME_MIN`, by the workflow's own cost model
  (``workflow/rules/resources.smk``, which takes its constants from here).

:func:`sidecrash.study.preflight.check_config` calls it first; a violation is one
:class:`~sidecrash.errors.InputError` naming the key to change.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ..errors import InputError

__all__ = [
    "JOB_START_S", "RUNTIME_SAFETY", "REFERENCE_STEPS", "TABLE_BASE_MB", "TABLE_ROW_KB", "UNCERTAINTY_ROW_KB",
    "TIMESERIES_MB_PER_SCENARIO", "OTHER_JOBS", "MAX_JOBS", "MAX_TABLE_ROWS", "MAX_JOB_MEMORY_MB",
    "MAX_JOB_RUNTIME_MIN", "Budget", "first_non_finite", "runtime_min", "uncertainty_chunk_memory_mb",
    "study_budget", "check_budget",
]

# The workflow's cost model (measured on the project's 2-core machine, 2026-12-16; the
# measurements are listed in workflow/rules/resources.smk, which imports these).

#: Fixed cost of one job: interpreter start, imports, reading the grid file [s]. Measured
#: 1.3 s for a script here, 10-20 s for a job of a group job (snakemake parses the workflow
#: again for every job); the allowance covers a cold start from a shared file system.
JOB_START_S = 60.0

#: Factor between the CPU-time estimate and the wall time requested from the cluster [-]
#: (slower or shared cluster cores; a job over its wall time is killed).
RUNTIME_SAFETY = 2.0

#: RK4 steps of the default scenario (t_max_s / time_step_s = 0.15 / 5e-4), at which
#: cluster.scenario_cpu_s is measured [-].
REFERENCE_STEPS = 300

#: Memory of one job that reads or writes tables: interpreter, numpy, pandas, pyarrow,
#: statsmodels or matplotlib [MB] (measured 175-245 MB; about twice that is requested).
TABLE_BASE_MB = 500

#: Memory per scenario of the rules that hold the whole study table [kB] (measured: 1.3 kB
#: per row in memory, 4.2 kB per row at the peak of fit_risk on 100 000 rows).
TABLE_ROW_KB = 8

#: Memory per row of an uncertainty chunk job [kB]: its row group of scenario texts as read,
#: the parsed batch, the kept collision runs and series tables (measured 2026-12-25: 690 MB at
#: the peak for 1620 rows, 419 MB for 252; a process with the kernel and one collision alone
#: 253 MB).
UNCERTAINTY_ROW_KB = 160

#: Memory of the time histories one collision holds until its chunk is written [MB]
#: (measured 0.21 MB: 301 rows x 85 columns; rounded up for the copies made while writing).
TIMESERIES_MB_PER_SCENARIO = 1.0

# Limits of one run.

#: Jobs besides the chunks: the grid, gather, fits, tables, figures and report pages (27
#: rules with a script, each one job) [-].
OTHER_JOBS = 30

#: Most jobs of one run [-]. Snakemake holds every job of the DAG in memory and checks every
#: file of it at each start; the default study (config/config.yaml) makes 65 with the
#: uncertainty target, a grid at MAX_GRID_POINTS in chunks of 8 makes 12 500 chunks.
MAX_JOBS = 20_000

#: Most rows of one table (the grid, the uncertainty design) [-]: each row is a collision of
#: about a second; the grid's own limit (sidecrash.study.grid.MAX_GRID_POINTS) is the same.
MAX_TABLE_ROWS = 100_000

#: Most memory one job may need by the cost model [MB] (a common cluster node's share; the
#: default study's jobs need 500-581 MB by it).
MAX_JOB_MEMORY_MB = 16_000

#: Longest wall time one job may need by the cost model [min] (7 days, a common MaxTime of a
#: Slurm partition; the default study's chunks request 4 min).
MAX_JOB_RUNTIME_MIN = 7 * 24 * 60


@dataclass(frozen=True)
class Budget:
    """Derived sizes of a study config.

    Attributes
    ----------
    grid_points : int
        Points of the grid before the energy filter (an upper bound of its scenarios) [-].
    chunks : int
        Jobs of simulate_chunk (at most) [-].
    uncertainty_rows, uncertainty_chunks : int
        Collisions of the uncertainty design and its jobs [-].
    jobs : int
        All jobs of a run with the uncertainty target (at most) [-].
    chunk_memory_mb, table_memory_mb : float
        Memory of one simulate_chunk job and of the job holding the largest table (the study
        table or the uncertainty design, written a row group at a time) [MB].
    chunk_runtime_min : int
        Wall time requested for one simulate_chunk job [min].
    uncertainty_chunk_memory_mb, uncertainty_chunk_runtime_min : int
        Memory [MB] and wall time [min] requested for one uncertainty_chunk job.
    """

    grid_points: int
    chunks: int
    uncertainty_rows: int
    uncertainty_chunks: int
    jobs: int
    chunk_memory_mb: float
    table_memory_mb: float
    chunk_runtime_min: int
    uncertainty_chunk_memory_mb: int
    uncertainty_chunk_runtime_min: int


def first_non_finite(value: Any, where: str = "") -> tuple[str, float] | None:
    """The dotted key and value of the first NaN or infinite number in a nested config (None
    when every number is finite)."""
    stack: list[tuple[str, Any]] = [(where, value)]
    while stack:
        key, item = stack.pop(0)
        if isinstance(item, float) and not math.isfinite(item):
            return key, item
        if isinstance(item, Mapping):
            stack[:0] = [(f"{key}.{k}" if key else str(k), v) for k, v in item.items()]
        elif isinstance(item, (list, tuple)):
            stack[:0] = [(f"{key}[{k}]", v) for k, v in enumerate(item)]
    return None


def runtime_min(cpu_s: float) -> int:
    """Wall time to request for a job of estimated CPU time ``cpu_s`` [s], whole minutes [min]."""
    return max(1, math.ceil((JOB_START_S + RUNTIME_SAFETY * cpu_s) / 60.0))


def uncertainty_chunk_memory_mb(rows: int) -> int:
    """Memory to request for an uncertainty chunk job of ``rows`` design rows [MB]:
    TABLE_BASE_MB + UNCERTAINTY_ROW_KB per row."""
    return TABLE_BASE_MB + math.ceil(UNCERTAINTY_ROW_KB * rows / 1024)


def _count(spec: Mapping[str, float]) -> int:
    """Values ``min, min + step, ...`` up to ``max`` of a ``{min, max, step}`` range [-] (the
    grid's own rule, sidecrash.study.grid; at least one)."""
    from .grid import STEP_SLACK

    lo, hi, step = float(spec["min"]), float(spec["max"]), float(spec["step"])
    return max(1, int(math.floor((hi - lo) / step + STEP_SLACK)) + 1)


def _solver_steps(study: Mapping[str, Any]) -> float:
    """RK4 steps of one grid scenario (the base scenario's solver settings) [-]."""
    from ..scenario import Scenario
    from ..studyconfig import named_under

    with named_under("study.base_scenario"):
        solver = Scenario.from_dict(dict(study["base_scenario"]))["solver"]
    return float(solver["t_max_s"]) / float(solver["time_step_s"])


def study_budget(config: Mapping[str, Any]) -> Budget:
    """The derived sizes of a complete, schema-valid study config (:class:`Budget`)."""
    from .. import uncertainty
    from ..studyconfig import named_under
    from .grid import LIST_KEYS, RANGE_KEYS

    study = config["study"]
    points = math.prod(_count(study[key]) for key in RANGE_KEYS) * math.prod(len(study[key]) for key in LIST_KEYS)
    chunk_size = int(study["chunk_size"])
    chunks = math.ceil(points / chunk_size)
    unc = config["uncertainty"]
    with named_under("uncertainty"):
        n_inputs = len(uncertainty.load_inputs(unc["inputs"]).inputs)
    rows = uncertainty.design_size(unc, n_inputs)
    unc_chunks = math.ceil(rows / int(unc["chunk_size"]))
    scenario_cpu_s = float(config["cluster"]["scenario_cpu_s"]) * _solver_steps(study) / REFERENCE_STEPS
    histories_mb = TIMESERIES_MB_PER_SCENARIO * min(chunk_size, points) if study["timeseries"] else 0.0
    return Budget(
        grid_points=points,
        chunks=chunks,
        uncertainty_rows=rows,
        uncertainty_chunks=unc_chunks,
        jobs=chunks + unc_chunks + OTHER_JOBS,
        chunk_memory_mb=TABLE_BASE_MB + histories_mb,
        table_memory_mb=TABLE_BASE_MB + TABLE_ROW_KB * max(points, rows) / 1024,
        chunk_runtime_min=runtime_min(scenario_cpu_s * min(chunk_size, points)),
        uncertainty_chunk_memory_mb=uncertainty_chunk_memory_mb(min(int(unc["chunk_size"]), rows)),
        uncertainty_chunk_runtime_min=runtime_min(float(config["cluster"]["scenario_cpu_s"])
                                                  * min(int(unc["chunk_size"]), rows)),
    )


def check_budget(config: Mapping[str, Any]) -> Budget:
    """Refuse a config whose numbers are not finite or whose derived sizes exceed the limits
    of this module, before the grid and the DAG are built.

    Parameters
    ----------
    config : Mapping
        The config with every section and key (after :func:`sidecrash.studyconfig.apply_schema`).

    Returns
    -------
    Budget

    Raises
    ------
    InputError
        Naming the key to change (``cluster.scenario_cpu_s: got nan; allowed: a finite number``,
        ``study.chunk_size: got 1; allowed: ...``).
    """
    bad = first_non_finite(config)
    if bad is not None:
        raise InputError(bad[0], bad[1], "a finite number (not NaN or infinity)")
    budget = study_budget(config)
    study, unc = config["study"], config["uncertainty"]
    rules = (
        (budget.uncertainty_rows <= MAX_TABLE_ROWS, "uncertainty.sensitivity.n_base",
         unc["sensitivity"]["n_base"],
         f"a design of at most {MAX_TABLE_ROWS} collisions (n_base x (inputs + 2) + n_draws x conditions; "
         f"this one has {budget.uncertainty_rows})"),
        (budget.jobs <= MAX_JOBS, *(("study.chunk_size", study["chunk_size"]) if budget.chunks >= budget.uncertainty_chunks
                                    else ("uncertainty.chunk_size", unc["chunk_size"])),
         f"chunks of more scenarios: at most {MAX_JOBS} jobs in one run (this config makes {budget.chunks} "
         f"chunks of the grid's {budget.grid_points} points and {budget.uncertainty_chunks} of the uncertainty "
         "design)"),
        (budget.chunk_memory_mb <= MAX_JOB_MEMORY_MB, "study.chunk_size", study["chunk_size"],
         f"chunks whose time histories fit in {MAX_JOB_MEMORY_MB} MB ({TIMESERIES_MB_PER_SCENARIO:g} MB per "
         f"collision with study.timeseries: this one needs {budget.chunk_memory_mb:.0f} MB)"),
        (budget.chunk_runtime_min <= MAX_JOB_RUNTIME_MIN,
         *(("study.chunk_size", study["chunk_size"]) if study["chunk_size"] > 1
           else ("cluster.scenario_cpu_s", config["cluster"]["scenario_cpu_s"])),
         f"chunks of at most {MAX_JOB_RUNTIME_MIN} min wall time by cluster.scenario_cpu_s = "
         f"{config['cluster']['scenario_cpu_s']:g} s and the base scenario's solver steps (this one needs "
         f"{budget.chunk_runtime_min} min)"),
        (budget.table_memory_mb <= MAX_JOB_MEMORY_MB, "study", f"{budget.grid_points} grid points",
         f"tables that fit in {MAX_JOB_MEMORY_MB} MB"),
        (budget.uncertainty_chunk_memory_mb <= MAX_JOB_MEMORY_MB
         and budget.uncertainty_chunk_runtime_min <= MAX_JOB_RUNTIME_MIN, "uncertainty.chunk_size", unc["chunk_size"],
         f"uncertainty chunks of at most {MAX_JOB_MEMORY_MB} MB ({UNCERTAINTY_ROW_KB} kB a row) and "
         f"{MAX_JOB_RUNTIME_MIN} min wall time by cluster.scenario_cpu_s = {config['cluster']['scenario_cpu_s']:g} s "
         f"(this one needs {budget.uncertainty_chunk_memory_mb} MB and {budget.uncertainty_chunk_runtime_min} min)"),
    )
    for ok, field, value, allowed in rules:
        if not ok:
            raise InputError(field, value, allowed)
    return budget
