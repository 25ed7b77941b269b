"""The example collision (sidecrash.study.example); its figures: tests/plotting/test_example.py."""
from __future__ import annotations

import json

import pandas as pd
import pytest

from sidecrash.errors import InputError
from sidecrash.study import example
from sidecrash.study.grid import scenario_id


def test_example_scenario_names_a_bad_override():
    assert example.example_scenario({"striking": {"speed_kmh": 50.0}})["striking"]["speed_kmh"] == 50.0
    with pytest.raises(InputError) as info:
        example.example_scenario({"striking": {"speed_kmh": -5.0}})
    assert info.value.field == "example.scenario.striking.speed_kmh"
    with pytest.raises(InputError) as info:
        example.example_scenario(["not", "a", "mapping"])
    assert info.value.field == "example.scenario"


def test_write_example_writes_what_the_given_simulate_returns(tmp_path, default_result):
    seen = []

    def fake(scenario):
        seen.append(scenario)
        return default_result

    example.write_example({}, tmp_path / "ts.parquet", tmp_path / "ex.json", simulate=fake)
    assert len(seen) == 1 and seen[0].to_dict() == default_result.scenario.to_dict()
    stored = json.loads((tmp_path / "ex.json").read_text())
    assert stored["scenario_id"] == scenario_id(default_result.scenario)
    assert stored["summary"] == json.loads(json.dumps(default_result.summary))
    assert stored["polygons"] == json.loads(json.dumps(default_result.polygons))  # the figures draw the cars from these
    pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "ts.parquet"), default_result.timeseries)
