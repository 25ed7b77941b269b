"""Tests of sidecrash.experiment and ``sidecrash experiment``.

Inputs:

* SYNTHETIC EV5 side tests written into ``tmp_path`` by :func:`write_side_test` (test number
  99101, "SYNTHETIC" in the title, comment and vehicle comments; NOT NHTSA data), following the
  EV5 layout of the reference ``crash-test-data-formats.md`` sect. 1 as implemented by
  :mod:`sidecrash.nhtsa`'s field lists.  The writer of ``tests/test_nhtsa.py`` is not reused:
  it is a test module, not an importable helper, and its curves and masses are fixed, while
  these tests need a struck car of 1500 kg, a CG accelerometer, crush fields and variants with
  channels removed.  The signals are analytic, so every expected number has a closed form:

  - struck-car lateral acceleration: half-sine of amplitude A over T from t0, then a constant
    deceleration: Delta-V = 2 A T / pi at t0 + T, kinetic-energy gain 0.5 m Delta-V^2;
  - head: a constant resultant acceleration a over 60 ms (X, Y = 0.6 a, 0.8 a):
    HIC36 = a^2.5 * 0.036;
  - ribs: haversine compressions of known peak;

* the REAL frontal NHTSA test 10146 at ``$SIDECRASH_NHTSA_DATA`` (default
  ``<repo>/../shared/data``), which must be refused; skipped with a reason when absent.
"""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.integrate import quad

from sidecrash import experiment, injury, nhtsa
from sidecrash.cli import main
from sidecrash.units import G_ACCEL_m_s2, J_PER_KJ, M_PER_MM, m_s_to_kmh
from sidecrash.errors import EXIT_BAD_INPUT, InputError
from sidecrash.params import load_parameter_set

REPO_ROOT = Path(__file__).resolve().parent.parent

# =============================================================================================
# SYNTHETIC side-test fixture
# =============================================================================================

SYNTH_TEST_NO = 99101
SYNTH_COMMENT = (f"# Source: SYNTHETIC fixture for sidecrash experiment tests, NOT NHTSA data"
                 f" - Test Number: {SYNTH_TEST_NO}")
#: Sampling: NFP, NLP, DELT [us] -> -10 ms .. 199.9 ms at 10 kHz.
NFP, NLP, DELT_US = -100, 1999, 100
US = 1.0e-6
DT_S = DELT_US * US
BULLET, STRUCK, DRIVER = 1, 2, "01"
#: Struck car: test mass [kg] and at rest.
STRUCK_MASS_KG = 1500.0
#: Struck-car lateral pulse: half-sine A over T from t0, then a constant tail [g].
LAT_G, PULSE_START_S, PULSE_DUR_S, TAIL_G = 15.0, 0.005, 0.060, -0.5
#: Longitudinal pulse of the struck car at the same point (smaller: a side impact) [g].
LONG_G = 2.0
#: Sill amplitudes for the fallback test: their mean equals LAT_G [g].
SILL_FRONT_G, SILL_REAR_G = 12.0, 18.0
#: Head: constant resultant over [start, end] [g, s]; 3-4-5 split into X and Y.
HEAD_G, HEAD_START_S, HEAD_END_S = 60.0, 0.020, 0.080
HEAD_X_SHARE, HEAD_Y_SHARE = 0.6, 0.8
#: Ribs: haversine compressions (negative in the data), 30 ms wide, centred at 40 ms [mm].
RIB_MM = {"RBLU": 20.0, "RBLM": 35.0, "RBLL": 28.0}
RIB_CENTER_S, RIB_WIDTH_S = 0.040, 0.030
#: Crush fields of the struck car (DPD1..DPD6 [mm] over LENCNT [mm]), synthetic.
DPD_MM = (100.0, 180.0, 220.0, 220.0, 180.0, 100.0)
LENCNT_MM = 1500.0
#: HIC exponent and HIC36 window (paper eq. 18).
HIC_EXPONENT, HIC36_WINDOW_S = 2.5, 0.036

#: Tolerances.  CFC 60 / 180 hardly touch these smooth pulses (their spectra lie far below the
#: classes' corner frequencies): 1 % on Delta-V, 2 % on its square, 0.5 % on rib peaks.  The
#: CFC 1000 ringing at the edges of the rectangular head pulse decays within about 1 ms, far
#: inside the 60 ms plateau: 0.5 % on HIC.  t_END within 2 ms (filter smoothing of the kink at
#: the end of the half-sine); the HIC window within 2 samples.
DV_RTOL, ENERGY_RTOL, PEAK_RTOL, HIC_RTOL = 0.01, 0.02, 0.005, 0.005
T_END_TOL_S, WINDOW_TOL_S = 0.002, 2 * DT_S


def _time() -> np.ndarray:
    return np.arange(NFP, NLP + 1) * DT_S


