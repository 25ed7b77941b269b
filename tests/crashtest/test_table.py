"""Tests of :mod:`sidecrash.crashtest.table`.

Inputs: SYNTHETIC metrics tables written into ``tmp_path`` (made-up numbers, not published results).
"""
from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from sidecrash.crashtest import table
from sidecrash.errors import InputError


# =============================================================================================
# metrics_table
# =============================================================================================

GOOD_CSV = """\
# SYNTHETIC table for tests: the numbers are made up, not published results
source,test_no,E_SI_kJ,delta_v_B_kmh,HIC36,rib_deflection_mm,P_torso_AIS3,W_DB_B3_kJ
SYNTHETIC row 1,99101,110.0,30.0,250,30.5,0.4,20.0
SYNTHETIC row 2,,150.0,,,,,
"""


def write_file(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def test_metrics_table_csv(tmp_path):
    frame = table.metrics_table(write_file(tmp_path, "ok.csv", GOOD_CSV))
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
    path = write_file(tmp_path, "bad.csv", f"# comment line\n{header}\n{row}\n")
    with pytest.raises(InputError) as err:
        table.metrics_table(path)
    message = str(err.value)
    assert f"{path}{where}" in message
    assert hint in message


def test_metrics_table_yaml(tmp_path):
    rows = [{"source": "SYNTHETIC A", "E_SI_kJ": 120.0, "HIC36": 300},
            {"source": "SYNTHETIC B", "E_SI_kJ": 140.0, "rib_deflection_mm": 33.0}]
    frame = table.metrics_table(write_file(tmp_path, "ok.yaml", yaml.safe_dump(rows)))
    assert frame["E_SI_kJ"].tolist() == [120.0, 140.0]
    assert math.isnan(frame["rib_deflection_mm"].iloc[0])
    wrapped = table.metrics_table(write_file(tmp_path, "wrapped.yml",
                                              yaml.safe_dump({"metrics": rows})))
    assert len(wrapped) == 2
    bad = write_file(tmp_path, "bad.yaml", "- source: SYNTHETIC A\n  E_SI_kJ: 120\n"
                                       "- source: SYNTHETIC B\n  E_SI_kJ: lots\n")
    with pytest.raises(InputError) as err:
        table.metrics_table(bad)
    assert f"{bad}:4: column 'E_SI_kJ'" in str(err.value)
    unit = write_file(tmp_path, "unit.yaml", "- source: SYNTHETIC A\n  rib_deflection_in: 1.2\n")
    with pytest.raises(InputError) as err:
        table.metrics_table(unit)
    assert f"{unit}:2: column 'rib_deflection_in'" in str(err.value)
    assert "rib_deflection_mm" in str(err.value)
    nosource = write_file(tmp_path, "nosource.yaml", "- E_SI_kJ: 120\n")
    with pytest.raises(InputError) as err:
        table.metrics_table(nosource)
    assert f"{nosource}:1: column 'source'" in str(err.value)
    with pytest.raises(InputError):
        table.metrics_table(write_file(tmp_path, "table.txt", "source\nx\n"))




def test_row_schema_agrees_with_metric_columns():
    """The row schema is generated from METRIC_COLUMNS/TEXT_COLUMNS: same names, ranges, units."""
    from sidecrash.crashtest.metrics import METRIC_COLUMNS, TEXT_COLUMNS

    schema = table.row_schema()
    props = schema["properties"]
    assert set(props) == {*METRIC_COLUMNS, *TEXT_COLUMNS}
    for name, col in METRIC_COLUMNS.items():
        assert props[name].get("minimum") == col.minimum
        assert props[name].get("maximum") == col.maximum
        if col.unit:
            assert f"[{col.unit}]" in props[name]["x-allowed"]
    assert schema["required"] == ["source"]
