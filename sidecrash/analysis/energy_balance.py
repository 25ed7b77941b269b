"""Crash tests against the model at the same side impact energy: the paper's Table 5.

For every crash test of the experiments table (:mod:`sidecrash.crashtest.experiments`) the test's
energy balance (eq. 2: E_SI = E_KB* + W_DB) is set beside the model's at the same E_SI,
interpolated over the study's scenarios of the test's struck-car mass class
(``results/energy_balance_comparison.csv``). Energies in kJ, masses in kg.
"""
from __future__ import annotations

import logging
import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..atomic import atomic_write_csv
from ..columns import (E_KB0_kJ, E_KB_END_kJ, E_KB_STAR_kJ, E_SI_kJ, ERROR_COLUMN, NOTES_COLUMN, W_DA_kJ, W_DAB_kJ,
                       W_DB_kJ, is_ok, ok_rows)
from ..study.grid import STRUCK_MASS_COLUMN
from ..studyconfig import check_section, section_defaults

__all__ = ["ENERGY_BALANCE_COLUMNS", "ENERGY_BALANCE_METHOD", "DEFAULT_MASS_CLASS_TOLERANCE_kg",
           "energy_balance_comparison", "write_energy_balance_comparison"]

log = logging.getLogger(__name__)

#: Default largest difference between a test's struck mass and its class [kg] (the workflow
#: schema's ``experiments.mass_class_tolerance_kg``).
DEFAULT_MASS_CLASS_TOLERANCE_kg: float = section_defaults("experiments")["mass_class_tolerance_kg"]

#: Columns of the energy-balance comparison, in order.
ENERGY_BALANCE_COLUMNS = (
    "experiment", "source", STRUCK_MASS_COLUMN, E_SI_kJ, E_KB_STAR_kJ, W_DB_kJ, W_DA_kJ, W_DAB_kJ,
    "model_struck_mass_kg", "model_n_scenarios", "model_E_SI_min_kJ", "model_E_SI_max_kJ",
    "model_E_KB_star_kJ", "model_W_DB_kJ", "model_W_DA_kJ", "model_W_DAB_kJ",
    "diff_E_KB_star_kJ", "diff_W_DB_kJ", "diff_W_DAB_kJ", "method", NOTES_COLUMN,
)

#: How the model's values are found (the ``method`` column).
ENERGY_BALANCE_METHOD = (
    "model values linearly interpolated in E_SI between the study's successful scenarios of the "
    "struck-car mass class (the study's struck mass nearest to the test's, within "
    "experiments.mass_class_tolerance_kg), sorted by E_SI, scenarios of equal E_SI averaged; no "
    "extrapolation; the other grid axes (striking mass and speed, offset, angle, friction) are not matched"
)


