"""Tests of :mod:`sidecrash.crashtest.channels`.

Inputs: the REAL NHTSA download of test 10146 (``$SIDECRASH_NHTSA_DATA``, default
``<repo>/../shared/data``; skipped with a reason when absent) and SYNTHETIC tests written into
``tmp_path`` (:mod:`ev5_synthetic`, :mod:`uds_synthetic`, :mod:`side_test_synthetic`; NOT NHTSA data).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from sidecrash import crashtest
from sidecrash.crashtest import channels
from sidecrash.errors import InputError
from sidecrash.signals import DEFAULT_CFC, cfc_filter, delta_v
from sidecrash.units import G_ACCEL_m_s2

from ev5_synthetic import (DRIVER, DV_RTOL, HEAD_CENTER_S, HEAD_RESULTANT_G, PEAK_RTOL, RIB_COMPRESSION_MM,
                           RIB_REBOUND_MM, SILL_DUR_S, SILL_G, STRUCK, SYNTH_DELT_US, SYNTH_N, US)


def test_head_resultant_uses_primary_acceleration_channels(synth):
    t = crashtest.read_test(synth)
    t_s, a_g = channels.head_resultant_g(t, DRIVER)
    assert t_s.size == SYNTH_N
    assert a_g.max() == pytest.approx(HEAD_RESULTANT_G, rel=PEAK_RTOL)
    assert t_s[int(np.argmax(a_g))] == pytest.approx(HEAD_CENTER_S, abs=SYNTH_DELT_US * US)


def test_rib_deflection_sign_handling(synth):
    t = crashtest.read_test(synth)
    deepest = max(RIB_COMPRESSION_MM.values())
    # Compression is negative in the data: the answer is the deepest compression (42 mm), not
    # the larger positive rebound (45 mm) and not |min| of a single rib.
    assert channels.rib_deflection_mm(t, DRIVER) == pytest.approx(deepest, rel=PEAK_RTOL)
    assert channels.rib_deflection_mm(t, DRIVER, side="left") == pytest.approx(deepest,
                                                                             rel=PEAK_RTOL)
    # With the opposite convention the rebound is read as compression.
    assert channels.rib_deflection_mm(t, DRIVER, compression_sign=+1) == pytest.approx(
        RIB_REBOUND_MM, rel=PEAK_RTOL)
    with pytest.raises(InputError):
        channels.rib_deflection_mm(t, DRIVER, side="right")
    with pytest.raises(InputError):
        channels.rib_deflection_mm(t, "02")
    with pytest.raises(InputError):
        channels.rib_deflection_mm(t, DRIVER, compression_sign=0)


def test_sill_delta_v_of_struck_vehicle(synth):
    t = crashtest.read_test(synth)
    sill = t.channel(t.find_channels(vehicle=STRUCK, attachment="DSLF", axis="YG")[0])
    a = cfc_filter(sill.t_s, sill.values * G_ACCEL_m_s2,
                   DEFAULT_CFC["vehicle_acceleration_delta_v"])
    expected = 2.0 * SILL_G * G_ACCEL_m_s2 * SILL_DUR_S / math.pi
    assert delta_v(sill.t_s, a) == pytest.approx(expected, rel=DV_RTOL)


