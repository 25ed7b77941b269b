"""Convergence in the time step: the collision's results and the dummy's (its door contact
starting from zero force, its fixed-step RK4 substeps) change little when the step is halved."""
from __future__ import annotations

import numpy as np
import pytest

import sidecrash
from sidecrash.occupant import simulate_solid


def test_time_step_convergence():
    coarse = sidecrash.simulate(solver__time_step_s=5e-4, occupant__enabled=False).summary
    fine = sidecrash.simulate(solver__time_step_s=2.5e-4, occupant__enabled=False).summary
    for key in ("E_SI_kJ", "t_END_s", "max_crush_B_m"):
        assert coarse[key] == pytest.approx(fine[key], rel=5e-3)


def test_default_dummy_contact_starts_from_zero_and_converges_in_dt(default_result):
    # The force starts from zero: at the first sample in contact the penetration is at most the
    # gap's closing speed times one step, so the force is at most k v dt (1 + alpha v) (a linear
    # damper would add d v there, 10-30 times more).
    from sidecrash.params import load_parameter_set

    ts, s = default_result.timeseries, default_result.summary
    solids = load_parameter_set("sedan-2001")["dummy"]["solids"]
    t = ts.t_s.to_numpy()
    for part in ("head", "torso"):
        force = ts[f"door_force_{part}_N"].to_numpy()
        first = int(np.flatnonzero(force > 0)[0])
        gap = ts[f"v_Bc_{part}_m"].to_numpy() - ts[f"v_{part}_m"].to_numpy() - solids[part]["half_width_m"]
        rate = abs(gap[first] - gap[first - 1]) / (t[first] - t[first - 1])
        k, alpha = solids[part]["k_door_N_per_m"], solids[part]["door_damping_s_per_m"]
        dt = t[first] - t[first - 1]
        assert 0 < force[first] <= 1.05 * k * rate * dt * (1 + alpha * rate)
    fine = sidecrash.simulate(solver__time_step_s=2.5e-4).summary
    for key in ("peak_a_torso_g", "peak_a_head_g", "rib_deflection_mm", "HIC36"):
        assert fine[key] == pytest.approx(s[key], rel=0.02)


def test_fixed_step_rk4_converges_in_the_default_collision(monkeypatch):
    # Peak accelerations, rib deflection and HIC36 with the default substeps are within 0.5 % of
    # those with 4x finer substeps (the car's motion and intrusion unchanged).
    import functools
    import sys

    from sidecrash.occupant import SUBSTEPS

    sim = sys.modules["sidecrash.simulation"]  # the module (the package's attribute is the function)

    base = sidecrash.simulate().summary
    monkeypatch.setattr(sim, "simulate_solid", functools.partial(simulate_solid, substeps=4 * SUBSTEPS))
    fine = sidecrash.simulate().summary
    for key in ("peak_a_head_g", "peak_a_torso_g", "rib_deflection_mm", "HIC36"):
        assert base[key] > 0
        assert base[key] == pytest.approx(fine[key], rel=5e-3), key
