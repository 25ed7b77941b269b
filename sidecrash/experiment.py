"""Side impact metrics from a crash test: NHTSA import, crush energy, tables of published results.

The simulation (:func:`sidecrash.simulate`) reports the side impact energy of the paper's eq. 2,
``E_SI = E_KB*(t_END) + W_DB(t_END)`` (E_KB* the struck car's kinetic-energy gain, W_DB the
deformation work of its side at the end of compression), the struck car's Delta-V, HIC36, the
maximum rib deflection and the ES-2re risks.  This module derives the same quantities, **under
the same column names**, from a measured crash test, so that model and experiment can be put on
one plot (the paper's Figs. 18-19, where the NHTSA tests are the dark marks).

Two inputs are supported:

* :func:`metrics_from_test`: an NHTSA download (EV5 ASCII X-Y or UDS-1992, read by
  :func:`sidecrash.nhtsa.read_test`) of a **front-to-side** test (configuration ITV, impactor
  into vehicle, or VTV, vehicle into vehicle; vehicle 1 is the bullet, vehicle 2 the struck car).
  A frontal or single-vehicle test is refused with an :class:`~sidecrash.errors.InputError`: a
  frontal test has no struck vehicle 2, and its numbers would be meaningless here.
* :func:`metrics_table`: a CSV or YAML table of already-derived metrics (e.g. published test
  results), with a required ``source`` column for the provenance of every row.

Struck-car kinematics (:func:`struck_car_kinematics`)
-----------------------------------------------------
* **Channel.**  The lateral (``YG``) acceleration [g] of the struck vehicle at its CG (``VECG``)
  is preferred, because eq. 25 uses the CG velocity.  Without it, the mean of the two sill
  accelerometers of the struck side (``DSLF``/``DSLR`` for the left side, ``DSRF``/``DSRR`` for
  the right) is used: the mean of a front and a rear point cancels the yaw contribution to
  first order when the two are about equally far from the CG.  The struck-side sill may be
  crushed locally, so a test with a CG accelerometer gives the better rigid-body velocity; pass
  ``channels=`` to choose curves yourself.  Only usable curves (DASTAT AM/CM) with a signal file
  are used; primary (CHSTAT ``P``) curves are preferred.
* **Processing.**  Each curve is filtered with SAE J211 CFC 60 (``DEFAULT_CFC
  ["vehicle_acceleration_delta_v"]``, reference ``crash-test-data-formats.md`` sect. 3.3), over
  the whole record (pre-trigger data included, so the filter start-up lies outside the event),
  then converted to m/s^2 and integrated (trapezoid) from t = 0, the contact reference of NHTSA
  data (reference sect. 1.2 [inferred]); pre-trigger samples are not integrated.
* **Sign.**  The reference (sect. 3.3) gives SAE J211 axes (+Y to the right) as its inference
  and advises verifying the direction per test by integrating.  Here the lateral velocity is
  integrated and the **magnitude** of its largest excursion is the Delta-V; its sign is reported
  (``lateral_sign``) and, when the struck side is known, compared with the J211 expectation (a
  left-side impact pushes the car towards +Y); a mismatch is reported in ``notes``, not hidden.
* **t_END.**  The time of the maximum lateral velocity magnitude is used as a **proxy of the end
  of compression** t_END.  The struck car keeps accelerating during restitution, so this instant
  is really the separation time, at or after the true end of compression; with a restitution
  coefficient e the velocity at the true t_END is about 1/(1 + e) of the maximum (e about
  0.1-0.3 in car-to-car side impacts), i.e. E_KB* is overestimated by up to (1 + e)^2.  Pass
  ``t_end_s=`` to :func:`metrics_from_test` when a better t_END is known (e.g. the common-velocity
  instant from the bullet's accelerometer).
* **Energy.**  ``E_KB* = 0.5 m v_y(t_END)^2`` with m = VEHTWT [kg] of the struck vehicle (eq. 25
  without the yaw term).  This is the exact kinetic-energy gain when the velocity change is
  perpendicular to the initial velocity (a struck car at rest, or one moving straight ahead);
  the longitudinal velocity change and the yaw energy are neglected.  ``E_KB0_kJ`` and
  ``E_KB_END_kJ`` are reported like the simulation's (absolute kinetic energies at t = 0 and
  t_END, with the struck car's VEHSPD as its initial speed), so ``E_SI_kJ = E_KB_END_kJ -
  E_KB0_kJ + W_DB_kJ`` in both.

Deformation work of the struck side
-----------------------------------
* :func:`deformation_work_from_profile`: a crush profile c(u) (depth at stations u along the
  side, linear between stations, zero outside the measured span) is averaged over each zone of
  the parameter set's struck car, ``c_s = (1/b_s) integral c(u) du = p_s / b_s`` (the paper's
  eq. 24: the mean depth is the deformation area over the zone width), and the work of loading
  the zone to that depth along its characteristic is
  ``W_s = b_s * integral_0^c_s f_s(c') dc'`` with ``f_s(c) = R_s(b_s c) / b_s`` the force per
  width of eq. 10 (:meth:`sidecrash.vehicle.Zone.force_per_width_N_per_m`); this is eq. 23
  (W = sum of R dc) taken along a monotonic loading path, and ``W_DB = sum_s W_s`` is eq. 26.
  The integral is evaluated with Gauss-Legendre quadrature of :data:`GAUSS_LEGENDRE_NODES`
  nodes, exact for polynomials up to degree 2 n - 1 (the cubic of eq. 10 needs 2).
  **Post-test crush is permanent crush**: it understates the dynamic (maximum) crush reached
  at t_END by the elastic rebound.  The correction ``c_dyn = c_perm / (1 - elastic_fraction)``
  is applied, by default with the parameter set's ``vehicles.struck.elastic_fraction`` (the
  same definition as the contact model's unloading line, :mod:`sidecrash.contact`: the fraction
  of the maximum crush recovered on unloading); pass ``elastic_fraction=0`` for a measured
  dynamic crush.
* :func:`crash3_energy`: the CRASH3 crush energy (K. L. Campbell, "Energy basis for collision
  severity", SAE 740565, 1974; R. R. McHenry / NHTSA, "CRASH3 User's Guide and Technical
  Manual", DOT HS 805 732, 1981, rev. 1986; B. G. McHenry, "The Algorithms of CRASH"): force per
  unit width ``F/w = A + B c`` with c the residual crush, so the energy per unit width is
  ``e(c) = A c + B c^2 / 2 + G`` with ``G = A^2 / (2 B)``, and for n equally spaced crush
  measurements C1..Cn over the damage width L, linear between them,
  ``E = (L / (n - 1)) sum_i [A (C_i + C_i+1)/2 + B (C_i^2 + C_i C_i+1 + C_i+1^2)/6 + G]``
  (for n = 6 this is the CRASH3 formula
  ``L/5 [A/2 (C1 + 2 C2 + ... + 2 C5 + C6) + B/6 (C1^2 + 2 C2^2 + ... + C6^2 + C1 C2 + ... +
  C5 C6) + 5 G]``).  ``rule="trapezoid"`` gives the plain trapezoid rule on e(c) instead
  (larger by ``B L/(n-1) (C_i - C_i+1)^2 / 12`` per segment; equal for a uniform profile).  A and
  B are fitted to residual crush, so no rebound correction is applied.  **No default
  coefficients are shipped**: no source at hand states side-structure A/B values precisely
  enough to cite, so the user must give A and B (with their source).  The CRASH3 correction of
  the energy for an oblique principal direction of force is not applied.

Occupant
--------
HIC36 of the resultant head CG acceleration (CFC 1000, :func:`sidecrash.nhtsa.head_resultant_g`,
then :func:`sidecrash.injury.hic` with a 0.036 s window, paper eq. 18), the maximum ES-2re rib
compression of the struck side (CFC 180, :func:`sidecrash.nhtsa.rib_deflection_mm`, compression
negative in NHTSA data) and :func:`sidecrash.injury.es2re_risks`.

Missing data
------------
Missing struck-car acceleration channels or test mass raise :class:`InputError` naming the
channel and the file (E_SI needs them).  Missing occupant channels give NaN and a ``notes``
entry (or :class:`InputError` with ``skip_missing=False``); without a crush profile W_DB and
E_SI are NaN with a note.
"""
from __future__ import annotations

import csv
import math
import os
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np
import pandas as pd
import yaml

from . import injury, nhtsa
from .units import G_ACCEL_m_s2, J_PER_KJ, M_PER_MM, kmh_to_m_s, m_s_to_kmh
from .energy import kinetic_energy_J
from .errors import InputError
from .params import load_parameter_set
from .signals import DEFAULT_CFC, cfc_filter, integrate
from .vehicle import Vehicle, vehicle_from_params
from .yamlio import load_document

