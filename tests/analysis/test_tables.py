"""Result tables read back as inputs (sidecrash.analysis.tables): one schema from the column tuple."""
from __future__ import annotations

import pandas as pd
import pytest

from sidecrash.analysis import riskfit
from sidecrash.analysis.tables import check_table, read_csv_table
from sidecrash.errors import InputError


def test_missing_column_names_the_table_its_columns_and_the_lacking_one():
    with pytest.raises(InputError) as info:
        check_table(pd.DataFrame({"status": ["ok"]}), "a study table", ("status", "E_SI_kJ"), "simulations")
    assert info.value.field == "simulations.columns" and info.value.value == ["status"]
    assert "(no column E_SI_kJ)" in info.value.allowed


def test_empty_coefficient_table_is_refused(tmp_path):
    path = tmp_path / "c.csv"
    path.write_text(",".join(riskfit.COEFFICIENT_COLUMNS) + "\n")
    with pytest.raises(InputError) as info:
        riskfit.read_coefficients(path)
    assert info.value.field == f"{path}: rows" and "at least 1 fitted curve(s)" in info.value.allowed


def test_missing_file_says_how_to_make_it(tmp_path):
    with pytest.raises(InputError) as info:
        read_csv_table(tmp_path / "none.csv", "a table", ("a",), field="--table", missing="run make first")
    assert (info.value.field, info.value.allowed) == ("--table", "run make first")
