"""Bad input: one clear InputError naming the field, the value and what is allowed (the CLI's
exit status 2 with one line: tests/test_cli.py)."""
from __future__ import annotations

import pytest

import sidecrash
from sidecrash.params import load_parameter_set
from sidecrash.simulation import build_model


def test_mass_override_scales_yaw_inertia():
    params = load_parameter_set("sedan-2001")
    spec = params["vehicles"]["striking"]
    setup = build_model(sidecrash.Scenario.default(striking__mass_kg=3500.0))
    # Same radius of gyration: J scales with the mass ratio.
    assert setup.striking.yaw_inertia_kg_m2 == pytest.approx(spec["yaw_inertia_kg_m2"] * 3500.0 / spec["mass_kg"])
    setup = build_model(sidecrash.Scenario.default(striking__mass_kg=3500.0, striking__yaw_inertia_kg_m2=5000.0))
    assert setup.striking.yaw_inertia_kg_m2 == 5000.0
