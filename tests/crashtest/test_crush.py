"""Tests of :mod:`sidecrash.crashtest.crush`.

Inputs: SYNTHETIC EV5 side tests (:mod:`side_test_synthetic`, test 99101, NOT NHTSA data).
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from sidecrash.errors import InputError
from sidecrash.crashtest.crush import CRASH3_RULES, CrushProfile, crash3_energy, deformation_work_from_profile
from sidecrash.params import load_parameter_set


# =============================================================================================
# Deformation work
# =============================================================================================

#: Arbitrary TEST INPUTS for the CRASH3 formula (not vehicle data) [N/m, N/m^2, m, m].
A_TEST, B_TEST, C_TEST, W_TEST = 4.0e4, 8.0e5, 0.25, 1.6


def test_crash3_uniform_crush_closed_form():
    g = A_TEST**2 / (2 * B_TEST)
    expected = W_TEST * (A_TEST * C_TEST + B_TEST * C_TEST**2 / 2 + g)
    for n in (2, 6):
        for rule in CRASH3_RULES:
            assert crash3_energy([C_TEST] * n, W_TEST, A_TEST, B_TEST,
                                            rule=rule) == pytest.approx(expected, rel=1e-12)
    # An explicit G replaces A^2 / (2 B).
    assert crash3_energy([C_TEST] * 4, W_TEST, A_TEST, B_TEST, G=0.0) == \
        pytest.approx(W_TEST * (A_TEST * C_TEST + B_TEST * C_TEST**2 / 2), rel=1e-12)


def test_crash3_non_uniform_profile_is_the_integral_of_the_linear_profile():
    crush = [0.05, 0.20, 0.31, 0.28, 0.15, 0.02]
    stations = np.linspace(0.0, W_TEST, len(crush))
    g = A_TEST**2 / (2 * B_TEST)

    def density(x):
        c = float(np.interp(x, stations, crush))
        return A_TEST * c + B_TEST * c * c / 2 + g

    exact = sum(quad(density, a, b)[0] for a, b in zip(stations[:-1], stations[1:]))
    assert crash3_energy(crush, W_TEST, A_TEST, B_TEST) == pytest.approx(exact,
                                                                                    rel=1e-9)
    # The six-point CRASH3 formula written out.
    c1, c2, c3, c4, c5, c6 = crush
    six = W_TEST / 5 * (A_TEST / 2 * (c1 + 2 * c2 + 2 * c3 + 2 * c4 + 2 * c5 + c6)
                        + B_TEST / 6 * (c1**2 + 2 * c2**2 + 2 * c3**2 + 2 * c4**2 + 2 * c5**2
                                        + c6**2 + c1 * c2 + c2 * c3 + c3 * c4 + c4 * c5
                                        + c5 * c6)
                        + 5 * g)
    assert crash3_energy(crush, W_TEST, A_TEST, B_TEST) == pytest.approx(six,
                                                                                    rel=1e-12)
    # The trapezoid rule exceeds it by B dx (C_i - C_i+1)^2 / 12 per segment.
    dx = W_TEST / (len(crush) - 1)
    excess = sum(B_TEST * dx * (a - b) ** 2 / 12 for a, b in zip(crush[:-1], crush[1:]))
    assert crash3_energy(crush, W_TEST, A_TEST, B_TEST, rule="trapezoid") == \
        pytest.approx(six + excess, rel=1e-12)


@pytest.mark.parametrize("kwargs", [
    dict(crush_m=[0.1], width_m=1.0, A_N_per_m=A_TEST, B_N_per_m2=B_TEST),
    dict(crush_m=[0.1, -0.1], width_m=1.0, A_N_per_m=A_TEST, B_N_per_m2=B_TEST),
    dict(crush_m=[0.1, 0.1], width_m=0.0, A_N_per_m=A_TEST, B_N_per_m2=B_TEST),
    dict(crush_m=[0.1, 0.1], width_m=1.0, A_N_per_m=A_TEST, B_N_per_m2=0.0),
    dict(crush_m=[0.1, math.nan], width_m=1.0, A_N_per_m=A_TEST, B_N_per_m2=B_TEST),
])
def test_crash3_bad_input(kwargs):
    with pytest.raises(InputError):
        crash3_energy(**kwargs)


def _zone_spec(name: str, params: str = "sedan-2001") -> dict:
    zones = load_parameter_set(params)["vehicles"]["struck"]["zones"]
    return next(z for z in zones if z["name"] == name)


def _zone_u_range(spec: dict) -> tuple[float, float]:
    u = [p[0] for p in spec["polygon_m"]]
    return min(u), max(u)


def _polynomial_work_J(spec: dict, depth_m: float) -> float:
    """b * integral_0^c R(b c')/b dc' = (1/b) integral_0^(b c) R(p) dp, R of eq. 10."""
    lo, hi = _zone_u_range(spec)
    b = hi - lo
    r = np.polynomial.Polynomial([0.0, spec.get("k3_N_per_m2", 0.0),
                                  spec.get("k2_N_per_m4", 0.0), spec.get("k1_N_per_m6", 0.0)])
    antiderivative = r.integ()
    return float(antiderivative(b * depth_m) - antiderivative(0.0)) / b


def test_profile_work_uniform_crush_over_one_zone():
    spec = _zone_spec("B3")
    lo, hi = _zone_u_range(spec)
    crush = 0.15
    elastic = load_parameter_set("sedan-2001")["vehicles"]["struck"]["elastic_fraction"]
    work = deformation_work_from_profile("sedan-2001", {lo: crush, hi: crush})
    assert work.elastic_fraction == elastic
    assert work.zone_permanent_crush_m["B3"] == pytest.approx(crush, rel=1e-12)
    assert work.zone_dynamic_crush_m["B3"] == pytest.approx(crush / (1 - elastic), rel=1e-12)
    expected = _polynomial_work_J(spec, crush / (1 - elastic))
    assert work.zone_work_J["B3"] == pytest.approx(expected, rel=1e-10)
    assert work.total_J == pytest.approx(expected, rel=1e-10)
    assert all(w == 0.0 for name, w in work.zone_work_J.items() if name != "B3")
    # elastic_fraction=0: the measured crush is the dynamic one.
    plain = deformation_work_from_profile("sedan-2001", [(lo, crush), (hi, crush)],
                                                     elastic_fraction=0.0)
    assert plain.total_J == pytest.approx(_polynomial_work_J(spec, crush), rel=1e-10)


def test_profile_work_over_several_zones_and_partial_cover():
    specs = [_zone_spec(n) for n in ("B3", "B4", "B5")]
    lo, hi = _zone_u_range(specs[2])[0], _zone_u_range(specs[0])[1]
    crush = 0.2
    profile = CrushProfile((crush,) * 5, width_m=hi - lo, centre_u_m=(hi + lo) / 2)
    work = deformation_work_from_profile("sedan-2001", profile, elastic_fraction=0.0)
    for spec in specs:
        assert work.zone_work_J[spec["name"]] == pytest.approx(
            _polynomial_work_J(spec, crush), rel=1e-10)
    assert work.total_J == pytest.approx(sum(_polynomial_work_J(s, crush) for s in specs),
                                         rel=1e-10)
    # A profile over the front half of B3 only: mean crush over B3 is half of it.
    b3_lo, b3_hi = _zone_u_range(specs[0])
    mid = 0.5 * (b3_lo + b3_hi)
    half = deformation_work_from_profile("sedan-2001", {mid: crush, b3_hi: crush},
                                                    elastic_fraction=0.0)
    assert half.zone_permanent_crush_m["B3"] == pytest.approx(crush / 2, rel=1e-12)
    assert half.total_J == pytest.approx(_polynomial_work_J(specs[0], crush / 2), rel=1e-10)


def test_crush_profile_stations_front_to_rear():
    profile = CrushProfile.from_mm([100, 200, 300], width_m=1.0, centre_u_m=0.5)
    np.testing.assert_allclose(profile.stations_u_m, [1.0, 0.5, 0.0])
    assert profile.crush_m == pytest.approx((0.1, 0.2, 0.3))


@pytest.mark.parametrize("crush, kwargs", [
    ({0.0: 0.1}, {}),                                   # one station
    ({0.0: 0.1, 0.5: -0.1}, {}),                        # negative crush
    ({0.0: 0.1, 0.5: 0.1}, {"elastic_fraction": 1.0}),  # no permanent crush possible
    ("not a profile", {}),
])
def test_profile_work_bad_input(crush, kwargs):
    with pytest.raises(InputError):
        deformation_work_from_profile("sedan-2001", crush, **kwargs)


