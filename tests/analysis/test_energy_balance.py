"""The paper's Table 5 (sidecrash.analysis.energy_balance): crash tests beside the model at the same E_SI."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from sidecrash.analysis.energy_balance import energy_balance_comparison


def test_table_5_interpolates_between_scenarios_of_the_class():
    sims = pd.DataFrame({"status": "ok", "struck_mass_kg": 1500.0, "E_SI_kJ": [50.0, 100.0, 100.0, 200.0],
                         "E_KB0_kJ": 0.0, "E_KB_END_kJ": [30.0, 40.0, 50.0, 60.0], "W_DB_kJ": [20.0, 60.0, 50.0, 140.0],
                         "W_DA_kJ": [5.0, 10.0, 12.0, 20.0]})
    tests = pd.DataFrame({"experiment": [0, 1], "status": "ok", "source": "SYNTHETIC", "struck_mass_kg": [1500.0, np.nan],
                          "E_SI_kJ": [75.0, 150.0], "E_KB0_kJ": 0.0, "E_KB_END_kJ": [30.0, 60.0], "W_DB_kJ": [45.0, 90.0],
                          "W_DA_kJ": [8.0, np.nan]})
    table = energy_balance_comparison(sims, tests)
    # equal E_SI averaged (100 kJ: E_KB* 45, W_DB 55, W_DA 11), then linear in E_SI
    assert table["model_E_KB_star_kJ"].tolist() == pytest.approx([37.5, 52.5])
    assert table["model_W_DB_kJ"].tolist() == pytest.approx([37.5, 97.5])
    assert table["model_W_DAB_kJ"].tolist() == pytest.approx([37.5 + 8.0, 97.5 + 15.5])
    assert table["W_DAB_kJ"].iloc[0] == 53.0 and table["diff_W_DAB_kJ"].iloc[0] == pytest.approx(45.5 - 53.0)
    assert "struck mass not given" in table["notes"].iloc[1]
    # a test that could not be derived is listed with its error
    failed = pd.DataFrame({"experiment": [0], "status": "failed", "error": "InputError: no lateral acceleration",
                           "source": "nhtsa v1", "E_SI_kJ": np.nan})
    row = energy_balance_comparison(sims, pd.concat([failed, tests.assign(experiment=[1, 2])])).iloc[0]
    assert row["notes"] == "test not derived: InputError: no lateral acceleration" and math.isnan(row["E_SI_kJ"])