__all__ = [
    "StruckKinematics",
    "DeformationWork",
    "CrushProfile",
    "Crash3Coefficients",
    "struck_car_kinematics",
    "deformation_work_from_profile",
    "crash3_energy",
    "metrics_from_test",
    "metrics_table",
    "require_side_test",
    "METRIC_COLUMNS",
    "TEXT_COLUMNS",
    "SIDE_TEST_CONFIGURATIONS",
    "CRASH3_RULES",
]

# ---------------------------------------------------------------------------------------------
# Constants
# ---------------------------------------------------------------------------------------------

#: Front-to-side configurations with a bullet vehicle 1 and a struck vehicle 2 (UDS rule [S1]
#: of the reference; ITV impactor into vehicle, VTV vehicle into vehicle).
SIDE_TEST_CONFIGURATIONS = nhtsa.TWO_VEHICLE_CONFIGURATIONS

#: VEHNO of the struck (target) vehicle in a two-vehicle test (reference sect. 1.3 [S1]).
STRUCK_VEHICLE_NO = 2

#: Long descriptions of test configurations (reference sect. 1.3 / 5 [S6]).
CONFIGURATION_DESCRIPTIONS = MappingProxyType({
    "VTB": "vehicle into barrier", "VTP": "vehicle into pole", "ITV": "impactor into vehicle",
    "VTV": "vehicle into vehicle",
})

#: Sensor attachment of the vehicle CG accelerometer.
CG_ATTACHMENT = "VECG"

#: Sill accelerometers per struck side: (front, rear) (reference sect. 3.1 [S1]).
SILL_ATTACHMENTS = MappingProxyType({"left": ("DSLF", "DSLR"), "right": ("DSRF", "DSRR")})

#: Global lateral and longitudinal axis codes (reference sect. 3.1).
LATERAL_AXIS, LONGITUDINAL_AXIS = "YG", "XG"

#: Start of the integration of the vehicle accelerations [s]: t = 0 is the contact reference of
#: NHTSA data, negative times are pre-trigger (reference sect. 1.2 [inferred]).
INTEGRATION_START_S = 0.0

#: Sign of the struck car's lateral velocity change expected under SAE J211 axes (+Y to the
#: right; reference sect. 3.3 [inferred]): a left-side impact pushes the car towards +Y.
J211_EXPECTED_LATERAL_SIGN = MappingProxyType({"left": +1, "right": -1})

#: Nodes of the Gauss-Legendre rule for the zone work integral [-] (exact to degree 15).
GAUSS_LEGENDRE_NODES = 8

#: Relative tolerance for "equally spaced" crush stations [-].
EQUAL_SPACING_RTOL = 1.0e-6

#: Rules of :func:`crash3_energy`.
CRASH3_RULES = ("crash3", "trapezoid")

#: Divisors of the CRASH3 segment integral: mean of the ends (A term) and of the quadratic
#: (B term) for a crush linear over the segment [-].
_LINEAR_MEAN_DIVISOR, _QUADRATIC_MEAN_DIVISOR = 2.0, 6.0

#: Number of crush depths in an NHTSA VEHICLE record (DPD1..DPD6).
N_NHTSA_CRUSH = 6

#: Separator of the ``notes`` column.
NOTES_SEPARATOR = "; "

#: Separator of the ``kinematics_channels`` column.
CHANNEL_SEPARATOR = ", "

#: Value of ``W_DB_method`` per method.
W_DB_METHODS = MappingProxyType({
    "profile": "crush profile integrated with the parameter set's zone characteristics "
               "(eqs. 10, 23, 24)",
    "crash3": "CRASH3 A/B crush energy (Campbell 1974; NHTSA CRASH3)",
    "none": "no crush data given: W_DB and E_SI not computed",
})

#: Value of ``t_END_method``.
T_END_METHODS = MappingProxyType({
    "max_lateral_velocity": "time of maximum lateral velocity of the struck car (proxy of the "
                            "end of compression; at or after the true t_END)",
    "given": "given by the user",
})

NAN = float("nan")

# ---------------------------------------------------------------------------------------------
# Columns (the simulation summary's names where they exist; units in the names)
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Column:
    """A numeric metric column: unit (``""`` for dimensionless) and allowed range."""

    unit: str
    minimum: float | None = None
    maximum: float | None = None
    description: str = ""


_ENERGY = dict(unit="kJ", minimum=0.0)
#: Numeric metric columns (name -> unit, range, meaning).  Shared with the simulation summary:
#: E_SI_kJ, E_KB0_kJ, E_KB_END_kJ, W_DB_kJ, W_DB_<zone>_kJ, delta_v_B_kmh, t_END_s, HIC36,
#: HIC36_t1_s, HIC36_t2_s, rib_deflection_mm and the P_* risks.
METRIC_COLUMNS = MappingProxyType({
    "test_no": _Column("", 0.0, description="NHTSA test number"),
    "struck_vehicle_no": _Column("", 0.0, description="VEHNO of the struck vehicle"),
    "struck_mass_kg": _Column("kg", 0.0, description="test mass of the struck vehicle (VEHTWT)"),
    "E_SI_kJ": _Column(**_ENERGY, description="side impact energy, eq. 2"),
    "E_KB0_kJ": _Column(**_ENERGY, description="kinetic energy of the struck car at t = 0"),
    "E_KB_END_kJ": _Column(**_ENERGY, description="kinetic energy of the struck car at t_END"),
    "W_DB_kJ": _Column(**_ENERGY, description="deformation work of the struck side at t_END"),
    "W_DA_kJ": _Column(**_ENERGY, description="deformation work of the striking car's front at t_END "
                                              "(only from a table of derived metrics)"),
    "crush_elastic_fraction": _Column("", 0.0, 1.0,
                                      "elastic share used to turn permanent into dynamic crush"),
    "crush_width_m": _Column("m", 0.0, description="width of the crush profile"),
    "crush_centre_u_m": _Column("m", description="centre of the crush profile along the car"),
    "delta_v_B_kmh": _Column("kmh", 0.0, description="struck-car lateral Delta-V (peak)"),
    "delta_v_B_long_kmh": _Column("kmh", 0.0,
                                  description="struck-car longitudinal Delta-V (peak), info"),
    "t_END_s": _Column("s", description="end of compression (see t_END_method)"),
    "kinematics_cfc": _Column("", 0.0, description="CFC of the vehicle accelerations"),
    "HIC36": _Column("", 0.0, description="HIC36 of the resultant head acceleration"),
    "HIC36_t1_s": _Column("s", description="start of the HIC36 window"),
    "HIC36_t2_s": _Column("s", description="end of the HIC36 window"),
    "rib_deflection_mm": _Column("mm", 0.0, description="maximum rib deflection"),
})

#: Text columns.
TEXT_COLUMNS = MappingProxyType({
    "source": "provenance of the row (required in a metrics table)",
    "test_configuration": "TSTCFN of the test",
    "vehicle": "free description of the struck vehicle",
    "seat": "occupant seat code",
    "dummy_type": "dummy family",
    "W_DB_method": "method of W_DB: " + ", ".join(W_DB_METHODS),
    "W_DB_params": "parameter set whose zones gave W_DB (profile method)",
    "crush_source": "where the crush profile came from",
    "t_END_method": "method of t_END: " + ", ".join(T_END_METHODS),
    "kinematics_channels": "curves used for the struck-car kinematics",
    "notes": "skipped metrics and caveats",
})

#: Pattern of per-zone deformation works (simulation name ``W_DB_<zone>_kJ``).
_ZONE_WORK_RE = re.compile(r"^W_DB_([A-Za-z][A-Za-z0-9]*)_kJ$")
#: Pattern of the risk columns of :func:`sidecrash.injury.es2re_risks`.
_RISK_RE = re.compile(r"^P_(head|torso|joint)_AIS[1-6]$")
#: Quantity stems with a unit suffix, for the "wrong unit" check of :func:`metrics_table`.
_UNIT_STEMS = MappingProxyType({
    name.rsplit("_", 1)[0]: col.unit for name, col in METRIC_COLUMNS.items() if col.unit
})
_INTEGER_COLUMNS = ("test_no", "struck_vehicle_no")


# ---------------------------------------------------------------------------------------------
# Small validators
# ---------------------------------------------------------------------------------------------


def _finite(field_name: str, value: Any, *, minimum: float | None = None,
            exclusive: bool = False, maximum: float | None = None, unit: str = "") -> float:
    """``value`` as a finite float within the bounds, or :class:`InputError`.

    ``exclusive`` makes the lower bound strict; the upper bound is inclusive.
    """
    bounds = []
    if minimum is not None:
        bounds.append(f"{'>' if exclusive else '>='} {minimum:g}")
    if maximum is not None:
        bounds.append(f"<= {maximum:g}")
    allowed = "a finite number" + (" " + " and ".join(bounds) if bounds else "") + (
        f" [{unit}]" if unit else "")
    if isinstance(value, (bool, np.bool_)) or value is None:
        raise InputError(field_name, value, allowed)
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(field_name, value, allowed) from None
    if not math.isfinite(x):
        raise InputError(field_name, value, allowed)
    if minimum is not None and (x <= minimum if exclusive else x < minimum):
        raise InputError(field_name, value, allowed)
    if maximum is not None and x > maximum:
        raise InputError(field_name, value, allowed)
    return x


