"""Contact law as physics (sidecrash.contact): no push while opening, work-consistent crush,
energy routes that agree, momentum, separation and a restitution that falls with speed.

The scenarios are the grid's corners and the oblique and offset impacts in which the first
contact law pushed while the bodies opened, all with tyres off (a free two-body system, so that
momentum is conserved and every joule is booked by the contact).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import sidecrash
from sidecrash import energy
from sidecrash.collision import integrate_collision
from sidecrash.units import KMH_TO_M_S
from sidecrash.simulation import build_model

#: Free collisions (tyres off, no dummy): the grid corners (30-60 km/h, 1000-3500 kg, impact
#: energy 30-350 kJ), the example, an oblique and an oblique-offset impact.
CASES = {
    "1000kg_30kmh": {"striking.mass_kg": 1000.0, "striking.speed_kmh": 30.0},
    "1000kg_60kmh": {"striking.mass_kg": 1000.0, "striking.speed_kmh": 60.0},
    "3500kg_30kmh": {"striking.mass_kg": 3500.0, "striking.speed_kmh": 30.0},
    "3500kg_50kmh": {"striking.mass_kg": 3500.0, "striking.speed_kmh": 50.0},
    "2520kg_60kmh": {"striking.mass_kg": 2520.0, "striking.speed_kmh": 60.0},
    "example": {},
    "45deg": {"impact.angle_deg": 45.0},
    "70deg_offset": {"impact.angle_deg": 70.0, "impact.offset_m": 0.5},
}


def _free_run(overrides):
    scenario = sidecrash.Scenario.default(**{"road.tyres": False, "occupant.enabled": False, **overrides})
    setup = build_model(scenario)
    solver = scenario["solver"]
    history = setup.model.contact.new_history(0.0)
    run = integrate_collision(setup.model, setup.y0, solver["time_step_s"], solver["t_max_s"], history,
                              t_limit_s=solver["t_limit_s"])
    return setup, run, energy.book(setup.model, run)


@pytest.fixture(scope="module", params=sorted(CASES))
def free_case(request):
    return (request.param, *_free_run(CASES[request.param]))


def _pairs(run, field):
    return np.array([getattr(cs, field) for cs in run.contact])


def test_no_push_while_opening(free_case):
    """Over every step in which a pair opens at both ends, its force per unit width and its
    crush fall (it is on its elastic line or unloaded), and its largest crush does not grow."""
    _, _, run, _ = free_case
    width, rn = _pairs(run, "width_m"), _pairs(run, "normal_force_N")
    closing, crush = _pairs(run, "closing_speed_m_s"), _pairs(run, "crush_m")
    f = np.divide(rn, width, out=np.zeros_like(rn), where=width > 0)
    opening = (closing[:-1] < 0) & (closing[1:] < 0) & (width[:-1] > 0) & (width[1:] > 0)
    assert opening.sum() > 50  # the runs do open
    scale = f.max()
    assert np.all(f[1:][opening] <= f[:-1][opening] + 1e-9 * scale)
    assert np.all(crush[1:][opening] <= crush[:-1][opening] + 1e-12)
    grew = np.diff(np.maximum.accumulate(crush, axis=0), axis=0) > 1e-12
    assert not np.any(grew & opening)
    # Where the largest crush grows, the pair closes and carries force.
    assert np.all(((closing[:-1] > 0) | (closing[1:] > 0))[grew])
    assert np.all((rn[1:] > 0)[grew])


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
    a, b = setup.model.states(run, 0), setup.model.states(run, 1)
    ma, mb = setup.striking.mass_kg, setup.struck.mass_kg
    ja, jb = setup.striking.yaw_inertia_kg_m2, setup.struck.yaw_inertia_kg_m2
    px = ma * a.vx_m_s + mb * b.vx_m_s
    py = ma * a.vy_m_s + mb * b.vy_m_s
    lz = (ma * (a.x_m * a.vy_m_s - a.y_m * a.vx_m_s) + ja * a.omega_rad_s
          + mb * (b.x_m * b.vy_m_s - b.y_m * b.vx_m_s) + jb * b.omega_rad_s)
    p0 = math.hypot(px[0], py[0])
    assert np.max(np.hypot(px - px[0], py - py[0])) <= 1e-6 * p0
    assert np.max(np.abs(lz - lz[0])) <= 1e-6 * p0 * math.hypot(a.x_m[0], a.y_m[0])


def test_separates_after_compression(free_case):
    _, _, run, books = free_case
    s = books.summary
    assert run.separated and s["separated"] == 1.0
    assert s["t_END_s"] < s["t_sep_s"] <= s["t_final_s"]
    assert s["contact_force_at_end_kN"] == 0.0


def test_crush_equals_overlap_depth_in_a_perpendicular_impact():
    """The crush (approach of the contact points) is the overlap depth p/w where zones do not
    slide across each other: the example at t_END, every pair wider than 5 cm, within 2 %."""
    _, run, books = _free_run({})
    i = int(np.searchsorted(run.t_s, books.summary["t_END_s"]))
    cs = run.contact[i]
    wide = cs.width_m > 0.05
    assert wide.sum() >= 5
    np.testing.assert_allclose(cs.crush_m[wide], cs.depth_m[wide], rtol=0.02)


def test_restitution_falls_with_closing_speed():
    """Restitution of the example geometry (dummy off, tyres on) in 0.05-0.25 and falling from
    30 to 60 km/h (crash tests: Monson and Germane 1999; Howard et al. 1993)."""
    e = [sidecrash.simulate(striking__speed_kmh=v, occupant__enabled=False).summary["restitution"]
         for v in (30.0, 45.0, 60.0)]
    assert all(0.05 <= x <= 0.25 for x in e)
    assert e[0] > e[1] > e[2]


def test_elastic_recovery_saturates():
    """e(c) = eps0 c / (1 + eps0 c / e_max): eps0 c for small crush, e_max for large."""
    from sidecrash.contact import SeriesTable

    rec = SeriesTable.elastic_recovery_m
    assert rec(1e-6, 0.1, 0.004) == pytest.approx(1e-7, rel=1e-3)
    assert rec(100.0, 0.1, 0.004) == pytest.approx(0.004, rel=1e-3)
    assert rec(0.04, 0.1, 0.004) == pytest.approx(0.002, rel=1e-12)  # eps0 c = e_max: half of it
    assert rec(0.3, 0.1, np.inf) == pytest.approx(0.03, rel=1e-12)


def test_run_is_extended_only_while_in_contact():
    """A run still in contact at t_max goes on to separation, and says so."""
    _, run, books = _free_run({"solver.t_max_s": 0.05})
    s = books.summary
    assert run.separated and s["t_extension_s"] > 0
    assert s["t_final_s"] == pytest.approx(s["t_sep_s"], abs=1e-12)
    _, run, books = _free_run({"solver.t_max_s": 0.15})
    assert books.summary["t_extension_s"] == 0.0
    assert books.summary["t_final_s"] == pytest.approx(0.15)


def test_not_separated_is_flagged():
    """A limit reached while the cars still push: separated = 0, the force still acting given."""
    _, run, books = _free_run({"solver.t_max_s": 0.03, "solver.t_limit_s": 0.03})
    s = books.summary
    assert not run.separated and s["separated"] == 0.0
    assert s["contact_force_at_end_kN"] > 0
    assert math.isnan(s["intrusion_permanent_m"])


def test_intrusion_is_that_of_the_compartment_zones():
    _, _, books = _free_run({"striking.speed_kmh": 50.0})
    s = books.summary
    dyn = max(s[f"max_crush_{z}_m"] for z in ("B3", "B4", "B5"))
    perm = max(s[f"permanent_crush_{z}_m"] for z in ("B3", "B4", "B5"))
    assert s["intrusion_dynamic_m"] == pytest.approx(dyn, rel=1e-12)
    assert s["intrusion_permanent_m"] == pytest.approx(perm, rel=1e-12)
    # Permanent: the dynamic crush less the (small) elastic recovery of both zones.
    assert 0.9 * dyn < perm < dyn
    v0 = 50.0 * KMH_TO_M_S
    assert s["intrusion_dynamic_m"] < v0 * s["t_END_s"]  # crush grows slower than the impact speed
