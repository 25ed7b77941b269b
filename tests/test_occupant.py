"""Dummy model (eqs. 11-17, 19-20) as physics: rest, steady acceleration, rotation, contact."""
from __future__ import annotations

import math

import numpy as np
import pytest

from sidecrash.units import G_ACCEL_m_s2
from sidecrash import kernel, occupant
from sidecrash.occupant import DummySolid, OccupantInput, station_depth

T = np.linspace(0.0, 1.5, 3751)  # long enough for the seat spring-damper to settle
CG = np.array([0.3855, 0.0])


def simulate_solid(solid, car, near_side=True, integrators=kernel.SOLID_INTEGRATORS):
    """The dummy solid through the compiled integrators (as simulations run it) unless told."""
    return occupant.simulate_solid(solid, car, near_side=near_side, integrators=integrators)


def _solid(**kw):
    base = dict(name="torso", mass_kg=22.0, u_m=-0.15, v_m=0.37, half_width_m=0.17, clearance_m=0.12,
                k_u_N_per_m=3.0e4, d_u_N_s_per_m=600.0, k_v_N_per_m=3.0e4, d_v_N_s_per_m=600.0,
                k_door_N_per_m=1.0e5, door_damping_s_per_m=0.06, intrusion_factor=1.0)
    base.update(kw)
    return DummySolid(**base)


def _car(psi=None, omega=None, alpha=None, a=None, intrusion=None, side=1.0):
    z = np.zeros_like(T)
    return OccupantInput(T, z if psi is None else psi, z if omega is None else omega,
                         z if alpha is None else alpha, np.zeros((T.size, 2)) if a is None else a,
                         CG, side, z if intrusion is None else intrusion)


def test_dummy_in_car_at_rest_stays_at_rest():
    solid = _solid()
    res = simulate_solid(solid, _car())
    assert np.max(np.abs(res.u_m - solid.u_m)) < 1e-12
    assert np.max(np.abs(res.v_m - solid.v_m)) < 1e-12
    assert np.max(res.acceleration_g) < 1e-12
    assert np.all(res.door_force_N == 0)
    assert np.allclose(res.gap_m, solid.clearance_m)


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_constant_lateral_acceleration_settles_at_seat_deflection(side):
    # Car accelerates at 5 m/s^2 toward its right (-v): the dummy settles at M a / k toward +v.
    solid = _solid(clearance_m=0.2)
    a_lat = 5.0
    a = np.column_stack([np.zeros_like(T), -a_lat * side * np.ones_like(T)])
    res = simulate_solid(solid, _car(a=a, side=side))
    v0 = side * solid.v_m
    expected = solid.mass_kg * a_lat / solid.k_v_N_per_m
    assert res.v_m[-1] - v0 == pytest.approx(side * expected, rel=1e-4)
    # The inertial acceleration of the dummy equals the car's once settled (eq. 19).
    assert res.acceleration_g[-1] == pytest.approx(a_lat / G_ACCEL_m_s2, rel=1e-4)
    assert np.all(res.door_force_N == 0)


def test_spinning_car_loads_dummy_with_centripetal_term():
    # Constant yaw rate, no translation: equilibrium k (r - r0) = -M omega^2 r (centrifugal
    # outward in the rotating frame) -> r = k r0 / (k - M omega^2) per axis (k_u = k_v).
    omega = 5.0
    solid = _solid(clearance_m=0.5)
    res = simulate_solid(solid, _car(psi=omega * T, omega=np.full_like(T, omega)))
    k, m = solid.k_u_N_per_m, solid.mass_kg
    r0 = np.array([solid.u_m - CG[0], solid.v_m - CG[1]])
    r_eq = k * r0 / (k - m * omega**2)
    assert res.u_m[-1] - CG[0] == pytest.approx(r_eq[0], rel=1e-4)
    assert res.v_m[-1] - CG[1] == pytest.approx(r_eq[1], rel=1e-4)
    # Its inertial acceleration is the centripetal omega^2 |r|.
    assert res.acceleration_g[-1] * G_ACCEL_m_s2 == pytest.approx(omega**2 * np.hypot(*r_eq), rel=1e-4)


