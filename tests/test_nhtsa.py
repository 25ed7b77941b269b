"""Tests of sidecrash.nhtsa: EV5 ASCII X-Y and UDS-1992 readers, side-impact helpers.

Three kinds of input:

* the REAL NHTSA download of test 10146 (``$SIDECRASH_NHTSA_DATA``, default
  ``<repo>/../shared/data``; skipped with a reason when absent).  Expected values are the ones
  NHTSA wrote into ``v10146.EV5`` and those listed in ``../shared/data/README.md`` and in the
  reference ``crash-test-data-formats.md``;
* a SYNTHETIC EV5 side-impact test (VTV, vehicle 2 struck, ES-2re driver with HDCG and
  RBLU/RBLM/RBLL channels, sill YG accelerations) written by :func:`write_synthetic_ev5`
  with analytic signals whose peak / delta-V is known in closed form;
* SYNTHETIC UDS-1992 files written by :func:`write_synthetic_uds` with the byte offsets of
  the reference (sect. 2), in little-endian (IEEE), big-endian (SUN) and VAX number formats.

Every synthetic file says SYNTHETIC in its name (test number 99001 / 99002, ``SYNTHETIC`` in
the title) and content.  Nothing is written into the repository: fixtures go to ``tmp_path``.
"""
from __future__ import annotations

import importlib
import importlib.util
import math
import os
import struct
from pathlib import Path

import numpy as np
import pytest

from sidecrash import nhtsa
from sidecrash.units import G_ACCEL_m_s2
from sidecrash.errors import InputError
from sidecrash.signals import DEFAULT_CFC, cfc_filter, delta_v

REPO_ROOT = Path(__file__).resolve().parent.parent

# =============================================================================================
# Field layout facts from the reference (crash-test-data-formats.md, sect. 1.3)
# =============================================================================================

#: Field counts per EV5 record type.
N_TEST_FIELDS, N_VEHICLE_FIELDS, N_OCCUPANT_FIELDS, N_INSTRUMENTATION_FIELDS = 20, 81, 44, 20
#: A few field positions (0-based) stated in the reference.
REFERENCE_POSITIONS = {
    "TEST": {"TSTCFN": 8, "CLSSPD": 14, "IMPANG": 15, "TOTCRV": 18},
    "VEHICLE": {"VEHTWT": 10, "VEHSPD": 41, "PDOF": 43, "VDI": 53, "VEHCOM": 80},
    "OCCUPANT": {"OCCLOC": 1, "OCCTYP": 2, "HIC": 32, "T1": 33, "T2": 34, "TTI": 41,
                 "PELVG": 42},
    "INSTRUMENTATION": {"VEHNO": 0, "CURNO": 1, "SENATT": 4, "AXIS": 5, "NFP": 14, "NLP": 15,
                        "DELT": 16, "DASTAT": 17, "CHSTAT": 18, "INSCOM": 19},
}


def test_field_lists_match_reference():
    assert len(nhtsa.TEST_FIELDS) == N_TEST_FIELDS
    assert len(nhtsa.VEHICLE_FIELDS) == N_VEHICLE_FIELDS
    assert len(nhtsa.OCCUPANT_FIELDS) == N_OCCUPANT_FIELDS
    assert len(nhtsa.INSTRUMENTATION_FIELDS) == N_INSTRUMENTATION_FIELDS
    lists = {"TEST": nhtsa.TEST_FIELDS, "VEHICLE": nhtsa.VEHICLE_FIELDS,
             "OCCUPANT": nhtsa.OCCUPANT_FIELDS, "INSTRUMENTATION": nhtsa.INSTRUMENTATION_FIELDS}
    for section, positions in REFERENCE_POSITIONS.items():
        for name, index in positions.items():
            assert lists[section].index(name) == index, (section, name)


#: UDS byte offsets stated in the reference (sect. 2): record -> field -> offset.
UDS_HEADER_OFFSETS = {
    "FILEVER": 0, "NCHAN": 12, "FILEFORM": 16, "NUMFORM": 26, "DIMSYS": 31, "TSTNO": 49,
    "TITLE": 65, "TSTCFN": 170, "IMPANG": 173, "CLSSPD": 177, "CMPNO": 181, "MAKE": 217,
    "YEAR": 257, "CMPWGT": 290, "CMPSPD": 294, "OCCTYP": 298, "HIC": 355, "T1": 359, "T2": 363,
}
UDS_CURVE_OFFSETS = {
    "CHANFORM": 16, "CURNO": 26, "CURNAM": 30, "SENATT": 42, "SENLOC": 72, "AXIS": 86,
    "YTYP": 88, "YUNITS": 108, "XTYP": 128, "XUNITS": 148, "STATUS": 168, "CURDSC": 208,
    "NFP": 278, "NLP": 282, "DEL": 286, "INIVEL": 290, "PREF": 294,
}
#: CMP-2 HDR: the component fields in the header's order, right after the 12-byte tag.
UDS_CMP2_OFFSETS = {"CMPNO2": 12, "CMPTYP2": 16, "CMPDSC2": 18, "MAKE2": 48, "MODEL2": 63,
                    "YEAR2": 88, "CMPWGT2": 121, "CMPSPD2": 125, "OCCTYP2": 129}
