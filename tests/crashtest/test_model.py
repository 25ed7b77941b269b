"""Tests of :mod:`sidecrash.crashtest.model`.

Inputs: the REAL NHTSA download of test 10146 (``$SIDECRASH_NHTSA_DATA``, default
``<repo>/../shared/data``; skipped with a reason when absent) and SYNTHETIC tests written into
``tmp_path`` (:mod:`ev5_synthetic`, :mod:`uds_synthetic`, :mod:`side_test_synthetic`; NOT NHTSA data).
"""
from __future__ import annotations


import pytest

from sidecrash import crashtest
from sidecrash.crashtest import model
from sidecrash.errors import InputError

from ev5_synthetic import BULLET, DRIVER, STRUCK, SYNTH_TEST_NO, write_synthetic_ev5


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
    assert len(model.TEST_FIELDS) == N_TEST_FIELDS
    assert len(model.VEHICLE_FIELDS) == N_VEHICLE_FIELDS
    assert len(model.OCCUPANT_FIELDS) == N_OCCUPANT_FIELDS
    assert len(model.INSTRUMENTATION_FIELDS) == N_INSTRUMENTATION_FIELDS
    lists = {"TEST": model.TEST_FIELDS, "VEHICLE": model.VEHICLE_FIELDS,
             "OCCUPANT": model.OCCUPANT_FIELDS, "INSTRUMENTATION": model.INSTRUMENTATION_FIELDS}
    for section, positions in REFERENCE_POSITIONS.items():
        for name, index in positions.items():
            assert lists[section].index(name) == index, (section, name)



def test_synthetic_metadata_and_struck_vehicle(synth):
    t = crashtest.read_test(synth.parent)
    assert t.test_no == SYNTH_TEST_NO
    assert t.test["TSTCFN"].iloc[0] == "VTV"
    assert list(t.vehicles["VEHNO"]) == [BULLET, STRUCK]
    assert t.vehicles["VEHTWT"].tolist() == [1500.0, 1400.0]
    assert t.struck_vehicle_no() == STRUCK
    assert model.is_es2re(t.occupant_type(DRIVER))
    assert model.dummy_family(t.occupant_type(DRIVER)) == "ES-2re"
    assert t.missing_channels() == [11]
    assert 10 not in t.usable_channels() and 11 not in t.usable_channels()
    # Same result through the EV5 file path.
    assert crashtest.read_test(synth).curve_numbers == t.curve_numbers


def test_struck_vehicle_ambiguous_two_vehicle_configuration(tmp_path):
    t = crashtest.read_test(write_synthetic_ev5(tmp_path / "SYNTHETIC", tstcfn="XXX"))
    with pytest.raises(InputError) as err:
        t.struck_vehicle_no()
    assert "TSTCFN" in str(err.value)
    t_itv = crashtest.read_test(write_synthetic_ev5(tmp_path / "SYNTHETIC_ITV", tstcfn="ITV"))
    assert t_itv.struck_vehicle_no() == STRUCK


def test_find_channels_side_impact(synth):
    t = crashtest.read_test(synth)
    assert t.find_channels(vehicle=STRUCK, axis="YG", location="NA") == [7, 8]
    assert t.find_channels(vehicle=STRUCK, axis="YG", include_flagged=True) == [7, 8, 10, 11]
    assert t.find_channels(vehicle=STRUCK, attachment="SILL - LEFT FRONT") == [7]
    assert t.find_channels(vehicle=STRUCK, attachment="DSLF") == [7]
    assert t.find_channels(vehicle=BULLET, attachment="VEHICLE CG", axis="XG") == [9]
    assert t.find_channels(attachment="RBLM", location=1) == [5]
    assert t.find_channels(vehicle=STRUCK, axis="YG", include_flagged=True,
                           present_only=True) == [7, 8, 10]


def test_flagged_channels_refused_unless_allowed(synth):
    t = crashtest.read_test(synth)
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

@pytest.mark.parametrize(
    "code, expected",
    [("ER", True), ("E2", True), ("ES2RE", True), ("ES-2re", True),
     ("EUROSID 2 (ES-2RE) SIDE IMPACT DUMMY", True), ("H3", False), ("SD", False),
     ("ES", False), ("SID-IIS SIDE IMPACT DUMMY", False)],
)
def test_es2re_code_mapping(code, expected):
    assert model.is_es2re(code) is expected


def test_generic_eurosid_code_only_on_request():
    assert model.is_es2re("ES", accept_generic_eurosid=True)
    assert model.dummy_family("ES") == "EuroSID (generation not stated)"
    assert model.dummy_family("SID-IIS SIDE IMPACT DUMMY") == "SID-IIs"


def test_canonical_attachment():
    assert model.canonical_attachment("head cg") == "HDCG"
    assert model.canonical_attachment("RIB \u2013 LEFT UPPER") == "RBLU"
    assert model.canonical_attachment("rbll") == "RBLL"

