"""Mirror symmetry: a right-side impact is the left-side one reflected about the struck car's axis."""
from __future__ import annotations

import numpy as np
import pytest

import sidecrash
from sidecrash.units import KMH_TO_M_S


def test_mirror_symmetry():
    left = sidecrash.simulate(impact__side="left", occupant__enabled=False)
    right = sidecrash.simulate(impact__side="right", occupant__enabled=False)
    tl, tr = left.timeseries, right.timeseries
    v_scale = 48 * KMH_TO_M_S
    for col in ("x_A_m", "x_B_m", "vx_A_m_s", "vx_B_m_s"):
        np.testing.assert_allclose(tl[col], tr[col], atol=1e-9 * v_scale * 10)
    for col in ("y_A_m", "y_B_m", "vy_A_m_s", "vy_B_m_s", "psi_B_rad", "omega_B_rad_s"):
        np.testing.assert_allclose(tl[col], -tr[col], atol=1e-9 * v_scale * 10)
    for key in ("E_SI_kJ", "W_DA_kJ", "W_DB_kJ", "E_KB_END_kJ", "W_FB_kJ", "t_END_s", "max_crush_B_m"):
        assert left.summary[key] == pytest.approx(right.summary[key], rel=1e-9, abs=1e-12)