def _elastic_fraction(value: Any, field_name: str = "elastic_fraction") -> float:
    """An elastic fraction 0 <= e < 1 [-]."""
    x = _finite(field_name, value, minimum=0.0)
    if x >= 1.0:
        raise InputError(field_name, value, "a number 0 <= e < 1 (share of the maximum crush "
                                            "recovered on unloading)")
    return x


# ---------------------------------------------------------------------------------------------
# Side-test check
# ---------------------------------------------------------------------------------------------


def require_side_test(test: nhtsa.CrashTest) -> int:
    """Check that ``test`` is a front-to-side test with a struck vehicle 2; return its VEHNO.

    Raises
    ------
    InputError
        The test configuration is not one of :data:`SIDE_TEST_CONFIGURATIONS` (e.g. VTB, a
        frontal barrier test), or the VEHICLE table has no vehicle 2.
    """
    config = str(test.test["TSTCFN"].iloc[0]).strip().upper() if len(test.test) else ""
    numbers = [int(n) for n in test.vehicles["VEHNO"]]
    if config not in SIDE_TEST_CONFIGURATIONS:
        described = CONFIGURATION_DESCRIPTIONS.get(config, "unknown configuration")
        accepted = ", ".join(f"{c} = {CONFIGURATION_DESCRIPTIONS[c]}"
                             for c in SIDE_TEST_CONFIGURATIONS)
        raise InputError(
            f"{test.source}: TEST.TSTCFN", config,
            f"a front-to-side test ({accepted}) "
            f"with a struck vehicle {STRUCK_VEHICLE_NO}; test {test.test_no} is {config} "
            f"({described}) with vehicle(s) {numbers}: not a side test, no struck vehicle "
            f"{STRUCK_VEHICLE_NO}")
    if STRUCK_VEHICLE_NO not in numbers:
        raise InputError(f"{test.source}: VEHICLE.VEHNO", numbers,
                         f"a struck vehicle {STRUCK_VEHICLE_NO} in the VEHICLE table of this "
                         f"{config} test (vehicle 1 is the bullet)")
    return STRUCK_VEHICLE_NO


def _vehicle_row(test: nhtsa.CrashTest, vehicle: int) -> Mapping[str, Any]:
    rows = test.vehicles[test.vehicles["VEHNO"] == int(vehicle)]
    if rows.empty:
        raise InputError(f"{test.source}: VEHICLE.VEHNO", int(vehicle),
                         "a vehicle listed in the VEHICLE table: "
                         + ", ".join(str(int(n)) for n in test.vehicles["VEHNO"]))
    return rows.iloc[0].to_dict()


def _struck_mass_kg(test: nhtsa.CrashTest, vehicle: int) -> float:
    mass = _vehicle_row(test, vehicle)["VEHTWT"]
    if not (isinstance(mass, (int, float, np.floating)) and math.isfinite(mass) and mass > 0):
        raise InputError(f"{test.source}: VEHICLE[VEHNO={vehicle}].VEHTWT", mass,
                         "the test mass of the struck vehicle, a number > 0 [kg]")
    return float(mass)


# ---------------------------------------------------------------------------------------------
# Struck-car kinematics
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class StruckKinematics:
    """Lateral motion of the struck car from its accelerometers (:func:`struck_car_kinematics`).

    Attributes
    ----------
    vehicle_no : int
        VEHNO of the struck car.
    mass_kg : float
        Test mass VEHTWT [kg].
    curves : tuple of int
        Curves averaged (CURNO).
    description : str
        Which measurement point was used (``"VECG YG curve 7"`` ...).
    side : str or None
        Struck side (``left``/``right``) if known.
    cfc : int
        Filter class applied to the accelerations [-].
    t_s : ndarray
        Sample times from the integration start on [s].
    v_lat_m_s : ndarray
        Signed lateral velocity change since the integration start [m/s] (J211 +Y right).
    lateral_sign : int
        Sign of the largest velocity excursion (+1: towards +Y).
    delta_v_kmh : float
        Magnitude of the largest lateral velocity change [km/h].
    t_vmax_s : float
        Time of that maximum [s]: proxy of the end of compression t_END.
    kinetic_energy_gain_kJ : float
        ``0.5 m Delta-v^2`` at ``t_vmax_s`` [kJ] (E_KB* of eq. 25 without yaw).
    delta_v_long_kmh : float
        Longitudinal (XG) Delta-V magnitude at the same point, NaN if not measured [km/h].
    notes : tuple of str
        Caveats (one sill only, sign mismatch ...).
    """

    vehicle_no: int
    mass_kg: float
    curves: tuple[int, ...]
    description: str
    side: str | None
    cfc: int
    t_s: np.ndarray = field(repr=False)
    v_lat_m_s: np.ndarray = field(repr=False)
    lateral_sign: int
    delta_v_kmh: float
    t_vmax_s: float
    kinetic_energy_gain_kJ: float
    delta_v_long_kmh: float
    notes: tuple[str, ...] = ()

    def speed_at_m_s(self, t_s: float) -> float:
        """Magnitude of the lateral velocity change at time ``t_s`` (linear interpolation) [m/s].

        Raises
        ------
        InputError
            ``t_s`` outside the integrated record.
        """
        lo, hi = float(self.t_s[0]), float(self.t_s[-1])
        t = _finite("t_end_s", t_s, unit="s")
        if not lo <= t <= hi:
            raise InputError("t_end_s", t_s, f"a time within the integrated record "
                                             f"[{lo:g}, {hi:g}] s")
        return abs(float(np.interp(t, self.t_s, self.v_lat_m_s)))


def _is_g(test: nhtsa.CrashTest, curve: int) -> bool:
    return str(test.row(curve)["YUNITS"]).strip().upper() in nhtsa.G_UNITS


def _usable_curve(test: nhtsa.CrashTest, vehicle: int, attachment: str, axis: str) -> int | None:
    """The usable, present g-unit curve at a vehicle point (primary preferred), or None."""
    found = [c for c in test.find_channels(vehicle=vehicle, attachment=attachment, axis=axis,
                                           present_only=True) if _is_g(test, c)]
    primary = [c for c in found if str(test.row(c)["CHSTAT"]).strip().upper() == "P"]
    return (primary or found or [None])[0]


def _listed_state(test: nhtsa.CrashTest, vehicle: int, attachments: Iterable[str],
                  axis: str) -> str:
    """Describe the listed-but-unusable curves at the given points (for error messages)."""
    parts = []
    for att in attachments:
        for c in test.find_channels(vehicle=vehicle, attachment=att, axis=axis,
                                    include_flagged=True):
            row = test.row(c)
            file_state = "file present" if test.signal_file(c) is not None else "no file"
            parts.append(f"curve {c} {att} {axis}: DASTAT {row['DASTAT']}, {file_state}, "
                         f"YUNITS {row['YUNITS']}")
    return "; ".join(parts) if parts else "none listed"


def _rib_sides(test: nhtsa.CrashTest, vehicle: int) -> list[str]:
    return [side for side, ribs in nhtsa.RIB_ATTACHMENTS.items()
            if any(test.find_channels(vehicle=vehicle, attachment=a, include_flagged=True)
                   for a in ribs)]


def _select_lateral_curves(test: nhtsa.CrashTest, vehicle: int, side: str | None,
                           notes: list[str]) -> tuple[list[int], str, str | None]:
    """Curves for the lateral acceleration: VECG, else the struck-side sills."""
    cg = _usable_curve(test, vehicle, CG_ATTACHMENT, LATERAL_AXIS)
    if cg is not None:
        return [cg], f"{CG_ATTACHMENT} {LATERAL_AXIS} curve {cg}", side
    sills = {s: [c for c in (_usable_curve(test, vehicle, a, LATERAL_AXIS) for a in atts)
                 if c is not None] for s, atts in SILL_ATTACHMENTS.items()}
    if side is None:
        with_sills = [s for s, curves in sills.items() if curves]
        if len(with_sills) > 1:
            rib_sides = _rib_sides(test, vehicle)
            if len(rib_sides) == 1:
                side = rib_sides[0]
                notes.append(f"struck side {side} taken from the dummy's rib channels")
            else:
                raise InputError(f"{test.source}: struck side", None,
                                 "side='left' or 'right': sills are measured on both sides "
                                 "and the dummy's rib channels do not tell the struck side")
        elif with_sills:
            side = with_sills[0]
    if side is None or not sills[side]:
        wanted = [CG_ATTACHMENT, *(a for atts in SILL_ATTACHMENTS.values() for a in atts)]
        raise InputError(
            f"{test.source}: struck-car lateral acceleration (vehicle {vehicle})",
            "no usable channel",
            f"a usable {LATERAL_AXIS} acceleration [g] with a signal file at {CG_ATTACHMENT} "
            f"(vehicle CG) or at the struck-side sills "
            + " or ".join("/".join(a) for a in SILL_ATTACHMENTS.values())
            + f"; found: {_listed_state(test, vehicle, wanted, LATERAL_AXIS)}")
    curves = sills[side]
    names = [test.row(c)["SENATT"] for c in curves]
    if len(curves) < len(SILL_ATTACHMENTS[side]):
        missing = [a for a in SILL_ATTACHMENTS[side] if a not in names]
        notes.append(f"no usable {CG_ATTACHMENT} {LATERAL_AXIS}; only {'/'.join(names)} of the "
                     f"{side} sills usable ({'/'.join(missing)} missing): yaw not averaged out")
    else:
        notes.append(f"no usable {CG_ATTACHMENT} {LATERAL_AXIS}: mean of the {side} sills "
                     f"{'/'.join(names)}")
    desc = f"mean of {side} sills " + CHANNEL_SEPARATOR.join(
        f"{n} {LATERAL_AXIS} curve {c}" for n, c in zip(names, curves))
    return curves, desc, side