def _half_sine_then_tail(t, amplitude_g, tail_g=TAIL_G):
    inside = (t >= PULSE_START_S) & (t <= PULSE_START_S + PULSE_DUR_S)
    after = t > PULSE_START_S + PULSE_DUR_S
    pulse = amplitude_g * np.sin(math.pi * (t - PULSE_START_S) / PULSE_DUR_S)
    return np.where(inside, pulse, np.where(after, tail_g, 0.0))


def _haversine(t, center, width, amplitude):
    phase = np.clip((t - (center - width / 2.0)) / width, 0.0, 1.0)
    return amplitude * np.sin(math.pi * phase) ** 2


def _rect(t, start, end, amplitude):
    return np.where((t >= start) & (t <= end), amplitude, 0.0)


def default_curves(*, lateral_sign: float = 1.0, cg: bool = True, sills: bool = False,
                   long_g: float = LONG_G, head: bool = True, ribs: bool = True) -> list[tuple]:
    """(VEHNO, SENTYP, SENLOC, SENATT, AXIS, YUNITS, DASTAT, CHSTAT, name, values) per curve."""
    t = _time()
    curves = []
    if head:
        curves += [
            (STRUCK, "AC", DRIVER, "HDCG", "XL", "G'S", "AM", "P", "DRIVER HEAD X",
             _rect(t, HEAD_START_S, HEAD_END_S, HEAD_X_SHARE * HEAD_G)),
            (STRUCK, "AC", DRIVER, "HDCG", "YL", "G'S", "AM", "P", "DRIVER HEAD Y",
             _rect(t, HEAD_START_S, HEAD_END_S, HEAD_Y_SHARE * HEAD_G)),
            (STRUCK, "AC", DRIVER, "HDCG", "ZL", "G'S", "AM", "P", "DRIVER HEAD Z",
             np.zeros_like(t)),
        ]
    if ribs:
        curves += [(STRUCK, "DS", DRIVER, name, "YL", "MM", "AM", "P", f"DRIVER {name}",
                    -_haversine(t, RIB_CENTER_S, RIB_WIDTH_S, mm)) for name, mm in RIB_MM.items()]
    if cg:
        curves += [
            (STRUCK, "AC", "NA", "VECG", "YG", "G'S", "AM", "P", "STRUCK CG Y",
             lateral_sign * _half_sine_then_tail(t, LAT_G)),
            (STRUCK, "AC", "NA", "VECG", "XG", "G'S", "AM", "P", "STRUCK CG X",
             _half_sine_then_tail(t, long_g, 0.0)),
        ]
    if sills:
        curves += [
            (STRUCK, "AC", "NA", "DSLF", "YG", "G'S", "AM", "P", "LEFT FRONT SILL Y",
             lateral_sign * _half_sine_then_tail(t, SILL_FRONT_G)),
            (STRUCK, "AC", "NA", "DSLR", "YG", "G'S", "AM", "P", "LEFT REAR SILL Y",
             lateral_sign * _half_sine_then_tail(t, SILL_REAR_G)),
            # Failed right-side sill: must not be used.
            (STRUCK, "AC", "NA", "DSRF", "YG", "G'S", "CF", "P", "RIGHT FRONT SILL Y: FAILED",
             _half_sine_then_tail(t, 99.0)),
        ]
    # Bullet (vehicle 1) CG: decelerates; must never enter the struck-car kinematics.
    curves.append((BULLET, "AC", "NA", "VECG", "XG", "G'S", "AM", "P", "BULLET CG X",
                   -_half_sine_then_tail(t, LAT_G)))
    curves.append((BULLET, "AC", "NA", "VECG", "YG", "G'S", "AM", "P", "BULLET CG Y",
                   _half_sine_then_tail(t, 3 * LAT_G)))
    return curves


def _record(fields: dict, names) -> str:
    return "|".join(str(fields.get(name, "")) for name in names)


