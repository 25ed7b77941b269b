"""Constants and conversions (sidecrash.units) against their definitions."""
from __future__ import annotations

import pytest

from sidecrash import units


def test_standard_gravity_is_the_cgpm_value():
    assert units.G_ACCEL_m_s2 == 9.80665  # CGPM 1901, exact by definition


@pytest.mark.parametrize("kmh, m_s", [(36.0, 10.0), (48.0, 13.0 + 1.0 / 3.0), (0.0, 0.0), (-18.0, -5.0)])
def test_speed_conversion_both_ways(kmh, m_s):
    assert units.kmh_to_m_s(kmh) == pytest.approx(m_s, rel=1e-15)
    assert units.m_s_to_kmh(units.kmh_to_m_s(kmh)) == pytest.approx(kmh, rel=1e-15)


def test_kinetic_energy_of_the_papers_example_in_kJ():
    # the paper's example striking car, 1532 kg at 48 km/h: 0.5 m v^2 = 0.5 x 1532 x (40/3)^2 J = 136.18 kJ
    e_kJ = 0.5 * 1532.0 * units.kmh_to_m_s(48.0) ** 2 / units.J_PER_KJ
    assert e_kJ == pytest.approx(136.18, abs=0.01)
    assert units.M_PER_MM * 1000.0 == 1.0