def _filtered_mean_m_s2(test: nhtsa.CrashTest, curves: Sequence[int],
                        cfc: int) -> tuple[np.ndarray, np.ndarray]:
    """Mean of the CFC-filtered accelerations of ``curves`` [m/s^2] on their common time base."""
    t_ref = None
    total = None
    for curve in curves:
        chan = test.channel(curve)
        if t_ref is None:
            t_ref = chan.t_s
        else:
            nhtsa.check_time_base(chan, t_ref, f"curve {curves[0]}, to average them")
        a = cfc_filter(chan.t_s, chan.values, cfc) * G_ACCEL_m_s2
        total = a if total is None else total + a
    return np.asarray(t_ref, dtype=float), total / len(curves)


def _velocity_from(t_s: np.ndarray, a_m_s2: np.ndarray, source: str) -> tuple[np.ndarray,
                                                                             np.ndarray]:
    keep = t_s >= INTEGRATION_START_S
    if np.count_nonzero(keep) < 2:
        raise InputError(f"{source}: time base", f"{t_s[0]!r} .. {t_s[-1]!r} s",
                         f"at least 2 samples at t >= {INTEGRATION_START_S:g} s (contact)")
    t = t_s[keep]
    return t, integrate(t, a_m_s2[keep])


def struck_car_kinematics(test: nhtsa.CrashTest, *, vehicle: int | None = None,
                          cfc: int = DEFAULT_CFC["vehicle_acceleration_delta_v"],
                          channels: Sequence[int] | None = None, side: str | None = None,
                          mass_kg: float | None = None) -> StruckKinematics:
    """Lateral Delta-V, kinetic-energy gain and t_END proxy of the struck car.

    Parameters
    ----------
    test : CrashTest
        A front-to-side test (checked with :func:`require_side_test` unless ``vehicle`` is
        given).
    vehicle : int, optional
        VEHNO of the struck car (default 2, after the side-test check).
    cfc : int
        Channel frequency class of the accelerations (default 60, SAE J211 practice for
        delta-V) [-].
    channels : sequence of int, optional
        Curves (CURNO) to average instead of the automatic choice (VECG, else the struck-side
        sills); each must be a usable YG acceleration in g of ``vehicle``.
    side : {"left", "right"}, optional
        Struck side: selects the sills and enables the J211 sign cross-check.  Default: the
        only side with usable sills, or the dummy's rib side.
    mass_kg : float, optional
        Test mass [kg] instead of VEHTWT.

    Returns
    -------
    StruckKinematics

    Raises
    ------
    InputError
        Not a side test, no usable lateral acceleration (naming the curves looked for and the
        file), missing VEHTWT, or a bad ``channels`` entry.
    """
    veh = require_side_test(test) if vehicle is None else int(vehicle)
    if side is not None and side not in SILL_ATTACHMENTS:
        raise InputError("side", side, "one of: " + ", ".join(SILL_ATTACHMENTS))
    notes: list[str] = []
    mass = (_struck_mass_kg(test, veh) if mass_kg is None
            else _finite("mass_kg", mass_kg, minimum=0.0, exclusive=True, unit="kg"))
    if channels is not None:
        curves = [int(c) for c in channels]
        if not curves:
            raise InputError("channels", list(channels), "at least one curve number")
        for c in curves:
            row = test.row(c)
            if int(row["VEHNO"]) != veh or str(row["AXIS"]).strip().upper() != LATERAL_AXIS \
                    or not _is_g(test, c):
                raise InputError(f"{test.source}: curve {c}",
                                 f"VEHNO {row['VEHNO']}, AXIS {row['AXIS']}, YUNITS "
                                 f"{row['YUNITS']}",
                                 f"a {LATERAL_AXIS} acceleration in g of vehicle {veh}")
        description = "given curves " + CHANNEL_SEPARATOR.join(
            f"{test.row(c)['SENATT']} {LATERAL_AXIS} curve {c}" for c in curves)
        points = [test.row(c)["SENATT"] for c in curves]
    else:
        curves, description, side = _select_lateral_curves(test, veh, side, notes)
        points = [test.row(c)["SENATT"] for c in curves]
    t_all, a_all = _filtered_mean_m_s2(test, curves, cfc)
    t_s, v = _velocity_from(t_all, a_all, test.source)
    k = int(np.argmax(np.abs(v)))
    sign = 1 if v[k] >= 0.0 else -1
    dv_m_s = abs(float(v[k]))
    if side is not None and sign != J211_EXPECTED_LATERAL_SIGN[side]:
        notes.append(f"lateral velocity change points to {'+' if sign > 0 else '-'}Y for a "
                     f"{side}-side impact, opposite to SAE J211 axes (+Y right): check this "
                     "test's sign convention (magnitude used)")
    # Longitudinal cross-check at the same points (side test: lateral Delta-V must dominate).
    long_curves = [c for c in (_usable_curve(test, veh, p, LONGITUDINAL_AXIS) for p in points)
                   if c is not None]
    dv_long_kmh = NAN
    if len(long_curves) == len(points):
        t_x, a_x = _filtered_mean_m_s2(test, long_curves, cfc)
        _, v_x = _velocity_from(t_x, a_x, test.source)
        dv_long = float(np.max(np.abs(v_x)))
        dv_long_kmh = m_s_to_kmh(dv_long)
        if dv_long > dv_m_s:
            raise InputError(
                f"{test.source}: vehicle {veh} Delta-V",
                f"longitudinal {dv_long_kmh:.3g} km/h > lateral {m_s_to_kmh(dv_m_s):.3g} km/h",
                "a side impact, in which the struck car's lateral (YG) Delta-V exceeds its "
                "longitudinal (XG) one: this does not look like a side test")
    else:
        notes.append(f"no {LONGITUDINAL_AXIS} acceleration at {'/'.join(points)}: "
                     "lateral dominance not cross-checked")
    gain_kJ = kinetic_energy_J(mass, 0.0, dv_m_s, 0.0, 0.0) / J_PER_KJ
    t_s.setflags(write=False)
    v.setflags(write=False)
    return StruckKinematics(
        vehicle_no=veh, mass_kg=mass, curves=tuple(curves), description=description, side=side,
        cfc=int(cfc), t_s=t_s, v_lat_m_s=v, lateral_sign=sign, delta_v_kmh=m_s_to_kmh(dv_m_s),
        t_vmax_s=float(t_s[k]), kinetic_energy_gain_kJ=float(gain_kJ),
        delta_v_long_kmh=dv_long_kmh, notes=tuple(notes))


# ---------------------------------------------------------------------------------------------
# Crush profiles and deformation work
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CrushProfile:
    """Crush depths C1..Cn measured at equally spaced stations along the struck side.

    Attributes
    ----------
    crush_m : tuple of float
        Crush depths [m], C1 at the **foremost** station, Cn at the rearmost (the order
        matters only for non-symmetric profiles; check it against the test report).
    width_m : float
        Damage width L from C1 to Cn [m] (NHTSA LENCNT).
    centre_u_m : float
        Station of the profile's centre along the struck car [m], in the parameter set's frame
        (u forward from the centre of the body outline), the convention of the scenario's
        ``impact.offset_m``.  Default 0: centred on the side.
    source : str
        Where the numbers come from (free text).
    """

    crush_m: tuple[float, ...]
    width_m: float
    centre_u_m: float = 0.0
    source: str = "user"

    def __post_init__(self):
        values = tuple(_finite(f"crush_m[{i}]", c, minimum=0.0, unit="m")
                       for i, c in enumerate(self.crush_m))
        if len(values) < 2:
            raise InputError("crush_m", list(self.crush_m), "at least 2 crush depths [m]")
        object.__setattr__(self, "crush_m", values)
        object.__setattr__(self, "width_m", _finite("width_m", self.width_m, minimum=0.0,
                                                    exclusive=True, unit="m"))
        object.__setattr__(self, "centre_u_m", _finite("centre_u_m", self.centre_u_m,
                                                       unit="m"))

    @classmethod
    def from_mm(cls, crush_mm: Iterable[float], width_m: float, centre_u_m: float = 0.0,
                source: str = "user") -> "CrushProfile":
        """Profile from depths in millimetres (as NHTSA's DPD1..DPD6) [mm -> m]."""
        values = [_finite(f"crush_mm[{i}]", c, minimum=0.0, unit="mm")
                  for i, c in enumerate(crush_mm)]
        return cls(tuple(c * M_PER_MM for c in values), width_m, centre_u_m, source)

    @property
    def stations_u_m(self) -> np.ndarray:
        """Stations of C1..Cn along the car, front to rear [m]."""
        n = len(self.crush_m)
        front = self.centre_u_m + self.width_m / 2.0
        return front - np.arange(n) * (self.width_m / (n - 1))

    def by_station(self) -> dict[float, float]:
        """Mapping station u [m] -> crush [m]."""
        return {float(u): c for u, c in zip(self.stations_u_m, self.crush_m)}


