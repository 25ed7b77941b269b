"""Batch API (sidecrash.simulate_many): one row per scenario in input order, failures recorded."""
from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

import sidecrash
from sidecrash.columns import ERROR_COLUMN, ID_COLUMN, SCENARIO_COLUMN, STATUS_COLUMN, STATUS_FAILED, STATUS_OK
from sidecrash.errors import InputError
from sidecrash.study.grid import scenario_id

SCENARIOS = [sidecrash.Scenario.default(striking__speed_kmh=v, occupant__enabled=False) for v in (30.0, 45.0, 60.0)]


@pytest.fixture(scope="module")
def in_process():
    return sidecrash.simulate_many(SCENARIOS, processes=1)


def test_rows_are_the_single_simulations_in_order(in_process):
    assert list(in_process[STATUS_COLUMN]) == [STATUS_OK] * 3
    for row, scenario in zip(in_process.to_dict(orient="records"), SCENARIOS):
        single = sidecrash.simulate(scenario).summary
        assert row[ID_COLUMN] == scenario_id(scenario)
        assert sidecrash.Scenario.from_dict(json.loads(row[SCENARIO_COLUMN])).to_dict() == scenario.to_dict()
        # Equal, NaN for NaN (a run that does not separate has no separation time).
        assert all(row[k] == v or (np.isnan(row[k]) and np.isnan(v)) for k, v in single.items())
    # E_SI grows with the striking speed (the order of the input is kept).
    assert np.all(np.diff(in_process["E_SI_kJ"]) > 0)


def test_process_pool_gives_the_same_table(in_process):
    pooled = sidecrash.simulate_many(SCENARIOS, processes=2)
    pd.testing.assert_frame_equal(pooled, in_process)


@pytest.mark.parametrize("processes", [1, 2])
def test_without_identities_the_rows_are_the_same_but_for_them(in_process, processes):
    bare = sidecrash.simulate_many([*SCENARIOS, {"striking": {"speed_kmh": -5.0}}], processes=processes,
                                   identify=False)
    assert bare[ID_COLUMN].isna().all() and bare[SCENARIO_COLUMN].isna().all()
    rest = [c for c in in_process.columns if c not in (ID_COLUMN, SCENARIO_COLUMN)]
    pd.testing.assert_frame_equal(bare[rest].iloc[:3], in_process[rest])
    assert bare[STATUS_COLUMN].iloc[3] == STATUS_FAILED and "striking.speed_kmh" in bare[ERROR_COLUMN].iloc[3]


def test_failures_are_recorded_not_raised():
    items = [SCENARIOS[0], {"striking": {"speed_kmh": -5.0}}, "not a scenario", {"impact": {"offset_m": 9.0}}]
    table = sidecrash.simulate_many(items, processes=1)
    assert list(table[STATUS_COLUMN]) == [STATUS_OK] + [STATUS_FAILED] * 3
    assert table[ERROR_COLUMN].iloc[0] is None
    assert "striking.speed_kmh" in table[ERROR_COLUMN].iloc[1]
    assert "a Scenario or a mapping" in table[ERROR_COLUMN].iloc[2]
    assert "impact.offset_m" in table[ERROR_COLUMN].iloc[3]
    assert table["E_SI_kJ"].iloc[1:].isna().all() and table["E_SI_kJ"].iloc[0] > 0


def test_time_series_on_request():
    table, frames = sidecrash.simulate_many(SCENARIOS[:1], processes=1, keep_timeseries=True)
    pd.testing.assert_frame_equal(frames[0], sidecrash.simulate(SCENARIOS[0]).timeseries)


@pytest.mark.parametrize("processes", [0, -1, 1.5, True])
def test_bad_process_count(processes):
    with pytest.raises(InputError, match="processes"):
        sidecrash.simulate_many(SCENARIOS[:1], processes=processes)


def test_input_columns_beside_the_scenario_json(in_process):
    from sidecrash.batch import INPUT_COLUMNS
    from sidecrash.params import load_parameter_set

    cars = load_parameter_set("sedan-2001")["vehicles"]
    leading = [ID_COLUMN, STATUS_COLUMN, ERROR_COLUMN, SCENARIO_COLUMN, *INPUT_COLUMNS]
    assert list(in_process.columns[:len(leading)]) == leading
    np.testing.assert_array_equal(in_process["striking_speed_kmh"], [30.0, 45.0, 60.0])
    # a null mass is the parameter set's: the column holds the mass the run used
    assert (in_process["striking_mass_kg"] == cars["striking"]["mass_kg"]).all()
    assert (in_process["struck_mass_kg"] == cars["struck"]["mass_kg"]).all()
    for row in in_process.to_dict(orient="records"):
        scenario = json.loads(row[SCENARIO_COLUMN])
        assert row["angle_deg"] == scenario["impact"]["angle_deg"] and row["road_friction"] == scenario["road"]["friction"]
    # a row that is no scenario has NaN inputs
    table = sidecrash.simulate_many(["not a scenario"], processes=1)
    assert table[list(INPUT_COLUMNS)].isna().all().all()


def test_progress_on_long_batches(capsys, caplog):
    import logging

    from sidecrash import batch

    caplog.set_level(logging.INFO, logger="sidecrash.progress")

    def said() -> str:  # the lines go to the log when logging is configured (as under pytest), else stderr
        text = caplog.text + capsys.readouterr().err
        caplog.clear()
        return text

    def fake(scenario):  # a stand-in simulation: the progress lines are what is tested
        return sidecrash.simulation.SimulationResult({"E_SI_kJ": 1.0}, pd.DataFrame(), scenario)

    many = [SCENARIOS[0]] * batch.PROGRESS_MIN_SCENARIOS
    said()
    sidecrash.simulate_many(many, processes=1, simulate=fake)
    assert f"simulate_many: {len(many)}/{len(many)} scenarios" in said()
    sidecrash.simulate_many(many[:-1], processes=1, simulate=fake)
    assert "simulate_many" not in said()  # a short batch stays quiet
    sidecrash.simulate_many(many[:2], processes=1, simulate=fake, progress=True)
    assert "simulate_many: 2/2 scenarios" in said()
