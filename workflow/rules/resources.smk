# Resources of every rule (threads, mem_mb [MB], runtime [min]), which rules stay on the
# submit host (localrules), and how simulation chunks are grouped into cluster jobs.
#
# Local runs use threads and mem_mb for scheduling (`--resources mem_mb=...`); a cluster
# executor turns them into the job request (Slurm: --cpus-per-task, --mem, --time). Every
# figure is an estimate from measurement on the project's 2-core machine (2026-12-16,
# `snakemake --cores 1` on config/ci.yaml and config/config.yaml, peak RSS sampled every 0.1 s
# per script process, the other core busy with other work):
#
# - simulate_chunk: 1.3 s start + 0.95 s per collision (chunks of 8: 8.1-9.1 s), 188-197 MB;
#   in a cluster group job 10-20 s more per chunk (snakemake parses the workflow per job).
#   Requested: JOB_START_S + RUNTIME_SAFETY x the chunk's CPU estimate; TABLE_BASE_MB plus
#   the time histories.
# - grid, gather, example, tables, plots: 1.1-4.2 s and 175-245 MB on 12-162 scenarios;
#   fit_risk on 100 000 rows (the CI table repeated): 3.8 s, 666 MB. Requested:
#   TABLE_BASE_MB + TABLE_ROW_KB and TABLE_ROW_S per scenario.
# - validate: about 1 min (README); calibrate: about 4 min (docs/calibration.md). Requested:
#   5 min and 20 min.
# - uncertainty_design (2026-12-25, /usr/bin/time, default config, 60 192 rows): 6.3 s and
#   578 MB, written a row group at a time (3.46 GB when it held every scenario text at once,
#   against a request of 981 MB). uncertainty_chunk: 690 MB for 1620 rows, 419 MB for 252.
#   Requested: the tables' rule, and TABLE_BASE_MB + UNCERTAINTY_ROW_KB per row for a chunk
#   (TABLE_BASE_MB alone, before, was under what it used).
#
# One collision costs config cluster.scenario_cpu_s at the default solver settings (0.15 s
# at 5e-4 s steps, 300 RK4 steps); a base scenario with other solver settings scales it by its
# number of steps. Only simulate_chunk, validate and calibrate are cluster jobs: the rest takes
# seconds and runs on the submit host (localrules), which must see the same file system.
#
# simulate_chunk is in the group "simulate": with a cluster executor, `--group-components
# simulate=N` (profiles/slurm) bundles N chunks into one cluster job; a local run ignores
# groups, and the outputs never depend on them (each chunk stays its own Snakemake job).

import json
import math

from sidecrash.columns import SCENARIO_COLUMN

# The cost model's constants (JOB_START_S, RUNTIME_SAFETY, REFERENCE_STEPS, TABLE_BASE_MB,
# TABLE_ROW_KB, TIMESERIES_MB_PER_SCENARIO) and runtime_min() live in sidecrash.study.budget,
# which checks a config's derived sizes with the same model before the DAG is built.
from sidecrash.study.budget import (JOB_START_S, REFERENCE_STEPS, RUNTIME_SAFETY, TABLE_BASE_MB, TABLE_ROW_KB,
                                    uncertainty_chunk_memory_mb,
                                    TIMESERIES_MB_PER_SCENARIO, runtime_min)

#: Time per scenario of the rules that hold the whole study table [s] (measured: fit_risk
#: 3.8 s for 100 000 rows, 0.04 ms per row; building the grid 1.56 s for 972 points, 1.6 ms
#: per point).
TABLE_ROW_S = 2.0e-3

#: Time to read one crash test and derive its metrics [s] (measured 0.1 s for the 840 kB
#: subset of NHTSA test 10146; a full download holds up to about 100 channels).
EXPERIMENT_TEST_S = 5.0

