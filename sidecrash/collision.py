"""Planar two-vehicle collision: equations of motion (the paper's eq. 6) and their integration.

State vector (its layout is :class:`StateLayout`, the one place that says where a state sits;
readers index it by name, never by bare position): for each car k in (A, B) the six kinematic
states of :data:`BODY_FIELDS` - CG position x_Ck, y_Ck [m], heading psi_k [rad], CG velocity
v_xk, v_yk [m/s] and yaw rate [rad/s] - followed by the work integrals integrated with the motion
(power-based energy bookkeeping): deformation work of A and of each struck zone, inter-body
friction work and tyre work of each car [J]; last, the crush delta of every zone pair [m] (see
:mod:`sidecrash.contact`).

Integration is a fixed-step classic Runge-Kutta (RK4). The contact's hysteresis history (the
largest crush each zone pair reached) is frozen within a step and advanced after it, which is
why a fixed-step scheme is used instead of an adaptive one: the history must not see rejected
trial steps. Events (contact start, end of compression t_END, separation) are located by linear
interpolation of their indicator between steps.

The run lasts ``t_max_s``; where the cars are still in contact then, it goes on, step by step,
until the contact forces have vanished after the end of compression (separation) or
``t_limit_s`` is reached (:func:`integrate_collision`).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from . import tyre as tyre_model
from .contact import PAIR_FIELDS, ContactHistory, ContactModel, ContactState
from .vehicle import Vehicle

__all__ = ["BODY_FIELDS", "N_BODY", "X", "Y", "PSI", "VX", "VY", "OMEGA", "CAR_A", "CAR_B", "StateLayout",
           "BodyStates", "BodyRates", "CollisionModel", "CollisionRun", "ContactSeries", "integrate_collision",
           "step_counts"]

#: Names of the six kinematic states of each car, in storage order: CG position x, y [m],
#: heading psi [rad], CG velocity v_x, v_y [m/s], yaw rate omega [rad/s] (global frame).
BODY_FIELDS = ("x_m", "y_m", "psi_rad", "vx_m_s", "vy_m_s", "omega_rad_s")
#: Kinematic states per car [-].
N_BODY = len(BODY_FIELDS)
#: Offsets of the kinematic states within a car's block of the state vector [-]: x [m], y [m],
#: psi [rad], v_x [m/s], v_y [m/s], omega [rad/s] (the order of :data:`BODY_FIELDS`).
X, Y, PSI, VX, VY, OMEGA = range(N_BODY)
#: Car indices (block k of the state vector, ``StateLayout.body(k)``): A striking, B struck.
CAR_A, CAR_B = 0, 1


@dataclass(frozen=True)
class StateLayout:
    """Where each state sits in the state vector y of a collision (and the columns of
    :attr:`CollisionRun.y`).

    The kinematic block of car k is ``body(k)`` (offsets within it: :data:`X` ... :data:`OMEGA`);
    the work integrals and crushes follow.

    Parameters
    ----------
    n_zones_b : int
        Zones of the struck car B [-].
    n_pairs : int
        Zone pairs of the contact [-].

    Attributes
    ----------
    w_da : int
        Deformation work of the striking car A [J].
    w_db : slice
        Deformation work of each struck zone B1, B2, ... [J].
    w_tab : int
        Inter-body friction work W_TAB [J].
    w_fa, w_fb : int
        Tyre work of car A and of car B [J] (minus the tyre forces' power, integrated).
    crush : slice
        Crush delta of each zone pair, pair index r * n_B + s [m].
    n_states : int
        Length of the state vector [-].
    """

    n_zones_b: int
    n_pairs: int

    @staticmethod
    def body(k: int) -> slice:
        """The six kinematic states of car k (:data:`CAR_A`, :data:`CAR_B`)."""
        return slice(k * N_BODY, (k + 1) * N_BODY)

    @staticmethod
    def index(k: int, offset: int) -> int:
        """Position of the kinematic state ``offset`` (:data:`X` ... :data:`OMEGA`) of car k."""
        return k * N_BODY + offset

    @property
    def n_kinematic(self) -> int:
        """Kinematic states of both cars [-] (the leading block of y)."""
        return 2 * N_BODY

    @property
    def w_da(self) -> int:
        return self.n_kinematic

    @property
    def w_db(self) -> slice:
        return slice(self.w_da + 1, self.w_da + 1 + self.n_zones_b)

    @property
    def w_tab(self) -> int:
        return self.w_db.stop

    @property
    def w_fa(self) -> int:
        return self.w_tab + 1

    @property
    def w_fb(self) -> int:
        return self.w_tab + 2

    @property
    def crush(self) -> slice:
        return slice(self.w_fb + 1, self.w_fb + 1 + self.n_pairs)

    @property
    def n_states(self) -> int:
        return self.crush.stop


class BodyStates(NamedTuple):
    """Kinematic states of one car over time (arrays), by name; see :data:`BODY_FIELDS`."""

    x_m: np.ndarray
    y_m: np.ndarray
    psi_rad: np.ndarray
    vx_m_s: np.ndarray
    vy_m_s: np.ndarray
    omega_rad_s: np.ndarray


class BodyRates(NamedTuple):
    """Time derivatives of :class:`BodyStates` (the derivative vector's fields, by name)."""

    vx_m_s: np.ndarray
    vy_m_s: np.ndarray
    omega_rad_s: np.ndarray
    ax_m_s2: np.ndarray
    ay_m_s2: np.ndarray
    alpha_rad_s2: np.ndarray


@dataclass
class TyreSet:
    """Tyres of both cars: wheels of one tyre data set evaluated together.

    Attributes
    ----------
    characteristic : TyreCharacteristic
        TMeasy characteristic at the static wheel loads (:func:`sidecrash.tyre.at_load`).
    car : ndarray of int
        Car of each wheel (0 = A, 1 = B).
    wheels_m : ndarray (n, 2)
        Contact points relative to the car's CG in its local axes [m].
    locked : ndarray of bool
        True for a locked wheel, False for a freely rolling one.
    fictitious_speed_m_s : float
        TMeasy v_N [m/s].
    """

    characteristic: object
    car: np.ndarray
    wheels_m: np.ndarray
    locked: np.ndarray
    fictitious_speed_m_s: float


class CollisionModel:
    """Right-hand side f(t, y) of the two-car collision and its bookkeeping.

    Parameters
    ----------
    striking, struck : Vehicle
        Car A and car B (already mirrored for a right-side impact).
    contact : ContactModel
        Zone-pair contact model.
    tyres : tuple of TyreSet or None
        Tyre groups (one per tyre data set); None switches tyre forces off.
    """

    def __init__(self, striking: Vehicle, struck: Vehicle, contact: ContactModel,
                 tyres: tuple[TyreSet, ...] | None):
        self.cars = (striking, struck)
        self.contact = contact
        self.tyres = tyres
        self.n_zones_b = len(struck.zones)
        #: Positions of the states in y (:class:`StateLayout`).
        self.layout = StateLayout(self.n_zones_b, contact.n_pairs)
        self.n_states = self.layout.n_states

    @staticmethod
    def body(y: np.ndarray, k: int) -> np.ndarray:
        """The six kinematic states of car k (:data:`CAR_A`, :data:`CAR_B`) as a view of y
        (along its first axis)."""
        return y[StateLayout.body(k)]

    def states(self, run: "CollisionRun", k: int) -> BodyStates:
        """States of car k over the run, by name."""
        return BodyStates(*self.body(run.y.T, k))

    def rates(self, run: "CollisionRun", k: int) -> BodyRates:
        """Time derivatives of the states of car k over the run, by name."""
        return BodyRates(*self.body(run.dy.T, k))

    def _tyre_forces(self, bodies):
        """Tyre force sums [N] (global), moments about the CGs [N m] and powers [W] per car."""
        out = np.zeros((2, 4))
        for ts in self.tyres:
            body = np.array([bodies[k] for k in ts.car])  # (n_wheels, 6)
            psi = body[:, PSI]
            c, s = np.cos(psi), np.sin(psi)
            wu, wv = ts.wheels_m[:, 0], ts.wheels_m[:, 1]
            rx, ry = c * wu - s * wv, s * wu + c * wv
            vx = body[:, VX] - body[:, OMEGA] * ry
            vy = body[:, VY] + body[:, OMEGA] * rx
            # Contact-point velocity in wheel (car) axes: x forward, y left.
            v_long = c * vx + s * vy
            v_lat = -s * vx + c * vy
            s_x, s_y = tyre_model.slips(v_long, v_lat, ts.locked, ts.fictitious_speed_m_s)
            f_long, f_lat = tyre_model.combined_forces(s_x, s_y, ts.characteristic)
            fx = c * f_long - s * f_lat
            fy = s * f_long + c * f_lat
            for k in (CAR_A, CAR_B):
                m = ts.car == k
                out[k, 0] += fx[m].sum()
                out[k, 1] += fy[m].sum()
                out[k, 2] += np.dot(rx[m], fy[m]) - np.dot(ry[m], fx[m])
                out[k, 3] += np.dot(fx[m], vx[m]) + np.dot(fy[m], vy[m])
        return out

    def rhs(self, t: float, y: np.ndarray, history: ContactHistory, diagnostics: bool = False):
        """Time derivative dy/dt and the contact state at (t, y) for a frozen contact history.

        With ``diagnostics`` (the first stage of a step) the contact normal is updated and the
        per-pair arrays are returned; the other stages reuse the normal of the history.
        """
        lay = self.layout
        dy = np.zeros_like(y)
        bodies = (self.body(y, CAR_A), self.body(y, CAR_B))
        pose, vel = slice(X, PSI + 1), slice(VX, OMEGA + 1)
        cs = self.contact.evaluate(bodies[CAR_A][pose], bodies[CAR_A][vel], bodies[CAR_B][pose], bodies[CAR_B][vel],
                                   y[lay.crush], history, diagnostics=diagnostics, update_normal=diagnostics)
        forces = np.array([[cs.force_N[0], cs.force_N[1], cs.moment_A_Nm, 0.0],
                           [-cs.force_N[0], -cs.force_N[1], cs.moment_B_Nm, 0.0]])
        if self.tyres is not None:
            forces += self._tyre_forces(bodies)
        for k, (car, body) in enumerate(zip(self.cars, bodies)):
            d = dy[lay.body(k)]
            d[X], d[Y], d[PSI] = body[VX], body[VY], body[OMEGA]
            d[VX] = forces[k, 0] / car.mass_kg
            d[VY] = forces[k, 1] / car.mass_kg
            d[OMEGA] = forces[k, 2] / car.yaw_inertia_kg_m2
        tyre_power = forces[:, 3]
        dy[lay.w_da] = cs.power_a_W
        dy[lay.w_db] = cs.power_b_W
        dy[lay.w_tab] = cs.friction_power_W
        dy[lay.w_fa] = -tyre_power[CAR_A]
        dy[lay.w_fb] = -tyre_power[CAR_B]
        dy[lay.crush] = cs.crush_rate_m_s
        return dy, cs


@dataclass
class ContactSeries:
    """Contact diagnostics of a run as arrays, one row per stored step (what the books read).

    Attributes
    ----------
    pairs : ndarray (n, len(PAIR_FIELDS), n_pairs)
        Per-pair diagnostics (:data:`~sidecrash.contact.PAIR_FIELDS`); read them by name
        (``series.normal_force_N`` is the (n, n_pairs) array).
    point_m : ndarray (n, n_pairs, 2)
        Contact points P_rs [m] (zeros for pairs without contact).
    force_N : ndarray (n, 2)
        Resultant contact force on A [N].
    application_point_m : ndarray (n, 2)
        Application point E_k [m] (NaN without contact force).
    normal : ndarray (n, 2)
        Contact normal [-].
    """

    pairs: np.ndarray
    point_m: np.ndarray
    force_N: np.ndarray
    application_point_m: np.ndarray
    normal: np.ndarray

    def __getattr__(self, name: str):
        if name in PAIR_FIELDS:
            return self.__dict__["pairs"][:, PAIR_FIELDS.index(name), :]
        raise AttributeError(name)

    @classmethod
    def from_states(cls, states: list[ContactState]) -> "ContactSeries":
        """Stack the diagnostics of contact states evaluated with ``diagnostics=True``."""
        return cls(np.array([cs.pairs for cs in states]), np.array([cs.point_m for cs in states]),
                   np.array([cs.force_N for cs in states]), np.array([cs.application_point_m for cs in states]),
                   np.array([cs.normal for cs in states]))


@dataclass
class CollisionRun:
    """Raw result of :func:`integrate_collision`: states and contact states at every step.

    Attributes
    ----------
    t_s : ndarray (n,)
    y, dy : ndarray (n, n_states)
        States and their derivatives at the stored steps.
    contact : list of ContactState
        The contact states of the steps (empty from the compiled kernel, which returns
        ``series`` only).
    separated : bool
        Whether the contact forces vanished after the end of compression within the run.
    t_max_s : float
        End time asked for [s]; ``t_s[-1]`` is larger where the run was extended.
    series : ContactSeries or None
        The contact diagnostics as arrays (None: built from ``contact`` when first read).
    """

    t_s: np.ndarray
    y: np.ndarray
    dy: np.ndarray
    contact: list[ContactState]
    separated: bool = False
    t_max_s: float = float("nan")
    series: ContactSeries | None = None

    def contact_series(self) -> ContactSeries:
        """The contact diagnostics as arrays (:class:`ContactSeries`)."""
        if self.series is None:
            self.series = ContactSeries.from_states(self.contact)
        return self.series


class _SeparationWatch:
    """Tracks contact start, end of compression and separation from the contact forces.

    Separated: after the cars have touched and the force-weighted closing speed at the contact
    points has turned to opening (end of compression), no pair carries force any more.
    """

    def __init__(self):
        self.touched = self.compressed = self.separated = False

    def see(self, cs: ContactState) -> None:
        rn = cs.normal_force_N
        total = float(rn.sum())
        if total > 0:
            self.touched = True
            if float(np.dot(rn, cs.closing_speed_m_s)) <= 0:
                self.compressed = True
        elif self.compressed:
            self.separated = True


def step_counts(time_step_s: float, t_max_s: float, t_limit_s: float | None) -> tuple[int, float, int]:
    """Steps to ``t_max_s`` [-], the step [s] (``t_max_s`` in whole steps of at most
    ``time_step_s``) and the largest step index of an extended run [-]."""
    n_steps = int(np.ceil(t_max_s / time_step_s - 1e-9))
    h = t_max_s / n_steps
    n_limit = n_steps if t_limit_s is None else max(n_steps, int(np.floor(t_limit_s / h + 1e-9)))
    return n_steps, h, n_limit


def integrate_collision(model: CollisionModel, y0: np.ndarray, time_step_s: float, t_max_s: float,
                        history: ContactHistory, t_limit_s: float | None = None) -> CollisionRun:
    """Integrate the collision with fixed-step RK4 from t = 0 to ``t_max_s`` [s] and on, where
    the cars are still in contact then, until they separate or ``t_limit_s`` [s] is reached.

    The step is ``t_max_s`` divided into whole steps of at most ``time_step_s``; the contact
    history is advanced at the start of each step with the crushes reached.
    """
    n_steps, h, n_limit = step_counts(time_step_s, t_max_s, t_limit_s)
    ts, ys, dys = [], [], []
    states: list[ContactState] = []
    watch = _SeparationWatch()
    y = y0.astype(float).copy()
    i = 0
    while True:
        t = i * h
        model.contact.update_history(history, y[model.layout.crush])
        k1, cs = model.rhs(t, y, history, diagnostics=True)
        history.normal = cs.normal
        watch.see(cs)
        ts.append(t)
        ys.append(y)
        dys.append(k1)
        states.append(cs)
        if i >= n_limit or (i >= n_steps and (watch.separated or not watch.touched)):
            break
        k2, _ = model.rhs(t + h / 2, y + h / 2 * k1, history)
        k3, _ = model.rhs(t + h / 2, y + h / 2 * k2, history)
        k4, _ = model.rhs(t + h, y + h * k3, history)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        i += 1
    return CollisionRun(np.array(ts), np.array(ys), np.array(dys), states, watch.separated, float(t_max_s))
