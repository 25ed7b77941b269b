"""Dummy model in the struck car (the paper's sect. 2.2, eqs. 11-17 and 19-20).

Each body part (head, torso) is a solid D of mass M_D at (u_BD, v_BD) in the struck car's frame,
held by a seat spring-damper in u and v (k_uB1, d_uB1, k_vB1, d_vB1, eqs. 11-12) and pushed by
the deforming side through a compression-only spring-damper (k_vB2 and a damper, eq. 13) once
the clearance Delta_v is used up.

The motion is solved in the moving, rotating frame of car B. With r the dummy position relative
to B's centre of gravity in B's axes, S the 90 degree rotation and Phi_B, psi_B as in eq. 5,
Newton's law M_D x_D'' = Phi_B f_D (eqs. 14-16) with the kinematics of eq. 17 extended by the
relative terms gives

    r'' = f_D / M_D - Phi_B^T a_CB - psi_B'' S r + psi_B'^2 r - 2 psi_B' S r'

(the last term is the Coriolis acceleration; eq. 17 is the case r' = 0). The resultant
acceleration of the solid in the inertial frame, eq. 19, is |f_D| / M_D.

Door contact (eq. 13, sign corrected as in docs/model.md): with eta the lateral coordinate
pointing out of the struck side and eta_c the inner side surface at the dummy's station, the gap
is g = eta_c - eta_D - w_D (= Delta_v at t = 0). For g < 0 the door pushes along -eta with the
penetration delta = -g. Eq. 13 takes a linear damper d_vB2 delta'; the door reaches the solid
at several m/s, so that damper is an impact at first touch (a force jump of d_vB2 times the
approach speed, tens of kN for the torso, and an acceleration peak that does not converge with
the time step). Its damping is therefore scaled by the penetration, as in the Hunt-Crossley model
(Hunt and Crossley 1975, J. Appl. Mech. 42(2), 440-445, with n = 1):

    f_vB2 = max(0, k_vB2 delta (1 + alpha delta')),

zero at first touch, dissipative while the door presses in, never pulling while it recedes
(the max). alpha [s/m] is the hysteresis damping factor; for a coefficient of restitution e of
the contact at an approach speed v, Lankarani and Nikravesh (1990, J. Mech. Des. 112(3),
369-376) give alpha = 3 (1 - e^2) / (4 v). The seat springs of eqs. 11-12 act from t = 0 on
the displacement from the initial position, so they have no first-touch jump and keep their
linear dampers. Rib (torso) deflection, eq. 20, is max(delta) = max(-g).

Integration: fixed-step classic Runge-Kutta (RK4) on the collision's time grid, with
:data:`SUBSTEPS` equal substeps per collision step and the car's motion interpolated linearly
within each step (:func:`integrate_solid`). A fixed-step scheme, unlike an adaptive one, is
the same algorithm in the readable path and in the compiled kernel
(:mod:`sidecrash.kernel` compiles :func:`integrate_solid` itself), so both give the same
result to rounding.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from .units import G_ACCEL_m_s2
from .errors import InputError
from . import schema

__all__ = ["EDGE_BLEND_m", "SUBSTEPS", "DummySolid", "OccupantInput", "OccupantResult", "dummy_from_params",
           "integrate_solid", "simulate_solid", "station_depth", "SOLID_NAMES"]

#: Body parts of the dummy model.
SOLID_NAMES = ("head", "torso")

#: Half length of the band at a zone edge over which the intrusion at a dummy station is
#: blended from one zone's depth to the next one's [m] (estimated: about a door-frame width).
EDGE_BLEND_m = 0.1

#: RK4 substeps per step of the input time grid [-] (peak loads within 0.5 % of 4x finer
#: substeps, tested).
SUBSTEPS = 4

# Layout of the parameter vector of :func:`integrate_solid`.
_P_MASS, _P_KU, _P_DU, _P_KV, _P_DV, _P_KDOOR, _P_ALPHA, _P_HALF, _P_U0, _P_V0, _P_SIGN, _P_CGV = range(12)
# Columns of the input table of :func:`integrate_solid`.
_IN_ETA_C, _IN_ETA_C_RATE, _IN_OMEGA, _IN_ALPHA, _IN_AU, _IN_AV = range(6)

#: Schema of a parameter set's ``dummy`` entry (``$defs/dummy`` of the parameter-set schema): the
#: solids' keys, their types and ranges are stated there once.
DUMMY_SCHEMA = schema.subschema("params", "dummy")
_KEYS = tuple(schema.load_schema("params")["$defs"]["solid"]["required"])


@dataclass(frozen=True)
class DummySolid:
    """Parameters of one dummy solid (head or torso).

    Attributes
    ----------
    name : str
    mass_kg : float
        M_D [kg].
    u_m, v_m : float
        Initial position (u_BD, v_BD) in car B's frame (origin at the outline centre) [m]; v_m is
        for a dummy on the left side of the car.
    half_width_m : float
        w_D, centre to outer surface toward the door [m].
    clearance_m : float
        Delta_v, gap to the side at t = 0 [m].
    k_u_N_per_m, d_u_N_s_per_m, k_v_N_per_m, d_v_N_s_per_m : float
        Seat spring and damper in u and v (eqs. 11-12) [N/m], [N s/m].
    k_door_N_per_m : float
        Side contact stiffness k_vB2 (eq. 13) [N/m].
    door_damping_s_per_m : float
        Hunt-Crossley damping factor alpha of the side contact [s/m]: the contact force is
        k_vB2 delta (1 + alpha delta').
    intrusion_factor : float
        Inner-side intrusion at this solid's height per unit crush depth at the station [-].
    """

    name: str
    mass_kg: float
    u_m: float
    v_m: float
    half_width_m: float
    clearance_m: float
    k_u_N_per_m: float
    d_u_N_s_per_m: float
    k_v_N_per_m: float
    d_v_N_s_per_m: float
    k_door_N_per_m: float
    door_damping_s_per_m: float
    intrusion_factor: float


def dummy_from_params(spec: Mapping[str, Any]) -> dict[str, DummySolid]:
    """Build the head and torso solids from a parameter set's ``dummy`` entry."""
    schema.validate(spec, DUMMY_SCHEMA, "dummy")
    return {name: DummySolid(name, **{key: float(spec["solids"][name][key]) for key in _KEYS}) for name in SOLID_NAMES}


def station_depth(u_station_m: float, zone_u_m: np.ndarray, depth_m: np.ndarray, blend_m: float) -> np.ndarray:
    """Crush depth of the struck side at a station along the car [m].

    Inside a zone the zone's depth applies; within ``blend_m`` of an edge between two zones the
    depth is blended linearly from one zone's value to the next one's.

    Parameters
    ----------
    u_station_m : float
        Station u [m] in car B's frame.
    zone_u_m : ndarray (n_zones, 2)
        Front and rear u of each zone [m], zones ordered front to rear.
    depth_m : ndarray (n_t, n_zones)
        Zone depths c_Bs(t) [m].
    blend_m : float
        Half length of the blend band at each zone edge [m].
    """
    front, rear = zone_u_m[:, 0], zone_u_m[:, 1]
    inside = np.flatnonzero((u_station_m <= front) & (u_station_m >= rear))
    if inside.size == 0:
        raise InputError("dummy.solids.*.u_m", u_station_m, "a station within the struck car's zones")
    i = int(inside[0])
    depth = depth_m[:, i]
    # Edge behind (toward the rear) and in front of the station.
    for j, edge in ((i + 1, rear[i]), (i - 1, front[i])):
        if 0 <= j < len(front) and abs(u_station_m - edge) < blend_m:
            w = 0.5 * (1 - abs(u_station_m - edge) / blend_m)  # 0.5 at the edge, 0 at blend_m
            depth = (1 - w) * depth + w * depth_m[:, j]
    return depth


@dataclass(frozen=True)
class OccupantInput:
    """Motion of car B and the side intrusion at the dummy's station, sampled on a time grid.

    Attributes
    ----------
    t_s : ndarray (n,)
    psi_rad, omega_rad_s, alpha_rad_s2 : ndarray (n,)
        Heading, yaw rate and yaw acceleration of car B.
    a_cg_m_s2 : ndarray (n, 2)
        Acceleration of B's centre of gravity in the global frame [m/s^2].
    cg_m : ndarray (2,)
        B's CG in its own frame [m].
    side_sign : float
        +1 for a left-side impact, -1 for a right-side impact.
    side_surface_eta_m : float
        Lateral coordinate of the undeformed struck side, outward positive [m] (W/2).
    intrusion_m : ndarray (n,)
        Crush depth of the struck side at the station [m].
    """

    t_s: np.ndarray
    psi_rad: np.ndarray
    omega_rad_s: np.ndarray
    alpha_rad_s2: np.ndarray
    a_cg_m_s2: np.ndarray
    cg_m: np.ndarray
    side_sign: float
    intrusion_m: np.ndarray


@dataclass
class OccupantResult:
    """Time histories and indicators of one dummy solid (SI units unless named)."""

    name: str
    t_s: np.ndarray
    u_m: np.ndarray
    v_m: np.ndarray
    v_side_m: np.ndarray          # v_Bc(t), inner side surface in car B's frame
    gap_m: np.ndarray
    door_force_N: np.ndarray      # magnitude of the side's push (>= 0)
    acceleration_g: np.ndarray    # resultant inertial acceleration (eq. 19)
    contact_time_s: float         # first door contact (nan if none)
    peak_door_force_N: float

    @property
    def deflection_mm(self) -> np.ndarray:
        """Compression of the solid by the side, max(0, -g) [mm] (eq. 20 before the max)."""
        return np.maximum(0.0, -self.gap_m) * 1e3


def solid_forces(p: np.ndarray, u: float, v: float, du: float, dv: float, eta_c: float, eta_c_rate: float):
    """Seat and door forces on a solid in car B's axes [N], its gap g [m] and the door's push [N].

    Parameters
    ----------
    p : ndarray
        Parameter vector of :func:`integrate_solid`.
    u, v : float
        Position relative to B's CG in B's axes [m].
    du, dv : float
        Its rate [m/s].
    eta_c, eta_c_rate : float
        Outward coordinate of the inner side surface [m] and its rate [m/s].

    Returns
    -------
    f_u, f_v, gap, door : float
        Force components [N], gap g [m], magnitude of the door's push (>= 0) [N].
    """
    sign = p[_P_SIGN]
    f_u = -p[_P_KU] * (u - p[_P_U0]) - p[_P_DU] * du
    f_v = -p[_P_KV] * (v - p[_P_V0]) - p[_P_DV] * dv
    eta = sign * (v + p[_P_CGV])
    gap = eta_c - eta - p[_P_HALF]
    door = 0.0
    if gap < 0:
        gap_rate = eta_c_rate - sign * dv
        # Hunt-Crossley: -k delta (1 + alpha delta') with delta = -g, never pulling.
        door = min(0.0, p[_P_KDOOR] * gap * (1.0 - p[_P_ALPHA] * gap_rate))
    return f_u, f_v + sign * door, gap, -door


def solid_rate(p, t, inputs, slopes, i, ti, u, v, du, dv):
    """Time derivative (u', v', u'', v'') [m/s, m/s, m/s^2, m/s^2] of a solid at time ti [s]
    within input interval i (the right-hand side of :func:`integrate_solid`; public so that
    :mod:`sidecrash.kernel` can compile it)."""
    h = ti - t[i]
    eta_c = inputs[i, _IN_ETA_C] + h * slopes[i, _IN_ETA_C]
    eta_c_rate = inputs[i, _IN_ETA_C_RATE] + h * slopes[i, _IN_ETA_C_RATE]
    w = inputs[i, _IN_OMEGA] + h * slopes[i, _IN_OMEGA]
    al = inputs[i, _IN_ALPHA] + h * slopes[i, _IN_ALPHA]
    au = inputs[i, _IN_AU] + h * slopes[i, _IN_AU]
    av = inputs[i, _IN_AV] + h * slopes[i, _IN_AV]
    f_u, f_v, _, _ = solid_forces(p, u, v, du, dv, eta_c, eta_c_rate)
    m = p[_P_MASS]
    # r'' = f/M - a_C(B axes) - alpha S r + omega^2 r - 2 omega S r'
    ddu = f_u / m - au + al * v + w * w * u + 2 * w * dv
    ddv = f_v / m - av - al * u + w * w * v - 2 * w * du
    return du, dv, ddu, ddv


def integrate_solid(p: np.ndarray, t: np.ndarray, inputs: np.ndarray, substeps: int) -> np.ndarray:
    """Fixed-step RK4 of one solid on the time grid ``t`` with ``substeps`` substeps per interval.

    Written in plain scalar Python so that :mod:`sidecrash.kernel` compiles this very function.

    Parameters
    ----------
    p : ndarray (12,)
        Mass [kg], k_u [N/m], d_u [N s/m], k_v [N/m], d_v [N s/m], k_door [N/m], alpha [s/m],
        half width w_D [m], initial position u0, v0 relative to B's CG [m], side sign [-], v of
        B's CG [m].
    t : ndarray (n,)
        Time grid [s].
    inputs : ndarray (n, 6)
        eta_c [m], eta_c' [m/s], omega [rad/s], alpha [rad/s^2], a_u, a_v [m/s^2] at ``t``,
        interpolated linearly within each interval.
    substeps : int
        RK4 steps per interval of ``t`` [-].

    Returns
    -------
    ndarray (n, 4)
        u, v [m] relative to B's CG in B's axes and their rates [m/s] at ``t``.
    """
    n = t.shape[0]
    slopes = np.zeros_like(inputs)
    for i in range(n - 1):
        for j in range(inputs.shape[1]):
            slopes[i, j] = (inputs[i + 1, j] - inputs[i, j]) / (t[i + 1] - t[i])
    y = np.zeros((n, 4))
    u, v, du, dv = p[_P_U0], p[_P_V0], 0.0, 0.0
    y[0, 0], y[0, 1] = u, v
    for i in range(n - 1):
        h = (t[i + 1] - t[i]) / substeps
        for j in range(substeps):
            ti = t[i] + j * h
            k1 = solid_rate(p, t, inputs, slopes, i, ti, u, v, du, dv)
            k2 = solid_rate(p, t, inputs, slopes, i, ti + h / 2, u + h / 2 * k1[0], v + h / 2 * k1[1],
                             du + h / 2 * k1[2], dv + h / 2 * k1[3])
            k3 = solid_rate(p, t, inputs, slopes, i, ti + h / 2, u + h / 2 * k2[0], v + h / 2 * k2[1],
                             du + h / 2 * k2[2], dv + h / 2 * k2[3])
            k4 = solid_rate(p, t, inputs, slopes, i, ti + h, u + h * k3[0], v + h * k3[1],
                             du + h * k3[2], dv + h * k3[3])
            u += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
            v += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
            du += h / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2])
            dv += h / 6 * (k1[3] + 2 * k2[3] + 2 * k3[3] + k4[3])
        y[i + 1, 0], y[i + 1, 1], y[i + 1, 2], y[i + 1, 3] = u, v, du, dv
    return y