UDS_RECORD = 512
UDS_VALUES = 125


def test_uds_layout_matches_reference_offsets():
    for name, offset in UDS_HEADER_OFFSETS.items():
        assert nhtsa.UDS_HEADER_LAYOUT[name][0] == offset, name
    for name, offset in UDS_CURVE_OFFSETS.items():
        assert nhtsa.UDS_CURVE_LAYOUT[name][0] == offset, name
    for name, offset in UDS_CMP2_OFFSETS.items():
        assert nhtsa.UDS_CMP2_LAYOUT[name][0] == offset, name


# =============================================================================================
# REAL data: NHTSA test 10146 (frontal NCAP, Toyota Camry)
# =============================================================================================

REAL_FOLDER_NAME = "nhtsa-v10146-frontal-subset"
#: Values NHTSA wrote into v10146.EV5 / stated in ../shared/data/README.md and the reference.
REAL_TEST_NO = 10146
REAL_VEHTWT_KG = 1719.0
REAL_CLSSPD_KMH = 57.09
REAL_N_CURVES = 634
REAL_SIGNAL_FILES = (1, 2, 3, 13, 14, 15, 19, 47, 48, 49, 93, 96)
REAL_NO_STATUS_CURVES = (45, 46, 91, 92)  # belts "not installed": status NO, no file
REAL_FAILED_CURVE = 96
REAL_FAILED_SAMPLES, REAL_FAILED_END_S = 1170, 0.0669
REAL_SAMPLES, REAL_T0_S, REAL_T_END_S = 3500, -0.0500, 0.2999
REAL_FIRST_VALUES_001 = (0.141039, 0.091667, -0.056449)  # reference sect. 4 byte dump
#: NHTSA's HIC15 results (OCCUPANT records): seat -> (HIC, T1 [ms], T2 [ms]).
REAL_HIC = {"01": (140.0, 77.7, 92.7), "02": (335.0, 67.8, 82.8)}
#: Head channels: seat -> curves X, Y, Z (primary HDCG, reference / README).
REAL_HEAD_CURVES = {"01": (1, 2, 3), "02": (47, 48, 49)}
#: Tolerances: HIC and its window are printed rounded (HIC to 1, T1/T2 to 0.1 ms); filter and
#: integration-rule details of NHTSA's software are not documented.  1.5 % / 0.3 ms (3 samples
#: at 10 kHz) cover rounding plus those details.
HIC_RTOL, WINDOW_TOL_MS = 0.015, 0.3
HIC15_WINDOW_S = 0.015
MS_PER_S = 1000.0


def _real_folder() -> Path:
    root = Path(os.environ.get("SIDECRASH_NHTSA_DATA", REPO_ROOT.parent / "shared" / "data"))
    return root / REAL_FOLDER_NAME


@pytest.fixture(scope="module")
def real_test():
    folder = _real_folder()
    if not (folder / f"v{REAL_TEST_NO}.EV5").is_file():
        pytest.skip(f"real NHTSA data not found at {folder} (set SIDECRASH_NHTSA_DATA to the "
                    "folder that holds nhtsa-v10146-frontal-subset/)")
    return nhtsa.read_test(folder)


def test_real_metadata(real_test):
    t = real_test
    assert t.test_no == REAL_TEST_NO
    assert t.format == "EV5"
    assert list(t.test.columns) == list(nhtsa.TEST_FIELDS)
    assert t.test["CLSSPD"].iloc[0] == pytest.approx(REAL_CLSSPD_KMH)
    assert t.test["TSTCFN"].iloc[0] == "VTB"
    assert int(t.test["TOTCRV"].iloc[0]) == REAL_N_CURVES
    assert t.vehicles["VEHTWT"].iloc[0] == pytest.approx(REAL_VEHTWT_KG)
    assert t.vehicles["VEHSPD"].iloc[0] == pytest.approx(REAL_CLSSPD_KMH)
    assert t.vehicles["VDI"].iloc[0] == "12FDEW2"
    assert t.vehicles.attrs["units"]["VEHTWT"] == "kg"
    assert t.instrumentation.attrs["units"]["DELT"] == "us"
    assert len(t.instrumentation) == REAL_N_CURVES
    assert set(t.instrumentation["DELT"]) == {100.0}
    assert t.barrier["BARSHP"].iloc[0] == "LCB"
    occ = t.occupants.set_index("OCCLOC")
    for seat, (hic, t1, t2) in REAL_HIC.items():
        assert occ.loc[seat, "HIC"] == hic
        assert occ.loc[seat, "T1"] == t1
        assert occ.loc[seat, "T2"] == t2
        assert occ.loc[seat, "OCCTYP"] == "H3"
    assert t.struck_vehicle_no() == 1  # VTB: single vehicle
    assert nhtsa.dummy_family(t.occupant_type("01")) == "Hybrid III"


