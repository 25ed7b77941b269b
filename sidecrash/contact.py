"""Contact forces between the striking front and the struck side (the paper's eqs. 7-10).

The paper's nine-step procedure, evaluated at every right-hand-side call:

1. relative position of the cars (rigid outlines and zones in the global frame);
2. zone pairs Ar-Bs with a common area;
3. interpenetration area p_rs of each pair (convex polygon intersection, shapely);
4. normal force of each pair from its series characteristic, eq. 7, and tangential force, eq. 9;
5. split p_rs = p_Ar + p_Bs so that both zones carry the same force (series springs);
6. contact points P_rs on the deformation boundary from that split;
7. resultant F_k, 8. its application point E_k, 9. forces and moments into eq. 6.

Per-width characteristics
-------------------------
Eq. 10 gives a zone's force R(p) for its deformation area p. A pair's contact covers a width
w <= b of the zone (b: zone width, eq. 24), so a pair carries w f(c) with f(c) = R(b c)/b the
force per unit width at crush c (the overlap depth p/w in a perpendicular impact, see below).
For a full-width contact (w = b) this is eq. 10 itself,
and a zone pressed by several partial contacts of equal depth gets the same total force however
the contact is split. The series characteristic of a pair, f(d) with c_A + c_B = d and
f_A(c_A) = f_B(c_B), is tabulated once per zone combination (the paper's R_rsn(p_rs)).

Crush of a pair (the work-conjugate of its force)
-------------------------------------------------
The overlap of the rigid outlines is the geometric truth: it says which zone pairs touch, how
wide the contact is (w, the chord of the overlap across the normal at mid depth), where the
deformation boundary lies and, through the outline crossings, the normal. The *crush* of a pair,
delta, is the approach of its two contact points P_Ars, P_Brs along the normal, integrated while
the pair touches (a state of the integration, d delta/dt = v_close). Its normal force is
R = w f(delta) and the work booked for it is R d delta, in both energy routes (power R v_close
integrated with the motion, and eq. 23's trapezoid of R against the crush), so the routes agree
in any impact, oblique and offset ones included, to the order of the time step. In a
perpendicular impact the approach equals the overlap depth p/w (tested); when zones slide across
each other the overlap also changes by material carried sideways, which is not crush: a pair
formed by sliding starts at delta = 0 and takes load only as it is pressed further (the lateral
resistance of the sliding front is the inter-body friction of eq. 9, as in the paper).

Unloading (hysteresis)
----------------------
The paper gives loading curves only. Past its largest crush delta_max a pair unloads along a
power-law line that recovers the elastic recovery e_k(c_max) of each zone's maximum crush,

    f = f_max ((delta - delta_max + e) / e)^n,    e = e_A + e_B,

and reloads along that line up to delta_max before following the loading curve again: the
elastic-plastic crush model of Kamal's lumped-mass models as described by Huang (2002,
*Vehicle Crash Mechanics*, CRC Press, ch. 2 and 3), whose unloading slope (n f_max / e at the
start of unloading) is much steeper than the loading slope. n = 1 is the linear unloading line;
n > 1 returns a large spring-back of displacement (the residual crush c_max - e that crash tests
measure) with little energy: the energy a pair returns is f_max w e / (n + 1), so the
restitution stays low while the permanent crush falls well below the dynamic one (tested).
Each car has its own exponent n_k; the pair's exponent is the one that returns the sum of what
each zone's own law would return, e / (n + 1) = e_A / (n_A + 1) + e_B / (n_B + 1), and the
pair's recovery splits between its zones in proportion e_A : e_B (the work-conjugate split of
the bookkeeping). delta_max grows only while the pair is pressed beyond it, i.e. while it closes
and carries force on its loading curve; an opening pair is on its unloading line, and once the
elastic recovery is spent it carries no force.

The elastic recovery grows with the crush, e(c) = eps0 c / (1 + eps0 c / e_max): a fraction
eps0 of the crush springs back, at most e_max (absent: no limit, e = eps0 c, the recovery ratio
of crash tests' residual against dynamic crush). Restitution falls with the crush, and so with
the closing speed, as crash tests show (Monson and Germane 1999, SAE 1999-01-0097: restitution
decreases with impact velocity; Howard et al. 1993, SAE 931842: about 0.1 at medium and high
speeds). Both zones of a pair carry the same force at all times, so they load and unload
together and the pair's history is the single number delta_max.

Normal direction
----------------
The tangent t-t runs through the two points where the edges of the striking and struck zones
cross (step 2 of the paper's list). The interior partition lines between neighbouring zones of
one car are not surfaces, so the crossing points are taken on the outer edges of the deformable
regions (the body outlines); all pairs share that normal. With fewer or more than two crossings
(no contact yet, a body inside the other) the last valid normal is kept.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import shapely

from . import barrier, loadpaths
from .vehicle import Vehicle

__all__ = ["SeriesTable", "ContactModel", "ContactHistory", "ContactState", "PAIR_FIELDS", "AREA_EPS_m2", "place"]

#: Grid points of the tabulated series characteristics [-].
_TABLE_POINTS = 4001
#: Bisection iterations used to tabulate the series split [-] (2^-50 of the depth range).
_BISECTION_STEPS = 50
#: Regula-falsi steps of the irreversible split within one depth step (SeriesTable._irreversible_split) [-].
_FALSI_STEPS = 6
#: Areas below this are treated as no overlap [m^2].
AREA_EPS_m2 = 1e-10


@dataclass(frozen=True)
class SeriesTable:
    """Tabulated series characteristic for every (Ar, Bs) zone combination.

    Attributes
    ----------
    d_step_m : float
        Grid step of the combined depth d = c_A + c_B [m].
    force_N_per_m : ndarray (n_pairs, n)
        Loading force per unit width f(d) [N/m].
    c_a_m : ndarray (n_pairs, n)
        Depth of the striking zone c_A(d) [m] on the loading curve (c_B = d - c_A).
    elastic_a, elastic_b : float
        Elastic fractions eps0 of small crush, striking and struck zones [-].
    elastic_limit_a_m, elastic_limit_b_m : float
        Largest elastic recovery e_max of a zone, striking and struck [m] (inf: no limit).
    unloading_exponent_a, unloading_exponent_b : float
        Exponent n_k >= 1 of each car's power-law unloading line [-] (1: linear).
    """

    d_step_m: float
    force_N_per_m: np.ndarray
    c_a_m: np.ndarray
    elastic_a: float
    elastic_b: float
    elastic_limit_a_m: float = np.inf
    elastic_limit_b_m: float = np.inf
    unloading_exponent_a: float = 1.0
    unloading_exponent_b: float = 1.0

    @classmethod
    def build(cls, striking: Vehicle, struck: Vehicle) -> "SeriesTable":
        """Tabulate f(d) and c_A(d) by bisection on f_A(c_A) = f_B(d - c_A) (:meth:`tabulate`).

        The rows (f and c_A) are cached by what the loading curves depend on
        (:class:`_ByLoading`), so a study that simulates many collisions with one parameter set
        builds them once per process, and cars that differ only in their recovery (elastic
        fraction, limit, unloading exponent: numbers the table carries, not its rows) share them.
        """
        return _cached_table(_ByLoading(striking), _ByLoading(struck), _recovery(striking), _recovery(struck))

    @classmethod
    def tabulate(cls, striking: Vehicle, struck: Vehicle) -> "SeriesTable":
        """Tabulate without the cache (:meth:`build` caches), compiled
        (:func:`sidecrash.seriestable.tabulate_rows`): the solution of f_A(c_A) = f_B(d - c_A)
        that :meth:`reference` bisects for, by safeguarded Newton iteration, equal to it within
        1e-12 of the depth and force scales (tested). Zone pairs whose zones have the same
        characteristics share their rows. Where a struck load path softens past its collapse,
        the split is then marched irreversibly along d as in :meth:`reference`
        (:meth:`_irreversible_split`), compiled (:func:`sidecrash.seriestable.irreversible_rows`:
        the same march bit for bit, all pairs marched together, in a tenth to a fifth of
        :meth:`reference`'s CPU, a quarter for the faced FMVSS 214 barrier; measured in loops of
        tabulations on a shared 2-core virtual machine, the range that of the load beside).
        """
        from .seriestable import irreversible_rows, tabulate_rows

        d, engaged, eta = _series_setup(striking, struck)
        if _softens(struck):
            force, c_a = irreversible_rows(striking, struck, d, engaged, eta, _FALSI_STEPS)
        else:
            force, c_a = tabulate_rows(striking, struck, d, engaged, eta, _BISECTION_STEPS)
        return cls(d[1] - d[0], force, c_a, striking.elastic_fraction, struck.elastic_fraction,
                   striking.elastic_limit_m, struck.elastic_limit_m, striking.unloading_exponent,
                   struck.unloading_exponent)

    @classmethod
    def reference(cls, striking: Vehicle, struck: Vehicle) -> "SeriesTable":
        """Tabulate with numpy, every zone pair over the whole grid at once: the readable
        reference of :meth:`tabulate` (about 30 times slower), kept for the tests and the bench."""
        za, zb = striking.zones, struck.zones
        d, engaged, eta = _series_setup(striking, struck)
        striking_force, struck_force = _zone_forces(striking, struck, engaged, eta)
        if _softens(struck):
            force, c_a = cls._irreversible_split(d, za, zb, striking_force, struck_force)
            return cls(d[1] - d[0], force, c_a, striking.elastic_fraction, struck.elastic_fraction,
                       striking.elastic_limit_m, struck.elastic_limit_m, striking.unloading_exponent,
                       struck.unloading_exponent)
        n_pairs = len(za) * len(zb)
        force = np.empty((n_pairs, d.size))
        c_a = np.empty((n_pairs, d.size))
        for r, zone_a in enumerate(za):
            for s, zone_b in enumerate(zb):
                lo, hi = np.zeros_like(d), d.copy()
                for _ in range(_BISECTION_STEPS):
                    mid = 0.5 * (lo + hi)
                    g = striking_force(zone_a, mid) - struck_force(zone_b, d - mid)
                    lo = np.where(g < 0, mid, lo)
                    hi = np.where(g < 0, hi, mid)
                k = r * len(zb) + s
                c_a[k] = 0.5 * (lo + hi)
                force[k] = striking_force(zone_a, c_a[k])
        return cls(d[1] - d[0], force, c_a, striking.elastic_fraction, struck.elastic_fraction,
                   striking.elastic_limit_m, struck.elastic_limit_m, striking.unloading_exponent,
                   struck.unloading_exponent)

    @staticmethod
    def _irreversible_split(d, za, zb, striking_force, struck_force):
        """The series split when a characteristic softens (a load path past its collapse).

        With a falling branch f_A(c_A) = f_B(d - c_A) can have several roots, and the root of the
        bisection may jump between them: a zone would "un-crush" while d grows. Crush on the
        loading curve is irreversible, so the split is marched along d with both crushes
        non-decreasing: c_A(d_i) in [c_A(d_{i-1}), c_A(d_{i-1}) + h]. When the softening zone
        is weaker than the other at its current crush, the other holds (it carries the same
        force elastically, below its own curve) and the softening zone alone crushes; when both
        can crush the root is found in the window (regula falsi). For monotone characteristics
        the root moves by 0..h per step, so the march returns the bisection's split (to the
        falsi's precision, below 1e-9 m). The zones' curves are sampled on a grid 8 times finer
        than d and interpolated linearly; pairs of zones with equal sampled curves share one march.
        The march starts from the split at d = 0 (c_A = 0, f = f_A(0)), so neither solver runs
        first. Returns (force [N/m], c_A [m]), rows r * n_B + s.
        """
        grid = np.linspace(0.0, d[-1], 8 * (d.size - 1) + 1)
        step = grid[1] - grid[0]
        fa_tab = np.array([striking_force(z, grid) for z in za])
        fb_tab = np.array([struck_force(z, grid) for z in zb])
        ia = np.repeat(np.arange(len(za)), len(zb))
        ib = np.tile(np.arange(len(zb)), len(za))

        # Zones with the same sampled curve march alike: each distinct pair of curves once.
        curve_a = [row.tobytes() for row in fa_tab]
        curve_b = [row.tobytes() for row in fb_tab]
        distinct: dict[tuple[bytes, bytes], int] = {}
        pair_of = np.array([distinct.setdefault((curve_a[i], curve_b[j]), len(distinct)) for i, j in zip(ia, ib)])
        first = np.array([int(np.argmax(pair_of == n)) for n in range(len(distinct))])
        march = _compiled_march()
        f, c = march(np.ascontiguousarray(d), float(step), fa_tab, fb_tab, ia[first], ib[first],
                     np.ascontiguousarray(fa_tab[ia[first], 0]), np.zeros(first.size), _FALSI_STEPS)
        return f[pair_of], c[pair_of]

    @staticmethod
    def elastic_recovery_m(c_max_m, fraction: float, limit_m: float):
        """Elastic recovery e(c_max) = eps0 c_max / (1 + eps0 c_max / e_max) of a zone [m].

        Parameters
        ----------
        c_max_m : array_like
            Largest crush of the zone in the pair [m].
        fraction : float
            eps0, the elastic share of small crush [-].
        limit_m : float
            e_max, the largest recovery [m] (inf: e = eps0 c_max).
        """
        e = fraction * np.asarray(c_max_m, dtype=float)
        return e / (1.0 + e / limit_m) if np.isfinite(limit_m) else e

    @staticmethod
    def pair_exponent(e_a_m, e_b_m, n_a: float, n_b: float):
        """Exponent n of a pair's unloading line [-]: e / (n + 1) = e_A / (n_A + 1) + e_B / (n_B + 1).

        Parameters
        ----------
        e_a_m, e_b_m : array_like
            Elastic recoveries of the striking and the struck zone [m].
        n_a, n_b : float
            Unloading exponents of the two cars [-].
        """
        e_a, e_b = np.asarray(e_a_m, dtype=float), np.asarray(e_b_m, dtype=float)
        returned = e_a / (n_a + 1.0) + e_b / (n_b + 1.0)
        return np.divide(e_a + e_b, returned, out=np.full_like(returned, n_a + 1.0), where=returned > 0) - 1.0

    def loading(self, k: np.ndarray, d_m: np.ndarray):
        """Loading-curve force per width [N/m], c_A [m] and dc_A/dd [-] of pairs ``k`` at depth d.

        Linear interpolation in the table; beyond its end the last segment is extended.
        """
        x = d_m / self.d_step_m
        i = np.minimum(x.astype(np.int64), self.force_N_per_m.shape[1] - 2)
        frac = x - i
        f0, f1 = self.force_N_per_m[k, i], self.force_N_per_m[k, i + 1]
        a0, a1 = self.c_a_m[k, i], self.c_a_m[k, i + 1]
        return f0 + frac * (f1 - f0), a0 + frac * (a1 - a0), (a1 - a0) / self.d_step_m

    def evaluate(self, k: np.ndarray, d_m: np.ndarray, d_max_m: np.ndarray):
        """Force per width [N/m], depths c_A, c_B [m] and dc_A/dd, dc_B/dd [-] with hysteresis.

        Parameters
        ----------
        k : ndarray of int
            Pair indices r * n_B + s.
        d_m : ndarray
            Current crush of each pair, delta = c_A + c_B [m] (values below 0: no contact force).
        d_max_m : ndarray
            Largest crush reached so far by each pair [m].
        """
        d_m = np.maximum(d_m, 0.0)
        n = k.size
        f_all, ca_all, ratio_all = self.loading(np.concatenate([k, k]), np.concatenate([d_m, d_max_m]))
        f, c_a, ratio_a = f_all[:n], ca_all[:n], ratio_all[:n]
        c_b = d_m - c_a
        ratio_b = 1.0 - ratio_a
        unloading = d_m < d_max_m
        if unloading.any():
            fmax, cam = f_all[n:], ca_all[n:]
            cbm = d_max_m - cam
            e_a = self.elastic_recovery_m(cam, self.elastic_a, self.elastic_limit_a_m)
            e_b = self.elastic_recovery_m(cbm, self.elastic_b, self.elastic_limit_b_m)
            elastic = np.where(unloading, e_a + e_b, 1.0)
            level = np.clip((d_m - d_max_m + elastic) / elastic, 0.0, 1.0)
            touching = level > 0.0
            n_pair = self.pair_exponent(e_a, e_b, self.unloading_exponent_a, self.unloading_exponent_b)
            f = np.where(unloading, fmax * level ** n_pair, f)
            c_a = np.where(unloading, cam - e_a * (1.0 - level), c_a)
            c_b = np.where(unloading, cbm - e_b * (1.0 - level), c_b)
            ratio_a = np.where(unloading, np.where(touching, e_a / elastic, 0.0), ratio_a)
            ratio_b = np.where(unloading, np.where(touching, e_b / elastic, 0.0), ratio_b)
        return f, c_a, c_b, ratio_a, ratio_b


def _interp(tab, row, c, step):
    """Linear interpolation of ``tab[row]`` sampled every ``step`` from 0 at c (clipped) [N/m]."""
    n = tab.shape[1]
    x = min(max(c, 0.0), (n - 1) * step) / step
    i = min(int(x), n - 2)
    w = x - i
    return tab[row, i] * (1.0 - w) + tab[row, i + 1] * w


def _march(d, step, fa_tab, fb_tab, ia, ib, f0, c0, falsi_steps):
    """The irreversible series split of :meth:`SeriesTable._irreversible_split`, scalar loops
    (compiled with numba by :func:`_compiled_march`). Returns (force [N/m], c_A [m])."""
    n_pairs, n = ia.size, d.size
    out_f = np.empty((n_pairs, n))
    out_c = np.empty((n_pairs, n))
    h = d[1] - d[0]
    for k in range(n_pairs):
        c = c0[k]
        out_f[k, 0] = f0[k]
        out_c[k, 0] = c
        for i in range(1, n):
            lo, hi = c, c + h
            g_lo = _interp_j(fa_tab, ia[k], lo, step) - _interp_j(fb_tab, ib[k], d[i] - lo, step)
            g_hi = _interp_j(fa_tab, ia[k], hi, step) - _interp_j(fb_tab, ib[k], d[i] - hi, step)
            if g_lo >= 0.0:
                c = lo
                out_f[k, i] = _interp_j(fb_tab, ib[k], d[i] - c, step)
            elif g_hi <= 0.0:
                c = hi
                out_f[k, i] = _interp_j(fa_tab, ia[k], c, step)
            else:
                a, b, ga, gb = lo, hi, g_lo, g_hi
                for _ in range(falsi_steps):
                    m = a - ga * (b - a) / (gb - ga)
                    gm = _interp_j(fa_tab, ia[k], m, step) - _interp_j(fb_tab, ib[k], d[i] - m, step)
                    if gm < 0.0:
                        a, ga = m, gm
                    else:
                        b, gb = m, gm
                    if gb - ga <= 0.0:
                        break
                c = a if abs(ga) <= abs(gb) else b
                out_f[k, i] = _interp_j(fa_tab, ia[k], c, step)
            out_c[k, i] = c
    return out_f, out_c


_interp_j = _interp


@functools.lru_cache(maxsize=1)
def _compiled_march():
    """:func:`_march` compiled with numba (imported here, not at the module's top: a table with
    a softening path is the only user), cached on disk like the kernel."""
    import numba

    global _interp_j
    _interp_j = numba.njit(cache=True)(_interp)
    return numba.njit(cache=True)(_march)


def place(local_m: np.ndarray, x_c: float, y_c: float, psi: float) -> np.ndarray:
    """Points in a car's frame (relative to its CG, local axes) [m] -> global coordinates [m].

    Parameters
    ----------
    local_m : ndarray (..., 2)
        Points or rings relative to the CG in the car's axes [m].
    x_c, y_c : float
        Global CG position [m].
    psi : float
        Heading [rad].
    """
    c, s = np.cos(psi), np.sin(psi)
    return local_m @ np.array([[c, s], [-s, c]]) + np.array([x_c, y_c])


def _series_setup(striking: Vehicle, struck: Vehicle) -> tuple[np.ndarray, list[float], dict[str, float]]:
    """Depth grid d [m] of the series tables, the engaged height of each face layer [m] and
    the engagement eta_j of each struck load path [-]."""
    d_max = max(z.depth_m for z in striking.zones) + max(z.depth_m for z in struck.zones)
    # A barrier face adds crush strength x engaged height per unit width to every front zone.
    paths = barrier.load_path_bands(struck.heights_m)
    engaged = [barrier.engaged_height_m(layer, paths) for layer in striking.face_layers]
    # The struck side's load paths add eta_j min(k_j c, q_j) to the zones they span.
    eta = {p.name: loadpaths.engagement(p.name, striking.heights_m, struck.heights_m, p.spread_m)
           for p in struck.load_paths}
    return np.linspace(0.0, d_max, _TABLE_POINTS), engaged, eta


def _softens(struck: Vehicle) -> bool:
    """Whether a load path of the struck car softens past its collapse (r_j < 1): its series
    split is then marched (:meth:`SeriesTable._irreversible_split`)."""
    return any(p.residual_fraction < 1.0 for p in struck.load_paths)


def _zone_forces(striking: Vehicle, struck: Vehicle, engaged: list[float], eta: dict[str, float]):
    """The loading curves of the series split: (striking_force(zone, c), struck_force(zone, c))
    [N/m], the zones' own curves plus the barrier face (striking) and the engaged load paths
    (struck), for crush c [m]."""

    def struck_force(zone, c):
        f = zone.force_per_width_N_per_m(c)
        for path in struck.load_paths:
            if zone.name in path.zones:
                f = f + loadpaths.path_force_per_width_N_per_m(c, path, eta[path.name])
        return f

    def striking_force(zone, c):
        f = zone.force_per_width_N_per_m(c)
        if striking.face_layers:
            f = f + barrier.face_force_per_width_N_per_m(c, striking.face_layers, engaged, striking.face_ramp_m)
        return f

    return striking_force, struck_force


#: Series-table rows kept per process (see :meth:`SeriesTable.build`) [-].
TABLE_CACHE_SIZE = 32


class _ByLoading:
    """A car compared and hashed by what the rows of its series tables depend on: its heights,
    barrier-face layers and ramp, load paths and each zone's width, depth and eq.-10
    coefficients (the cache key of the rows). The recovery (elastic fraction, limit, unloading
    exponent) is not in it: :meth:`SeriesTable.tabulate` hands it to the table as it is."""

    __slots__ = ("car", "key")

    def __init__(self, car: Vehicle):
        self.car = car
        self.key = (car.heights, car.face_layers, car.face_ramp_m, car.load_paths) + tuple(
            (z.width_m, z.depth_m, z.k1_N_per_m6, z.k2_N_per_m4, z.k3_N_per_m2) for z in car.zones)

    def __hash__(self) -> int:
        return hash(self.key)

    def __eq__(self, other) -> bool:
        return isinstance(other, _ByLoading) and self.key == other.key


def _recovery(car: Vehicle) -> tuple[float, float, float]:
    """What a series table takes of a car beside its rows: its elastic fraction [-], elastic
    limit [m] and unloading exponent [-]."""
    return car.elastic_fraction, car.elastic_limit_m, car.unloading_exponent


@functools.lru_cache(maxsize=TABLE_CACHE_SIZE)
def _cached_table(striking: _ByLoading, struck: _ByLoading, recovery_a: tuple[float, float, float],
                  recovery_b: tuple[float, float, float]) -> SeriesTable:
    """The series table of two cars: their shared rows (:func:`_cached_rows`) with each car's
    recovery (:func:`_recovery`), one table object per combination."""
    step, force, c_a = _cached_rows(striking, struck)
    (eps_a, limit_a, n_a), (eps_b, limit_b, n_b) = recovery_a, recovery_b
    return SeriesTable(step, force, c_a, eps_a, eps_b, limit_a, limit_b, n_a, n_b)


@functools.lru_cache(maxsize=TABLE_CACHE_SIZE)
def _cached_rows(striking: _ByLoading, struck: _ByLoading) -> tuple[float, np.ndarray, np.ndarray]:
    """The series table's grid step [m], force [N/m] and c_A [m] rows of two cars, tabulated once
    per combination of loading characteristics (shared by the tables built from them, which
    only read them)."""
    table = SeriesTable.tabulate(striking.car, struck.car)
    return table.d_step_m, table.force_N_per_m, table.c_a_m


@dataclass
class ContactHistory:
    """History variables of the contact, updated once per accepted time step.

    Attributes
    ----------
    d_max_m : ndarray (n_pairs,)
        Largest crush delta of each zone pair so far [m] (see :meth:`ContactModel.update_history`).
    normal : ndarray (2,)
        Contact normal of the last step (global, pointing out of the struck side) [-].
    """

    d_max_m: np.ndarray
    normal: np.ndarray


#: Per-pair quantities of a :class:`ContactState` (rows of its ``pairs`` array).
PAIR_FIELDS = ("area_m2", "width_m", "depth_m", "crush_m", "c_a_m", "c_b_m", "normal_force_N",
               "tangential_force_N", "closing_speed_m_s", "sliding_speed_m_s")


@dataclass
class ContactState:
    """Result of one contact evaluation (global frame; forces act on the striking car A, B gets
    the opposite).

    Attributes
    ----------
    active : bool
        Whether any zone pair overlaps.
    force_N : ndarray (2,)
        Resultant contact force on A [N].
    moment_A_Nm, moment_B_Nm : float
        Moments of the contact forces about C_A and about C_B (of the force on B) [N m].
    normal : ndarray (2,)
        Contact normal, out of the struck side [-].
    power_a_W : float
        Deformation power into the zones of A [W].
    power_b_W : ndarray (n_B,)
        Deformation power into each struck zone [W], shared along the side
        (:attr:`ContactModel.sharing`).
    friction_power_W : float
        Power dissipated by inter-body friction (>= 0) [W].
    application_point_m : ndarray (2,)
        Application point E_k of the resultant (normal-force weighted mean of the P_rs) [m].
    crush_rate_m_s : ndarray (n_pairs,)
        Rate of each pair's crush delta: the closing speed of its contact points while it
        touches, 0 otherwise [m/s] (the derivative of the crush states).
    pairs : ndarray (len(PAIR_FIELDS), n_pairs) or None
        Per-pair diagnostics (zeros for pairs without contact), only when requested; read them
        by name through the attributes of :data:`PAIR_FIELDS` (``state.depth_m``).
    point_m : ndarray (n_pairs, 2) or None
        Contact points P_rs [m] (with the diagnostics).
    """

    active: bool
    force_N: np.ndarray
    moment_A_Nm: float
    moment_B_Nm: float
    normal: np.ndarray
    power_a_W: float
    power_b_W: np.ndarray
    friction_power_W: float
    application_point_m: np.ndarray
    crush_rate_m_s: np.ndarray
    pairs: np.ndarray | None = None
    point_m: np.ndarray | None = None

    def __getattr__(self, name: str):
        if name in PAIR_FIELDS:
            pairs = self.__dict__.get("pairs")
            if pairs is None:
                raise AttributeError(f"{name}: evaluated without diagnostics")
            return pairs[PAIR_FIELDS.index(name)]
        raise AttributeError(name)


_ROW = {name: i for i, name in enumerate(PAIR_FIELDS)}


def _segment_crossings(ring_a: np.ndarray, ring_b: np.ndarray) -> np.ndarray:
    """Points where the edges of two closed rings cross (parallel edges ignored) [m].

    Each edge is taken half-open, so a crossing at a shared vertex is counted once.
    """
    p, r = ring_a[:-1, None, :], (ring_a[1:] - ring_a[:-1])[:, None, :]
    q, s = ring_b[None, :-1, :], (ring_b[1:] - ring_b[:-1])[None, :, :]
    rxs = r[..., 0] * s[..., 1] - r[..., 1] * s[..., 0]
    qp = q - p
    with np.errstate(invalid="ignore", divide="ignore"):
        ta = (qp[..., 0] * s[..., 1] - qp[..., 1] * s[..., 0]) / rxs
        tb = (qp[..., 0] * r[..., 1] - qp[..., 1] * r[..., 0]) / rxs
    ok = (rxs != 0) & (ta >= 0) & (ta < 1) & (tb >= 0) & (tb < 1)
    return (p + np.where(ok, ta, 0.0)[..., None] * r)[ok]


def _chord_at_mid_depth(xi, tau, index, starts, level):
    """Chord of each convex polygon along t at the normal coordinate ``level`` [m].

    ``xi``, ``tau``: vertex coordinates along n and t of closed rings (first vertex repeated),
    ``index``: ring number of each vertex, ``starts``: first vertex of each ring. Returns the
    smallest and largest t of the chord. The contact width w of a pair is this chord's length:
    for an overlap slanted against the normal it is the width across the contact, which its
    t-extent overstates.
    """
    same = index[1:] == index[:-1]
    lvl = level[index[:-1]]
    x0, x1, t0, t1 = xi[:-1], xi[1:], tau[:-1], tau[1:]
    crosses = same & ((x0 - lvl) * (x1 - lvl) <= 0) & (x0 != x1)
    with np.errstate(invalid="ignore", divide="ignore"):
        tc = t0 + (lvl - x0) * (t1 - t0) / (x1 - x0)
    lo = np.where(crosses, tc, np.inf)
    hi = np.where(crosses, tc, -np.inf)
    # Edges are indexed by their first vertex; reduce per ring (the last vertex of each ring
    # starts no edge, so pad with a neutral element).
    lo = np.minimum.reduceat(np.append(lo, np.inf), starts)
    hi = np.maximum.reduceat(np.append(hi, -np.inf), starts)
    return lo, hi


#: The struck zones' axis rectangles by car (:meth:`ContactModel._axis_rectangles`), keyed by the
#: car object's identity and holding the car, so that the key is not reused while it is kept: a
#: study builds the same cars (:func:`sidecrash.vehicle.vehicle_from_params` keeps them) for
#: many collisions, and the check (a shapely area per zone) is most of a contact model's set-up.
_RECTANGLES: dict[int, tuple[Vehicle, np.ndarray | None]] = {}
_RECTANGLES_SIZE = 64


def _axis_rectangles_of(car: Vehicle) -> np.ndarray | None:
    """:meth:`ContactModel._axis_rectangles` of ``car``, computed once per car object (a copy)."""
    hit = _RECTANGLES.get(id(car))
    if hit is None or hit[0] is not car:
        if len(_RECTANGLES) >= _RECTANGLES_SIZE:
            _RECTANGLES.pop(next(iter(_RECTANGLES)))
        hit = (car, ContactModel._axis_rectangles(car))
        _RECTANGLES[id(car)] = hit
    return None if hit[1] is None else hit[1].copy()


class ContactModel:
    """Zone-pair contact between a striking car A (front zones) and a struck car B (side zones).

    Parameters
    ----------
    striking, struck : Vehicle
        Car A with ``contact_edge='front'`` and car B with ``contact_edge='side'`` (already
        mirrored for a right-side impact).
    friction : float
        Inter-body friction coefficient mu_rs [-] (eq. 9; the paper uses 0.2).
    friction_speed_m_s : float
        Regularisation speed of the friction direction [m/s]: the tangential force is
        -mu R_n v_t / sqrt(v_t^2 + v_eps^2).
    damping_N_s_per_m2 : float
        Velocity term of eq. 7 per unit contact width [N s/m^2] (0 in the paper).
    struck_side_sign : float
        +1 when the struck car is hit on its left side, -1 on its right side.

    Attributes
    ----------
    outline_a_m, outline_b_m : ndarray (n + 1, 2)
        Closed outline rings of A and B relative to each car's CG in its axes [m].
    zones_a_m, zones_b_m : ndarray (n_zones, m + 1, 2)
        Closed zone rings of A and B, likewise [m] (shorter rings padded by repeating their
        closing point); :func:`place` puts them at a pose.
    rects_b_m : ndarray (n_zones_b, 4) or None
        Bounds (u_min, v_min, u_max, v_max) of B's zones relative to its CG [m] when they are all
        rectangles aligned with its axes (the overlaps are then clipped as rectangles), else None.
    initial_share_b : ndarray (n_pairs,)
        Share c_B / (c_A + c_B) of each pair at first touch [-].
    """

    def __init__(self, striking: Vehicle, struck: Vehicle, friction: float, friction_speed_m_s: float,
                 damping_N_s_per_m2: float, struck_side_sign: float):
        self.a, self.b = striking, struck
        self.table = SeriesTable.build(striking, struck)
        self.friction = friction
        self.friction_speed = friction_speed_m_s
        self.damping = damping_N_s_per_m2
        self.side_sign = struck_side_sign
        na, nb = len(striking.zones), len(struck.zones)
        self.n_a, self.n_b = na, nb
        self.pair_r = np.repeat(np.arange(na), nb)
        self.pair_s = np.tile(np.arange(nb), na)
        self.n_pairs = na * nb
        # Closed rings of the zones and outlines relative to each car's CG, in local axes.
        self.zones_a_m = self._rings(striking)
        self.zones_b_m = self._rings(struck)
        self.outline_a_m = self._close(striking.outline_m - striking.cg_m)
        self.outline_b_m = self._close(struck.outline_m - struck.cg_m)
        self.rects_b_m = _axis_rectangles_of(struck)
        #: Load sharing along the struck side (:func:`sidecrash.loadpaths.sharing_matrix`):
        #: S[i, s] is the share of zone s's load that zone i carries [-].
        beams = [p for p in struck.load_paths if p.name == "door_beam"]
        spans = [any(z.name in p.zones for p in beams) for z in struck.zones] if beams else None
        self.sharing = loadpaths.sharing_matrix([[z.polygon_m[:, 0].min(), z.polygon_m[:, 0].max()] for z in struck.zones],
                                                struck.sharing_length_m, spans)
        # Share c_B / (c_A + c_B) of each pair at first touch (ratio of the initial slopes).
        _, _, slope_a = self.table.loading(np.arange(self.n_pairs), np.zeros(self.n_pairs))
        self.initial_share_b = 1.0 - slope_a

    @staticmethod
    def _close(poly: np.ndarray) -> np.ndarray:
        return np.vstack([poly, poly[:1]])

    def _rings(self, car: Vehicle) -> np.ndarray:
        n = max(len(z.polygon_m) for z in car.zones)
        rings = np.empty((len(car.zones), n + 1, 2))
        for i, z in enumerate(car.zones):
            ring = self._close(z.polygon_m - car.cg_m)
            # Pad shorter rings by repeating the closing point (shapely accepts repeated points).
            rings[i, : len(ring)] = ring
            rings[i, len(ring):] = ring[-1]
        return rings

    @staticmethod
    def _axis_rectangles(car: Vehicle) -> np.ndarray | None:
        """Bounds (u_min, v_min, u_max, v_max) relative to the CG of every zone if all zones are
        rectangles aligned with the car's axes (then intersections can use the faster
        rectangle clipping), else None."""
        rects = []
        for z in car.zones:
            lo, hi = z.polygon_m.min(axis=0), z.polygon_m.max(axis=0)
            if len(z.polygon_m) != 4 or not np.isclose(shapely.Polygon(z.polygon_m).area, np.prod(hi - lo), rtol=1e-12):
                return None
            rects.append(np.concatenate([lo - car.cg_m, hi - car.cg_m]))
        return np.array(rects)

    def _overlaps(self, za: np.ndarray, cand: np.ndarray, pose_b) -> np.ndarray:
        """Intersections (global coordinates) of the candidate pairs' zones."""
        if self.rects_b_m is None:
            zb = place(self.zones_b_m, *pose_b)
            return shapely.intersection(shapely.polygons(za[self.pair_r[cand]]), shapely.polygons(zb[self.pair_s[cand]]))
        # Struck zones are axis-aligned rectangles in B's frame: clip the striking zones there.
        x_b, y_b, psi_b = pose_b
        c, s = np.cos(psi_b), np.sin(psi_b)
        local = (za - np.array([x_b, y_b])) @ np.array([[c, -s], [s, c]])
        polys_a = shapely.polygons(local[self.pair_r[cand]])
        out = np.empty(cand.size, dtype=object)
        pair_s = self.pair_s[cand]
        for s_zone in np.unique(pair_s):
            m = pair_s == s_zone
            out[m] = shapely.clip_by_rect(polys_a[m], *self.rects_b_m[s_zone])
        # Back to global coordinates.
        return shapely.transform(out, lambda xy: xy @ np.array([[c, s], [-s, c]]) + np.array([x_b, y_b]))

    def new_history(self, psi_b_rad: float) -> ContactHistory:
        """Initial history: no crush, normal = outward normal of the struck side."""
        return ContactHistory(np.zeros(self.n_pairs), self.side_normal(psi_b_rad))

    def side_normal(self, psi_b_rad: float) -> np.ndarray:
        """Outward unit normal of the struck side of car B in the global frame [-]."""
        return self.side_sign * np.array([-np.sin(psi_b_rad), np.cos(psi_b_rad)])

    def outlines(self, pose_a, pose_b):
        """Global outlines of both cars as shapely polygons (pose = x_C, y_C, psi)."""
        return (shapely.Polygon(place(self.outline_a_m, *pose_a)),
                shapely.Polygon(place(self.outline_b_m, *pose_b)))

    def zone_polygons(self, pose_a, pose_b):
        """Global zone polygons of both cars (shapely arrays), for plots and checks."""
        return (shapely.polygons(place(self.zones_a_m, *pose_a)),
                shapely.polygons(place(self.zones_b_m, *pose_b)))

    def _normal(self, ring_a: np.ndarray, ring_b: np.ndarray, history: ContactHistory, c_a, c_b) -> np.ndarray:
        """Contact normal from the two crossing points of the body outlines (closed rings)."""
        crossings = _segment_crossings(ring_a, ring_b)
        if len(crossings) != 2:
            return history.normal
        t = crossings[1] - crossings[0]
        length = np.hypot(*t)
        if length < 1e-9:
            return history.normal
        n = np.array([-t[1], t[0]]) / length
        if np.dot(n, c_a - c_b) < 0:  # point out of B, toward A
            n = -n
        return n

    def _no_contact(self, history: ContactHistory, diagnostics: bool) -> ContactState:
        return ContactState(False, np.zeros(2), 0.0, 0.0, history.normal, 0.0, np.zeros(self.n_b), 0.0,
                            np.full(2, np.nan), np.zeros(self.n_pairs),
                            np.zeros((len(PAIR_FIELDS), self.n_pairs)) if diagnostics else None,
                            np.zeros((self.n_pairs, 2)) if diagnostics else None)

    def evaluate(self, pose_a, vel_a, pose_b, vel_b, crush_m: np.ndarray, history: ContactHistory,
                 diagnostics: bool = True, update_normal: bool = True) -> ContactState:
        """Contact forces for the poses (x_C [m], y_C [m], psi [rad]) and velocities
        (v_x [m/s], v_y [m/s], yaw rate [rad/s]) of both cars' CGs and the crush delta of every
        pair (``crush_m``, n_pairs values [m]).

        ``diagnostics`` adds the per-pair arrays; ``update_normal=False`` reuses the normal of
        the history (the integrator freezes it within a time step, like the crush history).
        """
        ring_a = place(self.outline_a_m, *pose_a)
        ring_b = place(self.outline_b_m, *pose_b)
        if (ring_a.max(axis=0) < ring_b.min(axis=0)).any() or (ring_b.max(axis=0) < ring_a.min(axis=0)).any():
            return self._no_contact(history, diagnostics)
        za = place(self.zones_a_m, *pose_a)
        zb = place(self.zones_b_m, *pose_b)
        lo_a, hi_a = za.min(axis=1), za.max(axis=1)
        lo_b, hi_b = zb.min(axis=1), zb.max(axis=1)
        boxes = ((lo_a[:, None, :] <= hi_b[None, :, :]) & (lo_b[None, :, :] <= hi_a[:, None, :])).all(axis=2)
        cand = np.flatnonzero(boxes)
        if cand.size == 0:
            return self._no_contact(history, diagnostics)
        overlap = self._overlaps(za, cand, pose_b)
        area_c = shapely.area(overlap)
        keep = area_c > AREA_EPS_m2
        if not keep.any():
            return self._no_contact(history, diagnostics)
        active = cand[keep]
        p = area_c[keep]
        c_a = np.asarray(pose_a[:2], dtype=float)
        c_b = np.asarray(pose_b[:2], dtype=float)
        n = self._normal(ring_a, ring_b, history, c_a, c_b) if update_normal else history.normal
        t = np.array([-n[1], n[0]])
        coords, index = shapely.get_coordinates(overlap[keep], return_index=True)
        xi = coords @ n
        tau = coords @ t
        starts = np.flatnonzero(np.concatenate(([True], index[1:] != index[:-1])))
        xi_min, xi_max = np.minimum.reduceat(xi, starts), np.maximum.reduceat(xi, starts)
        tau_lo, tau_hi = _chord_at_mid_depth(xi, tau, index, starts, 0.5 * (xi_min + xi_max))
        width = np.maximum(tau_hi - tau_lo, 1e-9)
        depth = p / width
        crush = crush_m[active]
        f, ca, cb, ratio_a, ratio_b = self.table.evaluate(active, crush, history.d_max_m[active])
        # Contact point: on the deformation boundary, which divides the overlap's depth in the
        # proportion c_B : c_A of the series split (at first touch, that of the initial slopes);
        # mid-chord across the normal.
        split = ca + cb
        share_b = np.where(split > 0, cb / np.where(split > 0, split, 1.0), self.initial_share_b[active])
        xi_p = xi_max - share_b * (xi_max - xi_min)
        tau_p = 0.5 * (tau_lo + tau_hi)
        px = xi_p * n[0] + tau_p * t[0]
        py = xi_p * n[1] + tau_p * t[1]
        # Relative velocity of the coincident material points P_Ars and P_Brs (eq. 8).
        rax, ray = px - c_a[0], py - c_a[1]
        rbx, rby = px - c_b[0], py - c_b[1]
        vrx = (vel_a[0] - vel_a[2] * ray) - (vel_b[0] - vel_b[2] * rby)
        vry = (vel_a[1] + vel_a[2] * rax) - (vel_b[1] + vel_b[2] * rbx)
        closing = -(vrx * n[0] + vry * n[1])
        sliding = vrx * t[0] + vry * t[1]
        r_n = width * f
        if self.damping:
            r_n = np.maximum(r_n + self.damping * width * closing * (f > 0), 0.0)
        r_t = -self.friction * r_n * sliding / np.sqrt(sliding * sliding + self.friction_speed ** 2)
        fx = r_n * n[0] + r_t * t[0]
        fy = r_n * n[1] + r_t * t[1]
        normal_power = r_n * closing
        total_rn = r_n.sum()
        point = np.full(2, np.nan)
        if total_rn > 0:
            point = np.array([np.dot(r_n, px), np.dot(r_n, py)]) / total_rn
        rate = np.zeros(self.n_pairs)
        rate[active] = closing
        state = ContactState(
            True, np.array([fx.sum(), fy.sum()]),
            float(np.dot(rax, fy) - np.dot(ray, fx)), -float(np.dot(rbx, fy) - np.dot(rby, fx)), n,
            float(np.dot(normal_power, ratio_a)),
            self.sharing @ np.bincount(self.pair_s[active], weights=normal_power * ratio_b, minlength=self.n_b),
            float(-np.dot(r_t, sliding)), point, rate)
        if diagnostics:
            pairs = np.zeros((len(PAIR_FIELDS), self.n_pairs))
            pairs[:, active] = (p, width, depth, crush, ca, cb, r_n, r_t, closing, sliding)
            state.pairs = pairs
            state.point_m = np.zeros((self.n_pairs, 2))
            state.point_m[active, 0], state.point_m[active, 1] = px, py
        return state

    def update_history(self, history: ContactHistory, crush_m: np.ndarray, normal: np.ndarray | None = None) -> None:
        """Advance the history to an accepted state with pair crushes ``crush_m`` [m].

        delta_max grows only where a pair has been pressed beyond it (which needs a closing pair
        carrying force on its loading curve); ``normal`` (if given) becomes the frozen normal.
        """
        np.maximum(history.d_max_m, crush_m, out=history.d_max_m)
        if normal is not None:
            history.normal = normal