def write_side_test(folder: Path, *, tstcfn: str = "ITV", curves: list[tuple] | None = None,
                    struck_mass_kg: float | str = STRUCK_MASS_KG, with_vehicle_2: bool = True,
                    occtyp: str = "ER") -> Path:
    """Write a SYNTHETIC EV5 front-to-side test (vehicle 2 struck) into ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    curves = default_curves() if curves is None else curves
    test = {"VERNO": "V5", "TITLE": "SYNTHETIC SIDE IMPACT TEST - NOT NHTSA DATA",
            "TSTOBJ": "SYNTHETIC FIXTURE", "TSTDAT": "01/JAN/2000", "TSTCFN": tstcfn,
            "TSTTYP": "OTH", "TEMP": 20, "CLSSPD": 54.0, "IMPANG": 270, "OFFSET": 0,
            "IMPPNT": 0, "TOTCRV": len(curves), "TSTCOM": "SYNTHETIC"}
    vehicles = [{"VEHNO": BULLET, "VEHTWT": 1400, "VEHSPD": 54.0, "VEHCOM": "SYNTHETIC BULLET"}]
    if with_vehicle_2:
        struck = {"VEHNO": STRUCK, "VEHTWT": struck_mass_kg, "VEHSPD": 0.0, "PDOF": 270,
                  "LENCNT": LENCNT_MM, "DAMDST": 0, "VEHCOM": "SYNTHETIC STRUCK CAR"}
        struck.update({f"DPD{i + 1}": mm for i, mm in enumerate(DPD_MM)})
        vehicles.append(struck)
    occupant = {"VEHNO": STRUCK, "OCCLOC": DRIVER, "OCCTYP": occtyp, "OCCCOM": "SYNTHETIC"}
    lines = [SYNTH_COMMENT, "----- EV5 -----", "----- TEST -----",
             _record(test, nhtsa.TEST_FIELDS), "----- VEHICLE -----"]
    lines += [_record(v, nhtsa.VEHICLE_FIELDS) for v in vehicles]
    lines += ["----- OCCUPANT -----", _record(occupant, nhtsa.OCCUPANT_FIELDS),
              "----- INSTRUMENTATION -----"]
    t = _time()
    for number, (veh, sentyp, senloc, senatt, axis, yunits, dastat, chstat, name,
                 values) in enumerate(curves, start=1):
        lines.append(_record({"VEHNO": veh, "CURNO": number, "SENTYP": sentyp,
                              "SENLOC": senloc, "SENATT": senatt, "AXIS": axis,
                              "XUNITS": "SEC", "YUNITS": yunits, "PREFIL": 2800,
                              "INIVEL": 0.0, "NFP": NFP, "NLP": NLP, "DELT": DELT_US,
                              "DASTAT": dastat, "CHSTAT": chstat, "INSCOM": name},
                             nhtsa.INSTRUMENTATION_FIELDS))
        text = "".join(f"{ti:.6f}\t{vi:.6f}\n" for ti, vi in zip(t, values))
        (folder / f"v{SYNTH_TEST_NO}.{number:03d}").write_text(text)
    lines.append("----- END -----")
    ev5 = folder / f"v{SYNTH_TEST_NO}.EV5"
    ev5.write_text("\n".join(lines) + "\n")
    return ev5


@pytest.fixture()
def side_test(tmp_path) -> Path:
    return write_side_test(tmp_path / "SYNTHETIC_side")


def _expected_delta_v_m_s(amplitude_g: float = LAT_G) -> float:
    """Integral of a half-sine: 2 A T / pi [m/s]."""
    return 2.0 * amplitude_g * G_ACCEL_m_s2 * PULSE_DUR_S / math.pi


def _expected_gain_kJ(dv_m_s: float) -> float:
    return 0.5 * STRUCK_MASS_KG * dv_m_s**2 / J_PER_KJ


# =============================================================================================
# Struck-car kinematics
# =============================================================================================


def test_kinematics_half_sine_closed_form(side_test):
    kin = experiment.struck_car_kinematics(nhtsa.read_test(side_test))
    dv = _expected_delta_v_m_s()
    assert kin.vehicle_no == STRUCK
    assert kin.mass_kg == STRUCK_MASS_KG
    assert "VECG" in kin.description and len(kin.curves) == 1
    assert kin.delta_v_kmh == pytest.approx(m_s_to_kmh(dv), rel=DV_RTOL)
    assert kin.kinetic_energy_gain_kJ == pytest.approx(_expected_gain_kJ(dv), rel=ENERGY_RTOL)
    assert kin.t_vmax_s == pytest.approx(PULSE_START_S + PULSE_DUR_S, abs=T_END_TOL_S)
    assert kin.lateral_sign == 1
    assert kin.delta_v_long_kmh == pytest.approx(m_s_to_kmh(_expected_delta_v_m_s(LONG_G)),
                                                 rel=DV_RTOL)


def test_kinematics_sign_is_verified_by_integration(tmp_path):
    """A pulse towards -Y gives the same magnitude; the J211 mismatch is reported."""
    ev5 = write_side_test(tmp_path / "SYNTHETIC_neg", curves=default_curves(lateral_sign=-1.0))
    test = nhtsa.read_test(ev5)
    kin = experiment.struck_car_kinematics(test)
    assert kin.lateral_sign == -1
    assert kin.delta_v_kmh == pytest.approx(m_s_to_kmh(_expected_delta_v_m_s()), rel=DV_RTOL)
    assert not any("J211" in n for n in kin.notes)  # side unknown: nothing to compare
    left = experiment.struck_car_kinematics(test, side="left")
    assert any("J211" in n for n in left.notes)
    right = experiment.struck_car_kinematics(test, side="right")
    assert not any("J211" in n for n in right.notes)


def test_kinematics_falls_back_to_mean_of_struck_side_sills(tmp_path):
    ev5 = write_side_test(tmp_path / "SYNTHETIC_sills", curves=default_curves(cg=False,
                                                                             sills=True))
    kin = experiment.struck_car_kinematics(nhtsa.read_test(ev5))
    mean_g = 0.5 * (SILL_FRONT_G + SILL_REAR_G)
    assert kin.side == "left"
    assert len(kin.curves) == 2 and "DSLF" in kin.description and "DSLR" in kin.description
    assert kin.delta_v_kmh == pytest.approx(m_s_to_kmh(_expected_delta_v_m_s(mean_g)),
                                            rel=DV_RTOL)
    assert any("sills" in n for n in kin.notes)
    assert math.isnan(kin.delta_v_long_kmh)  # no XG at the sills: not cross-checked, noted
    assert any("not cross-checked" in n for n in kin.notes)


def test_kinematics_explicit_channels_must_be_struck_lateral(side_test):
    test = nhtsa.read_test(side_test)
    bullet_y = test.find_channels(vehicle=BULLET, attachment="VECG", axis="YG")
    with pytest.raises(InputError) as err:
        experiment.struck_car_kinematics(test, channels=bullet_y)
    assert "vehicle 2" in str(err.value)
    struck_y = test.find_channels(vehicle=STRUCK, attachment="VECG", axis="YG")
    kin = experiment.struck_car_kinematics(test, channels=struck_y)
    assert kin.curves == tuple(struck_y)


def test_missing_lateral_channel_names_channel_and_file(tmp_path):
    ev5 = write_side_test(tmp_path / "SYNTHETIC_nolat", curves=default_curves(cg=False))
    with pytest.raises(InputError) as err:
        experiment.metrics_from_test(ev5.parent)
    message = str(err.value)
    assert "VECG" in message and "DSLF" in message and str(ev5) in message


def test_longitudinal_dominant_pulse_is_not_a_side_impact(tmp_path):
    ev5 = write_side_test(tmp_path / "SYNTHETIC_long", curves=default_curves(long_g=3 * LAT_G))
    with pytest.raises(InputError) as err:
        experiment.struck_car_kinematics(nhtsa.read_test(ev5))
    assert "side" in str(err.value) and "longitudinal" in str(err.value)


def test_missing_test_mass(tmp_path):
    ev5 = write_side_test(tmp_path / "SYNTHETIC_nomass", struck_mass_kg="")
    with pytest.raises(InputError) as err:
        experiment.metrics_from_test(ev5)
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
        experiment.metrics_from_test(ev5)
    assert expected in str(err.value)


# =============================================================================================
# Deformation work
# =============================================================================================

#: Arbitrary TEST INPUTS for the CRASH3 formula (not vehicle data) [N/m, N/m^2, m, m].
A_TEST, B_TEST, C_TEST, W_TEST = 4.0e4, 8.0e5, 0.25, 1.6


def test_crash3_uniform_crush_closed_form():
    g = A_TEST**2 / (2 * B_TEST)
    expected = W_TEST * (A_TEST * C_TEST + B_TEST * C_TEST**2 / 2 + g)
    for n in (2, 6):
        for rule in experiment.CRASH3_RULES:
            assert experiment.crash3_energy([C_TEST] * n, W_TEST, A_TEST, B_TEST,
                                            rule=rule) == pytest.approx(expected, rel=1e-12)
    # An explicit G replaces A^2 / (2 B).
    assert experiment.crash3_energy([C_TEST] * 4, W_TEST, A_TEST, B_TEST, G=0.0) == \
        pytest.approx(W_TEST * (A_TEST * C_TEST + B_TEST * C_TEST**2 / 2), rel=1e-12)


def test_crash3_non_uniform_profile_is_the_integral_of_the_linear_profile():
    crush = [0.05, 0.20, 0.31, 0.28, 0.15, 0.02]
    stations = np.linspace(0.0, W_TEST, len(crush))
    g = A_TEST**2 / (2 * B_TEST)

    def density(x):
        c = float(np.interp(x, stations, crush))
        return A_TEST * c + B_TEST * c * c / 2 + g

    exact = sum(quad(density, a, b)[0] for a, b in zip(stations[:-1], stations[1:]))
    assert experiment.crash3_energy(crush, W_TEST, A_TEST, B_TEST) == pytest.approx(exact,
                                                                                    rel=1e-9)
    # The six-point CRASH3 formula written out.
    c1, c2, c3, c4, c5, c6 = crush
    six = W_TEST / 5 * (A_TEST / 2 * (c1 + 2 * c2 + 2 * c3 + 2 * c4 + 2 * c5 + c6)
                        + B_TEST / 6 * (c1**2 + 2 * c2**2 + 2 * c3**2 + 2 * c4**2 + 2 * c5**2
                                        + c6**2 + c1 * c2 + c2 * c3 + c3 * c4 + c4 * c5
                                        + c5 * c6)
                        + 5 * g)
    assert experiment.crash3_energy(crush, W_TEST, A_TEST, B_TEST) == pytest.approx(six,
                                                                                    rel=1e-12)
    # The trapezoid rule exceeds it by B dx (C_i - C_i+1)^2 / 12 per segment.
    dx = W_TEST / (len(crush) - 1)
    excess = sum(B_TEST * dx * (a - b) ** 2 / 12 for a, b in zip(crush[:-1], crush[1:]))
    assert experiment.crash3_energy(crush, W_TEST, A_TEST, B_TEST, rule="trapezoid") == \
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
        experiment.crash3_energy(**kwargs)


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
    work = experiment.deformation_work_from_profile("sedan-2001", {lo: crush, hi: crush})
    assert work.elastic_fraction == elastic
    assert work.zone_permanent_crush_m["B3"] == pytest.approx(crush, rel=1e-12)
    assert work.zone_dynamic_crush_m["B3"] == pytest.approx(crush / (1 - elastic), rel=1e-12)
    expected = _polynomial_work_J(spec, crush / (1 - elastic))
    assert work.zone_work_J["B3"] == pytest.approx(expected, rel=1e-10)
    assert work.total_J == pytest.approx(expected, rel=1e-10)
    assert all(w == 0.0 for name, w in work.zone_work_J.items() if name != "B3")
    # elastic_fraction=0: the measured crush is the dynamic one.
    plain = experiment.deformation_work_from_profile("sedan-2001", [(lo, crush), (hi, crush)],
                                                     elastic_fraction=0.0)
    assert plain.total_J == pytest.approx(_polynomial_work_J(spec, crush), rel=1e-10)


def test_profile_work_over_several_zones_and_partial_cover():
    specs = [_zone_spec(n) for n in ("B3", "B4", "B5")]
    lo, hi = _zone_u_range(specs[2])[0], _zone_u_range(specs[0])[1]
    crush = 0.2
    profile = experiment.CrushProfile((crush,) * 5, width_m=hi - lo, centre_u_m=(hi + lo) / 2)
    work = experiment.deformation_work_from_profile("sedan-2001", profile, elastic_fraction=0.0)
    for spec in specs:
        assert work.zone_work_J[spec["name"]] == pytest.approx(
            _polynomial_work_J(spec, crush), rel=1e-10)
    assert work.total_J == pytest.approx(sum(_polynomial_work_J(s, crush) for s in specs),
                                         rel=1e-10)
    # A profile over the front half of B3 only: mean crush over B3 is half of it.
    b3_lo, b3_hi = _zone_u_range(specs[0])
    mid = 0.5 * (b3_lo + b3_hi)
    half = experiment.deformation_work_from_profile("sedan-2001", {mid: crush, b3_hi: crush},
                                                    elastic_fraction=0.0)
    assert half.zone_permanent_crush_m["B3"] == pytest.approx(crush / 2, rel=1e-12)
    assert half.total_J == pytest.approx(_polynomial_work_J(specs[0], crush / 2), rel=1e-10)


def test_crush_profile_stations_front_to_rear():
    profile = experiment.CrushProfile.from_mm([100, 200, 300], width_m=1.0, centre_u_m=0.5)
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
        experiment.deformation_work_from_profile("sedan-2001", crush, **kwargs)


# =============================================================================================
# metrics_from_test
# =============================================================================================

#: A uniform crush over the middle of the side: centred, 1.2 m wide, 150 mm deep.
PROFILE = experiment.CrushProfile.from_mm([150.0] * 4, width_m=1.2, centre_u_m=0.0)


def test_metrics_energies_and_identification(side_test):
    m = experiment.metrics_from_test(side_test.parent, crush=PROFILE)
    dv = _expected_delta_v_m_s()
    assert m["source"] == f"NHTSA test {SYNTH_TEST_NO}"
    assert m["test_no"] == SYNTH_TEST_NO
    assert m["struck_mass_kg"] == STRUCK_MASS_KG
    assert m["struck_vehicle_no"] == STRUCK
    assert m["dummy_type"] == "ES-2re"
    assert m["delta_v_B_kmh"] == pytest.approx(m_s_to_kmh(dv), rel=DV_RTOL)
    assert m["E_KB0_kJ"] == 0.0
    assert m["E_KB_END_kJ"] == pytest.approx(_expected_gain_kJ(dv), rel=ENERGY_RTOL)
    assert m["t_END_s"] == pytest.approx(PULSE_START_S + PULSE_DUR_S, abs=T_END_TOL_S)
    assert m["t_END_method"] == "max_lateral_velocity"
    work = experiment.deformation_work_from_profile("sedan-2001", PROFILE)
    assert m["W_DB_method"] == "profile"
    assert m["W_DB_kJ"] == pytest.approx(work.total_J / J_PER_KJ, rel=1e-12)
    for name, value in work.zone_work_J.items():
        assert m[f"W_DB_{name}_kJ"] == pytest.approx(value / J_PER_KJ, rel=1e-12)
    assert m["E_SI_kJ"] == pytest.approx(m["E_KB_END_kJ"] - m["E_KB0_kJ"] + m["W_DB_kJ"],
                                         rel=1e-12)


def test_metrics_occupant(side_test):
    m = experiment.metrics_from_test(side_test, crush=PROFILE)
    assert m["HIC36"] == pytest.approx(HEAD_G**HIC_EXPONENT * HIC36_WINDOW_S, rel=HIC_RTOL)
    assert m["HIC36_t2_s"] - m["HIC36_t1_s"] == pytest.approx(HIC36_WINDOW_S, abs=WINDOW_TOL_S)
    assert m["HIC36_t1_s"] >= HEAD_START_S - WINDOW_TOL_S
    assert m["HIC36_t2_s"] <= HEAD_END_S + WINDOW_TOL_S
    assert m["rib_deflection_mm"] == pytest.approx(max(RIB_MM.values()), rel=PEAK_RTOL)
    risks = injury.es2re_risks(m["HIC36"], m["rib_deflection_mm"])
    assert risks  # the built-in mapping gives head, torso and joint risks
    for key, value in risks.items():
        assert m[key] == pytest.approx(value, rel=1e-12)


def test_metrics_given_t_end(side_test):
    """At t0 + T/2 the half-sine's velocity is A T / pi: half the Delta-V, a quarter of E."""
    m = experiment.metrics_from_test(side_test, crush=PROFILE,
                                     t_end_s=PULSE_START_S + PULSE_DUR_S / 2)
    dv = _expected_delta_v_m_s()
    assert m["t_END_method"] == "given"
    assert m["E_KB_END_kJ"] == pytest.approx(_expected_gain_kJ(dv / 2), rel=ENERGY_RTOL)
    assert m["delta_v_B_kmh"] == pytest.approx(m_s_to_kmh(dv), rel=DV_RTOL)  # still the peak
    with pytest.raises(InputError):
        experiment.metrics_from_test(side_test, crush=PROFILE, t_end_s=1.0)


