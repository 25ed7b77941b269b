"""Scans of fitted parameters against a spec's targets (sidecrash.tradeoff, tools/tradeoff_scan.py)."""
from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sidecrash.calibration import load_spec
from sidecrash.errors import InputError
from sidecrash.params import load_parameter_set
from sidecrash.tradeoff import COUNTED_COLUMN, MET_COLUMN, POINT_COLUMN, frontier, parameter_scan, scan_markdown

TOOL = Path(__file__).resolve().parents[1] / "tools" / "tradeoff_scan.py"


@pytest.fixture(scope="module")
def recovery_scan():
    """The side's largest elastic recovery e_max at three values (the set's n), and the set."""
    bundled = load_parameter_set("sedan-2001")["vehicles"]["struck"]
    axes = {"side_elastic_limit_m": [0.04, bundled["elastic_limit_m"], 0.15],
            "side_unloading_exponent": [bundled["unloading_exponent"]]}
    return parameter_scan(axes), bundled


def test_the_grid_point_at_the_sets_own_values_is_the_set(recovery_scan):
    """A grid point holding the set's own e_max and n scores every target exactly as the set
    does: the scan varies its axes and nothing else."""
    scan, _ = recovery_scan
    own, grid_point = scan.iloc[0], scan.iloc[2]
    assert own[POINT_COLUMN] == "parameter set" and grid_point[POINT_COLUMN] == "grid"
    targets = [c for c in scan.columns if c.endswith("_passed")]
    assert len(targets) == own[COUNTED_COLUMN] == len([t for t in load_spec("sedan-2001").targets if t.stage == "structure"])
    for column in scan.columns.drop(POINT_COLUMN):
        a, b = own[column], grid_point[column]
        assert (a == b) or (isinstance(a, float) and math.isnan(a) and math.isnan(b)), column


def test_more_spring_back_gives_the_struck_car_more_delta_v(recovery_scan):
    """Physics: a side that recovers more returns more energy, f_max e / (n + 1) (docs/model.md),
    so the barrier's impulse on the car, (1 + e*) times the plastic one, grows: the NCAP peak
    Delta-V and the example's restitution rise with e_max, and so does the derived time of
    maximum crush, which the rebound sets (docs/calibration.md)."""
    scan, _ = recovery_scan
    grid = scan[scan[POINT_COLUMN] == "grid"].sort_values("side_elastic_limit_m")
    for column in ("ncap_peak_delta_v_m_s", "restitution_example", "ncap_t_max_crush_accel_ms"):
        assert np.all(np.diff(grid[column].to_numpy()) > 0), column
    assert (grid[MET_COLUMN] <= grid[COUNTED_COLUMN]).all()


def test_frontier_of_two_targets_in_closed_form():
    frame = pd.DataFrame({"a": [1.0, 2.0, 3.0, 4.0], "a_passed": [False, False, True, True],
                          "b": [0.1, 0.2, 0.3, 0.4], "b_passed": [True, True, True, False]})
    assert frontier(frame, "a", "b") == {"best": 3.0, "best_row": 2, "both": 1, "points": 4}
    assert frontier(frame, "b", "a", maximise=False) == {"best": 0.3, "best_row": 2, "both": 1, "points": 4}
    never = frame.assign(b_passed=False)
    result = frontier(never, "a", "b")
    assert math.isnan(result["best"]) and result["best_row"] is None and result["both"] == 0
    with pytest.raises(InputError, match="target.*c.*a target scored in the scan"):
        frontier(frame, "c", "a")


def test_scan_markdown_marks_the_failed_values():
    frame = pd.DataFrame({POINT_COLUMN: ["grid"], "x": [0.5], "a": [1.25], "a_passed": [False], "b": [2.0],
                          "b_passed": [True], MET_COLUMN: [1], COUNTED_COLUMN: [2]})
    text = scan_markdown(frame, ["x", "a", "b"])
    assert text.splitlines()[2] == "| grid | 0.5 | 1.25* | 2 | 1 of 2 |"


@pytest.mark.parametrize("axes, field, allowed", [
    ({"no_such_parameter": [1.0]}, "axes.no_such_parameter", "a parameter of the spec"),
    ({"side_elastic_limit_m": [0.5]}, "axes.side_elastic_limit_m", r"within the spec's bounds \[0.01, 0.15\]"),
    ({"side_elastic_limit_m": []}, "axes.side_elastic_limit_m", "a non-empty list"),
    ({"side_elastic_limit_m": "0.05"}, "axes.side_elastic_limit_m", "a non-empty list"),
    ({"side_elastic_limit_m": [True]}, "axes.side_elastic_limit_m", "numbers within"),
    ({"side_elastic_limit_m": [float("nan")]}, "axes.side_elastic_limit_m", "numbers within"),
    ({}, "axes", "at least one spec parameter"),
])
def test_a_bad_axis_is_one_input_error_naming_it(axes, field, allowed):
    with pytest.raises(InputError, match=rf"{field}.*{allowed}"):
        parameter_scan(axes)


def test_the_tool_names_a_bad_axis_in_one_line_exits_2_and_writes_nothing(tmp_path):
    out = tmp_path / "out"
    run = subprocess.run([sys.executable, str(TOOL), "--out", str(out), "--axis", "side_elastic_limit_m=0.05,x"],
                         capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert run.returncode == 2
    assert "side_elastic_limit_m" in run.stderr and "Traceback" not in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_the_tool_writes_the_scan_and_its_frontier(tmp_path):
    out = tmp_path / "out"
    run = subprocess.run([sys.executable, str(TOOL), "--out", str(out), "--axis", "side_elastic_limit_m=0.15",
                          "--axis", "side_unloading_exponent=5.5"], capture_output=True, text=True, cwd=tmp_path,
                         timeout=300)
    assert run.returncode == 0, run.stderr
    table = pd.read_csv(out / "tradeoff-side-recovery.csv")
    assert list(table[POINT_COLUMN]) == ["parameter set", "grid"]
    text = (out / "tradeoff-side-recovery.md").read_text()
    assert "Points scored: 2." in text and "| grid | 0.15 | 5.5 |" in text
