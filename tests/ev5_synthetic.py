"""SYNTHETIC EV5 side-impact test (VTV, vehicle 2 struck, ES-2re driver with HDCG and RBLU/RBLM/RBLL
channels, sill YG accelerations) with analytic signals whose peak / delta-V is known in closed form.

Test number 99001, SYNTHETIC in the title and content: NOT NHTSA data.  Used by the tests of
:mod:`sidecrash.crashtest.ev5`, ``model`` and ``channels``.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from sidecrash.crashtest import model


SYNTH_TEST_NO = 99001
SYNTH_COMMENT = (f"# Source: SYNTHETIC fixture for sidecrash tests, NOT NHTSA data - "
                 f"Test Number: {SYNTH_TEST_NO}")
#: Sampling of every synthetic curve: NFP, NLP, DELT [us] -> -10 ms .. 199.9 ms at 10 kHz.
SYNTH_NFP, SYNTH_NLP, SYNTH_DELT_US = -100, 1999, 100
SYNTH_N = SYNTH_NLP - SYNTH_NFP + 1
US = 1.0e-6
#: Struck vehicle and ES-2re occupant code used in the fixture (one of the candidate codes).
STRUCK, BULLET, DRIVER, ES2RE_CODE = 2, 1, "01", "ER"
#: Head pulse: X and Y haversines 30 g and 40 g -> resultant 50 g (3-4-5), 10 ms wide.
HEAD_X_G, HEAD_Y_G, HEAD_RESULTANT_G = 30.0, 40.0, 50.0
HEAD_CENTER_S, HEAD_WIDTH_S = 0.030, 0.010
#: Rib compressions (negative = compression): upper, middle, lower [mm], 30 ms wide.
RIB_COMPRESSION_MM = {"RBLU": 30.0, "RBLM": 42.0, "RBLL": 25.0}
RIB_CENTER_S, RIB_WIDTH_S = 0.040, 0.030
#: A positive (extension) rebound on the lower rib, larger than any compression [mm].
RIB_REBOUND_MM, RIB_REBOUND_CENTER_S = 45.0, 0.120
#: Sill pulse: half-sine 20 g over 60 ms from t = 5 ms -> delta-V = 2 A T / pi.
SILL_G, SILL_START_S, SILL_DUR_S = 20.0, 0.005, 0.060
#: Filter attenuation of these smooth pulses is far below these tolerances (their spectra lie
#: well below F_L of the classes used).
PEAK_RTOL, DV_RTOL = 0.005, 0.01


def haversine(t, center, width, amplitude):
    start = center - width / 2.0
    phase = np.clip((t - start) / width, 0.0, 1.0)
    return amplitude * np.sin(math.pi * phase) ** 2


def _half_sine(t, start, duration, amplitude):
    inside = (t >= start) & (t <= start + duration)
    return np.where(inside, amplitude * np.sin(math.pi * (t - start) / duration), 0.0)


def _synthetic_time() -> np.ndarray:
    return np.arange(SYNTH_NFP, SYNTH_NLP + 1) * SYNTH_DELT_US * US


def _synthetic_curves():
    """(curve, vehicle, SENTYP, SENLOC, SENATT, AXIS, YUNITS, DASTAT, CHSTAT, name, values)."""
    t = _synthetic_time()
    zeros = np.zeros_like(t)
    rib = {name: -haversine(t, RIB_CENTER_S, RIB_WIDTH_S, mm)
           for name, mm in RIB_COMPRESSION_MM.items()}
    rib["RBLL"] = rib["RBLL"] + haversine(t, RIB_REBOUND_CENTER_S, RIB_WIDTH_S, RIB_REBOUND_MM)
    sill = _half_sine(t, SILL_START_S, SILL_DUR_S, SILL_G)
    return [
        (1, STRUCK, "AC", DRIVER, "HDCG", "XL", "G'S", "AM", "P", "DRIVER HEAD X",
         haversine(t, HEAD_CENTER_S, HEAD_WIDTH_S, HEAD_X_G)),
        (2, STRUCK, "AC", DRIVER, "HDCG", "YL", "G'S", "AM", "P", "DRIVER HEAD Y",
         haversine(t, HEAD_CENTER_S, HEAD_WIDTH_S, HEAD_Y_G)),
        (3, STRUCK, "AC", DRIVER, "HDCG", "ZL", "G'S", "AM", "P", "DRIVER HEAD Z", zeros),
        (4, STRUCK, "DS", DRIVER, "RBLU", "YL", "MM", "AM", "P", "DRIVER RIB UPPER", rib["RBLU"]),
        (5, STRUCK, "DS", DRIVER, "RBLM", "YL", "MM", "AM", "P", "DRIVER RIB MIDDLE", rib["RBLM"]),
        (6, STRUCK, "DS", DRIVER, "RBLL", "YL", "MM", "AM", "P", "DRIVER RIB LOWER", rib["RBLL"]),
        (7, STRUCK, "AC", "NA", "DSLF", "YG", "G'S", "AM", "P", "LEFT FRONT SILL Y", sill),
        (8, STRUCK, "AC", "NA", "DSLR", "YG", "G'S", "AM", "P", "LEFT REAR SILL Y", sill),
        (9, BULLET, "AC", "NA", "VECG", "XG", "G'S", "AM", "P", "BULLET CG X", -sill),
        (10, STRUCK, "AC", "NA", "DSRF", "YG", "G'S", "CF", "P", "RIGHT FRONT SILL Y: FAILED",
         sill),
        (11, STRUCK, "AC", "NA", "BPLL", "YG", "G'S", "NO", "P", "B PILLAR Y: NO DATA", None),
        # Redundant head X with absurd values: must not be picked over the primary curve 1.
        (12, STRUCK, "AC", DRIVER, "HDCG", "XL", "G'S", "AM", "R", "DRIVER HEAD XR",
         haversine(t, HEAD_CENTER_S, HEAD_WIDTH_S, 999.0)),
        # Head angular velocity at the same attachment: must not enter the acceleration.
        (13, STRUCK, "AV", DRIVER, "HDCG", "XL", "DPS", "AM", "P", "DRIVER HEAD AV X",
         haversine(t, HEAD_CENTER_S, HEAD_WIDTH_S, 2000.0)),
    ]


def _record(fields: dict, names) -> str:
    return "|".join(str(fields.get(name, "")) for name in names)


def write_synthetic_ev5(folder: Path, *, tstcfn: str = "VTV") -> Path:
    """Write a SYNTHETIC EV5 side test (vehicle 2 struck) and its signal files to ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    curves = _synthetic_curves()
    test = {"VERNO": "V5", "TITLE": "SYNTHETIC SIDE IMPACT TEST - NOT REAL NHTSA DATA",
            "TSTOBJ": "SYNTHETIC FIXTURE", "TSTDAT": "01/JAN/2000", "TSTCFN": tstcfn,
            "TSTTYP": "NCA", "TEMP": 20, "CLSSPD": 62.0, "IMPANG": 270, "OFFSET": 0,
            "IMPPNT": 0, "TOTCRV": len(curves), "TSTCOM": "SYNTHETIC"}
    vehicles = [{"VEHNO": BULLET, "YEAR": 2000, "VEHTWT": 1500, "VEHSPD": 62.0, "PDOF": 0,
                 "VEHCOM": "SYNTHETIC BULLET"},
                {"VEHNO": STRUCK, "YEAR": 2000, "VEHTWT": 1400, "VEHSPD": 0.0, "PDOF": 270,
                 "VEHCOM": ""}]
    occupant = {"VEHNO": STRUCK, "OCCLOC": DRIVER, "OCCTYP": ES2RE_CODE, "OCCSEX": "M",
                "DUMSIZ": "50", "OCCCOM": "SYNTHETIC ES-2RE"}
    lines = [SYNTH_COMMENT, "# Date: <SYNTHETIC>", "----- EV5 -----", "----- TEST -----",
             _record(test, model.TEST_FIELDS), "----- VEHICLE -----"]
    lines += [_record(v, model.VEHICLE_FIELDS) for v in vehicles]
    lines += ["----- BARRIER -----", "----- OCCUPANT -----",
              _record(occupant, model.OCCUPANT_FIELDS), "----- RESTRAINT -----",
              "----- INSTRUMENTATION -----"]
    t = _synthetic_time()
    for (curve, veh, sentyp, senloc, senatt, axis, yunits, dastat, chstat, name,
         values) in curves:
        row = {"VEHNO": veh, "CURNO": curve, "SENTYP": sentyp, "SENLOC": senloc,
               "SENATT": senatt, "AXIS": axis, "XUNITS": "SEC", "YUNITS": yunits,
               "PREFIL": 2800, "INSMAN": "SYNTHETIC", "INIVEL": 0.0, "NFP": SYNTH_NFP,
               "NLP": SYNTH_NLP, "DELT": SYNTH_DELT_US, "DASTAT": dastat, "CHSTAT": chstat,
               "INSCOM": name}
        lines.append(_record(row, model.INSTRUMENTATION_FIELDS))
        if values is not None:
            write_signal(folder, SYNTH_TEST_NO, curve, t, values)
    return finish_ev5(folder, SYNTH_TEST_NO, lines)


def write_signal(folder: Path, test_no: int, curve: int, t_s, values) -> None:
    """A two-column signal file ``v<test>.<curve>`` (time [s], value), as NHTSA writes them."""
    text = "".join(f"{ti:.6f}\t{vi:.6f}\n" for ti, vi in zip(t_s, values))
    (folder / f"v{test_no}.{curve:03d}").write_text(text)


def finish_ev5(folder: Path, test_no: int, lines: list[str]) -> Path:
    """End the records with the END marker and write ``v<test>.EV5``; returns its path."""
    ev5 = folder / f"v{test_no}.EV5"
    ev5.write_text("\n".join([*lines, "----- END -----"]) + "\n")
    return ev5