def test_real_missing_and_flagged_channels(real_test):
    t = real_test
    missing = t.missing_channels()
    assert len(missing) == REAL_N_CURVES - len(REAL_SIGNAL_FILES)
    assert 4 in missing
    assert all(c in missing for c in REAL_NO_STATUS_CURVES)
    assert not any(c in missing for c in REAL_SIGNAL_FILES)
    usable = t.usable_channels()
    assert REAL_FAILED_CURVE not in usable
    assert set(usable) == set(REAL_SIGNAL_FILES) - {REAL_FAILED_CURVE}
    assert t.row(REAL_FAILED_CURVE)["DASTAT"] == "CF"
    with pytest.raises(InputError) as err:
        t.channel(REAL_FAILED_CURVE)
    assert "CF" in str(err.value) and "allow_flagged" in str(err.value)
    failed = t.channel(REAL_FAILED_CURVE, allow_flagged=True)
    assert failed.t_s.size == REAL_FAILED_SAMPLES
    assert failed.t_s[-1] == pytest.approx(REAL_FAILED_END_S)
    with pytest.raises(InputError) as err:  # listed, status NO, no file
        t.channel(REAL_NO_STATUS_CURVES[0])
    assert "NO" in str(err.value)
    with pytest.raises(InputError) as err:  # listed, status AM, file absent in this subset
        t.channel(4)
    assert "v10146.004" in str(err.value)


def test_real_channel_reading(real_test):
    chan = real_test.channel(1)
    assert chan.t_s.size == REAL_SAMPLES
    assert chan.t_s[0] == pytest.approx(REAL_T0_S)
    assert chan.t_s[-1] == pytest.approx(REAL_T_END_S)
    np.testing.assert_allclose(chan.values[:3], REAL_FIRST_VALUES_001)
    assert (chan.units, chan.attachment, chan.axis, chan.location) == ("G'S", "HDCG", "XL", "01")
    assert (chan.sensor_type, chan.status, chan.channel_status) == ("AC", "AM", "P")
    assert chan.name == "DRIVER HEAD X"
    assert real_test.find_channels(vehicle=1, attachment="HEAD CG", location=1,
                                   sensor_type="AC") == [1, 2, 3, 4, 5, 6]
    assert real_test.find_channels(vehicle=1, attachment="HDCG", location="01",
                                   sensor_type="AC", present_only=True) == [1, 2, 3]


def test_real_ev5_file_path_equals_folder(real_test):
    direct = nhtsa.read_test(_real_folder() / f"v{REAL_TEST_NO}.EV5")
    assert direct.test_no == real_test.test_no
    assert direct.missing_channels() == real_test.missing_channels()


@pytest.mark.parametrize("seat", sorted(REAL_HIC))
def test_real_hic15_reproduces_nhtsa(real_test, seat):
    """CFC 1000 on head X, Y, Z -> resultant -> HIC15 reproduces NHTSA's OCCUPANT record."""
    if importlib.util.find_spec("sidecrash.injury") is None:
        pytest.skip("sidecrash.injury (hic) is not available yet")
    injury = importlib.import_module("sidecrash.injury")
    # The helper must use the primary head channels listed for this seat.
    for axis, curve in zip(nhtsa.HEAD_AXES, REAL_HEAD_CURVES[seat]):
        assert real_test.pick_channel(vehicle=1, attachment="HDCG", axis=axis, location=seat,
                                      units=nhtsa.G_UNITS) == curve
    t_s, a_g = nhtsa.head_resultant_g(real_test, seat, cfc=1000)
    result = injury.hic(t_s, a_g, window_s=HIC15_WINDOW_S)
    hic, t1_ms, t2_ms = REAL_HIC[seat]
    assert result.value == pytest.approx(hic, rel=HIC_RTOL)
    assert result.t1_s * MS_PER_S == pytest.approx(t1_ms, abs=WINDOW_TOL_MS)
    assert result.t2_s * MS_PER_S == pytest.approx(t2_ms, abs=WINDOW_TOL_MS)


# =============================================================================================
# SYNTHETIC EV5 side-impact test
# =============================================================================================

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


