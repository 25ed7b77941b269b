"""Physical constants and unit conversions used throughout :mod:`sidecrash`.

SI units are used inside the code; these are the only places where conversion factors live.
"""
from __future__ import annotations

#: Standard acceleration of gravity [m/s^2] (CGPM 1901; ISO 80000-3).
G_ACCEL_m_s2 = 9.80665

#: One kilometre per hour in metres per second [m/s per km/h].
KMH_TO_M_S = 1000.0 / 3600.0

#: Joules per kilojoule [J/kJ].
J_PER_KJ = 1000.0

#: Metres per millimetre [m/mm].
M_PER_MM = 1.0e-3


def kmh_to_m_s(v_kmh: float) -> float:
    """Convert a speed [km/h] to [m/s]."""
    return v_kmh * KMH_TO_M_S


def m_s_to_kmh(v_m_s: float) -> float:
    """Convert a speed [m/s] to [km/h]."""
    return v_m_s / KMH_TO_M_S
