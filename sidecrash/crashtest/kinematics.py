"""Struck-car kinematics of a front-to-side crash test: lateral Delta-V, t_END proxy, E_KB*.

The walk, in the order of this module: :func:`require_side_test` (an ITV or VTV test with a
struck vehicle 2), the struck car's test mass (VEHTWT), the lateral acceleration curves
(:func:`struck_car_kinematics` picks them), their CFC-filtered mean, its integral, the peak.

* **Channel.**  The lateral (``YG``) acceleration [g] of the struck vehicle at its CG (``VECG``)
  is preferred, because eq. 25 of ``Prochowski2022`` uses the CG velocity.  Without it, the mean
  of the two sill accelerometers of the struck side (``DSLF``/``DSLR`` for the left side,
  ``DSRF``/``DSRR`` for the right) is used: the mean of a front and a rear point cancels the yaw
  contribution to first order when the two are about equally far from the CG.  The struck-side
  sill may be crushed locally, so a test with a CG accelerometer gives the better rigid-body
  velocity; pass ``channels=`` to choose curves yourself.  Only usable curves (DASTAT AM/CM)
  with a signal file are used; primary (CHSTAT ``P``) curves are preferred.
* **Processing.**  Each curve is filtered with SAE J211 CFC 60 (``DEFAULT_CFC
  ["vehicle_acceleration_delta_v"]``, key ``SAEJ211``; reference ``CrashTestFormats`` sect. 3.3),
  over the whole record (pre-trigger data included, so the filter start-up lies outside the
  event), then converted to m/s^2 and integrated (trapezoid) from t = 0, the contact reference
  of NHTSA data (reference sect. 1.2 [inferred]); pre-trigger samples are not integrated.
* **Sign.**  The reference (sect. 3.3) gives SAE J211 axes (+Y to the right) as its inference
  and advises verifying the direction per test by integrating.  Here the lateral velocity is
  integrated and the **magnitude** of its largest excursion is the Delta-V; its sign is reported
  (``lateral_sign``) and, when the struck side is known, compared with the J211 expectation (a
  left-side impact pushes the car towards +Y); a mismatch is reported in ``notes``, not hidden.
* **t_END.**  The time of the maximum lateral velocity magnitude is used as a **proxy of the end
  of compression** t_END.  The struck car keeps accelerating during restitution, so this instant
  is really the separation time, at or after the true end of compression; with a restitution
  coefficient e the velocity at the true t_END is about 1/(1 + e) of the maximum (e about
  0.1-0.3 in car-to-car side impacts), i.e. E_KB* is overestimated by up to (1 + e)^2.
* **Energy.**  ``E_KB* = 0.5 m v_y(t_END)^2`` with m = VEHTWT [kg] of the struck vehicle (eq. 25
  without the yaw term).  This is the exact kinetic-energy gain when the velocity change is
  perpendicular to the initial velocity (a struck car at rest, or one moving straight ahead);
  the longitudinal velocity change and the yaw energy are neglected.

Missing struck-car acceleration channels or test mass raise :class:`InputError` naming the
channel and the file.
"""
from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from ..energy import kinetic_energy_J
from ..errors import InputError
from ..signals import DEFAULT_CFC, cfc_filter, integrate
from ..units import G_ACCEL_m_s2, J_PER_KJ, m_s_to_kmh
from .channels import G_UNITS, check_side, check_time_base, rib_sides
from .model import TWO_VEHICLE_CONFIGURATIONS, CrashTest, finite, vehicle_row

__all__ = [
    "StruckKinematics",
    "struck_car_kinematics",
    "require_side_test",
    "struck_mass_kg",
    "SIDE_TEST_CONFIGURATIONS",
    "SILL_ATTACHMENTS",
    "CG_ATTACHMENT",
]

#: Front-to-side configurations with a bullet vehicle 1 and a struck vehicle 2 (UDS rule [S1]
#: of the reference; ITV impactor into vehicle, VTV vehicle into vehicle).
SIDE_TEST_CONFIGURATIONS = TWO_VEHICLE_CONFIGURATIONS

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

#: Separator of the ``kinematics_channels`` column.
CHANNEL_SEPARATOR = ", "

NAN = float("nan")

# ---------------------------------------------------------------------------------------------
# Side-test check
# ---------------------------------------------------------------------------------------------


