"""Benchmark of the simulation kernel (run by hand: `make bench`; not a test).

In one run, on this machine and its current load:

1. **Warm calls**: the default collision to 0.15 s with and without the dummy, compiled kernel
   and readable reference path side by side, median of ``--repeat`` CPU times (CPU time of this
   process: less sensitive than wall time to the other load on a shared machine) and their
   ratio; the kept collision runs are dropped before each call
   (:func:`sidecrash.simulation.forget_collision_runs`), so each integrates. Beside them the
   same scenario on its kept run (the dummy, its criteria and the model's set-up alone).
2. **First calls**: one default collision in a fresh Python process, with the kernel's on-disk
   cache (as a study's chunk job meets it), without it (an empty cache folder: compilation), and
   on the reference path; the import of sidecrash and the first call are timed separately.
3. **Batch**: the first 10^2, 10^3 and 10^4 scenarios of ``benchmarks/grid-10k.yaml`` through
   :func:`sidecrash.simulate_many` on ``--processes`` processes: wall time and the CPU time of
   all processes (the workers' share is counted when the pool has ended), per scenario.
4. **Series tables**: building the series tables of a new parameter set (no cache),
   :meth:`SeriesTable.tabulate <sidecrash.contact.SeriesTable.tabulate>` (compiled) beside
   :meth:`SeriesTable.reference <sidecrash.contact.SeriesTable.reference>` (numpy bisection, the
   implementation before issue 26), median CPU times and their ratio, per parameter set.
5. **HIC36**: :func:`sidecrash.injury.hic` (compiled window search) beside
   :func:`sidecrash.injury.hic_reference` (the per-length numpy search before issue 26) on the
   default collision's head acceleration (a collision computes it once: the criterion and its
   window).

The machine's load average (1 min) is printed before and after each part.
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import sidecrash
from sidecrash.columns import SCENARIO_COLUMN, STATUS_COLUMN, STATUS_OK
from sidecrash.study.grid import build_grid
from sidecrash.yamlio import read_yaml_file

HERE = Path(__file__).resolve().parent
GRID_CONFIG = HERE / "grid-10k.yaml"
#: Parameter sets of the series-table part: the default sedan, the struck side as a structure,
#: the FMVSS 214 barrier (a faced striker), a vehicle class.
TABLE_SETS = ("sedan-2001", "large-car", "fmvss214-mdb", "suv")

#: Fresh-process probe: import time and first-call CPU and wall time of one default collision.
_FIRST_CALL = """
import json, sys, time
c0, w0 = time.process_time(), time.perf_counter()
import sidecrash
c1, w1 = time.process_time(), time.perf_counter()
sidecrash.simulate(solver__backend=sys.argv[1])
c2, w2 = time.process_time(), time.perf_counter()
print(json.dumps({"import_cpu_s": c1 - c0, "import_wall_s": w1 - w0, "call_cpu_s": c2 - c1, "call_wall_s": w2 - w1}))
"""


def load() -> str:
    """The 1-minute load average and the core count, as text."""
    return f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores"


def cpu_times(fn, repeat: int) -> list[float]:
    """CPU (process) times [s] of ``repeat`` calls of ``fn``."""
    out = []
    for _ in range(repeat):
        c0 = time.process_time()
        fn()
        out.append(time.process_time() - c0)
    return out


def warm(repeat: int) -> None:
    print(f"## Warm calls, median of {repeat} CPU times ({load()})")
    for backend in ("compiled", "reference"):
        sidecrash.simulate(solver__backend=backend)  # imports, tables, kernel loaded
    from sidecrash.simulation import forget_collision_runs

    def fresh(backend: str, overrides: dict):
        forget_collision_runs()  # a repeated scenario would reuse its kept run: integrate anew
        return sidecrash.simulate(solver__backend=backend, **overrides)

    cases = {(case, backend): (lambda b=backend, o=overrides: fresh(b, o))
             for case, overrides in (("collision + dummy", {}), ("collision only", {"occupant__enabled": False}))
             for backend in ("compiled", "reference")}
    # The same scenario again, its collision run kept (an uncertainty row that changes only an
    # occupant input pays this): the dummy, the criteria and the set-up.
    cases[("dummy on a kept run", "compiled")] = lambda: sidecrash.simulate()
    # Round robin: every case sees the same mix of the machine's other load.
    times = {key: [] for key in cases}
    for _ in range(repeat):
        for key, fn in cases.items():
            if key[0] == "dummy on a kept run":
                sidecrash.simulate()  # untimed: the run the timed call finds kept
            times[key] += cpu_times(fn, 1)
    rows = []
    for case in ("collision + dummy", "collision only"):
        c, r = statistics.median(times[(case, "compiled")]), statistics.median(times[(case, "reference")])
        rows.append((case, c, r, r / c))
    print("| case | compiled CPU median | reference CPU median | ratio |")
    print("|---|---|---|---|")
    for case, c, r, ratio in rows:
        print(f"| {case} | {1e3 * c:.1f} ms | {1e3 * r:.0f} ms | {ratio:.0f}x |")
    kept = statistics.median(times[("dummy on a kept run", "compiled")])
    print(f"| dummy on a kept collision run | {1e3 * kept:.1f} ms | - | - |")
    print(f"({load()})\n")


def tables(repeat: int) -> None:
    from sidecrash.contact import SeriesTable
    from sidecrash.simulation import build_model

    print(f"## Series tables of a new parameter set, median of {repeat} CPU times ({load()})")
    print("| parameter set | zone pairs | compiled (tabulate) | reference (numpy bisection; the same march where a path softens) | ratio |")
    print("|---|---|---|---|---|")
    for name in TABLE_SETS:
        setup = build_model(sidecrash.Scenario.default(params=name))
        cars = (setup.striking, setup.struck)
        fast, ref = [], []
        for _ in range(repeat):  # round robin, as the warm calls
            fast += cpu_times(lambda: SeriesTable.tabulate(*cars), 1)
            ref += cpu_times(lambda: SeriesTable.reference(*cars), 1)
        c, r = statistics.median(fast), statistics.median(ref)
        pairs = len(cars[0].zones) * len(cars[1].zones)
        print(f"| {name} | {pairs} | {1e3 * c:.2f} ms | {1e3 * r:.0f} ms | {r / c:.0f}x |")
    print(f"({load()})\n")


def hic36(repeat: int) -> None:
    from sidecrash import injury

    frame = sidecrash.simulate().timeseries
    t, a = frame["t_s"].to_numpy(), frame["a_head_g"].to_numpy()
    print(f"## HIC36 of the default collision's head ({t.size} samples), median of {repeat} CPU times ({load()})")
    fast, ref = [], []
    for _ in range(repeat):
        fast += cpu_times(lambda: injury.hic(t, a), 1)
        ref += cpu_times(lambda: injury.hic_reference(t, a), 1)
    c, r = statistics.median(fast), statistics.median(ref)
    print("| path | per collision (one call) |")
    print("|---|---|")
    print(f"| compiled (hic) | {1e3 * c:.3f} ms |")
    print(f"| reference (hic_reference) | {1e3 * r:.2f} ms |")
    print(f"| ratio | {r / c:.1f}x |")
    print(f"({load()})\n")


def _fresh(backend: str, cache_dir: str | None) -> dict[str, float]:
    env = dict(os.environ)
    if cache_dir is not None:
        env["NUMBA_CACHE_DIR"] = cache_dir
    out = subprocess.run([sys.executable, "-c", _FIRST_CALL, backend], env=env, capture_output=True, text=True,
                         check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def first_calls() -> None:
    print(f"## First call in a fresh process ({load()})")
    _fresh("compiled", None)  # make sure the on-disk cache exists
    with tempfile.TemporaryDirectory(prefix="sidecrash-numba-") as empty:
        cases = (("compiled, on-disk cache", "compiled", None), ("compiled, no cache (compiles)", "compiled", empty),
                 ("reference", "reference", None))
        print("| case | import CPU | first call CPU | first call wall |")
        print("|---|---|---|---|")
        for name, backend, cache in cases:
            r = _fresh(backend, cache)
            print(f"| {name} | {r['import_cpu_s']:.2f} s | {r['call_cpu_s']:.2f} s | {r['call_wall_s']:.2f} s |")
    print(f"({load()})\n")


def _cpu_with_children() -> float:
    """CPU time [s] of this process and of its finished child processes (the pool's workers)."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def batch(processes: int, sizes: list[int]) -> None:
    print(f"## simulate_many on {processes} processes, grid {GRID_CONFIG.name} ({load()})")
    grid = build_grid(read_yaml_file(GRID_CONFIG, "benchmark grid")["study"])
    scenarios = [json.loads(text) for text in grid[SCENARIO_COLUMN]]
    sidecrash.simulate()
    print("| scenarios | wall time | wall per scenario | CPU, all processes | CPU per scenario | failed |")
    print("|---|---|---|---|---|---|")
    for n in sizes:
        t0, c0 = time.perf_counter(), _cpu_with_children()
        table = sidecrash.simulate_many(scenarios[:n], processes=processes)
        wall, cpu = time.perf_counter() - t0, _cpu_with_children() - c0
        failed = int((table[STATUS_COLUMN] != STATUS_OK).sum())
        print(f"| {n} | {wall:.1f} s | {1e3 * wall / n:.1f} ms | {cpu:.1f} s | {1e3 * cpu / n:.1f} ms | {failed} |")
    print(f"({load()})\n")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeat", type=int, default=9, help="warm runs per case (default 9)")
    parser.add_argument("--processes", type=int, default=2, help="processes of the batch part (default 2)")
    parser.add_argument("--sizes", default="100,1000,10000", help="batch sizes (default 100,1000,10000)")
    parser.add_argument("--parts", default="warm,tables,hic,first,batch",
                        help="parts to run (default warm,tables,hic,first,batch)")
    args = parser.parse_args()
    parts = args.parts.split(",")
    print(f"sidecrash {sidecrash.__version__}, python {sys.version.split()[0]}, {load()}\n")
    if "warm" in parts:
        warm(args.repeat)
    if "tables" in parts:
        tables(args.repeat)
    if "hic" in parts:
        hic36(args.repeat)
    if "first" in parts:
        first_calls()
    if "batch" in parts:
        batch(args.processes, [int(n) for n in args.sizes.split(",")])


if __name__ == "__main__":
    main()
