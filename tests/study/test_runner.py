"""One chunk of the grid simulated (sidecrash.study.runner): failures recorded, the summary carried."""
from __future__ import annotations

import json
import math

import pytest

from sidecrash.columns import STATUS_FAILED, STATUS_OK
from sidecrash.scenario import Scenario
from sidecrash.simulation import simulate
from sidecrash.study.grid import INPUT_COLUMNS, build_grid
from sidecrash.study.runner import run_chunk
from sidecrash.units import J_PER_KJ

from study_helpers import fake_simulate, study_config


def test_failed_scenario_is_recorded_and_does_not_spoil_the_chunk():
    grid = build_grid(study_config(striking_speed_kmh={"min": 30.0, "max": 50.0, "step": 10.0},
                                   striking_mass_kg={"min": 1500.0, "max": 1500.0, "step": 1.0},
                                   chunk_size=3))
    result = run_chunk(grid, 0, keep_timeseries=True, simulate=fake_simulate(fail_speed_kmh=40.0))
    rows = result.summary.set_index("striking_speed_kmh")
    assert rows.loc[[30.0, 50.0], "status"].tolist() == [STATUS_OK, STATUS_OK]
    assert rows.loc[40.0, "status"] == STATUS_FAILED
    assert rows.loc[40.0, "error"] == "RuntimeError: solver blew up at 40.0 km/h"
    assert rows.loc[[30.0, 50.0], "error"].isna().all()
    assert math.isnan(rows.loc[40.0, "E_SI_kJ"]) and rows.loc[50.0, "E_SI_kJ"] == 50.0 * 1500.0 / J_PER_KJ
    # the failed scenario keeps its inputs and its full scenario
    assert rows.loc[40.0, "scenario_id"] == grid.loc[grid["striking_speed_kmh"] == 40.0, "scenario_id"].item()
    assert json.loads(rows.loc[40.0, "scenario_json"])["striking"]["speed_kmh"] == 40.0
    assert rows.loc[40.0, "impact_energy_kJ"] > 0
    assert list(result.summary.columns[:len(INPUT_COLUMNS)]) == list(INPUT_COLUMNS)
    # time histories of the successful scenarios only
    ok_ids = set(result.summary.loc[result.summary["status"] == STATUS_OK, "scenario_id"])
    assert set(result.timeseries["scenario_id"]) == ok_ids
    assert len(result.timeseries) == 2 * len(ok_ids)


def test_real_chunk_carries_the_simulation_summary():
    grid = build_grid(study_config(striking_speed_kmh={"min": 48.0, "max": 48.0, "step": 1.0},
                                   striking_mass_kg={"min": 1532.0, "max": 1532.0, "step": 1.0}))
    row = run_chunk(grid, 0).summary.iloc[0]
    reference = simulate(Scenario.from_dict(json.loads(grid["scenario_json"].iloc[0]))).summary
    assert row["status"] == STATUS_OK
    for key, value in reference.items():
        assert row[key] == pytest.approx(value, nan_ok=True, rel=0, abs=0)