def _profile_arrays(crush_m_by_station: Any) -> tuple[np.ndarray, np.ndarray]:
    """Stations (ascending) and crush depths [m] from a profile, mapping or (u, c) pairs."""
    if isinstance(crush_m_by_station, CrushProfile):
        pairs = list(crush_m_by_station.by_station().items())
    elif isinstance(crush_m_by_station, Mapping):
        pairs = list(crush_m_by_station.items())
    else:
        try:
            pairs = [tuple(p) for p in crush_m_by_station]
        except TypeError:
            pairs = None
        if pairs is None or any(len(p) != 2 for p in pairs):
            raise InputError("crush_m_by_station", crush_m_by_station,
                             "a CrushProfile, a mapping station u [m] -> crush [m] or "
                             "(u [m], crush [m]) pairs")
    if len(pairs) < 2:
        raise InputError("crush_m_by_station", pairs, "at least 2 stations")
    u = np.array([_finite(f"crush_m_by_station station {i}", p[0], unit="m")
                  for i, p in enumerate(pairs)])
    c = np.array([_finite(f"crush_m_by_station[{p[0]!r}]", p[1], minimum=0.0, unit="m")
                  for p in pairs])
    order = np.argsort(u)
    u, c = u[order], c[order]
    same = np.flatnonzero(np.diff(u) <= 0.0)
    if same.size:
        raise InputError("crush_m_by_station", float(u[same[0]]), "distinct stations")
    return u, c


def _mean_crush_over(u: np.ndarray, c: np.ndarray, lo: float, hi: float) -> float:
    """Mean of the piecewise-linear profile over [lo, hi], zero outside the stations [m]."""
    a, b = max(lo, float(u[0])), min(hi, float(u[-1]))
    if b <= a:
        return 0.0
    inner = u[(u > a) & (u < b)]
    points = np.concatenate([[a], inner, [b]])
    values = np.interp(points, u, c)
    area = float(np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(points)))  # exact (linear)
    return area / (hi - lo)


def _work_to_depth_J(zone, depth_m: float) -> float:
    """b * integral_0^c f(c') dc' for a zone's force per width f (Gauss-Legendre) [J]."""
    if depth_m <= 0.0:
        return 0.0
    x, w = np.polynomial.legendre.leggauss(GAUSS_LEGENDRE_NODES)
    nodes = 0.5 * depth_m * (x + 1.0)
    integral = 0.5 * depth_m * float(np.sum(w * zone.force_per_width_N_per_m(nodes)))
    return zone.width_m * integral


@dataclass(frozen=True)
class DeformationWork:
    """Deformation work of the struck side from a crush profile.

    Attributes
    ----------
    total_J : float
        W_DB, the sum over the zones (eq. 26) [J].
    zone_work_J : Mapping[str, float]
        W_DBs per zone [J].
    zone_permanent_crush_m, zone_dynamic_crush_m : Mapping[str, float]
        Mean crush per zone, as measured and after the rebound correction [m].
    elastic_fraction : float
        Elastic share used for the correction [-].
    params_name : str
        Name of the parameter set whose zones were used.
    notes : tuple of str
        Caveats (zone crushed beyond its depth ...).
    """

    total_J: float
    zone_work_J: Mapping[str, float]
    zone_permanent_crush_m: Mapping[str, float]
    zone_dynamic_crush_m: Mapping[str, float]
    elastic_fraction: float
    params_name: str
    notes: tuple[str, ...] = ()


def _struck_vehicle(params: Any) -> tuple[Vehicle, float, str]:
    """Struck car of a parameter set (name, path, mapping or Vehicle), its elastic fraction."""
    if isinstance(params, Vehicle):
        vehicle, name = params, params.name
    else:
        data = load_parameter_set(params)
        vehicles = data.get("vehicles")
        if not isinstance(vehicles, Mapping) or "struck" not in vehicles:
            raise InputError("params.vehicles", None if vehicles is None else sorted(vehicles),
                             "a parameter set with a vehicles.struck entry")
        vehicle = vehicle_from_params(vehicles["struck"], "struck")
        name = str(data.get("name", params))
    if vehicle.contact_edge != "side":
        raise InputError(f"vehicles.{vehicle.name}.contact_edge", vehicle.contact_edge,
                         "side (zones along the struck side)")
    return vehicle, vehicle.elastic_fraction, name


def deformation_work_from_profile(params: Any, crush_m_by_station: Any, *,
                                  elastic_fraction: float | None = None) -> DeformationWork:
    """Deformation work of the struck side from a post-test crush profile (eqs. 10, 23, 24).

    For every zone s of the parameter set's struck car the profile (linear between stations,
    zero outside the first and last station) is averaged over the zone's length b_s (eq. 24:
    ``c_s = p_s / b_s``), turned into a dynamic depth ``c_dyn = c_s / (1 - elastic_fraction)``
    and the zone is loaded to that depth along its characteristic (eq. 10, per width
    ``f_s(c) = R_s(b_s c) / b_s``)::

        W_s = b_s * integral_0^c_dyn f_s(c') dc'          (eq. 23 on a monotonic path)
        W_DB = sum_s W_s                                   (eq. 26)

    Parameters
    ----------
    params : str, Path, mapping or Vehicle
        Parameter set (name such as ``"sedan-2001"``, YAML file, loaded mapping) or the struck
        :class:`~sidecrash.vehicle.Vehicle` itself.
    crush_m_by_station : CrushProfile, mapping or sequence of pairs
        Permanent crush [m] at stations u [m] along the car (parameter-set frame: u forward
        from the centre of the body outline), e.g. ``CrushProfile.from_mm(DPD1..DPD6, L)``.
    elastic_fraction : float, optional
        Share of the maximum crush recovered on unloading, 0 <= e < 1 [-].  Default: the
        parameter set's ``vehicles.struck.elastic_fraction``; 0 for a dynamic crush.

    Returns
    -------
    DeformationWork
        Total and per-zone work [J], the crushes used [m].

    Raises
    ------
    InputError
        Bad parameter set, stations or depths, or ``elastic_fraction`` outside [0, 1).
    """
    vehicle, default_elastic, name = _struck_vehicle(params)
    e = default_elastic if elastic_fraction is None else _elastic_fraction(elastic_fraction)
    u, c = _profile_arrays(crush_m_by_station)
    factor = 1.0 / (1.0 - e)
    works, permanent, dynamic, notes = {}, {}, {}, []
    for zone in vehicle.zones:
        lo, hi = float(zone.polygon_m[:, 0].min()), float(zone.polygon_m[:, 0].max())
        c_perm = _mean_crush_over(u, c, lo, hi)
        c_dyn = c_perm * factor
        permanent[zone.name] = c_perm
        dynamic[zone.name] = c_dyn
        works[zone.name] = _work_to_depth_J(zone, c_dyn)
        if c_dyn > zone.depth_m:
            notes.append(f"zone {zone.name}: dynamic crush {c_dyn:.3g} m exceeds its depth "
                         f"{zone.depth_m:.3g} m (characteristic extrapolated)")
    covered = [z.name for z in vehicle.zones
               if min(float(z.polygon_m[:, 0].max()), float(u[-1]))
               > max(float(z.polygon_m[:, 0].min()), float(u[0]))]
    if not covered:
        notes.append(f"crush stations {u[0]:g}..{u[-1]:g} m lie outside every zone of "
                     f"{name}: W_DB = 0")
    return DeformationWork(
        total_J=float(sum(works.values())), zone_work_J=MappingProxyType(works),
        zone_permanent_crush_m=MappingProxyType(permanent),
        zone_dynamic_crush_m=MappingProxyType(dynamic), elastic_fraction=e, params_name=name,
        notes=tuple(notes))