def _haversine(t, center, width, amplitude):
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
    rib = {name: -_haversine(t, RIB_CENTER_S, RIB_WIDTH_S, mm)
           for name, mm in RIB_COMPRESSION_MM.items()}
    rib["RBLL"] = rib["RBLL"] + _haversine(t, RIB_REBOUND_CENTER_S, RIB_WIDTH_S, RIB_REBOUND_MM)
    sill = _half_sine(t, SILL_START_S, SILL_DUR_S, SILL_G)
    return [
        (1, STRUCK, "AC", DRIVER, "HDCG", "XL", "G'S", "AM", "P", "DRIVER HEAD X",
         _haversine(t, HEAD_CENTER_S, HEAD_WIDTH_S, HEAD_X_G)),
        (2, STRUCK, "AC", DRIVER, "HDCG", "YL", "G'S", "AM", "P", "DRIVER HEAD Y",
         _haversine(t, HEAD_CENTER_S, HEAD_WIDTH_S, HEAD_Y_G)),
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
         _haversine(t, HEAD_CENTER_S, HEAD_WIDTH_S, 999.0)),
        # Head angular velocity at the same attachment: must not enter the acceleration.
        (13, STRUCK, "AV", DRIVER, "HDCG", "XL", "DPS", "AM", "P", "DRIVER HEAD AV X",
         _haversine(t, HEAD_CENTER_S, HEAD_WIDTH_S, 2000.0)),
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
             _record(test, nhtsa.TEST_FIELDS), "----- VEHICLE -----"]
    lines += [_record(v, nhtsa.VEHICLE_FIELDS) for v in vehicles]
    lines += ["----- BARRIER -----", "----- OCCUPANT -----",
              _record(occupant, nhtsa.OCCUPANT_FIELDS), "----- RESTRAINT -----",
              "----- INSTRUMENTATION -----"]
    t = _synthetic_time()
    for (curve, veh, sentyp, senloc, senatt, axis, yunits, dastat, chstat, name,
         values) in curves:
        row = {"VEHNO": veh, "CURNO": curve, "SENTYP": sentyp, "SENLOC": senloc,
               "SENATT": senatt, "AXIS": axis, "XUNITS": "SEC", "YUNITS": yunits,
               "PREFIL": 2800, "INSMAN": "SYNTHETIC", "INIVEL": 0.0, "NFP": SYNTH_NFP,
               "NLP": SYNTH_NLP, "DELT": SYNTH_DELT_US, "DASTAT": dastat, "CHSTAT": chstat,
               "INSCOM": name}
        lines.append(_record(row, nhtsa.INSTRUMENTATION_FIELDS))
        if values is not None:
            text = "".join(f"{ti:.6f}\t{vi:.6f}\n" for ti, vi in zip(t, values))
            (folder / f"v{SYNTH_TEST_NO}.{curve:03d}").write_text(text)
    lines.append("----- END -----")
    ev5 = folder / f"v{SYNTH_TEST_NO}.EV5"
    ev5.write_text("\n".join(lines) + "\n")
    return ev5


@pytest.fixture()
def synth(tmp_path):
    ev5 = write_synthetic_ev5(tmp_path / "SYNTHETIC_v99001")
    return ev5


def test_synthetic_metadata_and_struck_vehicle(synth):
    t = nhtsa.read_test(synth.parent)
    assert t.test_no == SYNTH_TEST_NO
    assert t.test["TSTCFN"].iloc[0] == "VTV"
    assert list(t.vehicles["VEHNO"]) == [BULLET, STRUCK]
    assert t.vehicles["VEHTWT"].tolist() == [1500.0, 1400.0]
    assert t.struck_vehicle_no() == STRUCK
    assert nhtsa.is_es2re(t.occupant_type(DRIVER))
    assert nhtsa.dummy_family(t.occupant_type(DRIVER)) == "ES-2re"
    assert t.missing_channels() == [11]
    assert 10 not in t.usable_channels() and 11 not in t.usable_channels()
    # Same result through the EV5 file path.
    assert nhtsa.read_test(synth).curve_numbers == t.curve_numbers


def test_struck_vehicle_ambiguous_two_vehicle_configuration(tmp_path):
    t = nhtsa.read_test(write_synthetic_ev5(tmp_path / "SYNTHETIC", tstcfn="XXX"))
    with pytest.raises(InputError) as err:
        t.struck_vehicle_no()
    assert "TSTCFN" in str(err.value)
    t_itv = nhtsa.read_test(write_synthetic_ev5(tmp_path / "SYNTHETIC_ITV", tstcfn="ITV"))
    assert t_itv.struck_vehicle_no() == STRUCK


def test_find_channels_side_impact(synth):
    t = nhtsa.read_test(synth)
    assert t.find_channels(vehicle=STRUCK, axis="YG", location="NA") == [7, 8]
    assert t.find_channels(vehicle=STRUCK, axis="YG", include_flagged=True) == [7, 8, 10, 11]
    assert t.find_channels(vehicle=STRUCK, attachment="SILL - LEFT FRONT") == [7]
    assert t.find_channels(vehicle=STRUCK, attachment="DSLF") == [7]
    assert t.find_channels(vehicle=BULLET, attachment="VEHICLE CG", axis="XG") == [9]
    assert t.find_channels(attachment="RBLM", location=1) == [5]
    assert t.find_channels(vehicle=STRUCK, axis="YG", include_flagged=True,
                           present_only=True) == [7, 8, 10]


def test_flagged_channels_refused_unless_allowed(synth):
    t = nhtsa.read_test(synth)
    with pytest.raises(InputError) as err:
        t.channel(10)
    assert "CF" in str(err.value) and "channel failed" in str(err.value)
    assert t.channel(10, allow_flagged=True).status == "CF"
    with pytest.raises(InputError) as err:
        t.channel(11)
    assert "'NO'" in str(err.value)
    with pytest.raises(InputError) as err:
        t.channel(11, allow_flagged=True)
    assert "v99001.011" in str(err.value)
    with pytest.raises(InputError):
        t.channel(99)


def test_head_resultant_uses_primary_acceleration_channels(synth):
    t = nhtsa.read_test(synth)
    t_s, a_g = nhtsa.head_resultant_g(t, DRIVER)
    assert t_s.size == SYNTH_N
    assert a_g.max() == pytest.approx(HEAD_RESULTANT_G, rel=PEAK_RTOL)
    assert t_s[int(np.argmax(a_g))] == pytest.approx(HEAD_CENTER_S, abs=SYNTH_DELT_US * US)


