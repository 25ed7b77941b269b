"""Tests of sidecrash.signals: SAE J211-1 / ISO 6487 CFC filter, resultant, integration.

Expected numbers come from the standard's response corridor and from closed-form results,
never from the code's own output:

* J211-1 (Rev. MAR1995 / 2014) Table 1 / Figure 1 corridor: gain within +/-0.5 dB in the pass
  band, +0.5 / -1 dB at F_L (= CFC), +0.5 / -4 dB at F_H (100, 300, 1000, 1650 Hz for CFC 60,
  180, 600, 1000), and above F_H an upper bound falling at -9 dB/octave from +0.5 dB.
* A zero-phase (forward-backward) filter leaves a symmetric pulse's peak where it was.
* Trapezoidal integration is exact for linear acceleration; a half-sine pulse of amplitude A
  and duration T gives delta-V = 2 A T / pi.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.signal import lfilter

from sidecrash.units import G_ACCEL_m_s2
from sidecrash.errors import InputError
from sidecrash.signals import (
    CFC_CLASSES,
    CFC_F_H_HZ,
    DEFAULT_CFC,
    cfc_filter,
    cfc_for,
    delta_v,
    integrate,
    j211_coefficients,
    resultant,
    sampling_interval_s,
)

# -- J211-1 corridor (Table 1 / Figure 1) -----------------------------------------------------
#: Pass-band tolerance below F_L [dB].
PASSBAND_DB = 0.5
#: Corridor at F_L = CFC: upper / lower [dB].
F_L_UPPER_DB, F_L_LOWER_DB = 0.5, -1.0
#: Corridor at F_H: upper / lower [dB].
F_H_UPPER_DB, F_H_LOWER_DB = 0.5, -4.0
#: Slope of the upper corridor bound above F_H [dB/octave].
UPPER_SLOPE_DB_PER_OCTAVE = -9.0
#: "About -3 dB" at F_H: the nominal half-power point and a +/- band around it [dB].
NOMINAL_F_H_DB, NOMINAL_F_H_BAND_DB = -3.0, 1.0

#: Sample rates used for the sine tests [Hz]: 10 kHz (NHTSA's DELT = 100 us) and 20 kHz.
FS_10K_HZ, FS_20K_HZ = 10_000.0, 20_000.0
#: Minimum number of sine cycles / seconds in a test record.
MIN_CYCLES, MIN_RECORD_S = 40, 0.2


def _gain_db(cfc: int, f_hz: float, fs_hz: float) -> float:
    """Steady-state gain [dB] of cfc_filter for a unit sine, fitted on the middle half."""
    duration = max(MIN_RECORD_S, MIN_CYCLES / f_hz)
    n = int(round(duration * fs_hz))
    t = np.arange(n) / fs_hz
    w = 2.0 * math.pi * f_hz
    y = cfc_filter(t, np.sin(w * t), cfc)
    mid = slice(n // 4, 3 * n // 4)
    basis = np.column_stack([np.sin(w * t[mid]), np.cos(w * t[mid])])
    coef, *_ = np.linalg.lstsq(basis, y[mid], rcond=None)
    return 20.0 * math.log10(math.hypot(*coef))


CASES = [(cfc, FS_10K_HZ) for cfc in CFC_CLASSES] + [(1000, FS_20K_HZ)]


@pytest.mark.parametrize("cfc", CFC_CLASSES)
def test_dc_gain_is_one(cfc):
    t = np.arange(2000) * 1e-4
    level = 3.7
    for pad in (0.0, 0.010):
        y = cfc_filter(t, np.full_like(t, level), cfc, pad_s=pad)
        np.testing.assert_allclose(y, level, rtol=0, atol=1e-12)


@pytest.mark.parametrize("cfc, fs", CASES)
def test_passband_within_half_db(cfc, fs):
    for fraction in (0.1, 0.5):
        g = _gain_db(cfc, fraction * cfc, fs)
        assert -PASSBAND_DB <= g <= PASSBAND_DB, (cfc, fraction, g)


@pytest.mark.parametrize("cfc, fs", CASES)
def test_gain_at_f_l_within_corridor(cfc, fs):
    g = _gain_db(cfc, float(cfc), fs)
    assert F_L_LOWER_DB <= g <= F_L_UPPER_DB, g


@pytest.mark.parametrize("cfc, fs", CASES)
def test_gain_at_f_h_within_corridor_and_about_minus_3_db(cfc, fs):
    g = _gain_db(cfc, CFC_F_H_HZ[cfc], fs)
    assert F_H_LOWER_DB <= g <= F_H_UPPER_DB, g
    assert abs(g - NOMINAL_F_H_DB) <= NOMINAL_F_H_BAND_DB, g


@pytest.mark.parametrize("cfc, fs", CASES)
def test_gain_falls_after_f_h_below_upper_bound(cfc, fs):
    f_h = CFC_F_H_HZ[cfc]
    ratios = (1.0, 1.5, 2.0)
    gains = [_gain_db(cfc, r * f_h, fs) for r in ratios]
    assert gains[0] > gains[1] > gains[2]
    for r, g in zip(ratios[1:], gains[1:]):
        upper = F_H_UPPER_DB + UPPER_SLOPE_DB_PER_OCTAVE * math.log2(r)
        assert g <= upper, (r, g, upper)


def _haversine(t, center_s, width_s, amplitude):
    """Symmetric pulse: amplitude * sin^2(pi (t - t0) / width) on [t0, t0 + width]."""
    start = center_s - width_s / 2.0
    phase = np.clip((t - start) / width_s, 0.0, 1.0)
    return amplitude * np.sin(math.pi * phase) ** 2


@pytest.mark.parametrize("cfc", CFC_CLASSES)
def test_phaseless_filter_keeps_symmetric_pulse_peak_time(cfc):
    fs = FS_10K_HZ
    t = np.arange(1001) / fs  # 0 .. 100 ms
    center, width = 0.050, 0.008
    x = _haversine(t, center, width, 50.0)
    k_peak = int(np.argmax(x))
    y = cfc_filter(t, x, cfc)
    assert int(np.argmax(y)) == k_peak
    # Symmetric about the peak (zero phase), to a small fraction of the peak.
    half = 200
    np.testing.assert_allclose(y[k_peak - half:k_peak], y[k_peak + half:k_peak:-1],
                               atol=1e-6 * y.max())
    # The check is sensitive: one causal pass of the same 2-pole filter delays the peak.
    b, a = j211_coefficients(cfc, 1.0 / fs)
    assert int(np.argmax(lfilter(b, a, x))) > k_peak


def test_padding_removes_start_up_transient_of_a_ramp():
    """An offset + ramp (linear) record passes unchanged when the ends are mirror-padded.

    Without padding the recursion lags a ramp by 2*zeta/wn (2-pole Butterworth, zeta = 1/sqrt2,
    wn = 2 pi 2.0775 CFC) at the ends; 10 ms of padding lets that transient decay by
    exp(-zeta wn 10 ms) (about 0.004 for CFC 60).  Tolerance: 1 % of the un-padded lag error.
    """
    cfc, fs = 60, FS_10K_HZ
    t = np.arange(3000) / fs
    offset_g, slope_g_per_s = 5.0, 1000.0
    x = offset_g + slope_g_per_s * t
    wn = 2.0 * math.pi * 2.0775 * cfc
    zeta = 1.0 / math.sqrt(2.0)
    lag_error = slope_g_per_s * 2.0 * zeta / wn
    padded = cfc_filter(t, x, cfc)
    unpadded = cfc_filter(t, x, cfc, pad_s=0.0)
    assert np.max(np.abs(padded - x)) <= 0.01 * lag_error
    assert np.max(np.abs(unpadded - x)) > 0.1 * lag_error  # padding is what makes the difference


def test_unknown_class_lists_the_valid_ones():
    t = np.arange(100) * 1e-4
    with pytest.raises(InputError) as err:
        cfc_filter(t, np.zeros_like(t), 100)
    assert "60, 180, 600, 1000" in str(err.value)
    assert "cfc_class" in str(err.value)


@pytest.mark.parametrize(
    "t_bad, x_bad, field",
    [
        ("nan_x", None, "x[5]"),
        ("inf_t", None, "t_s[7]"),
        ("unsorted", None, "t_s[10]"),
        ("nonuniform", None, "t_s[51] - t_s[50]"),
        ("short_x", None, "x.size"),
    ],
)
def test_bad_input_gives_one_input_error(t_bad, x_bad, field):
    t = np.arange(100) * 1e-4
    x = np.sin(t * 100.0)
    if t_bad == "nan_x":
        x[5] = np.nan
    elif t_bad == "inf_t":
        t[7] = np.inf
    elif t_bad == "unsorted":
        t[10] = t[9] - 1e-5
    elif t_bad == "nonuniform":
        t[51:] += 0.5e-4
    elif t_bad == "short_x":
        x = x[:-1]
    with pytest.raises(InputError) as err:
        cfc_filter(t, x, 180)
    assert field in str(err.value)


def test_sample_rate_too_low_for_class():
    # 2.0775 * 1000 Hz must stay below Nyquist: 4 kHz sampling is not enough.
    t = np.arange(100) / 4000.0
    with pytest.raises(InputError) as err:
        cfc_filter(t, np.zeros_like(t), 1000)
    assert "sample rate" in str(err.value)


def test_negative_padding_rejected():
    t = np.arange(100) * 1e-4
    with pytest.raises(InputError):
        cfc_filter(t, np.zeros_like(t), 60, pad_s=-0.01)


def test_sampling_interval():
    assert sampling_interval_s(np.arange(11) * 1e-4) == pytest.approx(1e-4)
    with pytest.raises(InputError):
        sampling_interval_s([0.0])


def test_default_cfc_per_channel_type_and_override():
    # Classes from the reference, sect. 3.3 (SAE J211 / FMVSS 214 practice).
    assert DEFAULT_CFC["head_acceleration"] == 1000
    assert DEFAULT_CFC["rib_deflection"] == 180
    assert DEFAULT_CFC["abdominal_force"] == 600
    assert DEFAULT_CFC["pubic_force"] == 600
    assert DEFAULT_CFC["vehicle_acceleration_delta_v"] == 60
    assert DEFAULT_CFC["vehicle_acceleration_pulse"] == 180
    assert cfc_for("rib_deflection") == 180
    assert cfc_for("rib_deflection", {"rib_deflection": 600}) == 600
    with pytest.raises(TypeError):
        DEFAULT_CFC["rib_deflection"] = 600  # read-only; override through cfc_for
    with pytest.raises(InputError):
        cfc_for("rib_deflection", {"rib_deflection": 100})
    with pytest.raises(InputError):
        cfc_for("tibia")


def test_resultant():
    np.testing.assert_allclose(resultant([3.0, 0.0], [4.0, 0.0], [12.0, 2.0]), [13.0, 2.0])
    with pytest.raises(InputError):
        resultant([1.0, 2.0])
    with pytest.raises(InputError):
        resultant([1.0, 2.0], [1.0])
    with pytest.raises(InputError):
        resultant([1.0, np.nan], [1.0, 2.0])


def test_integrate_is_exact_for_linear_acceleration():
    t = np.linspace(0.0, 0.1, 101)
    a0, jerk = 20.0, 300.0
    v = integrate(t, a0 + jerk * t, v0=1.5)
    np.testing.assert_allclose(v, 1.5 + a0 * t + 0.5 * jerk * t**2, rtol=0, atol=1e-12)


def test_integrate_sine_matches_closed_form():
    omega = 2.0 * math.pi * 10.0
    t = np.arange(0.0, 0.3, 1e-4)
    v = integrate(t, np.sin(omega * t))
    exact = (1.0 - np.cos(omega * t)) / omega
    # Trapezoid error bound: T * dt^2 / 12 * max|a''| = T dt^2 omega^2 / 12.
    bound = t[-1] * 1e-4**2 * omega**2 / 12.0
    assert np.max(np.abs(v - exact)) <= bound


def test_integrate_bad_input():
    with pytest.raises(InputError):
        integrate([0.0, 0.0, 1.0], [1.0, 1.0, 1.0])
    with pytest.raises(InputError):
        integrate([0.0, 1.0], [1.0, np.inf])


def test_delta_v_of_filtered_half_sine_pulse():
    """Half-sine 20 g over 60 ms: delta-V = 2 A T / pi = 7.49 m/s (CFC 60 barely changes it)."""
    fs = FS_10K_HZ
    t = np.arange(-0.01, 0.2, 1.0 / fs)
    amp, dur = 20.0 * G_ACCEL_m_s2, 0.060
    a = np.where((t >= 0) & (t <= dur), amp * np.sin(math.pi * np.clip(t, 0, dur) / dur), 0.0)
    expected = 2.0 * amp * dur / math.pi
    filtered = cfc_filter(t, a, DEFAULT_CFC["vehicle_acceleration_delta_v"])
    assert delta_v(t, filtered) == pytest.approx(expected, rel=5e-3)
    assert delta_v(t, filtered, t_start_s=0.0, t_end_s=0.1) == pytest.approx(expected, rel=5e-3)


def test_delta_v_peak_mode_with_rebound():
    """One full sine period: v = A/w (1 - cos wt), peak 2A/w at half period, end 0."""
    omega = 2.0 * math.pi * 10.0
    t = np.linspace(0.0, 0.1, 2001)
    a = 50.0 * np.sin(omega * t)
    assert delta_v(t, a, mode="peak") == pytest.approx(2.0 * 50.0 / omega, rel=1e-5)
    assert abs(delta_v(t, a)) < 1e-5
    with pytest.raises(InputError):
        delta_v(t, a, mode="max")
    with pytest.raises(InputError):
        delta_v(t, a, t_start_s=0.2, t_end_s=0.3)