def test_metrics_crash3_and_crush_from_test(side_test):
    crash3 = experiment.Crash3Coefficients(A_TEST, B_TEST, source="test input")
    m = experiment.metrics_from_test(side_test, crush="test", crash3=crash3)
    expected = experiment.crash3_energy([mm * M_PER_MM for mm in DPD_MM], LENCNT_MM * M_PER_MM,
                                        A_TEST, B_TEST)
    assert m["W_DB_method"] == "crash3"
    assert m["W_DB_kJ"] == pytest.approx(expected / J_PER_KJ, rel=1e-12)
    assert "DPD1..DPD6" in m["notes"]
    profile = experiment.metrics_from_test(side_test, crush="test")
    work = experiment.deformation_work_from_profile(
        "sedan-2001", experiment.CrushProfile.from_mm(DPD_MM, LENCNT_MM * M_PER_MM))
    assert profile["W_DB_kJ"] == pytest.approx(work.total_J / J_PER_KJ, rel=1e-12)


def test_metrics_without_crush_skip_w_db(side_test):
    m = experiment.metrics_from_test(side_test)
    assert math.isnan(m["W_DB_kJ"]) and math.isnan(m["E_SI_kJ"])
    assert m["W_DB_method"] == "none"
    assert "no crush profile" in m["notes"]
    assert math.isfinite(m["E_KB_END_kJ"])


