"""Bad input: one clear InputError naming the field, the value and what is allowed (the CLI's
exit status 2 with one line: tests/test_cli.py)."""
from __future__ import annotations

import pytest

import sidecrash
from sidecrash.errors import InputError
from sidecrash.params import load_parameter_set, missing_provenance
from sidecrash.simulation import build_model


def _params_with(edit):
    params = load_parameter_set("sedan-2001")
    edit(params)
    return params


def _zone(params, car, name):
    return next(z for z in params["vehicles"][car]["zones"] if z["name"] == name)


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


@pytest.mark.parametrize(
    "edit, field",
    [
        (lambda p: _zone(p, "struck", "B3").__setitem__("polygon_m", [[-0.2945, -0.893], [0.6555, -0.893], [0.2, 0.0], [0.6555, 0.893], [-0.2945, 0.893]]), "B3"),
        (lambda p: _zone(p, "struck", "B3").__setitem__("polygon_m", [[-0.2, -0.893], [0.6555, -0.893], [0.6555, 0.893], [-0.2, 0.893]]), "tile"),
        (lambda p: _zone(p, "striking", "A1").__setitem__("polygon_m", [[1.5055, 0.6], [2.4055, 0.6], [2.4055, 0.893], [1.5055, 0.893]]), "A1"),
        (lambda p: _zone(p, "struck", "B4").__setitem__("k3_N_per_m2", -1e5), "B4"),
        (lambda p: _zone(p, "struck", "B4").__setitem__("stiffness", 1), "stiffness"),
        (lambda p: p["vehicles"]["struck"].pop("mass_kg"), "struck.mass_kg"),
        (lambda p: p["vehicles"]["struck"].__setitem__("elastic_fraction", 1.5), "elastic_fraction"),
        (lambda p: p["vehicles"]["striking"].__setitem__("track_m", 3.0), "track_m"),
    ],
)
def test_parameter_set_errors(edit, field):
    params = _params_with(edit)
    with pytest.raises(InputError) as exc:
        build_model(sidecrash.Scenario.default(params=params))
    assert field in str(exc.value)


def test_default_parameter_set_has_provenance_for_every_value():
    assert missing_provenance(load_parameter_set("sedan-2001")) == []


def test_provenance_check_finds_a_gap():
    params = load_parameter_set("sedan-2001")
    params["vehicles"]["struck"]["new_value_m"] = 1.0
    assert missing_provenance(params) == ["vehicles.struck.new_value_m"]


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


def test_mass_override_scales_yaw_inertia():
    params = load_parameter_set("sedan-2001")
    spec = params["vehicles"]["striking"]
    setup = build_model(sidecrash.Scenario.default(striking__mass_kg=3500.0))
    # Same radius of gyration: J scales with the mass ratio.
    assert setup.striking.yaw_inertia_kg_m2 == pytest.approx(spec["yaw_inertia_kg_m2"] * 3500.0 / spec["mass_kg"])
    setup = build_model(sidecrash.Scenario.default(striking__mass_kg=3500.0, striking__yaw_inertia_kg_m2=5000.0))
    assert setup.striking.yaw_inertia_kg_m2 == 5000.0
