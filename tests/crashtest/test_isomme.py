"""Tests of sidecrash.crashtest.isomme: the ISO-MME reader gives the EV5 reader's test model.

One SYNTHETIC side test (:mod:`nhtsa_synthetic`, test 99146, not NHTSA data) is written in the
EV5 ASCII X-Y layout and in the ISO-MME layout (``.mme``, ``Channel/.chn``, ``Channel/.NNN``)
with the same numbers; both are read and compared channel by channel, then bad ISO-MME files
must give one error naming the file and line.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from sidecrash import crashtest
from sidecrash.crashtest import isomme, metrics, model
from sidecrash.errors import InputError
from sidecrash.units import G_ACCEL_m_s2

import nhtsa_synthetic as syn

#: Instrumentation fields both layouts must agree on.
SHARED_FIELDS = ("VEHNO", "CURNO", "SENTYP", "SENLOC", "SENATT", "AXIS", "YUNITS", "NFP", "NLP",
                 "DELT", "DASTAT", "CHSTAT", "INSCOM")


@pytest.fixture()
def both(tmp_path):
    """The same SYNTHETIC test read from its EV5 and its ISO-MME folder."""
    syn.write_ev5(tmp_path / "SYNTHETIC_ev5")
    syn.write_mme(tmp_path / "SYNTHETIC_iso")
    return crashtest.read_test(tmp_path / "SYNTHETIC_ev5"), crashtest.read_test(tmp_path / "SYNTHETIC_iso")


def test_same_channels_as_the_ev5_reader(both):
    ev5, iso = both
    assert (ev5.format, iso.format) == ("EV5", "ISO-MME")
    assert iso.test_no == ev5.test_no == syn.TEST_NO
    assert iso.curve_numbers == ev5.curve_numbers
    for number in ev5.curve_numbers:
        a, b = ev5.channel(number), iso.channel(number)
        assert (b.name, b.units, b.attachment, b.axis, b.location, b.vehicle_no) == \
            (a.name, a.units, a.attachment, a.axis, a.location, a.vehicle_no)
        np.testing.assert_array_equal(b.t_s, a.t_s)
        np.testing.assert_array_equal(b.values, a.values)
        assert {k: b.info[k] for k in SHARED_FIELDS} == {k: a.info[k] for k in SHARED_FIELDS}
    assert iso.missing_channels() == ev5.missing_channels() == []


def test_same_test_vehicles_and_occupant(both):
    ev5, iso = both
    assert iso.test["TSTCFN"].iloc[0] == ev5.test["TSTCFN"].iloc[0] == "ITV"
    assert iso.test["TITLE"].iloc[0] == ev5.test["TITLE"].iloc[0]
    assert iso.struck_vehicle_no() == ev5.struck_vehicle_no() == syn.STRUCK
    columns = ["VEHNO", "VEHTWT", "VEHSPD"]
    np.testing.assert_allclose(iso.vehicles[columns].to_numpy(float),
                               ev5.vehicles[columns].to_numpy(float))
    assert iso.occupant_type("01") == ev5.occupant_type("01") == "ER"
    assert model.is_es2re(iso.occupant_type("01"))
    assert any(line.startswith("Title : SYNTHETIC") for line in iso.comments)


def test_same_side_impact_metrics(both):
    ev5, iso = both
    a, b = metrics.metrics_from_test(ev5), metrics.metrics_from_test(iso)
    for key in ("delta_v_B_kmh", "t_END_s", "HIC36", "rib_deflection_mm", "P_joint_AIS3",
                "struck_mass_kg"):
        assert b[key] == pytest.approx(a[key], rel=1e-12), key
    assert math.isfinite(b["HIC36"]) and b["rib_deflection_mm"] > 0


def test_mme_file_path_and_folder_give_the_same_test(tmp_path):
    mme = syn.write_mme(tmp_path / "SYNTHETIC_iso")
    by_file, by_folder = isomme.read_mme(mme), crashtest.read_test(mme.parent)
    assert by_file.source == by_folder.source == str(mme)
    assert crashtest.read_test(mme).format == isomme.FORMAT


def test_si_units_are_converted_to_the_nhtsa_units(tmp_path):
    # Curve 1 (head X) written in m/s**2, curve 4 (upper rib) in m.
    folder = tmp_path / "SYNTHETIC_si"
    syn.write_mme(folder, unit_overrides={1: "m/s**2", 4: "m"},
                  scale={1: G_ACCEL_m_s2, 4: 1.0e-3})
    syn.write_ev5(tmp_path / "SYNTHETIC_ev5")
    iso, ev5 = crashtest.read_test(folder), crashtest.read_test(tmp_path / "SYNTHETIC_ev5")
    for number, units in ((1, "G'S"), (4, "MM")):
        chan = iso.channel(number)
        assert chan.units == units
        np.testing.assert_allclose(chan.values, ev5.channel(number).values, rtol=1e-7,
                                   atol=1e-6)
    assert iso.row(1)["ISO_UNIT"] == "m/s**2"


@pytest.mark.parametrize("code, expected", [
    ("21HEAD0000ERACX0", {"VEHNO": 2, "SENLOC": "01", "SENATT": "HDCG", "AXIS": "XL",
                          "SENTYP": "AC"}),
    ("23RIBSRILOERDSYC", {"VEHNO": 2, "SENLOC": "02", "SENATT": "RBRL", "AXIS": "YL",
                          "SENTYP": "DS"}),
    ("20SILBRIRE00ACY0", {"VEHNO": 2, "SENLOC": "NA", "SENATT": "DSRR", "AXIS": "YG"}),
    ("M0VEHCCG0000ACR0", {"VEHNO": 1, "SENATT": "VECG", "AXIS": "RS"}),
    ("B0FBAR0000000FOX0", None),  # 17 characters: refused
    ("B0FBAR000000FOX0", {"VEHNO": 0, "SENATT": "FBAR0000", "SENTYP": "LC", "AXIS": "XG"}),
    ("T0SEAT000000AC00", {"VEHNO": isomme.NOT_A_VEHICLE, "AXIS": "NA"}),
])
def test_channel_code_mapping(code, expected):
    if expected is None:
        with pytest.raises(InputError, match="16 letters or digits"):
            isomme.parse_code(code)
        return
    fields = isomme.nhtsa_fields(isomme.parse_code(code))
    assert {k: fields[k] for k in expected} == expected


# =============================================================================================
# Bad ISO-MME folders: one error naming file and line
# =============================================================================================


def _channel_file(folder: Path, number: int) -> Path:
    return folder / "Channel" / f"{syn.TEST_NO}.{number:03d}"


def _replace(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))


def _error(call) -> str:
    with pytest.raises(InputError) as info:
        call()
    message = str(info.value)
    assert "\n" not in message
    return message


@pytest.fixture()
def mme(tmp_path) -> Path:
    return syn.write_mme(tmp_path / "SYNTHETIC_iso")


def test_missing_channel_file_is_listed_as_missing(mme):
    _channel_file(mme.parent, 5).unlink()
    test = crashtest.read_test(mme)
    assert test.missing_channels() == [5]
    assert test.row(5)["DASTAT"] == "NO"
    assert "NO" in _error(lambda: test.channel(5))


def test_filtered_channel_is_not_primary(mme):
    # Curve 1 relabelled CFC 1000 (filter class A): computed, so an unfiltered one is preferred.
    _replace(mme.parent / "Channel" / f"{syn.TEST_NO}.chn", "21HEAD0000ERACX0", "21HEAD0000ERACXA")
    _replace(_channel_file(mme.parent, 1), "21HEAD0000ERACX0", "21HEAD0000ERACXA")
    row = crashtest.read_test(mme).row(1)
    assert (row["DASTAT"], row["CHSTAT"]) == ("CM", "")


def test_channel_code_differs_from_the_list(mme):
    _replace(_channel_file(mme.parent, 2), "21HEAD0000ERACY0", "21HEAD0000ERACZ0")
    message = _error(lambda: crashtest.read_test(mme))
    assert f"{syn.TEST_NO}.002:" in message and "Channel code" in message


def test_truncated_channel_file(mme):
    path = _channel_file(mme.parent, 3)
    lines = path.read_text().splitlines()
    path.write_text("\n".join(lines[:-10]) + "\n")
    test = crashtest.read_test(mme)
    message = _error(lambda: test.channel(3))
    assert "values" in message and f"{syn.NLP - syn.NFP + 1} values" in message


def test_novalue_sample(mme):
    path = _channel_file(mme.parent, 4)
    lines = path.read_text().splitlines()
    lines[-5] = "NOVALUE"
    path.write_text("\n".join(lines) + "\n")
    message = _error(lambda: crashtest.read_test(mme).channel(4))
    assert f"{syn.TEST_NO}.004:{len(lines) - 4}: value" in message and "NOVALUE" in message


def test_explicit_time_channel_is_refused(mme):
    _replace(_channel_file(mme.parent, 1), "implicit", "explicit")
    assert "explicit time channels are not read" in _error(lambda: crashtest.read_test(mme))


def test_time_base_off_the_sampling_grid(mme):
    _replace(_channel_file(mme.parent, 1), "-0.010000", "-0.010040")
    assert "whole number of sampling intervals" in _error(lambda: crashtest.read_test(mme))


def test_channel_count_mismatch(mme):
    chn = mme.parent / "Channel" / f"{syn.TEST_NO}.chn"
    _replace(chn, "Number of channels          :10", "Number of channels          :11")
    message = _error(lambda: crashtest.read_test(mme))
    assert f"{syn.TEST_NO}.chn:2: Number of channels" in message


def test_bad_code_in_the_channel_list(mme):
    _replace(mme.parent / "Channel" / f"{syn.TEST_NO}.chn", "21HEAD0000ERACX0", "21HEAD")
    assert "ISO TS 13499 channel code" in _error(lambda: crashtest.read_test(mme))


def test_missing_channel_folder(mme):
    channel = mme.parent / "Channel"
    for path in channel.iterdir():
        path.unlink()
    channel.rmdir()
    assert "Channel folder" in _error(lambda: crashtest.read_test(mme))


def test_malformed_header_line(mme):
    _replace(mme, "Title", "Title without a colon\nTitle")
    assert f"{mme}:6: got 'Title without a colon'" in _error(lambda: crashtest.read_test(mme))


def test_header_longer_than_one_read_block(both, tmp_path, monkeypatch):
    monkeypatch.setattr(isomme, "_HEAD_BYTES", 64)  # headers span many blocks
    ev5, _ = both
    iso = crashtest.read_test(tmp_path / "SYNTHETIC_iso")
    assert iso.row(7)["INSCOM"] == ev5.row(7)["INSCOM"] == "STRUCK CG Y"
    np.testing.assert_array_equal(iso.channel(7).values, ev5.channel(7).values)


def test_experiment_command_on_an_mme_folder(mme, capsys):
    from sidecrash import cli

    assert cli.main(["experiment", str(mme.parent)]) == 0
    out = capsys.readouterr().out
    assert re.search(r"^HIC36\s+\d", out, re.MULTILINE)
    # No lateral acceleration of the struck car left (CG and sill listed, files missing).
    for number in (7, 9):
        _channel_file(mme.parent, number).unlink()
    assert cli.main(["experiment", str(mme.parent)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert "struck-car lateral acceleration" in err and "DASTAT NO, no file" in err
