"""Collision core as physics: energy closure, symmetry, convergence, limits (momentum and the
contact law on the grid corners: tests/test_contact.py)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import sidecrash
from sidecrash.units import KMH_TO_M_S
from sidecrash.contact import SeriesTable
from sidecrash.simulation import build_model

REQUIRED_SUMMARY = [
    "E_SI_kJ", "t_END_s", "E_KA0_kJ", "E_KB0_kJ", "E_KA_END_kJ", "E_KB_END_kJ", "W_DA_kJ",
    "W_DB_kJ", *[f"W_DB_B{s}_kJ" for s in range(1, 8)], "W_TAB_kJ", "W_FA_kJ", "W_FB_kJ",
    "E_R_kJ", "max_crush_B_m", "delta_v_B_kmh", "t_sep_s",
]


def test_summary_names(default_result):
    missing = [k for k in REQUIRED_SUMMARY if k not in default_result.summary]
    assert not missing
    cols = default_result.timeseries.columns
    for name in ("t_s", "x_A_m", "y_B_m", "psi_B_rad", "vx_B_m_s", "omega_B_rad_s", "ax_B_m_s2",
                 "a_lat_B_m_s2", "a_long_A_m_s2", "F_contact_N", "c_B3_m", "R_B3_N"):
        assert name in cols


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


def test_side_impact_energy_definition(default_result):
    s = default_result.summary
    assert s["E_SI_kJ"] == pytest.approx(s["E_KB_END_kJ"] - s["E_KB0_kJ"] + s["W_DB_kJ"], rel=1e-12)
    assert s["W_DB_kJ"] == pytest.approx(sum(s[f"W_DB_B{i}_kJ"] for i in range(1, 8)), rel=1e-12)


def test_end_of_compression_has_zero_closing_speed(default_result):
    ts = default_result.timeseries
    t_end = default_result.summary["t_END_s"]
    v = np.interp(t_end, ts.t_s, ts.v_close_E_m_s.fillna(0.0))
    v0 = KMH_TO_M_S * 48.0
    assert abs(v) < 1e-3 * v0
    # Before t_END the bodies close, after it they open.
    before = ts.v_close_E_m_s[(ts.t_s > 0.002) & (ts.t_s < t_end - 0.002)]
    assert (before > 0).all()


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


def test_kinetic_energy_initial_value(default_result):
    s = default_result.summary
    assert s["E_KA0_kJ"] == pytest.approx(0.5 * 1532.0 * (48 * KMH_TO_M_S) ** 2 / 1e3, rel=1e-9)
    assert s["E_KB0_kJ"] == 0.0


def test_mirror_symmetry():
    left = sidecrash.simulate(impact__side="left", occupant__enabled=False)
    right = sidecrash.simulate(impact__side="right", occupant__enabled=False)
    tl, tr = left.timeseries, right.timeseries
    v_scale = 48 * KMH_TO_M_S
    for col in ("x_A_m", "x_B_m", "vx_A_m_s", "vx_B_m_s"):
        np.testing.assert_allclose(tl[col], tr[col], atol=1e-9 * v_scale * 10)
    for col in ("y_A_m", "y_B_m", "vy_A_m_s", "vy_B_m_s", "psi_B_rad", "omega_B_rad_s"):
        np.testing.assert_allclose(tl[col], -tr[col], atol=1e-9 * v_scale * 10)
    for key in ("E_SI_kJ", "W_DA_kJ", "W_DB_kJ", "E_KB_END_kJ", "W_FB_kJ", "t_END_s", "max_crush_B_m"):
        assert left.summary[key] == pytest.approx(right.summary[key], rel=1e-9, abs=1e-12)


def test_time_step_convergence():
    coarse = sidecrash.simulate(solver__time_step_s=5e-4, occupant__enabled=False).summary
    fine = sidecrash.simulate(solver__time_step_s=2.5e-4, occupant__enabled=False).summary
    for key in ("E_SI_kJ", "t_END_s", "max_crush_B_m"):
        assert coarse[key] == pytest.approx(fine[key], rel=5e-3)


def _uniform_params():
    """The default set with the same force per unit width f(c) = R(b c)/b in every zone of each
    car (k1 b^2, k2 b and k3 equal across zones), so that a contact centred on the struck car's
    CG is centric."""
    from sidecrash.params import load_parameter_set

    params = load_parameter_set("sedan-2001")
    for car, ref, axis in (("striking", "A3", 1), ("struck", "B3", 0)):
        zones = params["vehicles"][car]["zones"]
        width = {z["name"]: np.ptp(np.asarray(z["polygon_m"])[:, axis]) for z in zones}
        k = next(z for z in zones if z["name"] == ref)
        for z in zones:
            ratio = width[ref] / width[z["name"]]
            z["k1_N_per_m6"] = k["k1_N_per_m6"] * ratio**2
            z["k2_N_per_m4"] = k["k2_N_per_m4"] * ratio
            z["k3_N_per_m2"] = k["k3_N_per_m2"]
    return params


def test_centric_impact_common_velocity():
    params = _uniform_params()
    setup = build_model(sidecrash.Scenario.default(params=params))
    offset = float(setup.struck.cg_m[0])  # front centre of A at the struck car's CG station
    r = sidecrash.simulate(params=params, road__tyres=False, contact__friction=0.0,
                           impact__offset_m=offset, occupant__enabled=False)
    ts, t_end = r.timeseries, r.summary["t_END_s"]
    ma, mb = setup.striking.mass_kg, setup.struck.mass_kg
    v_common = ma * 48 * KMH_TO_M_S / (ma + mb)  # along -y (A drives into B's left side)
    for col, expected in (("vy_A_m_s", -v_common), ("vy_B_m_s", -v_common), ("vx_A_m_s", 0.0), ("vx_B_m_s", 0.0)):
        assert np.interp(t_end, ts.t_s, ts[col]) == pytest.approx(expected, abs=2e-3 * v_common)
    # Centric: no yaw (scale: v_common over the half length of the car).
    assert np.max(np.abs(ts.omega_B_rad_s)) < 1e-6 * v_common / 2.4
    # Kinetic energy left at t_END is that of the common velocity (closed form).
    e_common = 0.5 * (ma + mb) * v_common**2 / 1e3
    assert r.summary["E_KA_END_kJ"] + r.summary["E_KB_END_kJ"] == pytest.approx(e_common, rel=2e-3)
    # With no friction anywhere, all the lost energy is deformation work.
    assert r.summary["W_DA_kJ"] + r.summary["W_DB_kJ"] == pytest.approx(r.summary["E_KA0_kJ"] - e_common, rel=2e-3)


def test_series_split_equal_forces():
    setup = build_model(sidecrash.Scenario.default())
    table = setup.model.contact.table
    za, zb = setup.striking.zones, setup.struck.zones
    rng = np.random.default_rng(7)
    for _ in range(20):
        r, s = rng.integers(len(za)), rng.integers(len(zb))
        d = rng.uniform(0.01, 0.8)
        k = np.array([r * len(zb) + s])
        f, ca, cb, _, _ = table.evaluate(k, np.array([d]), np.array([0.0]))
        # Independent root of f_A(c) = f_B(d - c).
        c_ref = brentq(lambda c: za[r].force_per_width_N_per_m(c) - zb[s].force_per_width_N_per_m(d - c), 0, d, xtol=1e-14)
        assert ca[0] == pytest.approx(c_ref, abs=2e-5 * d)
        assert cb[0] == pytest.approx(d - c_ref, abs=2e-5 * d)
        assert za[r].force_per_width_N_per_m(ca[0]) == pytest.approx(zb[s].force_per_width_N_per_m(cb[0]), rel=1e-3)
        assert f[0] == pytest.approx(zb[s].force_per_width_N_per_m(d - c_ref), rel=1e-3)


def test_series_split_in_run(default_result):
    setup = build_model(default_result.scenario)
    # Run the contact on the states of the run and check both zones carry the same force.
    from sidecrash.collision import integrate_collision

    history = setup.model.contact.new_history(0.0)
    run = integrate_collision(setup.model, setup.y0, 5e-4, 0.06, history)
    za, zb = setup.striking.zones, setup.struck.zones
    pr, ps = setup.model.contact.pair_r, setup.model.contact.pair_s
    depth = np.array([cs.crush_m for cs in run.contact])
    running_max = np.maximum.accumulate(depth, axis=0)
    checked = 0
    for i in range(10, len(run.contact), 5):
        cs = run.contact[i]
        # Pairs on their loading curve at this step (depth at its running maximum).
        for k in np.flatnonzero((cs.normal_force_N > 0) & (depth[i] >= running_max[i]) & (cs.c_a_m > 0)):
            fa = za[pr[k]].force_per_width_N_per_m(cs.c_a_m[k])
            fb = zb[ps[k]].force_per_width_N_per_m(cs.c_b_m[k])
            assert fa == pytest.approx(fb, rel=1e-4)
            checked += 1
    assert checked > 20


def test_rigid_zone_takes_no_area():
    # A striking front 1000 times stiffer than the side: nearly all the area is the side's.
    setup = build_model(sidecrash.Scenario.default())
    za = setup.striking.zones
    zb = setup.struck.zones
    from dataclasses import replace

    stiff = type(setup.striking)(**{**setup.striking.__dict__, "zones": tuple(
        replace(z, k1_N_per_m6=z.k1_N_per_m6 * 1e3, k2_N_per_m4=z.k2_N_per_m4 * 1e3, k3_N_per_m2=z.k3_N_per_m2 * 1e3)
        for z in za)})
    table = SeriesTable.build(stiff, setup.struck)
    d = np.array([0.3])
    _, ca, cb, _, _ = table.evaluate(np.array([2 * len(zb) + 2]), d, np.array([0.0]))
    assert ca[0] < 0.01 * d[0]
    assert cb[0] == pytest.approx(d[0] - ca[0], rel=1e-12)


def test_unloading_restitution_and_permanent_set(default_result):
    s = default_result.summary
    # Hysteresis: the bodies separate with a low restitution and keep most of the crush.
    assert math.isfinite(s["t_sep_s"]) and s["t_sep_s"] > s["t_END_s"]
    assert 0.05 <= s["restitution"] <= 0.35
    ts = default_result.timeseries
    assert ts.c_B3_m.iloc[-1] < ts.c_B3_m.max()
    assert ts.c_B3_m.iloc[-1] > 0.8 * ts.c_B3_m.max()
    # The deformation work only falls after t_END (elastic energy returned), never below zero.
    assert (ts.W_DB_kJ >= -1e-9).all()


def test_tyre_work_dominated_by_struck_car(default_result):
    # The paper: W_FB >> W_FA in a front-to-side collision (the struck car is slid sideways).
    s = default_result.summary
    assert s["W_FB_final_kJ"] > 5 * s["W_FA_final_kJ"]


def test_door_forces_only_push(default_result):
    ts = default_result.timeseries
    assert (ts.R_B3_N >= 0).all() and (ts.F_contact_N >= 0).all()


@pytest.mark.parametrize("angle_deg", [90.0, 60.0])
def test_rectangle_clipping_equals_general_intersection(angle_deg):
    # The fast path for axis-aligned struck zones must give the general polygon overlay's result.
    from sidecrash.collision import integrate_collision

    setup = build_model(sidecrash.Scenario.default(impact__angle_deg=angle_deg))
    contact = setup.model.contact
    assert contact._rects_b is not None
    history = contact.new_history(0.0)
    run = integrate_collision(setup.model, setup.y0, 5e-4, 0.04, history)
    a, b = setup.model.body(run.y[-1], 0), setup.model.body(run.y[-1], 1)
    crush = run.y[-1][setup.model.layout.crush]
    fast = contact.evaluate(a[:3], a[3:], b[:3], b[3:], crush, history)
    rects, contact._rects_b = contact._rects_b, None
    try:
        general = contact.evaluate(a[:3], a[3:], b[:3], b[3:], crush, history)
    finally:
        contact._rects_b = rects
    assert fast.area_m2.max() > 0
    np.testing.assert_allclose(fast.area_m2, general.area_m2, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(fast.force_N, general.force_N, rtol=1e-9)