def test_rib_deflection_sign_handling(synth):
    t = nhtsa.read_test(synth)
    deepest = max(RIB_COMPRESSION_MM.values())
    # Compression is negative in the data: the answer is the deepest compression (42 mm), not
    # the larger positive rebound (45 mm) and not |min| of a single rib.
    assert nhtsa.rib_deflection_mm(t, DRIVER) == pytest.approx(deepest, rel=PEAK_RTOL)
    assert nhtsa.rib_deflection_mm(t, DRIVER, side="left") == pytest.approx(deepest,
                                                                             rel=PEAK_RTOL)
    # With the opposite convention the rebound is read as compression.
    assert nhtsa.rib_deflection_mm(t, DRIVER, compression_sign=+1) == pytest.approx(
        RIB_REBOUND_MM, rel=PEAK_RTOL)
    with pytest.raises(InputError):
        nhtsa.rib_deflection_mm(t, DRIVER, side="right")
    with pytest.raises(InputError):
        nhtsa.rib_deflection_mm(t, "02")
    with pytest.raises(InputError):
        nhtsa.rib_deflection_mm(t, DRIVER, compression_sign=0)


def test_sill_delta_v_of_struck_vehicle(synth):
    t = nhtsa.read_test(synth)
    sill = t.channel(t.find_channels(vehicle=STRUCK, attachment="DSLF", axis="YG")[0])
    a = cfc_filter(sill.t_s, sill.values * G_ACCEL_m_s2,
                   DEFAULT_CFC["vehicle_acceleration_delta_v"])
    expected = 2.0 * SILL_G * G_ACCEL_m_s2 * SILL_DUR_S / math.pi
    assert delta_v(sill.t_s, a) == pytest.approx(expected, rel=DV_RTOL)


@pytest.mark.parametrize(
    "code, expected",
    [("ER", True), ("E2", True), ("ES2RE", True), ("ES-2re", True),
     ("EUROSID 2 (ES-2RE) SIDE IMPACT DUMMY", True), ("H3", False), ("SD", False),
     ("ES", False), ("SID-IIS SIDE IMPACT DUMMY", False)],
)
def test_es2re_code_mapping(code, expected):
    assert nhtsa.is_es2re(code) is expected


def test_generic_eurosid_code_only_on_request():
    assert nhtsa.is_es2re("ES", accept_generic_eurosid=True)
    assert nhtsa.dummy_family("ES") == "EuroSID (generation not stated)"
    assert nhtsa.dummy_family("SID-IIS SIDE IMPACT DUMMY") == "SID-IIs"


# -- bad EV5 / signal input: one InputError naming file, line and field ----------------------


def _lines(path: Path) -> list[str]:
    return path.read_text().split("\n")


def _line_no(path: Path, startswith: str) -> int:
    return next(i for i, line in enumerate(_lines(path), 1) if line.startswith(startswith))


def _rewrite_line(path: Path, line_no: int, new: str | None) -> None:
    lines = _lines(path)
    if new is None:
        del lines[line_no - 1]
    else:
        lines[line_no - 1] = new
    path.write_text("\n".join(lines))


def _signal(ev5: Path, curve: int) -> Path:
    return ev5.parent / f"v{SYNTH_TEST_NO}.{curve:03d}"


def _channel_error(ev5: Path, curve: int) -> str:
    t = nhtsa.read_test(ev5)
    with pytest.raises(InputError) as err:
        t.channel(curve)
    return str(err.value)


def _read_error(path: Path) -> str:
    with pytest.raises(InputError) as err:
        nhtsa.read_test(path)
    return str(err.value)


BAD_LINE = 17


def test_signal_non_numeric_value(synth):
    path = _signal(synth, 7)
    _rewrite_line(path, BAD_LINE, "-0.008400\tabc")
    message = _channel_error(synth, 7)
    assert f"{path}:{BAD_LINE}: value" in message and "'abc'" in message


def test_signal_wrong_number_of_columns(synth):
    path = _signal(synth, 7)
    _rewrite_line(path, BAD_LINE, "-0.008400\t0.0\t1.0")
    message = _channel_error(synth, 7)
    assert f"{path}:{BAD_LINE}: columns" in message and "3 column" in message


def test_signal_fewer_lines_than_nlp_minus_nfp_plus_one(synth):
    path = _signal(synth, 5)
    kept = 1000
    path.write_text("\n".join(_lines(path)[:kept]) + "\n")
    message = _channel_error(synth, 5)
    assert f"{path}:{kept + 1}: line count" in message
    assert f"{SYNTH_N} lines" in message and "NLP - NFP + 1" in message


def test_signal_comma_delimiter(synth):
    path = _signal(synth, 4)
    path.write_text(path.read_text().replace("\t", ","))
    message = _channel_error(synth, 4)
    assert f"{path}:1: columns" in message and "wrong delimiter" in message


def test_signal_time_column_disagrees_with_delt(synth):
    line = _line_no(synth, f"{STRUCK}|7|")
    _rewrite_line(synth, line, _lines(synth)[line - 1].replace(
        f"|{SYNTH_DELT_US}|AM|", f"|{2 * SYNTH_DELT_US}|AM|"))
    message = _channel_error(synth, 7)
    assert f"{_signal(synth, 7)}:1: time" in message


