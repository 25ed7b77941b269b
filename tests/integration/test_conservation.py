"""Conservation over whole runs: eq. 1 closes (default, free, oblique, moving and offset
impacts), the two energy routes agree, no zone ends with negative work, and a free two-body
collision conserves linear and angular momentum (the ``free_case`` runs of tests/conftest.py)."""
from __future__ import annotations

import math

import numpy as np
import pytest

import sidecrash
from sidecrash.collision import CAR_A, CAR_B


@pytest.mark.parametrize("which", ["default_result", "free_result"])
def test_energy_balance_closes(which, request):
    s = request.getfixturevalue(which).summary
    e0 = s["E_KA0_kJ"] + s["E_KB0_kJ"]
    assert abs(s["E_R_kJ"]) <= 0.01 * e0
    assert abs(s["E_R_final_kJ"]) <= 0.01 * e0
    # The eq. 23 works (depth route) close eq. 1 too in the perpendicular impact: a check of
    # the contact law's depth against the bodies' motion, independent of the integrator.
    assert abs(s["E_R_eq23_kJ"]) <= 0.01 * e0
    assert abs(s["E_R_eq23_final_kJ"]) <= 0.01 * e0
    assert abs(s["W_DAB_residual_kJ"]) <= 0.01 * (s["W_DA_kJ"] + s["W_DB_kJ"])
    # Eq. 1 terms are all non-negative dissipations or energies.
    for key in ("W_DA_kJ", "W_DB_kJ", "W_TAB_kJ", "W_FA_kJ", "W_FB_kJ", "E_KB_END_kJ"):
        assert s[key] >= 0


@pytest.mark.parametrize("overrides", [
    {"impact.angle_deg": 60.0},
    {"impact.angle_deg": 120.0, "struck.speed_kmh": 30.0},
    {"impact.side": "right", "impact.offset_m": -1.0, "struck.wheels": "locked"},
])
def test_energy_balance_oblique_and_moving(overrides):
    s = sidecrash.simulate(overrides, occupant__enabled=False).summary
    e0 = s["E_KA0_kJ"] + s["E_KB0_kJ"]
    assert abs(s["E_R_kJ"]) <= 0.01 * e0
    assert abs(s["E_R_final_kJ"]) <= 0.01 * e0
    for key in ("W_DA_kJ", "W_DB_kJ", "W_TAB_kJ", "W_FA_kJ", "W_FB_kJ"):
        assert s[key] >= -1e-9


def test_no_zone_ends_with_negative_work(free_case):
    _, setup, _, books = free_case
    s = books.summary
    for name in setup.struck.zone_names:
        assert s[f"W_DB_{name}_kJ"] >= -1e-9
        assert books.timeseries[f"W_DB_{name}_kJ"].iloc[-1] >= -1e-9
    assert s["W_DA_kJ"] >= 0 and s["W_DA_final_kJ"] >= 0


def test_energy_routes_agree(free_case):
    """Power route and eq. 23 route within 1 % of the collision energy, at t_END and at the end,
    and eq. 1 closes with either."""
    _, _, _, books = free_case
    s = books.summary
    e0 = s["E_KA0_kJ"] + s["E_KB0_kJ"]
    assert abs(s["E_SI_kJ"] - s["E_SI_eq23_kJ"]) <= 0.01 * e0
    assert abs(s["W_DAB_residual_kJ"]) <= 0.01 * e0
    assert abs(s["E_R_eq23_final_kJ"] - s["E_R_final_kJ"]) <= 0.01 * e0
    assert abs(s["E_R_final_kJ"]) <= 1e-6 * e0


def test_momentum_conserved(free_case):
    _, setup, run, _ = free_case
    a, b = setup.model.states(run, CAR_A), setup.model.states(run, CAR_B)
    ma, mb = setup.striking.mass_kg, setup.struck.mass_kg
    ja, jb = setup.striking.yaw_inertia_kg_m2, setup.struck.yaw_inertia_kg_m2
    px = ma * a.vx_m_s + mb * b.vx_m_s
    py = ma * a.vy_m_s + mb * b.vy_m_s
    lz = (ma * (a.x_m * a.vy_m_s - a.y_m * a.vx_m_s) + ja * a.omega_rad_s
          + mb * (b.x_m * b.vy_m_s - b.y_m * b.vx_m_s) + jb * b.omega_rad_s)
    p0 = math.hypot(px[0], py[0])
    assert np.max(np.hypot(px - px[0], py - py[0])) <= 1e-6 * p0
    assert np.max(np.abs(lz - lz[0])) <= 1e-6 * p0 * math.hypot(a.x_m[0], a.y_m[0])
