"""Tests of :mod:`sidecrash.crashtest.uds`.

Inputs: the REAL NHTSA download of test 10146 (``$SIDECRASH_NHTSA_DATA``, default
``<repo>/../shared/data``; skipped with a reason when absent) and SYNTHETIC tests written into
``tmp_path`` (:mod:`ev5_synthetic`, :mod:`uds_synthetic`, :mod:`side_test_synthetic`; NOT NHTSA data).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sidecrash import crashtest
from sidecrash.crashtest import channels, model, uds
from sidecrash.errors import InputError

from ev5_synthetic import BULLET, DRIVER, PEAK_RTOL, RIB_COMPRESSION_MM, STRUCK, US
from uds_synthetic import (UDS_BULLET_KG, UDS_CLSSPD_KMH, UDS_DEL_S, UDS_RECORD, UDS_STRUCK_KG, UDS_TEST_NO,
                           VAX_KNOWN, uds_rib, uds_time, vax_bytes, write_synthetic_uds)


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


def test_uds_layout_matches_reference_offsets():
    for name, offset in UDS_HEADER_OFFSETS.items():
        assert uds.UDS_HEADER_LAYOUT[name][0] == offset, name
    for name, offset in UDS_CURVE_OFFSETS.items():
        assert uds.UDS_CURVE_LAYOUT[name][0] == offset, name
    for name, offset in UDS_CMP2_OFFSETS.items():
        assert uds.UDS_CMP2_LAYOUT[name][0] == offset, name



def test_vax_encoder_matches_textbook_values():
    for value, raw in VAX_KNOWN.items():
        assert vax_bytes([value]) == raw

@pytest.mark.parametrize("numform", ["IEEE", "SUN", "VAX"])
def test_uds_read_each_number_format(tmp_path, numform):
    values = uds_rib(RIB_COMPRESSION_MM["RBLM"])
    path = write_synthetic_uds(tmp_path / f"SYNTHETIC_v{UDS_TEST_NO}_{numform}.uds", values,
                               numform=numform)
    t = crashtest.read_test(path)
    assert t.test_no == UDS_TEST_NO
    assert t.format == "UDS-1992"
    assert t.test["TSTCFN"].iloc[0] == "ITV"
    assert t.test["CLSSPD"].iloc[0] == pytest.approx(UDS_CLSSPD_KMH)
    assert t.struck_vehicle_no() == STRUCK
    vehicles = t.vehicles.set_index("VEHNO")
    assert vehicles.loc[STRUCK, "VEHTWT"] == pytest.approx(UDS_STRUCK_KG)
    assert vehicles.loc[BULLET, "VEHTWT"] == pytest.approx(UDS_BULLET_KG)
    assert model.is_es2re(t.occupant_type(DRIVER))
    row = t.row(1)
    assert (row["SENATT"], row["AXIS"], row["SENLOC"], row["DASTAT"]) == ("RBLM", "YL",
                                                                          DRIVER, "AM")
    assert row["DELT"] == pytest.approx(UDS_DEL_S / US, rel=1e-6)
    chan = t.channel(1)
    np.testing.assert_array_equal(chan.values, values.astype(float))
    np.testing.assert_allclose(chan.t_s, uds_time(), rtol=0, atol=1e-9)
    assert t.missing_channels() == []


def test_uds_x_y_channel(tmp_path):
    values = uds_rib(RIB_COMPRESSION_MM["RBLU"])
    x = uds_time().astype(np.float32)
    t = crashtest.read_test(write_synthetic_uds(tmp_path / "SYNTHETIC_xy.uds", values,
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
                            uds_rib(RIB_COMPRESSION_MM[att]), curno=curno, senatt=desc,
                            numform="SUN" if curno % 2 else "IEEE")
    t = crashtest.read_test(folder)
    assert t.curve_numbers == [1, 2, 3]
    assert t.find_channels(attachment="RIB - LEFT LOWER") == [3]
    assert channels.rib_deflection_mm(t, DRIVER) == pytest.approx(RIB_COMPRESSION_MM["RBLM"],
                                                               rel=PEAK_RTOL)


def _uds_error(path: Path) -> str:
    with pytest.raises(InputError) as err:
        crashtest.read_test(path)
    return str(err.value)


def test_uds_size_not_multiple_of_512(tmp_path):
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", uds_rib(10.0))
    path.write_bytes(path.read_bytes() + b"\0")
    message = _uds_error(path)
    assert str(path) in message and "file size" in message and "512" in message


def test_uds_wrong_byte_order_detected_from_nchan(tmp_path):
    # NUMFORM says IEEE (little-endian) but every integer is big-endian.
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", uds_rib(10.0), numform="IEEE",
                               int_order=">")
    message = _uds_error(path)
    assert f"{path}: record 0 (byte 12): NCHAN" in message and "byte order" in message


def test_uds_wrong_byte_order_detected_from_nfp_nlp(tmp_path):
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", uds_rib(10.0), numform="IEEE")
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
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", uds_rib(10.0))
    path.write_bytes(path.read_bytes()[:-UDS_RECORD])
    message = _uds_error(path)
    assert str(path) in message and "truncated" in message and "record 5" in message


def test_uds_wrong_file_version(tmp_path):
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", uds_rib(10.0))
    raw = bytearray(path.read_bytes())
    raw[:8] = b"UDS-1991"
    path.write_bytes(bytes(raw))
    assert "record 0 (byte 0): FILEVER" in _uds_error(path)


def test_uds_bad_data_record_tag(tmp_path):
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", uds_rib(10.0))
    raw = bytearray(path.read_bytes())
    fourth = 4 * UDS_RECORD  # second Y DATA record
    raw[fourth:fourth + 12] = b"Z DATA      "
    path.write_bytes(bytes(raw))
    t = crashtest.read_test(path)
    with pytest.raises(InputError) as err:
        t.channel(1)
    assert f"record 4 (byte {fourth}): TAG" in str(err.value) and "Z DATA" in str(err.value)


def test_uds_non_finite_data_value(tmp_path):
    values = uds_rib(10.0)
    values[130] = np.nan  # record 4 (second Y DATA), value 5 of that record
    path = write_synthetic_uds(tmp_path / "SYNTHETIC.uds", values)
    t = crashtest.read_test(path)
    with pytest.raises(InputError) as err:
        t.channel(1)
    byte = 4 * UDS_RECORD + 12 + 5 * 4
    assert f"record 4 (byte {byte})" in str(err.value)