def require_side_test(test: CrashTest) -> int:
    """Check that ``test`` is a front-to-side test with a struck vehicle 2; return its VEHNO.

    Raises
    ------
    InputError
        The test configuration is not one of :data:`SIDE_TEST_CONFIGURATIONS` (e.g. VTB, a
        frontal barrier test), or the VEHICLE table has no vehicle 2.
    """
    config = str(test.test["TSTCFN"].iloc[0]).strip().upper() if len(test.test) else ""
    numbers = [int(n) for n in test.vehicles["VEHNO"]]
    described = CONFIGURATION_DESCRIPTIONS.get(config, "unknown configuration")
    accepted = ", ".join(f"{c} = {CONFIGURATION_DESCRIPTIONS[c]}" for c in SIDE_TEST_CONFIGURATIONS)
    rules = ((config in SIDE_TEST_CONFIGURATIONS, "TEST.TSTCFN", config,
              f"a front-to-side test ({accepted}) "
              f"with a struck vehicle {STRUCK_VEHICLE_NO}; test {test.test_no} is {config} "
              f"({described}) with vehicle(s) {numbers}: not a side test, no struck vehicle "
              f"{STRUCK_VEHICLE_NO}"),
             (STRUCK_VEHICLE_NO in numbers, "VEHICLE.VEHNO", numbers,
              f"a struck vehicle {STRUCK_VEHICLE_NO} in the VEHICLE table of this "
              f"{config} test (vehicle 1 is the bullet)"))
    for ok, key, value, allowed in rules:  # in order: the configuration, then its vehicle
        if not ok:
            raise InputError(f"{test.source}: {key}", value, allowed)
    return STRUCK_VEHICLE_NO


def struck_mass_kg(test: CrashTest, vehicle: int) -> float:
    """Test mass VEHTWT of vehicle ``vehicle`` [kg] (> 0)."""
    return finite(f"{test.source}: VEHICLE[VEHNO={vehicle}].VEHTWT", vehicle_row(test, vehicle)["VEHTWT"],
                  minimum=0.0, exclusive=True, allowed="the test mass of the struck vehicle, a number > 0 [kg]")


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
        t = finite("t_end_s", t_s, minimum=lo, maximum=hi, allowed=f"a time within the integrated record "
                                                                     f"[{lo:g}, {hi:g}] s")
        return abs(float(np.interp(t, self.t_s, self.v_lat_m_s)))


def _is_g(test: CrashTest, curve: int) -> bool:
    return str(test.row(curve)["YUNITS"]).strip().upper() in G_UNITS


def _usable_curve(test: CrashTest, vehicle: int, attachment: str, axis: str) -> int | None:
    """The usable, present g-unit curve at a vehicle point (primary preferred), or None."""
    found = [c for c in test.find_channels(vehicle=vehicle, attachment=attachment, axis=axis,
                                           present_only=True) if _is_g(test, c)]
    primary = [c for c in found if str(test.row(c)["CHSTAT"]).strip().upper() == "P"]
    return (primary or found or [None])[0]


def _listed_state(test: CrashTest, vehicle: int, attachments: Iterable[str],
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


def _select_lateral_curves(test: CrashTest, vehicle: int, side: str | None,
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
            ribs = rib_sides(test, vehicle)
            if len(ribs) == 1:
                side = ribs[0]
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


def _filtered_mean_m_s2(test: CrashTest, curves: Sequence[int],
                        cfc: int) -> tuple[np.ndarray, np.ndarray]:
    """Mean of the CFC-filtered accelerations of ``curves`` [m/s^2] on their common time base."""
    t_ref = None
    total = None
    for curve in curves:
        chan = test.channel(curve)
        if t_ref is None:
            t_ref = chan.t_s
        else:
            check_time_base(chan, t_ref, f"curve {curves[0]}, to average them")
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


def struck_car_kinematics(test: CrashTest, *, vehicle: int | None = None,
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
    check_side(side, allow_none=True)
    notes: list[str] = []
    mass = (struck_mass_kg(test, veh) if mass_kg is None
            else finite("mass_kg", mass_kg, minimum=0.0, exclusive=True, unit="kg"))
    if channels is not None:
        curves = [int(c) for c in channels]
        rows = {c: test.row(c) for c in curves}
        wrong = next((c for c, row in rows.items() if int(row["VEHNO"]) != veh
                      or str(row["AXIS"]).strip().upper() != LATERAL_AXIS or not _is_g(test, c)), None)
        rules = ((bool(curves), "channels", list(channels), "at least one curve number"),
                 (wrong is None, f"{test.source}: curve {wrong}",
                  None if wrong is None else f"VEHNO {rows[wrong]['VEHNO']}, AXIS {rows[wrong]['AXIS']}, "
                                             f"YUNITS {rows[wrong]['YUNITS']}",
                  f"a {LATERAL_AXIS} acceleration in g of vehicle {veh}"))
        for ok, name, value, allowed in rules:  # the given curves
            if not ok:
                raise InputError(name, value, allowed)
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

