"""The results' vocabulary (sidecrash.columns): units read from names, status filtering."""
from __future__ import annotations

import pandas as pd
import pytest

from sidecrash import columns


@pytest.mark.parametrize("name, unit", [
    ("E_SI_kJ", "kJ"), ("W_DB_B3_kJ", "kJ"), ("t_END_s", "s"), ("rib_deflection_mm", "mm"),
    ("striking_speed_kmh", "km/h"), ("struck_mass_kg", "kg"), ("angle_deg", "deg"), ("offset_m", "m"),
    ("a_torso_peak_g", "g"), ("k_door_N_per_m", "N/m"), ("door_damping_s_per_m", "s/m"),
    ("contact_force_at_end_kN", "kN"), ("restitution", None), ("status", None),
])
def test_unit_of_reads_the_suffix(name, unit):
    assert columns.unit_of(name) == unit


def test_every_named_energy_column_is_in_kJ():
    names = [columns.E_SI_kJ, columns.E_SI_EQ23_kJ, columns.E_KB0_kJ, columns.E_KB_END_kJ, columns.E_KB_STAR_kJ,
             columns.W_DA_kJ, columns.W_DB_kJ, columns.W_DAB_kJ, columns.IMPACT_ENERGY_kJ]
    assert {columns.unit_of(n) for n in names} == {"kJ"} and len(set(names)) == len(names)


def test_ok_rows_keeps_the_successful_rows_only():
    frame = pd.DataFrame({columns.STATUS_COLUMN: [columns.STATUS_OK, columns.STATUS_FAILED, columns.STATUS_OK],
                          columns.E_SI_kJ: [10.0, float("nan"), 30.0]})
    assert columns.ok_rows(frame)[columns.E_SI_kJ].tolist() == [10.0, 30.0]
    no_status = frame.drop(columns=columns.STATUS_COLUMN)
    assert columns.ok_rows(no_status) is no_status  # one simulation's summary has no status column
    assert columns.is_ok({columns.STATUS_COLUMN: columns.STATUS_FAILED}) is False and columns.is_ok({}) is True
