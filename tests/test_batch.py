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
        assert {k: row[k] for k in single} == single
    # E_SI grows with the striking speed (the order of the input is kept).
    assert np.all(np.diff(in_process["E_SI_kJ"]) > 0)


def test_process_pool_gives_the_same_table(in_process):
    pooled = sidecrash.simulate_many(SCENARIOS, processes=2)
    pd.testing.assert_frame_equal(pooled, in_process)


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