def test_signal_non_finite_value(synth):
    path = _signal(synth, 8)
    _rewrite_line(path, BAD_LINE, "-0.008400\tnan")
    assert f"{path}:{BAD_LINE}: value" in _channel_error(synth, 8)


def test_ev5_missing_instrumentation_section(synth):
    lines = _lines(synth)
    start = lines.index("----- INSTRUMENTATION -----")
    end = lines.index("----- END -----")
    synth.write_text("\n".join(lines[:start] + lines[end:]))
    message = _read_error(synth)
    assert str(synth) in message and "INSTRUMENTATION" in message and "section" in message


def test_ev5_missing_end_marker(synth):
    _rewrite_line(synth, _line_no(synth, "----- END -----"), None)
    message = _read_error(synth)
    assert str(synth) in message and "END" in message


def test_ev5_comma_delimiter(synth):
    line = _line_no(synth, f"{STRUCK}|5|")
    _rewrite_line(synth, line, _lines(synth)[line - 1].replace("|", ","))
    message = _read_error(synth)
    assert f"{synth}:{line}: INSTRUMENTATION record" in message
    assert "wrong delimiter" in message


def test_ev5_non_numeric_nfp(synth):
    line = _line_no(synth, f"{STRUCK}|5|")
    _rewrite_line(synth, line, _lines(synth)[line - 1].replace(f"|{SYNTH_NFP}|", "|-1O0|"))
    message = _read_error(synth)
    assert f"{synth}:{line}: INSTRUMENTATION.NFP" in message and "'-1O0'" in message


def test_ev5_wrong_field_count(synth):
    line = _line_no(synth, "V5|")
    _rewrite_line(synth, line, _lines(synth)[line - 1] + "|EXTRA|FIELD")
    message = _read_error(synth)
    assert f"{synth}:{line}: TEST record" in message and "20 fields" in message


def test_ev5_duplicate_curve(synth):
    line = _line_no(synth, f"{STRUCK}|5|")
    _rewrite_line(synth, line, _lines(synth)[line - 1].replace(f"{STRUCK}|5|", f"{STRUCK}|4|"))
    message = _read_error(synth)
    assert f"{synth}:{line}: INSTRUMENTATION.CURNO" in message


def test_ev5_record_before_first_section(synth):
    lines = _lines(synth)
    synth.write_text("\n".join(["stray text"] + lines))
    assert f"{synth}:1: record" in _read_error(synth)


def test_crlf_line_ends_are_accepted(synth):
    """The original NHTSA files may use CRLF line ends (reference sect. 1.2)."""
    for path in (synth, _signal(synth, 7)):
        path.write_bytes(path.read_bytes().replace(b"\n", b"\r\n"))
    chan = nhtsa.read_test(synth).channel(7)
    assert chan.values.size == SYNTH_N
    with pytest.raises(ValueError):  # cached arrays are read-only
        chan.values[0] = 1.0


def test_canonical_attachment():
    assert nhtsa.canonical_attachment("head cg") == "HDCG"
    assert nhtsa.canonical_attachment("RIB \u2013 LEFT UPPER") == "RBLU"
    assert nhtsa.canonical_attachment("rbll") == "RBLL"


def test_folder_without_test_files(tmp_path):
    assert "no .EV5 or .uds file" in _read_error(tmp_path)


# =============================================================================================
# SYNTHETIC UDS-1992 files
# =============================================================================================

UDS_TEST_NO = 99002
UDS_NFP, UDS_NLP, UDS_DEL_S = -10, 289, 1.0e-4  # 300 points: 125 + 125 + 50
UDS_N = UDS_NLP - UDS_NFP + 1
UDS_CLSSPD_KMH, UDS_STRUCK_KG, UDS_BULLET_KG = 50.0, 1400.0, 1368.0
#: Textbook VAX F-floating encodings (bytes in file order): 1.0 = word 0x4080, 0.5 = 0x4000,
#: -2.0 = 0xC100 (sign, excess-128 exponent, 0.1f mantissa).
VAX_KNOWN = {1.0: bytes([0x80, 0x40, 0, 0]), 0.5: bytes([0x00, 0x40, 0, 0]),
             -2.0: bytes([0x00, 0xC1, 0, 0])}


def _vax_bytes(values) -> bytes:
    """Encode float32 values as VAX F-floating: IEEE bits + 2 in the exponent, words swapped."""
    ieee = np.asarray(values, dtype="<f4").view("<u4").astype(np.uint64)
    exponent_step = 1 << 23
    vax = np.where(ieee & 0x7FFFFFFF, ieee + 2 * exponent_step, 0).astype("<u4")
    b = vax.view(np.uint8).reshape(-1, 4)
    return b[:, [2, 3, 0, 1]].tobytes()


def test_vax_encoder_matches_textbook_values():
    for value, raw in VAX_KNOWN.items():
        assert _vax_bytes([value]) == raw


def _put(record: bytearray, offset: int, kind: str, value, order: str, numform: str):
    if kind == "c":
        text = str(value).encode("latin-1")
        record[offset:offset + len(text)] = text
    elif kind == "i":
        record[offset:offset + 4] = struct.pack(order + "i", int(value))
    elif numform == "VAX":
        record[offset:offset + 4] = _vax_bytes([value])
    else:
        record[offset:offset + 4] = struct.pack(order + "f", float(value))