@dataclass(frozen=True)
class Crash3Coefficients:
    """CRASH3 stiffness coefficients of the struck side (give them with their source).

    Attributes
    ----------
    A_N_per_m : float
        Force per unit width at zero crush, A [N/m] (>= 0).
    B_N_per_m2 : float
        Stiffness per unit width, B [N/m^2] (> 0).
    G_N : float, optional
        Energy per unit width below the no-damage threshold [N = J/m]; default A^2 / (2 B).
    source : str
        Citation of the coefficients.
    """

    A_N_per_m: float
    B_N_per_m2: float
    G_N: float | None = None
    source: str = "user"

    def __post_init__(self):
        object.__setattr__(self, "A_N_per_m", _finite("crash3.A_N_per_m", self.A_N_per_m,
                                                      minimum=0.0, unit="N/m"))
        object.__setattr__(self, "B_N_per_m2", _finite("crash3.B_N_per_m2", self.B_N_per_m2,
                                                       minimum=0.0, exclusive=True,
                                                       unit="N/m^2"))
        if self.G_N is not None:
            object.__setattr__(self, "G_N", _finite("crash3.G_N", self.G_N, minimum=0.0,
                                                    unit="N"))


def crash3_energy(crush_m: Iterable[float], width_m: float, A_N_per_m: float,
                  B_N_per_m2: float, G: float | None = None, *, rule: str = "crash3") -> float:
    """CRASH3 crush energy of n equally spaced crush depths (Campbell 1974; NHTSA CRASH3).

    Energy per unit width ``e(c) = A c + B c^2 / 2 + G`` with ``G = A^2 / (2 B)`` (the energy
    below the threshold of permanent damage), integrated over the damage width L with the
    crush linear between the stations::

        E = L/(n-1) sum_i [A (C_i + C_i+1)/2 + B (C_i^2 + C_i C_i+1 + C_i+1^2)/6 + G]

    For n = 6 this is CRASH3's ``L/5 [A/2 (C1 + 2C2 + 2C3 + 2C4 + 2C5 + C6) + B/6 (C1^2 +
    2C2^2 + 2C3^2 + 2C4^2 + 2C5^2 + C6^2 + C1C2 + C2C3 + C3C4 + C4C5 + C5C6) + 5G]``.

    Parameters
    ----------
    crush_m : iterable of float
        Residual crush C1..Cn [m], n >= 2, each >= 0.
    width_m : float
        Damage width L from C1 to Cn [m], > 0.
    A_N_per_m : float
        CRASH3 coefficient A [N/m], >= 0.
    B_N_per_m2 : float
        CRASH3 coefficient B [N/m^2], > 0.
    G : float, optional
        Threshold energy per width [N = J/m]; default ``A^2 / (2 B)``.
    rule : {"crash3", "trapezoid"}
        ``crash3``: exact integral of the piecewise-linear profile (above); ``trapezoid``:
        trapezoid rule on e(c) at the stations (same for a uniform profile).

    Returns
    -------
    float
        Crush energy [J].

    Raises
    ------
    InputError
        Fewer than two depths, a negative or non-finite value, B <= 0, unknown rule.
    """
    if rule not in CRASH3_RULES:
        raise InputError("rule", rule, "one of: " + ", ".join(CRASH3_RULES))
    try:
        raw = list(crush_m)
    except TypeError:
        raise InputError("crush_m", crush_m, "a sequence of crush depths [m]") from None
    c = np.array([_finite(f"crush_m[{i}]", x, minimum=0.0, unit="m") for i, x in enumerate(raw)])
    if c.size < 2:
        raise InputError("crush_m", raw, "at least 2 crush depths [m] (C1..Cn)")
    coeff = Crash3Coefficients(A_N_per_m, B_N_per_m2, G)
    width = _finite("width_m", width_m, minimum=0.0, exclusive=True, unit="m")
    a, b = coeff.A_N_per_m, coeff.B_N_per_m2
    g = a * a / (2.0 * b) if coeff.G_N is None else coeff.G_N
    dx = width / (c.size - 1)
    left, right = c[:-1], c[1:]
    if rule == "crash3":
        per_width = (a * (left + right) / _LINEAR_MEAN_DIVISOR
                     + b * (left * left + left * right + right * right) / _QUADRATIC_MEAN_DIVISOR
                     + g)
    else:
        def density(x):
            return a * x + b * x * x / 2.0 + g
        per_width = 0.5 * (density(left) + density(right))
    return float(dx * np.sum(per_width))


def _crash3_from(value: Any) -> Crash3Coefficients:
    if isinstance(value, Crash3Coefficients):
        return value
    if isinstance(value, Mapping):
        allowed = {"A_N_per_m", "B_N_per_m2", "G_N", "source"}
        extra = sorted(set(value) - allowed)
        if extra or not {"A_N_per_m", "B_N_per_m2"} <= set(value):
            raise InputError("crash3", dict(value),
                             "a mapping with A_N_per_m, B_N_per_m2 and optionally G_N, source")
        return Crash3Coefficients(**value)
    try:
        a, b = value
    except (TypeError, ValueError):
        raise InputError("crash3", value, "a Crash3Coefficients, a mapping or a pair (A [N/m], "
                                          "B [N/m^2])") from None
    return Crash3Coefficients(a, b)


def _crush_from_test(test: nhtsa.CrashTest, vehicle: int,
                     centre_u_m: float) -> tuple[CrushProfile, str]:
    """The VEHICLE record's DPD1..DPD6 over LENCNT as a profile (meanings inferred)."""
    row = _vehicle_row(test, vehicle)
    names = [f"DPD{i}" for i in range(1, N_NHTSA_CRUSH + 1)]
    for name in [*names, "LENCNT"]:
        value = row[name]
        if not (isinstance(value, (int, float, np.floating)) and math.isfinite(value)
                and value >= 0):
            raise InputError(f"{test.source}: VEHICLE[VEHNO={vehicle}].{name}", value,
                             "a crush depth / contact length >= 0 [mm] (crush='test' reads "
                             "DPD1..DPD6 and LENCNT)")
    width_m = float(row["LENCNT"]) * M_PER_MM
    if width_m <= 0:
        raise InputError(f"{test.source}: VEHICLE[VEHNO={vehicle}].LENCNT", row["LENCNT"],
                         "a damage width > 0 [mm]")
    profile = CrushProfile.from_mm([row[n] for n in names], width_m, centre_u_m,
                                   source=f"NHTSA VEHICLE record of vehicle {vehicle}: "
                                          "DPD1..DPD6 over LENCNT")
    note = (f"crush from VEHICLE[VEHNO={vehicle}] DPD1..DPD6 = "
            f"{', '.join(f'{row[n]:g}' for n in names)} mm over LENCNT = {row['LENCNT']:g} mm "
            "(field meanings inferred: reference sect. 1.3), DPD1 taken as the foremost "
            f"station, centred at u = {centre_u_m:g} m (DAMDST = {row['DAMDST']:g} not used)")
    return profile, note


# ---------------------------------------------------------------------------------------------
# Metrics of one test
# ---------------------------------------------------------------------------------------------


def _occupant_value(compute, skip_missing: bool, notes: list[str], what: str):
    """Run ``compute()``; on InputError return None and a note (or re-raise)."""
    try:
        return compute()
    except InputError as exc:
        if not skip_missing:
            raise
        notes.append(f"{what} skipped: {exc}")
        return None