def test_missing_head_channels_skip_or_raise(tmp_path):
    ev5 = write_side_test(tmp_path / "SYNTHETIC_nohead", curves=default_curves(head=False))
    m = experiment.metrics_from_test(ev5, crush=PROFILE)
    assert math.isnan(m["HIC36"]) and math.isnan(m["P_head_AIS3"])
    assert math.isnan(m["P_joint_AIS3"])
    assert math.isfinite(m["P_torso_AIS3"])  # the torso risk needs only the ribs
    assert "HIC36 skipped" in m["notes"] and "HDCG" in m["notes"]
    with pytest.raises(InputError) as err:
        experiment.metrics_from_test(ev5, crush=PROFILE, skip_missing=False)
    assert "HDCG" in str(err.value) and str(ev5) in str(err.value)


def test_non_es2re_dummy_gets_no_es2re_risks(tmp_path):
    ev5 = write_side_test(tmp_path / "SYNTHETIC_h3", occtyp="H3")
    m = experiment.metrics_from_test(ev5, crush=PROFILE)
    assert m["dummy_type"] == "Hybrid III"
    assert math.isfinite(m["HIC36"])
    assert math.isnan(m["P_head_AIS3"]) and "not an ES-2re" in m["notes"]


# =============================================================================================
# metrics_table
# =============================================================================================

