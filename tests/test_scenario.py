"""sidecrash.scenario: a collision from YAML, a dict or overrides, checked against the scenario
schema (sections, keys, words, defaults) and the physical ranges of sidecrash.limits. Scenario
tests moved here from tests/test_inputs.py."""
from __future__ import annotations

import json

import pytest

import sidecrash
from sidecrash import schema
from sidecrash.errors import InputError
from sidecrash.scenario import DEFAULT_SCENARIO, Scenario
from sidecrash.simulation import build_model


@pytest.mark.parametrize(
    "overrides, field",
    [
        ({"striking": {"mass_kg": 0.0}}, "mass_kg"),
        ({"struck": {"mass_kg": -10.0}}, "struck.mass_kg"),
        ({"struck": {"yaw_inertia_kg_m2": 0}}, "struck.yaw_inertia_kg_m2"),
        ({"striking": {"speed_kmh": -5}}, "striking.speed_kmh"),
        ({"solver": {"time_step_s": 0}}, "solver.time_step_s"),
        ({"solver": {"time_step_s": -1e-4}}, "solver.time_step_s"),
        ({"impact": {"initial_gap_m": -0.05}}, "impact.initial_gap_m"),
        ({"impact": {"side": "top"}}, "impact.side"),
        ({"impact": {"angle_deg": 0}}, "impact.angle_deg"),
        ({"impact": {"offset_m": 9.0}}, "impact.offset_m"),
        ({"road": {"friction": float("nan")}}, "road.friction"),
        ({"striking": {"wheels": "braked"}}, "striking.wheels"),
        ({"striking": {"colour": "red"}}, "striking.colour"),
        ({"gravity": 9.8}, "gravity"),
        ({"striking": {"speed_kmh": "fast"}}, "striking.speed_kmh"),
        ({"params": "no-such-car"}, "params"),
    ],
)
def test_scenario_errors_name_the_field(overrides, field):
    with pytest.raises(InputError) as exc:
        build_model(sidecrash.Scenario.from_dict(overrides))
    assert field in str(exc.value)
    assert "allowed" in str(exc.value)


def test_unknown_parameter_set_lists_valid_names():
    with pytest.raises(InputError) as exc:
        build_model(sidecrash.Scenario.default(params="no-such-car"))
    assert "sedan-2001" in str(exc.value)