def energy_balance_comparison(simulations: pd.DataFrame, experiments: pd.DataFrame,
                              mass_class_tolerance_kg: float = DEFAULT_MASS_CLASS_TOLERANCE_kg) -> pd.DataFrame:
    """The paper's Table 5: each crash test's energy balance beside the model's at the same E_SI.

    For every test: the test's E_SI, E_KB*(t_END) =
    E_KB_END - E_KB0 (E_KB0 = 0 when not given, noted), W_DB and, where the test gives W_DA_kJ,
    W_DA and W_DAB = W_DA + W_DB; and the model's E_KB*, W_DB, W_DA and W_DAB at that E_SI,
    interpolated as :data:`ENERGY_BALANCE_METHOD` says. ``diff_*`` are model minus test [kJ].

    Parameters
    ----------
    simulations : pandas.DataFrame
        The study table (``status``, ``struck_mass_kg``, ``E_SI_kJ``, ``E_KB0_kJ``,
        ``E_KB_END_kJ``, ``W_DB_kJ``, ``W_DA_kJ``).
    experiments : pandas.DataFrame
        From :func:`sidecrash.crashtest.experiments_table`.
    mass_class_tolerance_kg : float
        Largest difference between a test's struck mass and the study's struck mass of its
        class [kg]; a test without a struck mass takes the study's only struck mass.

    Returns
    -------
    pandas.DataFrame
        :data:`ENERGY_BALANCE_COLUMNS`, one row per test (energies in kJ, masses in kg); model
        columns NaN with a note where no class or E_SI range covers the test; a test that could
        not be derived (``status`` failed) is a row of NaN whose note gives the error.
    """
    check_section(mass_class_tolerance_kg, "experiments", "mass_class_tolerance_kg")
    tolerance = float(mass_class_tolerance_kg)
    classes = {}
    for mass, rows in ok_rows(simulations).groupby(STRUCK_MASS_COLUMN, sort=True):
        e_kb = (rows[E_KB_END_kJ] - rows[E_KB0_kJ]).to_numpy(dtype=float)
        table = pd.DataFrame({"E_SI": rows[E_SI_kJ].to_numpy(dtype=float), "E_KB": e_kb,
                              "W_DB": rows[W_DB_kJ].to_numpy(dtype=float), "W_DA": rows[W_DA_kJ].to_numpy(dtype=float)})
        table = table.loc[np.isfinite(table.to_numpy()).all(axis=1)].groupby("E_SI", sort=True).mean().reset_index()
        if not table.empty:
            classes[float(mass)] = table
    masses = np.array(sorted(classes), dtype=float)
    records = []
    nan = float("nan")
    for test in experiments.to_dict(orient="records"):
        if not is_ok(test):
            record = {column: nan for column in ENERGY_BALANCE_COLUMNS}
            record.update(experiment=int(test["experiment"]), source=str(test.get("source", "")), model_n_scenarios=0,
                          method=ENERGY_BALANCE_METHOD, notes=f"test not derived: {test.get(ERROR_COLUMN)}")
            records.append(record)
            continue
        e_si = float(test.get(E_SI_kJ, nan))
        notes = []
        e_kb0 = float(test.get(E_KB0_kJ, nan))
        if not math.isfinite(e_kb0):
            notes.append("E_KB0_kJ not given: struck car taken at rest")
            e_kb0 = 0.0
        e_kb = float(test.get(E_KB_END_kJ, nan)) - e_kb0
        w_db = float(test.get(W_DB_kJ, nan))
        w_da = float(test.get(W_DA_kJ, nan)) if W_DA_kJ in test else nan
        mass = float(test.get(STRUCK_MASS_COLUMN, nan))
        record = {"experiment": int(test["experiment"]), "source": str(test.get("source", "")), STRUCK_MASS_COLUMN: mass,
                  E_SI_kJ: e_si, E_KB_STAR_kJ: e_kb, W_DB_kJ: w_db, W_DA_kJ: w_da, W_DAB_kJ: w_da + w_db,
                  "model_struck_mass_kg": nan, "model_n_scenarios": 0, "model_E_SI_min_kJ": nan, "model_E_SI_max_kJ": nan,
                  "model_E_KB_star_kJ": nan, "model_W_DB_kJ": nan, "model_W_DA_kJ": nan, "model_W_DAB_kJ": nan,
                  "method": ENERGY_BALANCE_METHOD}
        chosen = None
        if masses.size == 0:
            notes.append("no successful study scenario")
        elif math.isfinite(mass):
            nearest = float(masses[np.argmin(np.abs(masses - mass))])
            if abs(nearest - mass) <= tolerance:
                chosen = nearest
            else:
                notes.append(f"struck mass {mass:g} kg is more than {tolerance:g} kg from the study's struck masses "
                             + ", ".join(f"{m:g}" for m in masses) + " kg: no mass class")
        elif masses.size == 1:
            chosen = float(masses[0])
            notes.append(f"struck mass not given: the study's {chosen:g} kg taken")
        else:
            notes.append("struck mass not given and the study has several: no mass class")
        if chosen is not None:
            table = classes[chosen]
            lo, hi = float(table["E_SI"].iloc[0]), float(table["E_SI"].iloc[-1])
            record.update(model_struck_mass_kg=chosen, model_n_scenarios=int(len(table)), model_E_SI_min_kJ=lo,
                          model_E_SI_max_kJ=hi)
            if not math.isfinite(e_si):
                notes.append("no E_SI for this test: no model values")
            elif not lo <= e_si <= hi:
                notes.append(f"E_SI {e_si:.4g} kJ outside the study's {lo:.4g}-{hi:.4g} kJ for struck mass "
                             f"{chosen:g} kg: not extrapolated")
            else:
                values = {key: float(np.interp(e_si, table["E_SI"], table[key])) for key in ("E_KB", "W_DB", "W_DA")}
                record.update(model_E_KB_star_kJ=values["E_KB"], model_W_DB_kJ=values["W_DB"],
                              model_W_DA_kJ=values["W_DA"], model_W_DAB_kJ=values["W_DA"] + values["W_DB"])
        record["diff_E_KB_star_kJ"] = record["model_E_KB_star_kJ"] - e_kb
        record["diff_W_DB_kJ"] = record["model_W_DB_kJ"] - w_db
        record["diff_W_DAB_kJ"] = record["model_W_DAB_kJ"] - record[W_DAB_kJ]
        if not math.isfinite(w_da):
            notes.append("W_DA not given by the test: W_DAB not compared")
        record[NOTES_COLUMN] = "; ".join(notes)
        records.append(record)
    frame = pd.DataFrame.from_records(records, columns=list(ENERGY_BALANCE_COLUMNS))
    frame = frame.astype({"experiment": "int64", "model_n_scenarios": "int64", "source": str, "method": str, NOTES_COLUMN: str})
    numeric = [c for c in ENERGY_BALANCE_COLUMNS if c not in ("experiment", "model_n_scenarios", "source", "method", NOTES_COLUMN)]
    frame[numeric] = frame[numeric].astype("float64")
    return frame


def write_energy_balance_comparison(simulations_path: str | Path, experiments_path: str | Path,
                                    mass_class_tolerance_kg: float, output: str | Path) -> pd.DataFrame:
    """Compute :func:`energy_balance_comparison` from the study files and write it as CSV (atomic)."""
    frame = energy_balance_comparison(pd.read_parquet(simulations_path), pd.read_parquet(experiments_path),
                                      mass_class_tolerance_kg)
    log.info("%d tests compared, %d with model values", len(frame), int(np.isfinite(frame["model_E_KB_star_kJ"]).sum()))
    atomic_write_csv(output, frame)
    return frame
