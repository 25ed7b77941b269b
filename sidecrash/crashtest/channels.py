"""Measurement points of a side test: the head resultant and the rib deflection of a dummy.

Channels are picked with :meth:`~sidecrash.crashtest.model.CrashTest.pick_channel` (usable
status, a signal file, primary preferred), filtered with SAE J211 channel frequency classes
(:func:`sidecrash.signals.cfc_filter`, key ``SAEJ211`` in ``docs/references.md``) and combined
sample by sample on one time base (:func:`check_time_base`).

ES-2re rib deflection channels (``RBLU/RBLM/RBLL``, ``RBRU/RBRM/RBRL``, sensor type DS, mm)
are expected to read **negative in compression** (NHTSA/ISO practice per the reference
``CrashTestFormats`` sect. 3.3, which advises checking this per test);
:func:`rib_deflection_mm` returns the largest compression as a positive number.
"""
from __future__ import annotations

import math
from types import MappingProxyType
from typing import Any

import numpy as np

from ..errors import InputError
from ..signals import DEFAULT_CFC, cfc_filter, resultant
from .model import Channel, CrashTest, seat_code

__all__ = [
    "check_time_base",
    "rib_sides",
    "check_side",
    "head_resultant_g",
    "rib_deflection_mm",
    "RIB_ATTACHMENTS",
    "HEAD_ATTACHMENT",
    "HEAD_AXES",
    "G_UNITS",
    "MM_UNITS",
]

#: ES-2re rib attachment codes per struck side, in the order upper, middle, lower.
RIB_ATTACHMENTS = MappingProxyType({
    "left": ("RBLU", "RBLM", "RBLL"),
    "right": ("RBRU", "RBRM", "RBRL"),
})

#: Sign of rib compression in NHTSA / ISO data (reference sect. 3.3: compression negative;
#: pyisomme's R95 limits treat -42 mm as the failure side) [-].
RIB_COMPRESSION_SIGN = -1

#: Head accelerometer attachment and its local axes.
HEAD_ATTACHMENT = "HDCG"
HEAD_AXES = ("XL", "YL", "ZL")

#: Accepted spellings of acceleration units in g.
G_UNITS = frozenset({"G'S", "G", "GS", "G'"})

#: Accepted spellings of millimetres.
MM_UNITS = frozenset({"MM", "MILLIMETERS", "MILLIMETER", "MILLIMETRES", "MILLIMETRE"})


def check_time_base(channel: Channel, t_ref_s: np.ndarray, reference: str) -> None:
    """Raise one InputError unless ``channel`` is sampled at the times ``t_ref_s`` [s] of
    ``reference`` (channels are combined sample by sample)."""
    if channel.t_s.shape != t_ref_s.shape or not np.allclose(channel.t_s, t_ref_s):
        raise InputError(f"{channel.source}: curve {channel.curve_no} time base",
                         f"{channel.t_s.size} samples from {channel.t_s[0]!r} s",
                         f"the time base of {reference} ({t_ref_s.size} samples from {t_ref_s[0]!r} s)")


def check_side(side: Any, allow_none: bool = False) -> None:
    """One InputError unless ``side`` is a struck side of :data:`RIB_ATTACHMENTS` (``left`` or
    ``right``; None too with ``allow_none``)."""
    if not ((side is None and allow_none) or side in RIB_ATTACHMENTS):
        raise InputError("side", side, "one of: " + ", ".join(RIB_ATTACHMENTS))


def rib_sides(test: CrashTest, vehicle: int, seat: Any = None) -> list[str]:
    """Sides (``left``/``right``, :data:`RIB_ATTACHMENTS`) with rib channels listed for
    ``vehicle`` (at ``seat``; any seat if None), whatever their status."""
    return [side for side, ribs in RIB_ATTACHMENTS.items()
            if any(test.find_channels(vehicle=vehicle, attachment=att, location=seat,
                                      include_flagged=True) for att in ribs)]