def test_scenario_yaml_round_trip(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text("striking:\n  speed_kmh: 40\nsolver:\n  time_step_s: 4e-4\n")
    sc = sidecrash.Scenario.from_yaml(path)
    assert sc["striking"]["speed_kmh"] == 40
    assert sc["solver"]["time_step_s"] == 4e-4
    assert sc["struck"]["speed_kmh"] == 0.0


def test_scenario_yaml_syntax_error_names_line(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("striking:\n  speed_kmh: [40\n")
    with pytest.raises(InputError) as exc:
        sidecrash.Scenario.from_yaml(path)
    assert "bad.yaml:" in str(exc.value)


def test_dotted_keys_in_a_plain_dict():
    sc = sidecrash.Scenario.from_dict({"impact.angle_deg": 60, "striking": {"speed_kmh": 40}})
    assert sc["impact"]["angle_deg"] == 60 and sc["striking"]["speed_kmh"] == 40


def test_default_scenario_is_the_schema_defaults_in_order():
    assert json.dumps(DEFAULT_SCENARIO) == json.dumps(schema.defaults("scenario"))
    assert list(DEFAULT_SCENARIO) == ["params", "striking", "struck", "impact", "road", "contact", "solver", "occupant"]
    assert DEFAULT_SCENARIO["striking"]["speed_kmh"] == 48.0 and DEFAULT_SCENARIO["solver"]["time_step_s"] == 5.0e-4


@pytest.mark.parametrize("data, field, needle", [
    ({"striking": 1}, "striking", "a mapping"),
    ({"road": {"tyres": "yes"}}, "road.tyres", "true or false"),
    ({"occupant": {"enabled": 1}}, "occupant.enabled", "true or false"),
    ({"solver": {"backend": "gpu"}}, "solver.backend", "compiled, reference"),
    ({"occupant": {"position": "middle"}}, "occupant.position", "near, far"),
    ({"params": 3}, "params", "a parameter-set name"),
    ({"occupant": {"risk_curves": 3}}, "occupant.risk_curves", "null or a path"),
    ({"solver": {"t_max_s": 0.05}}, "solver.t_max_s", "occupant.enabled: false"),
    ({"striking": {"speed_kmh": "fast"}}, "striking.speed_kmh", "1 <= x <= 100 km/h"),
])
def test_bad_scenario_names_the_key(data, field, needle):
    with pytest.raises(InputError) as info:
        Scenario.from_dict(data)
    assert info.value.field == field
    assert needle in info.value.allowed


def test_from_dict_and_from_yaml_need_a_mapping(tmp_path):
    with pytest.raises(InputError) as info:
        Scenario.from_dict([1])
    assert info.value.field == "scenario"
    path = tmp_path / "list.yaml"
    path.write_text("- 1\n")
    with pytest.raises(InputError) as info:
        Scenario.from_yaml(path)
    assert info.value.field == str(path)


def test_relative_files_are_taken_from_the_scenario_folder(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text("params: own.yaml\noccupant:\n  risk_curves: curves.yaml\n")
    sc = Scenario.from_yaml(path)
    assert sc["params"] == str(tmp_path / "own.yaml")
    assert sc["occupant"]["risk_curves"] == str(tmp_path / "curves.yaml")


def test_replace_keeps_the_rest():
    sc = Scenario.default(striking__speed_kmh=40.0).replace(impact__angle_deg=60.0)
    assert sc["striking"]["speed_kmh"] == 40.0 and sc["impact"]["angle_deg"] == 60.0
    assert sc.to_dict()["road"] == DEFAULT_SCENARIO["road"]


def test_a_scenario_is_validated_once_per_process(monkeypatch):
    # The preflight rebuilds each grid point from its canonical JSON after the grid has built it:
    # the same data, value for value and type for type, is checked once.
    from sidecrash import scenario as scenario_module
    from sidecrash.scenario import canonical_json

    calls = []
    original = scenario_module.schema.validate

    def counting(instance, schema_name, where):
        calls.append(schema_name)
        return original(instance, schema_name, where)

    monkeypatch.setattr(scenario_module.schema, "validate", counting)
    first = Scenario.default(striking__speed_kmh=41.25, impact__offset_m=0.125)  # data no other test builds
    assert calls == ["scenario"]
    again = Scenario.from_dict(json.loads(canonical_json(first.to_dict())))
    assert again.to_dict() == first.to_dict()
    assert scenario_module.data_fingerprint(again.data) == scenario_module.data_fingerprint(first.data)
    assert calls == ["scenario"]
    # Other data is checked anew.
    Scenario.default(striking__speed_kmh=41.5, impact__offset_m=0.125)
    assert calls == ["scenario", "scenario"]


def test_the_fingerprint_tells_types_and_depth_apart():
    from sidecrash.scenario import FINGERPRINT_MAX_DEPTH, data_fingerprint

    assert data_fingerprint({"a": [1, 2.0], "b": "x"}) == data_fingerprint({"b": "x", "a": [1, 2.0]})  # key order aside
    assert data_fingerprint({"a": [1, 2]}) != data_fingerprint({"a": (1, 2)}) != data_fingerprint({"a": [1, 2.0]})
    assert data_fingerprint({"a": True}) != data_fingerprint({"a": 1})
    deep: dict = {}
    node = deep
    for _ in range(FINGERPRINT_MAX_DEPTH + 1):
        node["x"] = {}
        node = node["x"]
    assert data_fingerprint(deep) is None and data_fingerprint({"a": object()}) is None


def test_the_fingerprint_cannot_be_forged_by_the_data_and_takes_exact_types_only():
    from collections import OrderedDict

    import numpy as np

    from sidecrash.scenario import data_fingerprint

    # A container is a tuple with its tag first: data spelling a tag is still other data.
    assert data_fingerprint({"a": {"b": 1}}) != data_fingerprint({"a": ["\x00{", "b", 1]})
    assert data_fingerprint({"a": ["\x00[", 1]}) != data_fingerprint({"a": [[1]]})
    assert data_fingerprint({"a": [1, [2]]}) != data_fingerprint({"a": [[1, 2]]}) != data_fingerprint({"a": [[1], 2]})
    assert data_fingerprint({"a": "1"}) != data_fingerprint({"a": 1}) != data_fingerprint({"a": None})
    assert data_fingerprint({"a": 0.1 + 0.2}) != data_fingerprint({"a": 0.3})  # every bit of a float
    assert data_fingerprint(OrderedDict(a=1)) != data_fingerprint({"a": 1})
    # Subclasses of the plain types are not taken for them (no fingerprint, no cache).
    assert data_fingerprint({"a": np.float64(1.0)}) is None
    assert data_fingerprint({1: "a"}) is None
    # The same data built twice, with other objects, gives the same digest.
    assert data_fingerprint(json.loads('{"b": [1.5, "x"], "a": {"c": null}}')) == data_fingerprint(
        {"a": {"c": None}, "b": [1.5, "x"]})


def test_bad_data_is_refused_every_time():
    for _ in range(2):
        with pytest.raises(InputError) as info:
            Scenario.default(striking__speed_kmh=-41.25)
        assert info.value.field == "striking.speed_kmh"