def write_synthetic_uds(path: Path, values, *, numform: str = "IEEE", int_order: str | None = None,
                        curno: int = 1, senatt: str = "RIB - LEFT MIDDLE", axis: str = "YL",
                        ytyp: str = "DISPLACEMENT", yunits: str = "MILLIMETERS",
                        status: str = "AS MEASURED", x_values=None, cmp2: bool = True) -> Path:
    """Write a SYNTHETIC single-channel UDS-1992 file with the reference's byte offsets."""
    order = {"IEEE": "<", "SUN": ">", "VAX": "<"}[numform] if int_order is None else int_order
    float_order = {"IEEE": "<", "SUN": ">", "VAX": "<"}[numform]

    def rec(tag: str) -> bytearray:
        r = bytearray(b" " * UDS_RECORD)
        r[:len(tag)] = tag.encode()
        return r

    def put_i(r, offset, v):
        r[offset:offset + 4] = struct.pack(order + "i", int(v))

    def put_f(r, offset, v):
        _put(r, offset, "f", v, float_order, numform)

    def put_c(r, offset, v):
        _put(r, offset, "c", v, order, numform)

    header = rec("UDS-1992")
    put_i(header, 12, 1)
    put_c(header, 16, "X-Y" if x_values is not None else "Y")
    put_c(header, 26, numform)
    put_c(header, 31, "MET")
    put_c(header, 34, "SYNTHETIC")
    put_i(header, 49, UDS_TEST_NO)
    put_c(header, 65, "SYNTHETIC UDS FIXTURE - NOT REAL NHTSA DATA")
    put_c(header, 170, "ITV")
    put_i(header, 173, 270)
    put_f(header, 177, UDS_CLSSPD_KMH)
    put_i(header, 181, STRUCK)
    put_c(header, 217, "SYNTHETIC")
    put_i(header, 257, 2000)
    put_f(header, 290, UDS_STRUCK_KG)
    put_f(header, 294, 0.0)
    put_c(header, 298, "ES2RE")
    records = [header]
    if cmp2:
        second = rec("CMP-2 HDR")
        put_i(second, 12, BULLET)
        put_c(second, 48, "SYNTHETIC MDB")
        put_f(second, 121, UDS_BULLET_KG)
        put_f(second, 125, UDS_CLSSPD_KMH)
        records.append(second)
    curve = rec("CURVE HDR")
    put_i(curve, 12, 1)
    put_c(curve, 16, "X-Y" if x_values is not None else "Y")
    put_i(curve, 26, curno)
    put_c(curve, 30, f"SYN{curno:03d}")
    put_c(curve, 42, senatt)
    put_c(curve, 72, DRIVER)
    put_c(curve, 86, axis)
    put_c(curve, 88, ytyp)
    put_c(curve, 108, yunits)
    put_c(curve, 128, "TIME")
    put_c(curve, 148, "SECONDS")
    put_c(curve, 168, status)
    put_c(curve, 208, f"SYNTHETIC CURVE {curno}")
    put_i(curve, 278, UDS_NFP)
    put_i(curve, 282, UDS_NLP)
    put_f(curve, 286, UDS_DEL_S)
    put_f(curve, 294, 2800.0)
    records.append(curve)
    blocks = [("Y DATA", values)] + ([("X DATA", x_values)] if x_values is not None else [])
    for tag, data in blocks:
        data = np.asarray(data, dtype=np.float32)
        for start in range(0, data.size, UDS_VALUES):
            chunk = np.zeros(UDS_VALUES, dtype=np.float32)
            part = data[start:start + UDS_VALUES]
            chunk[:part.size] = part
            r = rec(tag)
            if numform == "VAX":
                r[12:] = _vax_bytes(chunk)
            else:
                r[12:] = chunk.astype(float_order + "f4").tobytes()
            records.append(r)
    path.write_bytes(b"".join(bytes(r) for r in records))
    return path


def _uds_time() -> np.ndarray:
    return np.arange(UDS_NFP, UDS_NLP + 1) * UDS_DEL_S


def _uds_rib(mm: float) -> np.ndarray:
    return (-_haversine(_uds_time(), 0.012, 0.020, mm)).astype(np.float32)


@pytest.mark.parametrize("numform", ["IEEE", "SUN", "VAX"])
def test_uds_read_each_number_format(tmp_path, numform):
    values = _uds_rib(RIB_COMPRESSION_MM["RBLM"])
    path = write_synthetic_uds(tmp_path / f"SYNTHETIC_v{UDS_TEST_NO}_{numform}.uds", values,
                               numform=numform)
    t = nhtsa.read_test(path)
    assert t.test_no == UDS_TEST_NO
    assert t.format == "UDS-1992"
    assert t.test["TSTCFN"].iloc[0] == "ITV"
    assert t.test["CLSSPD"].iloc[0] == pytest.approx(UDS_CLSSPD_KMH)
    assert t.struck_vehicle_no() == STRUCK
    vehicles = t.vehicles.set_index("VEHNO")
    assert vehicles.loc[STRUCK, "VEHTWT"] == pytest.approx(UDS_STRUCK_KG)
    assert vehicles.loc[BULLET, "VEHTWT"] == pytest.approx(UDS_BULLET_KG)
    assert nhtsa.is_es2re(t.occupant_type(DRIVER))
    row = t.row(1)
    assert (row["SENATT"], row["AXIS"], row["SENLOC"], row["DASTAT"]) == ("RBLM", "YL",
                                                                          DRIVER, "AM")
    assert row["DELT"] == pytest.approx(UDS_DEL_S / US, rel=1e-6)
    chan = t.channel(1)
    np.testing.assert_array_equal(chan.values, values.astype(float))
    np.testing.assert_allclose(chan.t_s, _uds_time(), rtol=0, atol=1e-9)
    assert t.missing_channels() == []