def metrics_from_test(path_or_test: Any, *, params: Any = "sedan-2001", seat: Any = "01",
                      crush: Any = None, crash3: Any = None,
                      elastic_fraction: float | None = None, side: str | None = None,
                      t_end_s: float | None = None, crush_centre_u_m: float = 0.0,
                      kinematics_channels: Sequence[int] | None = None,
                      skip_missing: bool = True, assume_es2re: bool = False,
                      risk_curves: Any = None) -> dict[str, Any]:
    """Side impact metrics of one NHTSA front-to-side test, under the simulation's names.

    Parameters
    ----------
    path_or_test : str, PathLike or CrashTest
        Test folder / EV5 file / UDS file(s) (:func:`sidecrash.nhtsa.read_test`) or a test.
    params : str, Path, mapping or Vehicle
        Parameter set whose struck-car zones integrate a crush profile (default
        ``"sedan-2001"``; unused with ``crash3``).
    seat : str or int
        Seat of the dummy (``"01"`` driver).
    crush : None, "test", CrushProfile, mapping or pairs
        Permanent crush of the struck side: None (W_DB and E_SI not computed, noted);
        ``"test"`` the VEHICLE record's DPD1..DPD6 [mm] over LENCNT [mm] (meanings inferred
        by the reference; DPD1 taken as the foremost station); a :class:`CrushProfile`; or a
        mapping station u [m] -> crush [m] (profile method only unless equally spaced).
    crash3 : Crash3Coefficients, mapping or (A, B), optional
        Use :func:`crash3_energy` with these coefficients instead of the zone characteristics.
    elastic_fraction : float, optional
        Rebound correction of the profile method (default: the parameter set's).
    side : {"left", "right"}, optional
        Struck side (sill choice, sign cross-check, rib side).
    t_end_s : float, optional
        End of compression [s] to use instead of the maximum-lateral-velocity proxy.
    crush_centre_u_m : float
        Profile centre for ``crush="test"`` [m] (parameter-set frame, u forward).
    kinematics_channels : sequence of int, optional
        Curves for :func:`struck_car_kinematics` instead of the automatic choice.
    skip_missing : bool
        Missing occupant channels give NaN and a note (True) or raise (False).
    assume_es2re : bool
        Apply the ES-2re risk curves even if OCCTYP is not recognised as an ES-2re.
    risk_curves : optional
        Curve set for :func:`sidecrash.injury.es2re_risks` (default: built-in).

    Returns
    -------
    dict
        Flat mapping: identification (``source`` = "NHTSA test <no>", ``test_no``,
        ``test_configuration``, ``struck_vehicle_no``, ``struck_mass_kg``, ``seat``,
        ``dummy_type``), energies (``E_SI_kJ``, ``E_KB0_kJ``, ``E_KB_END_kJ``, ``W_DB_kJ``,
        ``W_DB_method``, per-zone ``W_DB_<zone>_kJ`` for the profile method), kinematics
        (``delta_v_B_kmh``, ``delta_v_B_long_kmh``, ``t_END_s``, ``t_END_method``,
        ``kinematics_channels``, ``kinematics_cfc``), occupant (``HIC36``, ``HIC36_t1_s``,
        ``HIC36_t2_s``, ``rib_deflection_mm``, ``P_*``) and ``notes``.

    Raises
    ------
    InputError
        Not a front-to-side test, no struck-car lateral acceleration or test mass, bad crush
        or coefficients, or (with ``skip_missing=False``) missing occupant channels.
    """
    test = path_or_test if isinstance(path_or_test, nhtsa.CrashTest) else nhtsa.read_test(
        path_or_test)
    veh = require_side_test(test)
    seat_code = nhtsa._seat_code(seat)
    notes: list[str] = []
    out: dict[str, Any] = {
        "source": f"NHTSA test {test.test_no}",
        "test_no": int(test.test_no),
        "test_configuration": str(test.test["TSTCFN"].iloc[0]).strip().upper(),
        "struck_vehicle_no": veh,
    }

    # -- struck-car kinematics (required) --------------------------------------------------
    kin = struck_car_kinematics(test, vehicle=veh, channels=kinematics_channels, side=side)
    notes.extend(kin.notes)
    side = kin.side if side is None else side
    v0_kmh = _vehicle_row(test, veh)["VEHSPD"]
    if not (isinstance(v0_kmh, (int, float, np.floating)) and math.isfinite(v0_kmh)):
        notes.append(f"VEHSPD of vehicle {veh} not given: struck car taken at rest")
        v0_kmh = 0.0
    elif v0_kmh != 0.0:
        notes.append(f"struck car moving at VEHSPD = {v0_kmh:g} km/h: lateral Delta-V taken "
                     "perpendicular to its initial velocity")
    if t_end_s is None:
        t_end, v_end, t_method = kin.t_vmax_s, kmh_to_m_s(kin.delta_v_kmh), \
            "max_lateral_velocity"
    else:
        t_end, v_end, t_method = float(t_end_s), kin.speed_at_m_s(t_end_s), "given"
    v0 = kmh_to_m_s(float(v0_kmh))
    e_kb0 = kinetic_energy_J(kin.mass_kg, 0.0, v0, 0.0, 0.0) / J_PER_KJ
    e_kb_end = kinetic_energy_J(kin.mass_kg, 0.0, v0, v_end, 0.0) / J_PER_KJ
    out.update({
        "struck_mass_kg": kin.mass_kg,
        "seat": seat_code,
        "dummy_type": "unknown",
        "E_SI_kJ": NAN,
        "E_KB0_kJ": float(e_kb0),
        "E_KB_END_kJ": float(e_kb_end),
        "W_DB_kJ": NAN,
        "W_DB_method": "none",
        "delta_v_B_kmh": kin.delta_v_kmh,
        "delta_v_B_long_kmh": kin.delta_v_long_kmh,
        "t_END_s": float(t_end),
        "t_END_method": t_method,
        "kinematics_channels": kin.description,
        "kinematics_cfc": kin.cfc,
    })

    # -- deformation work -------------------------------------------------------------------
    if isinstance(crush, str):
        if crush != "test":
            raise InputError("crush", crush, "None, 'test', a CrushProfile or a mapping "
                                             "station u [m] -> crush [m]")
        crush, note = _crush_from_test(test, veh, crush_centre_u_m)
        notes.append(note)
    if crush is None:
        notes.append("no crush profile given: W_DB_kJ and E_SI_kJ not computed")
    elif crash3 is not None:
        coeff = _crash3_from(crash3)
        if isinstance(crush, CrushProfile):
            depths, width = list(crush.crush_m), crush.width_m
            out.update(crush_width_m=width, crush_centre_u_m=crush.centre_u_m,
                       crush_source=crush.source)
        else:
            u, c = _profile_arrays(crush)
            steps = np.diff(u)
            if not np.allclose(steps, steps[0], rtol=EQUAL_SPACING_RTOL):
                raise InputError("crush", dict(zip(u.tolist(), c.tolist())),
                                 "equally spaced stations for the CRASH3 method")
            depths, width = list(c[::-1]), float(u[-1] - u[0])  # C1 foremost
        w_db_J = crash3_energy(depths, width, coeff.A_N_per_m, coeff.B_N_per_m2, coeff.G_N)
        out.update(W_DB_kJ=w_db_J / J_PER_KJ, W_DB_method="crash3")
        notes.append(f"CRASH3 coefficients A = {coeff.A_N_per_m:g} N/m, B = "
                     f"{coeff.B_N_per_m2:g} N/m^2 ({coeff.source}); residual crush, no rebound "
                     "correction")
    else:
        work = deformation_work_from_profile(params, crush, elastic_fraction=elastic_fraction)
        out.update(W_DB_kJ=work.total_J / J_PER_KJ, W_DB_method="profile",
                   W_DB_params=work.params_name, crush_elastic_fraction=work.elastic_fraction)
        if isinstance(crush, CrushProfile):
            out.update(crush_width_m=crush.width_m, crush_centre_u_m=crush.centre_u_m,
                       crush_source=crush.source)
        for name, value in work.zone_work_J.items():
            out[f"W_DB_{name}_kJ"] = value / J_PER_KJ
        notes.extend(work.notes)
        notes.append(f"W_DB from the zone characteristics of {work.params_name} (not of the "
                     "tested car unless it is that car)")
    if math.isfinite(out["W_DB_kJ"]):
        out["E_SI_kJ"] = out["E_KB_END_kJ"] - out["E_KB0_kJ"] + out["W_DB_kJ"]

    # -- occupant ---------------------------------------------------------------------------
    occtyp = _occupant_value(lambda: test.occupant_type(seat_code, vehicle=veh), skip_missing,
                             notes, f"occupant at seat {seat_code}")
    es2re = False
    if occtyp is not None:
        out["dummy_type"] = nhtsa.dummy_family(occtyp)
        es2re = nhtsa.is_es2re(occtyp) or assume_es2re
        if not es2re:
            notes.append(f"dummy OCCTYP {occtyp!r} is not an ES-2re: ES-2re risk curves not "
                         "applied (assume_es2re=True to apply them)")
    head = _occupant_value(
        lambda: nhtsa.head_resultant_g(test, seat_code, DEFAULT_CFC["head_acceleration"],
                                       vehicle=veh), skip_missing, notes, "HIC36")
    if head is not None:
        result = injury.hic(head[0], head[1], window_s=injury.HIC36_WINDOW_S)
        out.update(HIC36=float(result.value), HIC36_t1_s=float(result.t1_s),
                   HIC36_t2_s=float(result.t2_s))
    else:
        out.update(HIC36=NAN, HIC36_t1_s=NAN, HIC36_t2_s=NAN)
    rib = _occupant_value(
        lambda: nhtsa.rib_deflection_mm(test, seat_code, vehicle=veh, side=side,
                                        cfc=DEFAULT_CFC["rib_deflection"]),
        skip_missing, notes, "rib_deflection_mm")
    if rib is not None and rib < 0.0:
        notes.append(f"ribs never compressed under the NHTSA sign (compression negative; max "
                     f"{rib:.3g} mm): rib_deflection_mm set to 0, check the sign")
        rib = 0.0
    out["rib_deflection_mm"] = NAN if rib is None else float(rib)
    hic_ok, rib_ok = math.isfinite(out["HIC36"]), math.isfinite(out["rib_deflection_mm"])
    risks = injury.es2re_risks(out["HIC36"] if hic_ok else 0.0,
                               out["rib_deflection_mm"] if rib_ok else 0.0, curves=risk_curves)
    for key, value in risks.items():
        region = key.split("_")[1]
        usable = es2re and {"head": hic_ok, "torso": rib_ok, "joint": hic_ok and rib_ok}[region]
        out[key] = float(value) if usable else NAN
    out["notes"] = NOTES_SEPARATOR.join(notes)
    return out


# ---------------------------------------------------------------------------------------------
# Tables of already-derived metrics
# ---------------------------------------------------------------------------------------------