GOOD_CSV = """\
# SYNTHETIC table for tests: the numbers are made up, not published results
source,test_no,E_SI_kJ,delta_v_B_kmh,HIC36,rib_deflection_mm,P_torso_AIS3,W_DB_B3_kJ
SYNTHETIC row 1,99101,110.0,30.0,250,30.5,0.4,20.0
SYNTHETIC row 2,,150.0,,,,,
"""


def _write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def test_metrics_table_csv(tmp_path):
    frame = experiment.metrics_table(_write(tmp_path, "ok.csv", GOOD_CSV))
    assert list(frame["source"]) == ["SYNTHETIC row 1", "SYNTHETIC row 2"]
    assert frame["E_SI_kJ"].tolist() == [110.0, 150.0]
    assert math.isnan(frame["HIC36"].iloc[1])
    assert frame.attrs["units"]["E_SI_kJ"] == "kJ"
    assert frame.attrs["units"]["W_DB_B3_kJ"] == "kJ"


@pytest.mark.parametrize("header, row, where, hint", [
    ("E_SI_kJ,HIC36", "110,250", ":2:", "source"),                        # no source column
    ("source,E_SI_J", "x,110000", ":2: column 'E_SI_J'", "E_SI_kJ"),     # wrong unit
    ("source,delta_v_B_mph", "x,20", ":2: column 'delta_v_B_mph'", "delta_v_B_kmh"),
    ("source,e_si_kj", "x,110", ":2: column 'e_si_kj'", "E_SI_kJ"),      # case
    ("source,W_DB_B3_J", "x,1", ":2: column 'W_DB_B3_J'", "W_DB_B3_kJ"),
    ("source,speed", "x,1", ":2: column 'speed'", "one of"),             # unknown column
    ("source,E_SI_kJ", "x,110 kJ", ":3: column 'E_SI_kJ'", "without a unit"),
    ("source,E_SI_kJ", "x,-5", ":3: column 'E_SI_kJ'", ">= 0"),
    ("source,P_torso_AIS3", "x,33", ":3: column 'P_torso_AIS3'", "not %"),
    ("source,E_SI_kJ", ",110", ":3: column 'source'", "provenance"),
    ("source,E_SI_kJ", "x,110,7", ":3: row", "2 comma-separated"),
])
def test_metrics_table_csv_errors(tmp_path, header, row, where, hint):
    path = _write(tmp_path, "bad.csv", f"# comment line\n{header}\n{row}\n")
    with pytest.raises(InputError) as err:
        experiment.metrics_table(path)
    message = str(err.value)
    assert f"{path}{where}" in message
    assert hint in message