def test_door_contact_only_after_clearance_and_never_pulls():
    # Intrusion ramps to 0.25 m in 40 ms, then springs back 0.05 m within 5 ms.
    intrusion = np.interp(T, [0.0, 0.04, 0.045, 1.0], [0.0, 0.25, 0.20, 0.20])
    solid = _solid()
    res = simulate_solid(solid, _car(intrusion=intrusion))
    touching = res.door_force_N > 0
    assert touching.any()
    assert np.all(res.gap_m[touching] < 0)       # force only once the clearance is used up
    assert np.all(res.door_force_N >= 0)         # the side never pulls
    t_contact = res.contact_time_s
    # The solid barely moves before contact, so contact begins when the intrusion reaches Delta_v.
    t_gap_closed = np.interp(solid.clearance_m, intrusion[T <= 0.04], T[T <= 0.04])
    assert t_contact == pytest.approx(t_gap_closed, abs=2e-3)
    assert res.deflection_mm.max() > 0
    assert res.peak_door_force_N == pytest.approx(res.door_force_N.max())


def test_rib_deflection_is_eq20():
    intrusion = np.interp(T, [0.0, 0.04, 1.0], [0.0, 0.25, 0.25])
    solid = _solid()
    res = simulate_solid(solid, _car(intrusion=intrusion))
    # eq. 20: max[v_BD - v_Bc + w_D] in the outward coordinate (left side: v itself).
    eq20 = np.max(res.v_m - res.v_side_m + solid.half_width_m)
    assert res.deflection_mm.max() == pytest.approx(1e3 * eq20, rel=1e-9)


def test_far_side_dummy_sees_no_door_at_moderate_intrusion():
    intrusion = np.interp(T, [0.0, 0.04, 1.0], [0.0, 0.25, 0.25])
    res = simulate_solid(_solid(), _car(intrusion=intrusion), near_side=False)
    assert np.all(res.door_force_N == 0)


def test_station_depth_blends_only_near_edges():
    zone_u = np.array([[1.0, 0.0], [0.0, -0.2]])
    depth = np.array([[0.3, 0.1]])
    assert station_depth(0.5, zone_u, depth, 0.1)[0] == pytest.approx(0.3)
    assert station_depth(0.0, zone_u, depth, 0.1)[0] == pytest.approx(0.2)   # on the edge: mean
    assert station_depth(0.05, zone_u, depth, 0.1)[0] == pytest.approx(0.3 - 0.25 * 0.2)


def test_simulation_reports_occupant(default_result):
    s, ts = default_result.summary, default_result.timeseries
    for key in ("HIC36", "rib_deflection_mm", "P_head_AIS2", "P_head_AIS3", "P_head_AIS4", "P_torso_AIS3",
                "P_torso_AIS4", "P_joint_AIS3", "P_joint_AIS4", "t_head_contact_s", "t_torso_contact_s"):
        assert key in s
    for col in ("u_head_m", "v_head_m", "u_torso_m", "v_torso_m", "a_head_g", "rib_deflection_mm",
                "v_Bc_head_m", "v_Bc_torso_m"):
        assert col in ts.columns
    assert s["rib_deflection_mm"] == pytest.approx(ts.rib_deflection_mm.max())
    # Joint risk (eq. 28) from the reported head and torso risks.
    for level in (3, 4):
        expected = 1 - (1 - s[f"P_head_AIS{level}"]) * (1 - s[f"P_torso_AIS{level}"])
        assert s[f"P_joint_AIS{level}"] == pytest.approx(expected, rel=1e-12)
    # The occupant runs at least to 0.1 s (the paper analyses loads to t = 0.1 s).
    assert ts.t_s.iloc[-1] >= 0.1


def test_user_curve_set_in_scenario(tmp_path, default_result):
    # A SYNTHETIC curve set (not a published curve): a user replaces the torso AIS3+ curve.
    path = tmp_path / "synthetic_curves.yaml"
    path.write_text(
        "schema_version: 1\n"
        "es2re_mapping:\n  P_torso_AIS3: synthetic_torso_AIS3\n"
        "curves:\n"
        "  - name: synthetic_torso_AIS3\n    body_region: torso\n    ais_level: 3\n"
        "    predictor: rib_deflection_mm\n    form: logistic\n    parameters: {c0: 4.0, c1: 0.1}\n"
        "    source: synthetic test curve\n    status: unverified\n")
    import sidecrash

    r = sidecrash.simulate(occupant__risk_curves=str(path))
    rib = r.summary["rib_deflection_mm"]
    assert rib == pytest.approx(default_result.summary["rib_deflection_mm"])
    assert r.summary["P_torso_AIS3"] == pytest.approx(1 / (1 + math.exp(4.0 - 0.1 * rib)), rel=1e-12)
    # The other risks keep the bundled curves.
    assert r.summary["P_head_AIS3"] == pytest.approx(default_result.summary["P_head_AIS3"])