#: File suffixes read by :func:`metrics_table`.
TABLE_SUFFIXES = MappingProxyType({".csv": "csv", ".yaml": "yaml", ".yml": "yaml"})

#: Comment marker of CSV metrics tables (lines starting with it are skipped).
CSV_COMMENT = "#"


def _column_kind(path: Path, line: int, column: str) -> str:
    """``numeric``, ``risk``, ``zone`` or ``text`` for an allowed column; else InputError."""
    if column in METRIC_COLUMNS:
        return "numeric"
    if column in TEXT_COLUMNS:
        return "text"
    if _RISK_RE.match(column):
        return "risk"
    if _ZONE_WORK_RE.match(column):
        return "zone"
    known = [*METRIC_COLUMNS, *TEXT_COLUMNS]
    for name in known:
        if column.lower() == name.lower():
            raise InputError(f"{path}:{line}: column {column!r}", column,
                             f"{name!r} (names are case-sensitive)")
    for stem, unit in _UNIT_STEMS.items():
        prefix = stem + "_"
        if column.lower().startswith(prefix.lower()) and "_" not in column[len(prefix):]:
            raise InputError(f"{path}:{line}: column {column!r}",
                             f"unit {column[len(prefix):]!r}",
                             f"{stem}_{unit} (unit {unit}; convert the values)")
    zone = re.match(r"^W_DB_([A-Za-z][A-Za-z0-9]*)_(.+)$", column)
    if zone:
        raise InputError(f"{path}:{line}: column {column!r}", f"unit {zone.group(2)!r}",
                         f"W_DB_{zone.group(1)}_kJ (unit kJ)")
    raise InputError(f"{path}:{line}: column {column!r}", column,
                     "one of: " + ", ".join(known)
                     + ", P_head|torso|joint_AIS<n>, W_DB_<zone>_kJ")


def _cell(path: Path, line: int, column: str, kind: str, raw: Any) -> Any:
    """Convert and check one cell."""
    where = f"{path}:{line}: column {column!r}"
    empty = raw is None or (isinstance(raw, str) and raw.strip() == "")
    if kind == "text":
        if column == "source" and empty:
            raise InputError(where, raw, "a non-empty provenance (who published the numbers)")
        return "" if empty else str(raw).strip()
    if empty:
        return NAN
    if isinstance(raw, (bool, np.bool_)):
        raise InputError(where, raw, "a number")
    try:
        x = float(raw)
    except (TypeError, ValueError):
        unit = METRIC_COLUMNS[column].unit if column in METRIC_COLUMNS else (
            "kJ" if kind == "zone" else "-")
        raise InputError(where, raw, f"a number (unit {unit} is in the column name; write "
                                     "the value without a unit)") from None
    if not math.isfinite(x):
        raise InputError(where, raw, "a finite number or an empty cell")
    if kind == "risk":
        if not 0.0 <= x <= 1.0:
            raise InputError(where, raw, "a probability 0 <= P <= 1 (a fraction, not %)")
        return x
    if kind == "zone":
        if x < 0.0:
            raise InputError(where, raw, "a work >= 0 [kJ]")
        return x
    spec = METRIC_COLUMNS[column]
    unit = f" [{spec.unit}]" if spec.unit else ""
    if spec.minimum is not None and x < spec.minimum:
        raise InputError(where, raw, f"a number >= {spec.minimum:g}{unit}")
    if spec.maximum is not None and x > spec.maximum:
        raise InputError(where, raw, f"a number <= {spec.maximum:g}{unit}")
    if column in _INTEGER_COLUMNS and x != int(x):
        raise InputError(where, raw, "an integer")
    return x


def _read_csv_rows(path: Path, text: str) -> tuple[list[str], int, list[tuple[int, list[str]]]]:
    reader = csv.reader(text.splitlines(keepends=True))
    header = None
    header_line = 0
    rows = []
    for fields in reader:
        line = reader.line_num
        if not fields or all(f.strip() == "" for f in fields):
            continue
        if fields[0].lstrip().startswith(CSV_COMMENT):
            continue
        if header is None:
            header, header_line = [f.strip() for f in fields], line
            continue
        if len(fields) != len(header):
            raise InputError(f"{path}:{line}: row", f"{len(fields)} fields",
                             f"{len(header)} comma-separated fields, as the header on line "
                             f"{header_line}")
        rows.append((line, fields))
    if header is None:
        raise InputError(str(path), "no header line", "a CSV header with a 'source' column")
    return header, header_line, rows


def _read_yaml_rows(path: Path, text: str) -> tuple[list[str], int, list[tuple[dict, dict]]]:
    try:
        data, root = load_document(text, str(path))
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark is not None else 1
        raise InputError(f"{path}:{line}", getattr(exc, "problem", None) or "invalid YAML",
                         "valid YAML") from None
    node = root
    if isinstance(data, Mapping) and set(data) == {"metrics"}:
        data = data["metrics"]
        node = next(v for k, v in root.value if k.value == "metrics")
    if not isinstance(data, list) or not data:
        raise InputError(str(path), type(data).__name__,
                         "a non-empty list of rows (mappings), or {metrics: [rows]}")
    columns: list[str] = []
    rows = []
    for entry, item in zip(data, node.value):
        line = item.start_mark.line + 1
        if not isinstance(entry, Mapping):
            raise InputError(f"{path}:{line}: row", entry, "a mapping column -> value")
        lines = {}
        for key_node, value_node in item.value:
            lines[str(key_node.value)] = value_node.start_mark.line + 1
        for key in entry:
            if str(key) not in columns:
                columns.append(str(key))
        rows.append(({str(k): v for k, v in entry.items()}, lines | {"": line}))
    return columns, (node.start_mark.line + 1), rows


def metrics_table(path: str | os.PathLike) -> pd.DataFrame:
    """Read and validate a table of already-derived side impact metrics (CSV or YAML).

    Columns are those of :func:`metrics_from_test` (the simulation summary's names, units in
    the names): :data:`METRIC_COLUMNS` (numbers), :data:`TEXT_COLUMNS`, ``P_<region>_AIS<n>``
    (probabilities as fractions) and ``W_DB_<zone>_kJ``.  ``source`` is required in every row
    (the provenance of the published numbers).  Empty numeric cells are NaN.

    CSV: a header line, then one row per test; lines starting with ``#`` are comments.  YAML:
    a list of mappings (or ``{metrics: [...]}``), one mapping per test.

    Parameters
    ----------
    path : str or PathLike
        ``*.csv``, ``*.yaml`` or ``*.yml``.

    Returns
    -------
    pandas.DataFrame
        One row per test; numeric columns float64, text columns str.  ``attrs["units"]`` maps
        each column to its unit and ``attrs["source_file"]`` is the path.

    Raises
    ------
    InputError
        Unreadable file, no ``source`` column or an empty source, an unknown column, a column
        whose name carries a wrong unit (``E_SI_J``, ``delta_v_B_mph``), a non-numeric or
        out-of-range value: the message names the file, the line and the column.
    """
    p = Path(path)
    kind = TABLE_SUFFIXES.get(p.suffix.lower())
    if kind is None:
        raise InputError("metrics table", str(p), "a file ending in " + ", ".join(TABLE_SUFFIXES))
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError("metrics table", str(p),
                         f"a readable UTF-8 file ({type(exc).__name__})") from None
    records: list[dict[str, Any]] = []
    if kind == "csv":
        header, header_line, rows = _read_csv_rows(p, text)
        seen = set()
        for col in header:
            if col in seen:
                raise InputError(f"{p}:{header_line}: column {col!r}", col, "unique column names")
            seen.add(col)
        kinds = {col: _column_kind(p, header_line, col) for col in header}
        if "source" not in kinds:
            raise InputError(f"{p}:{header_line}: columns", header,
                             "a 'source' column (provenance of each row)")
        for line, fields in rows:
            records.append({col: _cell(p, line, col, kinds[col], raw)
                            for col, raw in zip(header, fields)})
        columns = header
    else:
        columns, _, rows = _read_yaml_rows(p, text)
        kinds = {}
        for entry, lines in rows:
            for col in entry:
                if col not in kinds:
                    kinds[col] = _column_kind(p, lines.get(col, lines[""]), col)
            if "source" not in entry:
                raise InputError(f"{p}:{lines['']}: column 'source'", None,
                                 "a 'source' entry in every row (provenance)")
            records.append({col: _cell(p, lines.get(col, lines[""]), col, kinds[col], raw)
                            for col, raw in entry.items()})
    frame = pd.DataFrame(records, columns=columns)
    units = {}
    for col in columns:
        if kinds[col] == "text":
            frame[col] = frame[col].fillna("").astype(str)
            units[col] = "text"
        else:
            frame[col] = frame[col].astype("float64")
            units[col] = (METRIC_COLUMNS[col].unit if col in METRIC_COLUMNS
                          else "kJ" if kinds[col] == "zone" else "-") or "-"
    frame.attrs["units"] = units
    frame.attrs["source_file"] = str(p)
    return frame