#: Rules that take seconds: run on the submit host, never as cluster jobs.
localrules:
    all,
    grid,
    gather_simulations,
    simulate_example,
    fit_risk,
    class_fits,
    fit_risk_plateau,
    delta_v_table,
    experiments,
    fit_risk_experiments,
    energy_balance_comparison,
    literature_marks,
    plot_study,
    plot_regions,
    plot_example,
    side_test_comparison,
    provenance,
    paper_vs_model,
    table_pages,
    front_page,
    animate_example,
    plot_side_tests,
    uncertainty_design,
    uncertainty_gather,
    uncertainty_analyse,
    sufficiency,
    plot_uncertainty,
    uncertainty,


def _solver_steps():
    """RK4 steps of one grid scenario (the solver settings are the base scenario's) [-]."""
    solver = json.loads(GRID[SCENARIO_COLUMN].iloc[0])["solver"]
    return solver["t_max_s"] / solver["time_step_s"]


#: Scenarios of the study grid [-].
N_SCENARIOS = len(GRID)

#: Estimated CPU time of one collision of the grid [s].
SCENARIO_CPU_S = config["cluster"]["scenario_cpu_s"] * _solver_steps() / REFERENCE_STEPS

#: Estimated CPU time of one full chunk [s].
CHUNK_CPU_S = SCENARIO_CPU_S * config["study"]["chunk_size"]


def table_resources(n_rows=N_SCENARIOS):
    """mem_mb [MB] and runtime [min] of a job that holds a table of n_rows scenarios."""
    return {
        "mem_mb": TABLE_BASE_MB + math.ceil(TABLE_ROW_KB * n_rows / 1024),
        "runtime": runtime_min(TABLE_ROW_S * n_rows),
    }


def chunk_resources():
    """mem_mb [MB] and runtime [min] of one simulate_chunk job."""
    chunk_size = config["study"]["chunk_size"]
    histories_mb = TIMESERIES_MB_PER_SCENARIO * chunk_size if config["study"]["timeseries"] else 0.0
    return {
        "mem_mb": TABLE_BASE_MB + math.ceil(histories_mb),
        "runtime": runtime_min(CHUNK_CPU_S),
    }


#: Crash tests of the experiments section [-].
N_EXPERIMENTS = len(config["experiments"]["tests"])

#: Resources of the rules that are not tables or chunks [MB, min].
EXPERIMENT_RESOURCES = {"mem_mb": 2 * TABLE_BASE_MB, "runtime": runtime_min(EXPERIMENT_TEST_S * N_EXPERIMENTS)}
EXAMPLE_RESOURCES = {"mem_mb": TABLE_BASE_MB, "runtime": runtime_min(SCENARIO_CPU_S)}
VALIDATE_RESOURCES = {"mem_mb": TABLE_BASE_MB, "runtime": 5}
CALIBRATE_RESOURCES = {"mem_mb": TABLE_BASE_MB, "runtime": 20}

#: Side tests: each test is simulated three times (the stand-in face as is, half and twice as
#: stiff); six collisions of a few seconds, on the submit host.
SIDE_TEST_RESOURCES = {"mem_mb": TABLE_BASE_MB,
                       "runtime": runtime_min(3 * SCENARIO_CPU_S * len(config["side_tests"]["tests"]))}

#: Rows of the uncertainty design [-] (its chunk files follow from the config, common.smk).
N_UNCERTAINTY = len(uncertainty_chunk_labels()) * config["uncertainty"]["chunk_size"]

#: Tables of the uncertainty design (design, gather, analysis with bootstrap, figures) [MB, min].
UNCERTAINTY_TABLE_RESOURCES = table_resources(N_UNCERTAINTY)


def uncertainty_chunk_resources():
    """mem_mb [MB] and runtime [min] of one uncertainty_chunk job (a parameter set per row)."""
    size = config["uncertainty"]["chunk_size"]
    return {"mem_mb": uncertainty_chunk_memory_mb(size), "runtime": runtime_min(SCENARIO_CPU_S * size)}