def test_uds_x_y_channel(tmp_path):
    values = _uds_rib(RIB_COMPRESSION_MM["RBLU"])
    x = _uds_time().astype(np.float32)
    t = nhtsa.read_test(write_synthetic_uds(tmp_path / "SYNTHETIC_xy.uds", values,
                                            x_values=x, numform="SUN"))
    chan = t.channel(1)
    np.testing.assert_array_equal(chan.t_s, x.astype(float))
    np.testing.assert_array_equal(chan.values, values.astype(float))


def test_uds_folder_of_rib_channels(tmp_path):
    folder = tmp_path / "SYNTHETIC_uds_folder"
    folder.mkdir()
    for curno, (att, desc) in enumerate([("RBLU", "RIB - LEFT UPPER"),
                                         ("RBLM", "RIB - LEFT MIDDLE"),
                                         ("RBLL", "RIB - LEFT LOWER")], start=1):
        write_synthetic_uds(folder / f"v{UDS_TEST_NO}_{curno:03d}aa0.uds",
                            _uds_rib(RIB_COMPRESSION_MM[att]), curno=curno, senatt=desc,
                            numform="SUN" if curno % 2 else "IEEE")
    t = nhtsa.read_test(folder)
    assert t.curve_numbers == [1, 2, 3]
    assert t.find_channels(attachment="RIB - LEFT LOWER") == [3]
    assert nhtsa.rib_deflection_mm(t, DRIVER) == pytest.approx(RIB_COMPRESSION_MM["RBLM"],
                                                               rel=PEAK_RTOL)


def _uds_error(path: Path) -> str:
    with pytest.raises(InputError) as err:
        nhtsa.read_test(path)
    return str(err.value)


def test_uds_size_not_multiple_of_512(tmp_path):
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", _uds_rib(10.0))
    path.write_bytes(path.read_bytes() + b"\0")
    message = _uds_error(path)
    assert str(path) in message and "file size" in message and "512" in message


def test_uds_wrong_byte_order_detected_from_nchan(tmp_path):
    # NUMFORM says IEEE (little-endian) but every integer is big-endian.
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", _uds_rib(10.0), numform="IEEE",
                               int_order=">")
    message = _uds_error(path)
    assert f"{path}: record 0 (byte 12): NCHAN" in message and "byte order" in message


def test_uds_wrong_byte_order_detected_from_nfp_nlp(tmp_path):
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", _uds_rib(10.0), numform="IEEE")
    raw = bytearray(path.read_bytes())
    curve_start = 2 * UDS_RECORD  # header, CMP-2 HDR, CURVE HDR
    for offset in (278, 282):
        at = curve_start + offset
        raw[at:at + 4] = raw[at:at + 4][::-1]
    path.write_bytes(bytes(raw))
    message = _uds_error(path)
    assert f"{path}: record 2 (byte {curve_start + 278}): NFP" in message
    assert "byte order" in message


def test_uds_truncated_file(tmp_path):
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", _uds_rib(10.0))
    path.write_bytes(path.read_bytes()[:-UDS_RECORD])
    message = _uds_error(path)
    assert str(path) in message and "truncated" in message and "record 5" in message


def test_uds_wrong_file_version(tmp_path):
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", _uds_rib(10.0))
    raw = bytearray(path.read_bytes())
    raw[:8] = b"UDS-1991"
    path.write_bytes(bytes(raw))
    assert "record 0 (byte 0): FILEVER" in _uds_error(path)


def test_uds_bad_data_record_tag(tmp_path):
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", _uds_rib(10.0))
    raw = bytearray(path.read_bytes())
    fourth = 4 * UDS_RECORD  # second Y DATA record
    raw[fourth:fourth + 12] = b"Z DATA      "
    path.write_bytes(bytes(raw))
    t = nhtsa.read_test(path)
    with pytest.raises(InputError) as err:
        t.channel(1)
    assert f"record 4 (byte {fourth}): TAG" in str(err.value) and "Z DATA" in str(err.value)


def test_uds_non_finite_data_value(tmp_path):
    values = _uds_rib(10.0)
    values[130] = np.nan  # record 4 (second Y DATA), value 5 of that record
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", values)
    t = nhtsa.read_test(path)
    with pytest.raises(InputError) as err:
        t.channel(1)
    byte = 4 * UDS_RECORD + 12 + 5 * 4
    assert f"record 4 (byte {byte})" in str(err.value)


def test_read_test_needs_a_path():
    with pytest.raises(InputError) as exc:
        nhtsa.read_test(5)
    assert "path" in str(exc.value)
