"""SYNTHETIC EV5 side tests for the metrics of :mod:`sidecrash.crashtest` (test number 99101, SYNTHETIC
in the title, comment and vehicle comments; NOT NHTSA data), written by :func:`write_side_test` into
``tmp_path``.  The signals are analytic, so every expected number has a closed form:

- struck-car lateral acceleration: half-sine of amplitude A over T from t0, then a constant
  deceleration: Delta-V = 2 A T / pi at t0 + T, kinetic-energy gain 0.5 m Delta-V^2;
- head: a constant resultant acceleration a over 60 ms (X, Y = 0.6 a, 0.8 a):
  HIC36 = a^2.5 * 0.036;
- ribs: haversine compressions of known peak.

Used by tests/crashtest and by the cross-cutting tests (hardening, fuzz).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from sidecrash.crashtest import model
from sidecrash.units import G_ACCEL_m_s2, J_PER_KJ

from ev5_synthetic import finish_ev5, write_signal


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


def haversine(t, center, width, amplitude):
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
                    -haversine(t, RIB_CENTER_S, RIB_WIDTH_S, mm)) for name, mm in RIB_MM.items()]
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
             _record(test, model.TEST_FIELDS), "----- VEHICLE -----"]
    lines += [_record(v, model.VEHICLE_FIELDS) for v in vehicles]
    lines += ["----- OCCUPANT -----", _record(occupant, model.OCCUPANT_FIELDS),
              "----- INSTRUMENTATION -----"]
    t = _time()
    for number, (veh, sentyp, senloc, senatt, axis, yunits, dastat, chstat, name,
                 values) in enumerate(curves, start=1):
        lines.append(_record({"VEHNO": veh, "CURNO": number, "SENTYP": sentyp,
                              "SENLOC": senloc, "SENATT": senatt, "AXIS": axis,
                              "XUNITS": "SEC", "YUNITS": yunits, "PREFIL": 2800,
                              "INIVEL": 0.0, "NFP": NFP, "NLP": NLP, "DELT": DELT_US,
                              "DASTAT": dastat, "CHSTAT": chstat, "INSCOM": name},
                             model.INSTRUMENTATION_FIELDS))
        write_signal(folder, SYNTH_TEST_NO, number, t, values)
    return finish_ev5(folder, SYNTH_TEST_NO, lines)


def expected_delta_v_m_s(amplitude_g: float = LAT_G) -> float:
    """Integral of a half-sine: 2 A T / pi [m/s]."""
    return 2.0 * amplitude_g * G_ACCEL_m_s2 * PULSE_DUR_S / math.pi


def expected_gain_kJ(dv_m_s: float) -> float:
    return 0.5 * STRUCK_MASS_KG * dv_m_s**2 / J_PER_KJ