def head_resultant_g(test: CrashTest, seat: Any, cfc: int = DEFAULT_CFC["head_acceleration"],
                     *, vehicle: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """CFC-filtered resultant head CG acceleration of one occupant.

    The HDCG channels with axes XL, YL, ZL at ``seat`` are picked with
    :meth:`CrashTest.pick_channel` (usable, primary preferred), each filtered with
    :func:`~sidecrash.signals.cfc_filter`, then combined with
    :func:`~sidecrash.signals.resultant`.

    Parameters
    ----------
    test : CrashTest
        The test.
    seat : str or int
        Occupant seat code (``"01"`` driver).
    cfc : int
        Channel frequency class (default 1000, for HIC).
    vehicle : int, optional
        VEHNO (default :meth:`CrashTest.struck_vehicle_no`).

    Returns
    -------
    t_s : ndarray
        Sample times [s].
    a_g : ndarray
        Resultant acceleration [g].
    """
    veh = test.struck_vehicle_no() if vehicle is None else int(vehicle)
    components = []
    t_ref = None
    for axis in HEAD_AXES:
        number = test.pick_channel(vehicle=veh, attachment=HEAD_ATTACHMENT, axis=axis,
                                   location=seat, units=G_UNITS)
        chan = test.channel(number)
        if t_ref is None:
            t_ref = chan.t_s
        else:
            check_time_base(chan, t_ref, f"the {HEAD_AXES[0]} head channel")
        components.append(cfc_filter(chan.t_s, chan.values, cfc))
    return t_ref.copy(), resultant(*components)


def rib_deflection_mm(test: CrashTest, seat: Any, *, vehicle: int | None = None,
                      side: str | None = None, cfc: int = DEFAULT_CFC["rib_deflection"],
                      compression_sign: int = RIB_COMPRESSION_SIGN) -> float:
    """Largest ES-2re rib compression of one occupant, as a positive number [mm].

    Each of the three ribs (upper, middle, lower; :data:`RIB_ATTACHMENTS`) is filtered with
    ``cfc`` (default CFC 180), multiplied by ``compression_sign`` and the maximum over time
    and ribs is returned.  NHTSA/ISO practice records compression as **negative**
    (``compression_sign=-1``, reference sect. 3.3); the reference recommends checking this
    per test, so pass ``compression_sign=+1`` for a test that records compression as
    positive.  A negative result means the ribs never compressed under the chosen sign.

    Parameters
    ----------
    test : CrashTest
        The side test.
    seat : str or int
        Seat code of the dummy (``"01"`` driver).
    vehicle : int, optional
        VEHNO (default :meth:`CrashTest.struck_vehicle_no`).
    side : {"left", "right"}, optional
        Instrumented rib side; by default the only side that has rib channels.
    cfc : int
        Channel frequency class [-].
    compression_sign : {-1, +1}
        Sign of compression in the data [-].

    Returns
    -------
    float
        Maximum rib compression [mm].
    """
    veh = test.struck_vehicle_no() if vehicle is None else int(vehicle)
    sides = rib_sides(test, veh, seat) if side is None else [side]
    rules = ((compression_sign in (-1, 1), "compression_sign", compression_sign, "-1 or +1"),
             (len(sides) == 1, f"{test.source}: side", sides or None,
              f"exactly one instrumented rib side at seat {seat_code(seat)} of vehicle "
              f"{veh} (pass side='left' or 'right'); codes: "
              + ", ".join(f"{k}={'/'.join(v)}" for k, v in RIB_ATTACHMENTS.items())))
    for ok, field, value, allowed in rules:  # the arguments, then the side the test gives
        if not ok:
            raise InputError(field, value, allowed)
    side = sides[0]
    check_side(side)
    worst = -math.inf
    for attachment in RIB_ATTACHMENTS[side]:
        number = test.pick_channel(vehicle=veh, attachment=attachment, location=seat,
                                   units=MM_UNITS)
        chan = test.channel(number)
        filtered = cfc_filter(chan.t_s, chan.values, cfc)
        worst = max(worst, float(np.max(compression_sign * filtered)))
    return worst