def forces_on_grid(p: np.ndarray, y: np.ndarray, eta_c: np.ndarray, eta_c_rate: np.ndarray) -> np.ndarray:
    """:func:`solid_forces` at every sample: columns f_u, f_v [N], gap [m], door push [N].

    Parameters
    ----------
    p : ndarray
        Parameter vector of :func:`integrate_solid`.
    y : ndarray (n, 4)
        States from :func:`integrate_solid`.
    eta_c, eta_c_rate : ndarray (n,)
        Inner side surface [m] and its rate [m/s].
    """
    out = np.empty((y.shape[0], 4))
    for i in range(y.shape[0]):
        f_u, f_v, gap, door = solid_forces(p, y[i, 0], y[i, 1], y[i, 2], y[i, 3], eta_c[i], eta_c_rate[i])
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = f_u, f_v, gap, door
    return out


def simulate_solid(solid: DummySolid, car: OccupantInput, near_side: bool = True, substeps: int = SUBSTEPS,
                   integrators=None) -> OccupantResult:
    """Integrate one dummy solid in the moving frame of car B (fixed-step RK4, :func:`integrate_solid`).

    Parameters
    ----------
    solid : DummySolid
    car : OccupantInput
    near_side : bool
        True: the solid sits on the struck side (the paper's driver in a driver-side impact).
        False: it sits on the far side, mirrored across the car's centreline.
    substeps : int
        RK4 substeps per interval of ``car.t_s`` [-].
    integrators : tuple or None
        The pair (:func:`integrate_solid`, :func:`forces_on_grid`) to run: None for these Python
        functions, ``sidecrash.kernel.SOLID_INTEGRATORS`` for the same functions compiled (the
        runs layer chooses; the algorithm is the same).
    """
    t = car.t_s
    sign = car.side_sign
    # Position relative to B's CG, in B's axes, with the solid on the requested side.
    v0_side = solid.v_m if near_side else -solid.v_m  # outward (toward the struck side) coordinate
    r0 = np.array([solid.u_m - car.cg_m[0], sign * v0_side - car.cg_m[1]])
    eta_d0 = v0_side  # outward lateral coordinate of the solid's centre in B's frame
    if near_side:
        eta_c0 = eta_d0 + solid.half_width_m + solid.clearance_m
    else:
        # The near-side inner surface is where it would be for a near-side solid.
        eta_c0 = solid.v_m + solid.half_width_m + solid.clearance_m
    eta_c = eta_c0 - solid.intrusion_factor * car.intrusion_m
    eta_c_rate = np.gradient(eta_c, t)
    c, s = np.cos(car.psi_rad), np.sin(car.psi_rad)
    # Acceleration of B's CG in B's axes.
    a_u = c * car.a_cg_m_s2[:, 0] + s * car.a_cg_m_s2[:, 1]
    a_v = -s * car.a_cg_m_s2[:, 0] + c * car.a_cg_m_s2[:, 1]
    m = solid.mass_kg
    p = np.array([m, solid.k_u_N_per_m, solid.d_u_N_s_per_m, solid.k_v_N_per_m, solid.d_v_N_s_per_m,
                  solid.k_door_N_per_m, solid.door_damping_s_per_m, solid.half_width_m, r0[0], r0[1],
                  sign, car.cg_m[1]], dtype=float)
    # Inputs sampled on t, interpolated linearly: columns eta_c, eta_c', omega, alpha, a_u, a_v.
    inputs = np.ascontiguousarray(np.column_stack([eta_c, eta_c_rate, car.omega_rad_s, car.alpha_rad_s2, a_u, a_v]),
                                  dtype=float)
    t = np.ascontiguousarray(t, dtype=float)
    eta_c = np.ascontiguousarray(eta_c, dtype=float)
    eta_c_rate = np.ascontiguousarray(eta_c_rate, dtype=float)
    integrate, forces = (integrate_solid, forces_on_grid) if integrators is None else integrators
    y = integrate(p, t, inputs, int(substeps))
    f = forces(p, y, eta_c, eta_c_rate)
    f_u, f_v, gap, door = f[:, 0], f[:, 1], f[:, 2], f[:, 3]
    accel_g = np.hypot(f_u, f_v) / m / G_ACCEL_m_s2
    contact = np.flatnonzero(door > 0)
    contact_time = float(t[contact[0]]) if contact.size else float("nan")
    return OccupantResult(
        name=solid.name, t_s=t, u_m=y[:, 0] + car.cg_m[0], v_m=y[:, 1] + car.cg_m[1],
        v_side_m=sign * eta_c, gap_m=gap, door_force_N=door, acceleration_g=accel_g,
        contact_time_s=contact_time, peak_door_force_N=float(door.max(initial=0.0)),
    )