def test_metrics_table_yaml(tmp_path):
    rows = [{"source": "SYNTHETIC A", "E_SI_kJ": 120.0, "HIC36": 300},
            {"source": "SYNTHETIC B", "E_SI_kJ": 140.0, "rib_deflection_mm": 33.0}]
    frame = experiment.metrics_table(_write(tmp_path, "ok.yaml", yaml.safe_dump(rows)))
    assert frame["E_SI_kJ"].tolist() == [120.0, 140.0]
    assert math.isnan(frame["rib_deflection_mm"].iloc[0])
    wrapped = experiment.metrics_table(_write(tmp_path, "wrapped.yml",
                                              yaml.safe_dump({"metrics": rows})))
    assert len(wrapped) == 2
    bad = _write(tmp_path, "bad.yaml", "- source: SYNTHETIC A\n  E_SI_kJ: 120\n"
                                       "- source: SYNTHETIC B\n  E_SI_kJ: lots\n")
    with pytest.raises(InputError) as err:
        experiment.metrics_table(bad)
    assert f"{bad}:4: column 'E_SI_kJ'" in str(err.value)
    unit = _write(tmp_path, "unit.yaml", "- source: SYNTHETIC A\n  rib_deflection_in: 1.2\n")
    with pytest.raises(InputError) as err:
        experiment.metrics_table(unit)
    assert f"{unit}:2: column 'rib_deflection_in'" in str(err.value)
    assert "rib_deflection_mm" in str(err.value)
    nosource = _write(tmp_path, "nosource.yaml", "- E_SI_kJ: 120\n")
    with pytest.raises(InputError) as err:
        experiment.metrics_table(nosource)
    assert f"{nosource}:1: column 'source'" in str(err.value)
    with pytest.raises(InputError):
        experiment.metrics_table(_write(tmp_path, "table.txt", "source\nx\n"))


# =============================================================================================
# Command line
# =============================================================================================

CRUSH_ARGS = ["--crush-mm", "150,150,150,150", "--crush-width-m", "1.2"]


