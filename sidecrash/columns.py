"""The results' vocabulary: column names, their units and the status values.

Every table that sidecrash writes (the per-collision summary, the study's gathered
``simulations.parquet``, the crash-test metrics, the fits) names its columns with these
constants, and every reader (the fits, the plots, the report) imports them from here, so a
column is spelled once.  A column's unit is part of its name (``E_SI_kJ``, ``t_END_s``,
``rib_deflection_mm``); :func:`unit_of` reads it back.

See ``docs/glossary.md`` for the symbols behind the names.
"""
from __future__ import annotations

import re
from typing import Any

import pandas as pd

__all__ = [
    "ID_COLUMN", "CHUNK_COLUMN", "SCENARIO_COLUMN", "STATUS_COLUMN", "ERROR_COLUMN", "NOTES_COLUMN",
    "STATUS_OK", "STATUS_FAILED",
    "E_SI_kJ", "E_SI_EQ23_kJ", "E_KB0_kJ", "E_KB_END_kJ", "E_KB_STAR_kJ", "W_DA_kJ", "W_DB_kJ", "W_DAB_kJ",
    "IMPACT_ENERGY_kJ", "UNIT_SUFFIXES", "unit_of", "ok_rows",
]

# ---------------------------------------------------------------------------------------------
# Row identity and status
# ---------------------------------------------------------------------------------------------

#: Scenario id (12 hex digits of the SHA-256 of the canonical scenario JSON).
ID_COLUMN = "scenario_id"

#: Index of the study chunk a row was simulated in.
CHUNK_COLUMN = "chunk"

#: The scenario's canonical JSON (re-simulate a row with ``Scenario.from_dict``).
SCENARIO_COLUMN = "scenario_json"

#: Status of a row (a simulation, a crash test, a fit) and the message of a failed one.
STATUS_COLUMN, ERROR_COLUMN = "status", "error"

#: Status of a row that succeeded and of one that failed.
STATUS_OK, STATUS_FAILED = "ok", "failed"

#: Free-text notes on how a row's values were found.
NOTES_COLUMN = "notes"

# ---------------------------------------------------------------------------------------------
# Energy balance (paper sect. 2.5, eqs. 2 and 20-23) [kJ]
# ---------------------------------------------------------------------------------------------

#: Side impact energy E_SI (eq. 2) and the same from the balance of eq. 23 [kJ].
E_SI_kJ, E_SI_EQ23_kJ = "E_SI_kJ", "E_SI_eq23_kJ"

#: Struck car's kinetic energy at t = 0 and at t_END, and its change E_KB* [kJ].
E_KB0_kJ, E_KB_END_kJ, E_KB_STAR_kJ = "E_KB0_kJ", "E_KB_END_kJ", "E_KB_star_kJ"

#: Deformation work of the striking car, of the struck car and of both at t_END [kJ].
W_DA_kJ, W_DB_kJ, W_DAB_kJ = "W_DA_kJ", "W_DB_kJ", "W_DAB_kJ"

#: Striking car's kinetic energy at impact, m_A v_A^2 / 2 (the grid's energy axis) [kJ].
IMPACT_ENERGY_kJ = "impact_energy_kJ"

# ---------------------------------------------------------------------------------------------
# Units from names
# ---------------------------------------------------------------------------------------------

#: Name suffix -> unit, longest suffix first where two share an ending.
UNIT_SUFFIXES: dict[str, str] = {
    "_kJ": "kJ", "_J": "J", "_kN": "kN", "_N": "N", "_kmh": "km/h", "_m_s2": "m/s^2", "_m_s": "m/s",
    "_rad_s2": "rad/s^2", "_rad_s": "rad/s", "_mm": "mm", "_m": "m", "_kg_m2": "kg m^2", "_kg": "kg",
    "_deg": "deg", "_rad": "rad", "_ms": "ms", "_s": "s", "_g": "g",
    "_N_per_m": "N/m", "_N_s_per_m": "N s/m", "_s_per_m": "s/m",
}

_SUFFIX_RE = re.compile("(" + "|".join(re.escape(s) for s in sorted(UNIT_SUFFIXES, key=len, reverse=True)) + ")$")


def unit_of(column: str) -> str | None:
    """The unit of a column, read from its name's suffix (``"W_DB_B3_kJ"`` -> ``"kJ"``), or
    ``None`` for a dimensionless or text column (``"restitution"``, ``"status"``)."""
    match = _SUFFIX_RE.search(column)
    return UNIT_SUFFIXES[match.group(1)] if match else None


def ok_rows(frame: pd.DataFrame) -> pd.DataFrame:
    """The rows of ``frame`` whose status is :data:`STATUS_OK` (all rows of a table that has
    no status column, such as one simulation's summary)."""
    if STATUS_COLUMN not in frame.columns:
        return frame
    return frame.loc[frame[STATUS_COLUMN] == STATUS_OK]


def is_ok(row: Any) -> bool:
    """Whether one row (a mapping or a pandas Series) has status :data:`STATUS_OK`."""
    return row.get(STATUS_COLUMN, STATUS_OK) == STATUS_OK
