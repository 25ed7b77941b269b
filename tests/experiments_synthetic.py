"""SYNTHETIC inputs of the experiments tests (NOT crash-test data): metrics tables whose risks follow eq. 27
exactly with known a, b and energies whose split E_KB* / W_DB is known; study tables (no simulation) with
E_KB* and W_DB as known functions of E_SI; experiments configurations.
"""
from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.special import expit

from sidecrash.crashtest import experiments


SYNTHETIC = "SYNTHETIC fixture of tests/test_experiments_study.py, not a crash test"

#: Known eq.-27 coefficients of the synthetic tests, per risk column: a [-], b [1/kJ].
TRUE_AB = {"P_head_AIS2": (-6.5, 0.032), "P_head_AIS3": (-8.5, 0.036), "P_head_AIS4": (-10.5, 0.041),
           "P_torso_AIS3": (-1.4, 0.021), "P_torso_AIS4": (-2.9, 0.024)}

#: Energies of the synthetic tests [kJ] (within the default fit interval 30-350 kJ).
TEST_E_SI = np.array([45.0, 60.0, 80.0, 95.0, 120.0, 150.0, 180.0, 220.0])

#: Struck-car mass of the synthetic tests [kg] and their share of E_KB* in E_SI [-].
TEST_MASS_KG, TEST_KB_SHARE = 1560.0, 0.45

#: Synthetic study: E_KB* = MODEL_KB_SHARE E_SI, W_DA = MODEL_DA_SHARE E_SI for struck mass
#: 1500 kg over 30-300 kJ; a decoy class of 1100 kg with other shares that must be ignored.
MODEL_KB_SHARE, MODEL_DA_SHARE, MODEL_MASS_KG = 0.4, 0.15, 1500.0


def synthetic_metrics_csv(path: Path, energies=TEST_E_SI, masses=None, drop=()) -> Path:
    """A SYNTHETIC table of derived metrics (CSV) whose risks follow eq. 27 exactly."""
    masses = [TEST_MASS_KG] * len(energies) if masses is None else masses
    frame = pd.DataFrame({"source": [f"{SYNTHETIC} #{k}" for k in range(len(energies))],
                          "struck_mass_kg": masses, "E_SI_kJ": energies, "E_KB0_kJ": 0.0,
                          "E_KB_END_kJ": TEST_KB_SHARE * np.asarray(energies),
                          "W_DB_kJ": (1.0 - TEST_KB_SHARE) * np.asarray(energies)})
    for column, (a, b) in TRUE_AB.items():
        frame[column] = expit(a + b * np.asarray(energies))
    frame = frame.drop(columns=list(drop))
    path.write_text(f"# {SYNTHETIC}: risks exact eq. 27 with known a, b\n" + frame.to_csv(index=False, float_format="%.17g"),
                    encoding="utf-8")
    return path


def synthetic_simulations() -> pd.DataFrame:
    """A SYNTHETIC study table (no simulation): known energy split, two struck-mass classes."""
    e_si = np.linspace(30.0, 300.0, 28)
    main = pd.DataFrame({"status": "ok", "struck_mass_kg": MODEL_MASS_KG, "E_SI_kJ": e_si, "E_KB0_kJ": 0.0,
                         "E_KB_END_kJ": MODEL_KB_SHARE * e_si, "W_DB_kJ": (1 - MODEL_KB_SHARE) * e_si,
                         "W_DA_kJ": MODEL_DA_SHARE * e_si})
    decoy = main.assign(struck_mass_kg=1100.0, E_KB_END_kJ=0.7 * e_si, W_DB_kJ=0.3 * e_si, W_DA_kJ=0.5 * e_si)
    failed = main.iloc[:1].assign(status="failed", E_SI_kJ=100.0, E_KB_END_kJ=np.nan, W_DB_kJ=np.nan, W_DA_kJ=np.nan)
    return pd.concat([main, decoy, failed], ignore_index=True)


def experiments_config(**changes):
    cfg = copy.deepcopy(experiments.DEFAULT_EXPERIMENTS)
    cfg.update(changes)
    return cfg