def test_cli_prints_metrics_and_writes_one_row(side_test, tmp_path, capsys):
    out = tmp_path / "metrics.csv"
    assert main(["experiment", str(side_test.parent), *CRUSH_ARGS, "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "E_SI_kJ" in printed and "HIC36" in printed
    expected = experiment.metrics_from_test(side_test.parent, crush=PROFILE)
    line = next(x for x in printed.splitlines() if x.startswith("E_SI_kJ "))
    assert float(line.split()[1]) == pytest.approx(expected["E_SI_kJ"], rel=1e-5)
    # The written row reads back through the table validator (same column names and units).
    frame = experiment.metrics_table(out)
    assert len(frame) == 1
    assert frame["E_SI_kJ"].iloc[0] == pytest.approx(expected["E_SI_kJ"], rel=1e-9)
    assert frame["source"].iloc[0] == f"NHTSA test {SYNTH_TEST_NO}"
    # Parquet too, and the crash3 options.
    parquet = tmp_path / "metrics.parquet"
    assert main(["experiment", str(side_test), *CRUSH_ARGS, "--crash3-A", str(A_TEST),
                 "--crash3-B", str(B_TEST), "--out", str(parquet)]) == 0
    import pandas as pd
    row = pd.read_parquet(parquet).iloc[0]
    assert row["W_DB_method"] == "crash3"
    assert row["W_DB_kJ"] == pytest.approx(
        experiment.crash3_energy([0.15] * 4, 1.2, A_TEST, B_TEST) / J_PER_KJ, rel=1e-12)


def test_cli_validates_a_metrics_table(tmp_path, capsys):
    path = _write(tmp_path, "published.csv", GOOD_CSV)
    assert main(["experiment", str(path)]) == 0
    assert "E_SI_kJ" in capsys.readouterr().out
    line = _bad_exit(["experiment", str(path), *CRUSH_ARGS], capsys)
    assert "--crush-mm" in line and "metrics table" in line


def _bad_exit(argv, capsys) -> str:
    assert main(argv) == EXIT_BAD_INPUT
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1, captured.err
    return lines[0]


@pytest.mark.parametrize("extra, hint", [
    (["--crush-mm", "150,abc", "--crush-width-m", "1.2"], "--crush-mm value 2"),
    (["--crush-mm", "150,150"], "--crush-width-m"),
    (["--crash3-A", "40000"], "--crash3-A"),
    (["--crash3-A", "40000", "--crash3-B", "800000"], "crush profile"),
    ([*CRUSH_ARGS, "--elastic-fraction", "1.5"], "elastic_fraction"),
])
def test_cli_bad_options(side_test, tmp_path, capsys, extra, hint):
    out = tmp_path / "never.csv"
    line = _bad_exit(["experiment", str(side_test), *extra, "--out", str(out)], capsys)
    assert hint in line
    assert not out.exists()


def test_cli_missing_channel_exits_2_and_writes_nothing(tmp_path, capsys):
    ev5 = write_side_test(tmp_path / "SYNTHETIC_nolat", curves=default_curves(cg=False))
    out = tmp_path / "never.csv"
    line = _bad_exit(["experiment", str(ev5.parent), *CRUSH_ARGS, "--out", str(out)], capsys)
    assert "VECG" in line
    assert not out.exists()
    assert not list(tmp_path.glob(".never.csv.*"))  # no temporary left behind
    line = _bad_exit(["experiment", str(ev5.parent), "--out", str(tmp_path / "x.txt")], capsys)
    assert "--out" in line


def test_cli_help_documents_every_option(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["experiment", "--help"])
    assert exc.value.code == 0
    text = capsys.readouterr().out
    for option in ("--params", "--seat", "--side", "--crush-mm", "--crush-width-m",
                   "--crush-centre-u-m", "--crush-from-test", "--elastic-fraction",
                   "--crash3-A", "--crash3-B", "--t-end-s", "--out", "PATH"):
        assert option in text
    assert "E_SI_kJ" in text and "CRASH3" in text


# =============================================================================================
# REAL frontal NHTSA test 10146: must be refused
# =============================================================================================

REAL_FOLDER_NAME = "nhtsa-v10146-frontal-subset"
REAL_TEST_NO = 10146


def _real_folder() -> Path:
    root = Path(os.environ.get("SIDECRASH_NHTSA_DATA", REPO_ROOT.parent / "shared" / "data"))
    return root / REAL_FOLDER_NAME


@pytest.fixture(scope="module")
def real_folder() -> Path:
    folder = _real_folder()
    if not (folder / f"v{REAL_TEST_NO}.EV5").is_file():
        pytest.skip(f"real NHTSA data not found at {folder} (set SIDECRASH_NHTSA_DATA to the "
                    "folder that holds nhtsa-v10146-frontal-subset/)")
    return folder


def test_real_frontal_test_is_refused(real_folder, capsys):
    with pytest.raises(InputError) as err:
        experiment.metrics_from_test(real_folder, crush="test")
    message = str(err.value)
    assert "not a side test" in message
    assert "no struck vehicle 2" in message
    assert "VTB" in message and str(REAL_TEST_NO) in message
    with pytest.raises(InputError):
        experiment.struck_car_kinematics(nhtsa.read_test(real_folder))
    line = _bad_exit(["experiment", str(real_folder)], capsys)
    assert "not a side test" in line
