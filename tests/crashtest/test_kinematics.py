"""Tests of :mod:`sidecrash.crashtest.kinematics`.

Inputs: SYNTHETIC EV5 side tests (:mod:`side_test_synthetic`, test 99101, NOT NHTSA data).
"""
from __future__ import annotations

import math

import pytest

from sidecrash import crashtest
from sidecrash.crashtest import kinematics, metrics
from sidecrash.errors import InputError
from sidecrash.units import m_s_to_kmh

from side_test_synthetic import (BULLET, DV_RTOL, ENERGY_RTOL, LAT_G, LONG_G, PULSE_DUR_S, PULSE_START_S,
                                 SILL_FRONT_G, SILL_REAR_G, STRUCK, STRUCK_MASS_KG, T_END_TOL_S, default_curves,
                                 expected_delta_v_m_s, expected_gain_kJ, write_side_test)


# =============================================================================================
# Struck-car kinematics
# =============================================================================================


def test_kinematics_half_sine_closed_form(side_test):
    kin = kinematics.struck_car_kinematics(crashtest.read_test(side_test))
    dv = expected_delta_v_m_s()
    assert kin.vehicle_no == STRUCK
    assert kin.mass_kg == STRUCK_MASS_KG
    assert "VECG" in kin.description and len(kin.curves) == 1
    assert kin.delta_v_kmh == pytest.approx(m_s_to_kmh(dv), rel=DV_RTOL)
    assert kin.kinetic_energy_gain_kJ == pytest.approx(expected_gain_kJ(dv), rel=ENERGY_RTOL)
    assert kin.t_vmax_s == pytest.approx(PULSE_START_S + PULSE_DUR_S, abs=T_END_TOL_S)
    assert kin.lateral_sign == 1
    assert kin.delta_v_long_kmh == pytest.approx(m_s_to_kmh(expected_delta_v_m_s(LONG_G)),
                                                 rel=DV_RTOL)


def test_kinematics_sign_is_verified_by_integration(tmp_path):
    """A pulse towards -Y gives the same magnitude; the J211 mismatch is reported."""
    ev5 = write_side_test(tmp_path / "SYNTHETIC_neg", curves=default_curves(lateral_sign=-1.0))
    test = crashtest.read_test(ev5)
    kin = kinematics.struck_car_kinematics(test)
    assert kin.lateral_sign == -1
    assert kin.delta_v_kmh == pytest.approx(m_s_to_kmh(expected_delta_v_m_s()), rel=DV_RTOL)
    assert not any("J211" in n for n in kin.notes)  # side unknown: nothing to compare
    left = kinematics.struck_car_kinematics(test, side="left")
    assert any("J211" in n for n in left.notes)
    right = kinematics.struck_car_kinematics(test, side="right")
    assert not any("J211" in n for n in right.notes)


def test_kinematics_falls_back_to_mean_of_struck_side_sills(tmp_path):
    ev5 = write_side_test(tmp_path / "SYNTHETIC_sills", curves=default_curves(cg=False,
                                                                             sills=True))
    kin = kinematics.struck_car_kinematics(crashtest.read_test(ev5))
    mean_g = 0.5 * (SILL_FRONT_G + SILL_REAR_G)
    assert kin.side == "left"
    assert len(kin.curves) == 2 and "DSLF" in kin.description and "DSLR" in kin.description
    assert kin.delta_v_kmh == pytest.approx(m_s_to_kmh(expected_delta_v_m_s(mean_g)),
                                            rel=DV_RTOL)
    assert any("sills" in n for n in kin.notes)
    assert math.isnan(kin.delta_v_long_kmh)  # no XG at the sills: not cross-checked, noted
    assert any("not cross-checked" in n for n in kin.notes)


def test_kinematics_explicit_channels_must_be_struck_lateral(side_test):
    test = crashtest.read_test(side_test)
    bullet_y = test.find_channels(vehicle=BULLET, attachment="VECG", axis="YG")
    with pytest.raises(InputError) as err:
        kinematics.struck_car_kinematics(test, channels=bullet_y)
    assert "vehicle 2" in str(err.value)
    struck_y = test.find_channels(vehicle=STRUCK, attachment="VECG", axis="YG")
    kin = kinematics.struck_car_kinematics(test, channels=struck_y)
    assert kin.curves == tuple(struck_y)


def test_missing_lateral_channel_names_channel_and_file(tmp_path):
    ev5 = write_side_test(tmp_path / "SYNTHETIC_nolat", curves=default_curves(cg=False))
    with pytest.raises(InputError) as err:
        metrics.metrics_from_test(ev5.parent)
    message = str(err.value)
    assert "VECG" in message and "DSLF" in message and str(ev5) in message


def test_longitudinal_dominant_pulse_is_not_a_side_impact(tmp_path):
    ev5 = write_side_test(tmp_path / "SYNTHETIC_long", curves=default_curves(long_g=3 * LAT_G))
    with pytest.raises(InputError) as err:
        kinematics.struck_car_kinematics(crashtest.read_test(ev5))
    assert "side" in str(err.value) and "longitudinal" in str(err.value)


def test_missing_test_mass(tmp_path):
    ev5 = write_side_test(tmp_path / "SYNTHETIC_nomass", struck_mass_kg="")
    with pytest.raises(InputError) as err:
        metrics.metrics_from_test(ev5)
    assert "VEHTWT" in str(err.value) and str(ev5) in str(err.value)


@pytest.mark.parametrize("tstcfn, with_vehicle_2, expected", [
    ("VTB", True, "not a side test"),
    ("VTP", False, "not a side test"),
    ("ITV", False, "vehicle 2"),
])
def test_non_side_tests_are_refused(tmp_path, tstcfn, with_vehicle_2, expected):
    ev5 = write_side_test(tmp_path / f"SYNTHETIC_{tstcfn}", tstcfn=tstcfn,
                          with_vehicle_2=with_vehicle_2)
    with pytest.raises(InputError) as err:
        metrics.metrics_from_test(ev5)
    assert expected in str(err.value)