def _free_solid(**kw):
    """A solid with no seat restraint, hit by a door moving at constant speed (closed forms)."""
    return _solid(k_u_N_per_m=0.0, d_u_N_s_per_m=0.0, k_v_N_per_m=0.0, d_v_N_s_per_m=0.0, **kw)


def _door_at_constant_speed(v_door: float, alpha: float):
    """Time grid [s], free solid and its result for a door intruding at v_door [m/s] in a car at rest."""
    t = np.linspace(0.0, 0.2, 40001)
    solid = _free_solid(door_damping_s_per_m=alpha)
    z = np.zeros_like(t)
    car = OccupantInput(t, z, z, z, np.zeros((t.size, 2)), CG, 1.0, v_door * t)
    return t, solid, simulate_solid(solid, car)


def test_linear_door_contact_is_a_half_sine():
    # Without damping (alpha = 0) a door at constant speed V hits a free mass m through a spring
    # k: delta = (V/w) sin(w t'), w = sqrt(k/m), so the peak force is V sqrt(k m), the contact
    # lasts pi/w and the solid leaves at 2 V.
    v_door = 5.0
    t, solid, res = _door_at_constant_speed(v_door, alpha=0.0)
    k, m = solid.k_door_N_per_m, solid.mass_kg
    w = math.sqrt(k / m)
    assert res.peak_door_force_N == pytest.approx(v_door * math.sqrt(k * m), rel=2e-3)
    touching = t[res.door_force_N > 0]
    assert touching[-1] - touching[0] == pytest.approx(math.pi / w, rel=2e-3)
    assert touching[0] == pytest.approx(solid.clearance_m / v_door, abs=1e-5)


def test_door_damping_vanishes_at_first_touch():
    # Hunt-Crossley: k delta (1 + alpha delta'), so the force starts from zero (a linear damper
    # would jump to d V at first touch) and dissipates: the solid leaves slower than 2 V.
    v_door = 10.0
    t, solid, res = _door_at_constant_speed(v_door, alpha=0.06)
    i0 = int(np.flatnonzero(res.door_force_N > 0)[0])
    dt = t[1] - t[0]
    k, alpha = solid.k_door_N_per_m, solid.door_damping_s_per_m
    # First sample in contact: penetration below V dt, rate below V.
    assert res.door_force_N[i0] <= k * v_door * dt * (1 + alpha * v_door) * 1.01
    assert np.max(np.abs(np.diff(res.door_force_N))) < 0.01 * res.peak_door_force_N
    # Dissipation: the solid leaves the door slower than the 2 V of the undamped contact (but
    # faster than the door, or it would not leave).
    speed_after = abs(res.v_m[-1] - res.v_m[-2]) / dt
    assert res.door_force_N[-1] == 0
    assert v_door < speed_after < 2 * v_door * (1 - 1e-3)


def test_python_and_compiled_integrators_agree():
    # The reference path runs occupant.integrate_solid in Python, the kernel the same function
    # compiled: the same algorithm, so the same result to rounding.
    intrusion = np.interp(T, [0.0, 0.04, 0.045, 1.0], [0.0, 0.25, 0.20, 0.20])
    solid = _solid()
    car = _car(intrusion=intrusion, omega=np.full_like(T, 0.5), alpha=np.full_like(T, 2.0))
    py = simulate_solid(solid, car, integrators=None)
    nb = simulate_solid(solid, car, integrators=kernel.SOLID_INTEGRATORS)
    np.testing.assert_allclose(nb.v_m, py.v_m, rtol=1e-12)
    np.testing.assert_allclose(nb.acceleration_g, py.acceleration_g, rtol=1e-9, atol=1e-12)
