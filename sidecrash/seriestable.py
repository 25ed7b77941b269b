"""Compiled tabulation of the series characteristics of :class:`sidecrash.contact.SeriesTable`.

A zone pair's series characteristic is the solution c_A(d) of f_A(c_A) = f_B(d - c_A) on a grid
of combined crush d (the paper's R_rsn, eqs. 7 and 10; :mod:`sidecrash.contact`), with

* f_A(c) = R_r(b_r c) / b_r (eq. 10 per unit width) plus the barrier face's layers
  sum_j sigma_j h_j clip((c - o_j) / c_r, 0, 1) (:func:`sidecrash.barrier.face_force_per_width_N_per_m`),
* f_B(c) = R_s(b_s c) / b_s plus eta_j min(k_j max(c, 0), q_j) of each load path through zone s
  (:func:`sidecrash.loadpaths.path_force_per_width_N_per_m`).

:meth:`SeriesTable.reference <sidecrash.contact.SeriesTable.reference>` bisects for it with
numpy, 50 halvings of [0, d] at every grid point. Here, when both characteristics are
nondecreasing (every coefficient >= 0) and g(c) = f_A(c) - f_B(d - c) is strictly increasing
(k3 of one zone > 0), the root is unique and found by Newton's method kept inside a bracket
(a bisection step whenever Newton leaves it; Press et al. 2007, *Numerical Recipes*, 3rd ed.,
sect. 9.4, ``rtsafe``), started from the slopes' share on every 32nd grid point and from the
interpolation of those roots elsewhere: about three iterations per point instead of 50. The
root is the same as the bisection's to the bisection's own resolution, 2^-50 of the depth
(tested: within 1e-12 of the depth and force scales). A pair whose characteristics are not
monotone (a negative coefficient, possible several roots) is bisected like the reference,
with the same arithmetic, so it gets the reference's root bit for bit.

Rows of pairs whose zones have the same characteristics (width, eq.-10 coefficients, the load
paths through the struck zone) are solved once.

Where a struck load path softens past its collapse, the split is marched irreversibly along d
(:meth:`SeriesTable._irreversible_split <sidecrash.contact.SeriesTable._irreversible_split>`,
the readable reference): :func:`irreversible_rows` is the same march with the same arithmetic
(bit for bit, tested), cheaper in four ways: the zones' curves are sampled by compiled loops
(:func:`sample_curves`, the arithmetic of the numpy characteristics), each value of a curve
that the march has already computed is kept instead of computed again, the regula falsi of
a step stops at its fixed point (when the next secant point is an end of the bracket, every
further step repeats it: the result is the one of all steps), and the pairs are marched
together (:func:`march_into`: grid steps outside, pairs inside, so that the CPU overlaps the
pairs' independent chains of divisions and loads, which one pair alone leaves waiting). Only
the curves of the zones in distinct pairs are sampled, into a work array kept per thread.
"""
from __future__ import annotations

import threading

import numba
import numpy as np

__all__ = ["distinct_pairs", "tabulate_rows", "series_newton", "series_bisection", "sample_curves", "irreversible_rows",
           "march_split", "march_into"]

_JIT = dict(cache=True, nogil=True)
#: The helpers are inlined into their callers (numba IR inlining): no call, no reference
#: counting of the array arguments per evaluation.
_INLINE = dict(_JIT, inline="always")

#: Grid stride of the first Newton pass, whose roots start the others [-].
_COARSE_STRIDE = 32
#: Newton iterations per point at most (bisection steps included) [-].
_MAX_ITERATIONS = 200
#: Plain Newton steps on the whole grid after the first pass (the last one only checks) [-].
_SWEEPS = 3
#: Machine epsilon of float64 [-] (a literal: numba freezes it into the cached code).
_EPS = 2.220446049250313e-16


def distinct_pairs(striking, struck) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The zone pairs (rows r * n_B + s) grouped by their characteristics: the width and eq.-10
    coefficients of both zones and the load paths through the struck one, so that pairs with the
    same series split are solved once.

    Returns
    -------
    row_of_pair : ndarray of int (n_A n_B,)
        The distinct pair each pair takes its rows from.
    pair_a, pair_b : ndarray of int (n_distinct,)
        The striking and struck zone of each distinct pair (its first pair in row order).
    """
    keys_a = [(z.width_m, z.k1_N_per_m6, z.k2_N_per_m4, z.k3_N_per_m2) for z in striking.zones]
    keys_b = [(z.width_m, z.k1_N_per_m6, z.k2_N_per_m4, z.k3_N_per_m2)
              + tuple(z.name in p.zones for p in struck.load_paths) for z in struck.zones]
    rows: dict[tuple, int] = {}
    row_of_pair = np.array([rows.setdefault((a, b), len(rows)) for a in keys_a for b in keys_b], dtype=np.int64)
    first = np.unique(row_of_pair, return_index=True)[1].astype(np.int64)  # rows are numbered as first met
    return row_of_pair, first // len(keys_b), first % len(keys_b)


def tabulate_rows(striking, struck, d_m: np.ndarray, engaged_m, eta, bisection_steps: int):
    """Force per width f(d) [N/m] and c_A(d) [m] of every zone pair, rows r * n_B + s.

    Parameters
    ----------
    striking, struck : Vehicle
    d_m : ndarray (n,)
        Grid of the combined crush d [m], from 0.
    engaged_m : sequence of float
        Engaged height of each of the striking car's face layers [m].
    eta : mapping
        Engagement eta_j [-] of each of the struck car's load paths, by name.
    bisection_steps : int
        Halvings of [0, d] of the reference (used for pairs that are not monotone).
    """
    za, zb = striking.zones, struck.zones
    face = np.array([[layer.strength_Pa * h, layer.offset_m] for layer, h in zip(striking.face_layers, engaged_m)],
                    dtype=float).reshape(-1, 2)
    paths = np.array([[eta[p.name], p.stiffness_N_per_m2, p.collapse_N_per_m] for p in struck.load_paths],
                     dtype=float).reshape(-1, 3)
    member = np.zeros((len(zb), len(struck.load_paths)), dtype=np.bool_)
    for s, z in enumerate(zb):
        member[s] = [z.name in p.zones for p in struck.load_paths]
    zone_a = np.array([(z.width_m, z.k1_N_per_m6, z.k2_N_per_m4, z.k3_N_per_m2) for z in za], dtype=float)
    zone_b = np.array([(z.width_m, z.k1_N_per_m6, z.k2_N_per_m4, z.k3_N_per_m2) for z in zb], dtype=float)
    row_of_pair, pair_a, pair_b = distinct_pairs(striking, struck)
    n_rows = pair_a.size
    monotone = (np.all(zone_a[pair_a, 1:] >= 0, axis=1) & np.all(zone_b[pair_b, 1:] >= 0, axis=1)
                & (zone_a[pair_a, 3] + zone_b[pair_b, 3] > 0) & bool(np.all(face[:, 0] >= 0))
                & bool(np.all(paths >= 0)))
    force, c_a = np.empty((n_rows, d_m.size)), np.empty((n_rows, d_m.size))
    ramp = float(striking.face_ramp_m)
    for solver, chosen in ((series_newton, monotone), (series_bisection, ~monotone)):
        if chosen.any():
            f, c = np.empty((int(chosen.sum()), d_m.size)), np.empty((int(chosen.sum()), d_m.size))
            extra = (_COARSE_STRIDE,) if solver is series_newton else (bisection_steps,)
            solver(d_m, pair_a[chosen], pair_b[chosen], zone_a, zone_b, face, ramp, paths, member, *extra, f, c)
            force[chosen], c_a[chosen] = f, c
    return force[row_of_pair], c_a[row_of_pair]


@numba.njit(**_INLINE)
def _striking(c, b, k1, k2, k3, face, ramp):
    """f_A(c) [N/m] and df_A/dc [N/m^2] (the reference's arithmetic for f_A)."""
    p = b * c
    f = ((k1 * p + k2) * p + k3) * p / b
    df = (3.0 * k1 * p + 2.0 * k2) * p + k3
    if face.shape[0] > 0:
        extra = 0.0
        for j in range(face.shape[0]):
            x = (c - face[j, 1]) / ramp
            extra = extra + face[j, 0] * min(max(x, 0.0), 1.0)
            if 0.0 < x < 1.0:
                df += face[j, 0] / ramp
        f = f + extra
    return f, df


@numba.njit(**_INLINE)
def _struck(c, b, k1, k2, k3, paths, member, s):
    """f_B(c) [N/m] and df_B/dc [N/m^2] of struck zone s (the reference's arithmetic for f_B)."""
    p = b * c
    f = ((k1 * p + k2) * p + k3) * p / b
    df = (3.0 * k1 * p + 2.0 * k2) * p + k3
    for j in range(paths.shape[0]):
        if member[s, j]:
            f = f + paths[j, 0] * min(paths[j, 1] * max(c, 0.0), paths[j, 2])
            if paths[j, 1] * c < paths[j, 2]:
                df += paths[j, 0] * paths[j, 1]
    return f, df


@numba.njit(**_INLINE)
def _newton(d, x, za, zb, face, ramp, paths, member, s):
    """Root c in [0, d] of f_A(c) - f_B(d - c), Newton's method from x kept inside the bracket."""
    lo, hi = 0.0, d
    if d <= 0.0:
        return 0.0
    x = min(max(x, 0.0), d)
    for _ in range(_MAX_ITERATIONS):
        fa, dfa = _striking(x, za[0], za[1], za[2], za[3], face, ramp)
        fb, dfb = _struck(d - x, zb[0], zb[1], zb[2], zb[3], paths, member, s)
        g, dg = fa - fb, dfa + dfb
        if g < 0.0:
            lo = x
        else:
            hi = x
        step = g / dg if dg > 0.0 else np.inf
        if abs(step) <= _EPS * d:  # converged (Newton's next step is below the grid's rounding)
            return min(max(x - step, lo), hi)
        new = x - step
        if not lo <= new <= hi:  # Newton leaves the bracket: halve it instead
            new = 0.5 * (lo + hi)
        if hi - lo <= 4.0 * _EPS * d:
            return new
        x = new
    return x


@numba.njit(**_JIT)
def series_newton(d_m, pair_a, pair_b, zone_a, zone_b, face, ramp_m, paths, member, stride, force, c_a):
    """Rows of monotone zone pairs by Newton's method (module docstring).

    The roots on every ``stride``-th grid point by the bracketed iteration (:func:`_newton`),
    started from the initial slopes' share; then, from the interpolation of those, a few plain
    Newton steps on all points at once, one pass over the grid per term (the loops over the grid
    are the inner ones, which the compiler vectorises); a point whose last step is not below
    the rounding (near a kink of a face layer or a load path) is finished by :func:`_newton`.
    Arguments as :func:`series_bisection` (``stride`` instead of the steps).
    """
    n = d_m.size
    coarse = np.append(np.arange(0, n, stride), n - 1)
    roots = np.empty(coarse.size)
    x, g, dg = np.empty(n), np.empty(n), np.empty(n)
    for row in range(pair_a.size):
        za, zb, s = zone_a[pair_a[row]], zone_b[pair_b[row]], pair_b[row]
        b_a, k1_a, k2_a, k3_a = za[0], za[1], za[2], za[3]
        b_b, k1_b, k2_b, k3_b = zb[0], zb[1], zb[2], zb[3]
        share_b = k3_b / (k3_a + k3_b)  # c_A / d of the initial slopes
        for k in range(coarse.size):
            i = coarse[k]
            guess = roots[k - 1] + (d_m[i] - d_m[coarse[k - 1]]) * share_b if k > 0 else d_m[i] * share_b
            roots[k] = _newton(d_m[i], guess, za, zb, face, ramp_m, paths, member, s)
        for k in range(coarse.size - 1):
            i0, i1 = coarse[k], coarse[k + 1]
            for i in range(i0, i1):
                x[i] = roots[k] + (d_m[i] - d_m[i0]) / (d_m[i1] - d_m[i0]) * (roots[k + 1] - roots[k])
        x[n - 1] = roots[coarse.size - 1]
        for sweep in range(_SWEEPS):
            for i in range(n):  # the zones' cubic terms
                p, q = b_a * x[i], b_b * (d_m[i] - x[i])
                g[i] = ((k1_a * p + k2_a) * p + k3_a) * p / b_a - ((k1_b * q + k2_b) * q + k3_b) * q / b_b
                dg[i] = (3.0 * k1_a * p + 2.0 * k2_a) * p + k3_a + (3.0 * k1_b * q + 2.0 * k2_b) * q + k3_b
            for j in range(face.shape[0]):
                for i in range(n):
                    u = (x[i] - face[j, 1]) / ramp_m
                    g[i] += face[j, 0] * min(max(u, 0.0), 1.0)
                    dg[i] += face[j, 0] / ramp_m if 0.0 < u < 1.0 else 0.0
            for j in range(paths.shape[0]):
                if member[s, j]:
                    for i in range(n):
                        c = max(d_m[i] - x[i], 0.0)
                        g[i] -= paths[j, 0] * min(paths[j, 1] * c, paths[j, 2])
                        dg[i] += paths[j, 0] * paths[j, 1] if paths[j, 1] * c < paths[j, 2] else 0.0
            if sweep < _SWEEPS - 1:
                for i in range(n):
                    x[i] = min(max(x[i] - g[i] / dg[i], 0.0), d_m[i])
        for i in range(n):
            step = g[i] / dg[i]
            if abs(step) <= _EPS * d_m[n - 1]:
                c = min(max(x[i] - step, 0.0), d_m[i])
            else:
                c = _newton(d_m[i], x[i], za, zb, face, ramp_m, paths, member, s)
            c_a[row, i] = c
            force[row, i] = _striking(c, b_a, k1_a, k2_a, k3_a, face, ramp_m)[0]


@numba.njit(**_JIT)
def series_bisection(d_m, pair_a, pair_b, zone_a, zone_b, face, ramp_m, paths, member, steps, force, c_a):
    """Rows of zone pairs by bisection, the arithmetic of the reference bit for bit.

    Parameters
    ----------
    d_m : ndarray (n,)
        Depth grid [m].
    pair_a, pair_b : ndarray of int (n_rows,)
        Striking and struck zone of each row.
    zone_a, zone_b : ndarray (n_zones, 4)
        Width b [m], k1 [N/m^6], k2 [N/m^4], k3 [N/m^2] of each zone.
    face : ndarray (n_layers, 2)
        sigma_j h_j [N/m] and set-back o_j [m] of each face layer of the striking car.
    ramp_m : float
        c_r [m] (used only with face layers).
    paths : ndarray (n_paths, 3)
        eta_j [-], k_j [N/m^2], q_j [N/m] of each load path of the struck car.
    member : ndarray of bool (n_zones_b, n_paths)
        Whether a path spans a struck zone.
    steps : int
        Halvings of [0, d].
    force, c_a : ndarray (n_rows, n)
        Written: f(d) [N/m] and c_A(d) [m].
    """
    n = d_m.size
    for row in range(pair_a.size):
        za, zb, s = zone_a[pair_a[row]], zone_b[pair_b[row]], pair_b[row]
        for i in range(n):
            lo, hi = 0.0, d_m[i]
            for _ in range(steps):
                mid = 0.5 * (lo + hi)
                fa = _striking(mid, za[0], za[1], za[2], za[3], face, ramp_m)[0]
                fb = _struck(d_m[i] - mid, zb[0], zb[1], zb[2], zb[3], paths, member, s)[0]
                if fa - fb < 0:
                    lo = mid
                else:
                    hi = mid
            c_a[row, i] = 0.5 * (lo + hi)
            force[row, i] = _striking(c_a[row, i], za[0], za[1], za[2], za[3], face, ramp_m)[0]


def sample_curves(striking, struck, grid_m: np.ndarray, engaged_m, eta):
    """The loading curves of the series split sampled on a grid [N/m]: f_A of every striking zone
    and f_B of every struck zone (rows in zone order), the values of
    :func:`sidecrash.contact._zone_forces` bit for bit (the same operations in the same order:
    eq. 10 per unit width, plus the face layers sum_j sigma_j h_j clip((c - o_j) / c_r, 0, 1),
    plus each engaged load path's eta_j f_j(c), eq. LP-1 of :mod:`sidecrash.loadpaths`).

    Parameters
    ----------
    striking, struck : Vehicle
    grid_m : ndarray (n,)
        Crush c [m].
    engaged_m : sequence of float
        Engaged height of each face layer [m].
    eta : mapping
        Engagement of each struck load path [-], by name.
    """
    fa = np.empty((len(striking.zones), grid_m.size))
    fb = np.empty((len(struck.zones), grid_m.size))
    _sample_into(striking, struck, grid_m, engaged_m, eta, range(len(striking.zones)), range(len(struck.zones)), fa, fb)
    return fa, fb


def _sample_into(striking, struck, grid_m: np.ndarray, engaged_m, eta, zones_a, zones_b, fa, fb) -> None:
    """:func:`sample_curves` of some zones, into given rows [N/m].

    Parameters
    ----------
    striking, struck, grid_m, engaged_m, eta
        As :func:`sample_curves`.
    zones_a, zones_b : sequence of int
        The striking and struck zones sampled (indices into the cars' zones), in row order.
    fa, fb : ndarray (len(zones_a), n), (len(zones_b), n)
        Written: f_A and f_B on the grid [N/m].
    """
    face = np.array([[layer.strength_Pa * h, layer.offset_m] for layer, h in zip(striking.face_layers, engaged_m)],
                    dtype=float).reshape(-1, 2)
    paths = []
    for p in struck.load_paths:
        soft = p.residual_fraction < 1.0 and p.stiffness_N_per_m2 > 0
        c_y = p.collapse_N_per_m / p.stiffness_N_per_m2 if soft else 0.0
        paths.append((eta[p.name], p.stiffness_N_per_m2, p.collapse_N_per_m, float(soft), c_y, p.residual_fraction,
                      p.softening_crush_m))
    paths = np.array(paths, dtype=float).reshape(-1, 7)
    for row, r in enumerate(zones_a):
        z = striking.zones[r]
        _striking_curve(grid_m, z.width_m, z.k1_N_per_m6, z.k2_N_per_m4, z.k3_N_per_m2, face,
                        float(striking.face_ramp_m), fa[row])
    for row, s in enumerate(zones_b):
        z = struck.zones[s]
        member = np.array([z.name in p.zones for p in struck.load_paths], dtype=np.bool_)
        _struck_curve(grid_m, z.width_m, z.k1_N_per_m6, z.k2_N_per_m4, z.k3_N_per_m2, paths, member, fb[row])


@numba.njit(**_JIT)
def _striking_curve(c_m, b, k1, k2, k3, face, ramp_m, out):
    """f_A(c) [N/m] on the grid: :meth:`Zone.force_per_width_N_per_m
    <sidecrash.vehicle.Zone.force_per_width_N_per_m>` plus
    :func:`sidecrash.barrier.face_force_per_width_N_per_m`, their arithmetic."""
    for i in range(c_m.size):
        p = b * c_m[i]
        f = ((k1 * p + k2) * p + k3) * p / b
        if face.shape[0] > 0:
            extra = 0.0
            for j in range(face.shape[0]):
                extra = extra + face[j, 0] * min(max((c_m[i] - face[j, 1]) / ramp_m, 0.0), 1.0)
            f = f + extra
        out[i] = f


@numba.njit(**_JIT)
def _struck_curve(c_m, b, k1, k2, k3, paths, member, out):
    """f_B(c) [N/m] on the grid: the zone's eq. 10 per width plus eta_j f_j(c) of each member path
    in the paths' order (:func:`sidecrash.loadpaths.path_force_per_width_N_per_m`, its
    arithmetic). Columns of ``paths``: eta_j, k_j [N/m^2], q_j [N/m], softens (1.0 or 0.0),
    c_y = q_j / k_j [m], r_j [-], d_j [m]."""
    for i in range(c_m.size):
        p = b * c_m[i]
        out[i] = ((k1 * p + k2) * p + k3) * p / b
    for j in range(paths.shape[0]):
        if member[j]:
            eta, k, q, c_y, r, d = paths[j, 0], paths[j, 1], paths[j, 2], paths[j, 4], paths[j, 5], paths[j, 6]
            if paths[j, 3] == 0.0:
                for i in range(c_m.size):
                    out[i] = out[i] + eta * min(k * max(c_m[i], 0.0), q)
            else:
                for i in range(c_m.size):
                    c = max(c_m[i], 0.0)
                    if d > 0:
                        past = min(max((c - c_y) / d, 0.0), 1.0)
                    else:
                        past = 1.0 if c > c_y else 0.0
                    f = q * (1.0 - (1.0 - r) * past) if c > c_y else min(k * c, q)
                    out[i] = out[i] + eta * f


def irreversible_rows(striking, struck, d_m: np.ndarray, engaged_m, eta, falsi_steps: int):
    """The irreversible series split of every zone pair (rows r * n_B + s): force [N/m] and
    c_A [m], equal bit for bit to :meth:`SeriesTable._irreversible_split
    <sidecrash.contact.SeriesTable._irreversible_split>` (its grid 8 times finer than d, its
    march: :func:`march_into`).

    Pairs of zones with the same characteristics (:func:`distinct_pairs`) are marched once, into
    all their rows; only the curves of the zones in the distinct pairs are sampled (zones with
    the same characteristics have the same curve; the march is deterministic, so sharing a run
    changes no bit). The sampled curves (about 2.6 MB for 10 curves of 32001 points) go into a
    work array of the calling thread that is kept between calls, as is the fine grid of the
    last depth range (:func:`_work`, :func:`_fine_grid`): a new array of that size costs a page
    fault per 4 KiB when first written, about 3 us each on the virtual machine of the timings.
    The returned force and c_A rows are new, the two halves (views) of one (2, n_pairs, n)
    array: in a loop of tabulations glibc's malloc reuses one block of that size, where it
    mapped and faulted in two separate blocks of half the size anew at every call (about
    550 faults per call, measured). The first table of a process, or one that is kept while
    the next is built, still takes those faults.

    Parameters
    ----------
    striking, struck : Vehicle
    d_m : ndarray (n,)
        Grid of the combined crush d [m], from 0, uniform.
    engaged_m : sequence of float
        Engaged height of each of the striking car's face layers [m].
    eta : mapping
        Engagement eta_j [-] of each of the struck car's load paths, by name.
    falsi_steps : int
        Regula-falsi steps per grid step at most.

    Returns
    -------
    force, c_a : ndarray (n_A n_B, n)
        f(d) [N/m] and c_A(d) [m] of every pair (C-contiguous views of one array).
    """
    d_m = np.ascontiguousarray(d_m, dtype=float)
    grid = _fine_grid(float(d_m[-1]), 8 * (d_m.size - 1) + 1)
    pair_of, pair_a, pair_b = distinct_pairs(striking, struck)
    zones_a, ia = np.unique(pair_a, return_inverse=True)
    zones_b, ib = np.unique(pair_b, return_inverse=True)
    work = _work(zones_a.size + zones_b.size, grid.size)
    fa_tab, fb_tab = work[:zones_a.size], work[zones_a.size:]
    _sample_into(striking, struck, grid, engaged_m, eta, zones_a, zones_b, fa_tab, fb_tab)
    ia, ib = ia.astype(np.int64).ravel(), ib.astype(np.int64).ravel()
    force, c_a = np.empty((2, pair_of.size, d_m.size))
    march_into(d_m, float(grid[1] - grid[0]), fa_tab, fb_tab, ia, ib, np.ascontiguousarray(fa_tab[ia, 0]),
               np.zeros(ia.size), int(falsi_steps), pair_of, force, c_a)
    return force, c_a


#: Work arrays of :func:`irreversible_rows`, one set per thread (:func:`_work`, :func:`_fine_grid`).
_SCRATCH = threading.local()


def _work(rows: int, n: int) -> np.ndarray:
    """A (rows, n) float64 array of this thread for the sampled curves [N/m], kept (and grown
    when needed) between calls, C-contiguous; its values are left from the last use and are
    to be overwritten."""
    buf = getattr(_SCRATCH, "work", None)
    if buf is None or buf.size < rows * n:
        buf = _SCRATCH.work = np.empty(rows * n)
    return buf[:rows * n].reshape(rows, n)


def _fine_grid(end_m: float, n: int) -> np.ndarray:
    """``np.linspace(0.0, end_m, n)`` [m], the last one of this thread kept (read only)."""
    key = (end_m, n)
    if getattr(_SCRATCH, "grid_key", None) != key:
        _SCRATCH.grid = np.linspace(0.0, end_m, n)
        _SCRATCH.grid.flags.writeable = False
        _SCRATCH.grid_key = key
    return _SCRATCH.grid


@numba.njit(**_INLINE)
def _grid_point(x, start, last):
    """Where :func:`sidecrash.contact._interp`, the reference's interpolation, reads a curve
    sampled on the grid at x = clip(c) / step [grid steps]: the index of the left sample in the
    flat table (``start`` the curve's first, ``last`` = n - 2) and the weight w = x - i of the
    right one. For x >= 0 the index is the reference's min(int(x), n - 2) (clamping before the
    truncation gives the same integer, and a NaN, in a lane whose value is not used, gives 0
    instead of an undefined conversion); it is unsigned (no negative-index wraparound when it
    is read); int -> float of it is exact, so w is the reference's bit for bit."""
    i = int(min(max(0.0, x), float(last)))
    return np.uint64(start + i), x - i


@numba.njit(**_INLINE)
def _read(flat, p, w):
    """The value at ``flat[p]`` + w steps [N/m]: the last operation of
    :func:`sidecrash.contact._interp`."""
    return flat[p] * (1.0 - w) + flat[p + np.uint64(1)] * w


#: Lanes of the vectorised stages of :func:`march_into`: pairs marched at once, at most; the
#: rows of its state arrays are this long (a constant: the rows' distances are then known to
#: the compiler, which vectorises the stages without run-time overlap checks) [-].
_LANES = 32
#: Lanes of one vector register (8 float64 with AVX-512); a batch of pairs is padded to it [-].
_VECTOR = 8


def march_split(d_m, step_m, fa_tab, fb_tab, ia, ib, f0, c0, falsi_steps):
    """The march of :meth:`SeriesTable._irreversible_split
    <sidecrash.contact.SeriesTable._irreversible_split>` (:func:`sidecrash.contact._march`), with
    its arithmetic, computing each curve value once, the pairs marched together
    (:func:`march_into`, which writes into given rows).

    Parameters
    ----------
    d_m : ndarray (n,)
        Grid of the combined crush d [m] (uniform, from 0).
    step_m : float
        Step of the curves' grid [m] (from 0).
    fa_tab, fb_tab : ndarray (rows, n_grid)
        f_A and f_B sampled on that grid [N/m].
    ia, ib : ndarray of int (n_pairs,)
        Row of ``fa_tab`` and ``fb_tab`` of each pair.
    f0, c0 : ndarray (n_pairs,)
        Force [N/m] and c_A [m] at d = 0.
    falsi_steps : int
        Regula-falsi steps per grid step at most.

    Returns
    -------
    force, c_a : ndarray (n_pairs, n)
        f(d) [N/m] and c_A(d) [m] of each pair.
    """
    n_pairs = ia.size
    force, c_a = np.empty((n_pairs, d_m.size)), np.empty((n_pairs, d_m.size))
    march_into(np.ascontiguousarray(d_m, dtype=float), float(step_m), np.ascontiguousarray(fa_tab, dtype=float),
               np.ascontiguousarray(fb_tab, dtype=float), np.ascontiguousarray(ia, dtype=np.int64),
               np.ascontiguousarray(ib, dtype=np.int64), np.ascontiguousarray(f0, dtype=float),
               np.ascontiguousarray(c0, dtype=float), int(falsi_steps), np.arange(n_pairs, dtype=np.int64), force, c_a)
    return force, c_a


#: Rows of :func:`march_into`'s lane state ``s`` (one lane per pair): the split c [m], f_A(c)
#: [N/m] and the step's force f [N/m]; the weights of stage 1's three points (f_B at d_i - c,
#: f_A at c + h, f_B at d_i - c - h) [-] and the values there [N/m]; the falsi bracket a, b [m],
#: g(a), g(b), f_A(a), f_A(b) [N/m]; the secant point m [m], the weights of its two points [-],
#: f_A(m) and g(m) [N/m]. Module constants: numba freezes them, so the rows' distances stay
#: known to the compiler.
(_C, _FA_C, _F, _W_B_LO, _W_A_HI, _W_B_HI, _FB_LO, _FA_HI, _FB_HI, _A, _B, _G_A, _G_B, _FA_A, _FA_B, _M, _W_A_M,
 _W_B_M, _FA_M, _G_M) = range(20)
_N_STATE = 20
#: Rows of its table indices ``idx``: of stage 1's three points and of the secant point's two.
_I_B_LO, _I_A_HI, _I_B_HI, _I_A_M, _I_B_M = range(5)
_N_INDEX = 5
#: Rows of ``start`` (the first entry of the lane's f_A and f_B curve in the flat tables) and
#: of ``flag`` (the lane is in the falsi this step; it goes on).
_START_A, _START_B = 0, 1
_IN_FALSI, _GOES_ON = 0, 1


@numba.njit(**_INLINE)
def _point_at(c, top, step_m, start, last):
    """:func:`_grid_point` of the crush c [m] clipped to the grid [0, top] and divided by its
    step: the reference's interpolation point, its index and weight."""
    return _grid_point(min(max(c, 0.0), top) / step_m, start, last)


@numba.njit(**_INLINE)
def _pack_lanes(flag, todo, n_pairs):
    """The lanes that go on (``flag[_GOES_ON]``) packed into the front of ``todo``; their count."""
    n_todo = 0
    for k in range(n_pairs):
        todo[n_todo] = np.uint64(k)
        n_todo += int(flag[_GOES_ON, k])
    return n_todo


@numba.njit(cache=True, nogil=True, error_model="numpy")
def march_into(d_m, step_m, fa_tab, fb_tab, ia, ib, f0, c0, falsi_steps, row_of_pair, force, c_a):
    """The irreversible march of every distinct pair k written into ``force`` and ``c_a``: the
    rows r with ``row_of_pair[r] == k`` (each computed once, at the first, and copied).

    The per-pair arithmetic is :func:`sidecrash.contact._march`'s (so the bits are its bits):
    at step i the bracket of c_A is [c, c + h] (c the last split, h the step of d) and
    g(x) = f_A(x) - f_B(d_i - x); if g(c) >= 0 the striking zone holds (f = f_B(d_i - c)),
    else if g(c + h) <= 0 it crushes by h (f = f_A(c + h)), else regula falsi from the bracket,
    ending at the end of the smaller |g|. f_A(c) is the last step's value (kept, not
    interpolated again), and the falsi stops where its next point x equals an end of the
    bracket (then g(x) is that end's value and no later falsi step changes anything) or where
    the reference's own test (g_b - g_a <= 0) stops it.

    The schedule is not the reference's. One pair's march is a serial chain of divisions,
    float-int conversions, dependent loads and compares (about 70 cycles of latency per falsi
    step, which the CPU mostly waits for), so here up to :data:`_LANES` pairs are marched at
    once: the grid steps are the outer loop and the pairs the inner one, each pair's state a
    lane of small arrays (the batch padded to :data:`_VECTOR` lanes), and every stage is a
    loop over the lanes, so that the independent pairs overlap. A grid step:

    1. (with the last step's 5) for all lanes, vectorised: the three points d_i - c, c + h and
       d_i - c - h in grid steps (the divisions), their table indices and weights
       (:func:`_grid_point`);
    2. for the pairs: the three interpolations (:func:`_read`, the table reads);
    3. for all lanes, vectorised: hold, crush or falsi, the falsi bracket, and its first
       secant point with its two points' indices and weights;
    4. falsi rounds while a pair goes on, at most ``falsi_steps``: for the pairs that go on,
       f_A and g at the secant point (the table reads); then for all lanes, vectorised, the
       bracket's update by selects, not branches (a pair that has stopped keeps its
       bracket), and the next secant point with its indices and weights;
    5. for all lanes, vectorised: the falsi result (the end of the smaller |g|) and, with
       d_(i+1), the next step's 1; then the outputs.

    Lanes of pairs that are not in the falsi, or have stopped, and the padding compute values
    that are not used; their table indices stay in range. ``error_model="numpy"`` lets the
    division stages vectorise; no division by zero occurs where a value is used (step_m > 0 is
    checked; g_b - g_a > 0 in a falsi bracket, g_a < 0 <= g_b). Batches of pairs beyond
    :data:`_LANES` are marched one after the other.

    Parameters
    ----------
    d_m, step_m, fa_tab, fb_tab, ia, ib, f0, c0, falsi_steps
        As :func:`march_split` (``fa_tab``, ``fb_tab`` C-contiguous).
    row_of_pair : ndarray of int (n_rows,)
        The distinct pair (index into ``ia``) of each output row.
    force, c_a : ndarray (n_rows, n)
        Written: f(d) [N/m] and c_A(d) [m].
    """
    if not step_m > 0.0:
        raise ZeroDivisionError("division by zero")  # what the reference's interpolation raises
    n_all, n = ia.size, d_m.size
    n_grid = fa_tab.shape[1]
    top = (n_grid - 1) * step_m
    last = n_grid - 2
    fa, fb = fa_tab.ravel(), fb_tab.ravel()
    h = d_m[1] - d_m[0]
    first = np.full(n_all, -1, np.int64)
    for r in range(row_of_pair.size):
        if first[row_of_pair[r]] < 0:
            first[row_of_pair[r]] = r
    # The lanes' state, one row per quantity (rows of _LANES: known distances), rows named by
    # the constants above the function.
    s = np.zeros((_N_STATE, _LANES))
    idx = np.zeros((_N_INDEX, _LANES), np.uint64)
    start = np.zeros((2, _LANES), np.int64)
    flag = np.zeros((2, _LANES), np.bool_)
    todo = np.zeros(_LANES, np.uint64)  # the lanes that go on
    for base in range(0, n_all, _LANES):
        n_pairs = min(_LANES, n_all - base)
        lanes = min(_LANES, (n_pairs + _VECTOR - 1) // _VECTOR * _VECTOR)
        s[:, :] = 0.0
        idx[:, :] = 0
        start[:, :] = 0
        for k in range(n_pairs):
            start[_START_A, k], start[_START_B, k] = ia[base + k] * n_grid, ib[base + k] * n_grid
            s[_C, k] = c0[base + k]
            p, w = _point_at(c0[base + k], top, step_m, start[_START_A, k], last)
            s[_FA_C, k] = _read(fa, p, w)
            force[first[base + k], 0] = f0[base + k]
            c_a[first[base + k], 0] = c0[base + k]
        if n > 1:
            di = d_m[1]
            for k in range(lanes):  # 1 of the first step
                lo = s[_C, k]
                hi = lo + h
                idx[_I_B_LO, k], s[_W_B_LO, k] = _point_at(di - lo, top, step_m, start[_START_B, k], last)
                idx[_I_A_HI, k], s[_W_A_HI, k] = _point_at(hi, top, step_m, start[_START_A, k], last)
                idx[_I_B_HI, k], s[_W_B_HI, k] = _point_at(di - hi, top, step_m, start[_START_B, k], last)
        for i in range(1, n):
            di = d_m[i]
            for k in range(n_pairs):  # 2
                s[_FB_LO, k] = _read(fb, idx[_I_B_LO, k], s[_W_B_LO, k])  # f_B(d_i - c)
                s[_FA_HI, k] = _read(fa, idx[_I_A_HI, k], s[_W_A_HI, k])  # f_A(c + h)
                s[_FB_HI, k] = _read(fb, idx[_I_B_HI, k], s[_W_B_HI, k])  # f_B(d_i - c - h)
            for k in range(lanes):  # 3
                lo = s[_C, k]
                hi = lo + h
                fc, fb_lo, fa_hi = s[_FA_C, k], s[_FB_LO, k], s[_FA_HI, k]
                g_lo = fc - fb_lo
                g_hi = fa_hi - s[_FB_HI, k]
                hold = g_lo >= 0.0
                crush = (not hold) & (g_hi <= 0.0)
                s[_A, k], s[_B, k], s[_G_A, k], s[_G_B, k], s[_FA_A, k], s[_FA_B, k] = lo, hi, g_lo, g_hi, fc, fa_hi
                on = not (hold | crush)
                flag[_IN_FALSI, k] = on
                flag[_GOES_ON, k] = on
                s[_C, k] = hi if crush else lo
                s[_FA_C, k] = fa_hi if crush else fc
                s[_F, k] = fb_lo if hold else fa_hi
                m = lo - g_lo * (hi - lo) / (g_hi - g_lo)
                s[_M, k] = m
                idx[_I_A_M, k], s[_W_A_M, k] = _point_at(m, top, step_m, start[_START_A, k], last)
                idx[_I_B_M, k], s[_W_B_M, k] = _point_at(di - m, top, step_m, start[_START_B, k], last)
            n_todo = _pack_lanes(flag, todo, n_pairs)
            for _ in range(falsi_steps if n_todo > 0 else 0):  # 4
                for q in range(n_todo):
                    k = todo[q]
                    fm = _read(fa, idx[_I_A_M, k], s[_W_A_M, k])
                    s[_FA_M, k] = fm
                    s[_G_M, k] = fm - _read(fb, idx[_I_B_M, k], s[_W_B_M, k])
                for k in range(lanes):
                    a, b, ga, gb, m, gm, fm = s[_A, k], s[_B, k], s[_G_A, k], s[_G_B, k], s[_M, k], s[_G_M, k], s[_FA_M, k]
                    f_a, f_b = s[_FA_A, k], s[_FA_B, k]
                    on = flag[_GOES_ON, k] & (m != a) & (m != b)
                    left = on & (gm < 0.0)
                    right = on & (not gm < 0.0)
                    a = m if left else a
                    b = m if right else b
                    ga = gm if left else ga
                    gb = gm if right else gb
                    s[_A, k], s[_B, k], s[_G_A, k], s[_G_B, k] = a, b, ga, gb
                    s[_FA_A, k] = fm if left else f_a
                    s[_FA_B, k] = fm if right else f_b
                    flag[_GOES_ON, k] = on & (not gb - ga <= 0.0)
                    m = a - ga * (b - a) / (gb - ga)
                    s[_M, k] = m
                    idx[_I_A_M, k], s[_W_A_M, k] = _point_at(m, top, step_m, start[_START_A, k], last)
                    idx[_I_B_M, k], s[_W_B_M, k] = _point_at(di - m, top, step_m, start[_START_B, k], last)
                n_todo = _pack_lanes(flag, todo, n_pairs)
                if n_todo == 0:
                    break
            dn = d_m[i + 1] if i + 1 < n else di
            for k in range(lanes):  # 5, and the next step's 1
                ga, gb, a, b, f_a, f_b = s[_G_A, k], s[_G_B, k], s[_A, k], s[_B, k], s[_FA_A, k], s[_FA_B, k]
                c_old, fc_old, f_old, on = s[_C, k], s[_FA_C, k], s[_F, k], flag[_IN_FALSI, k]
                use_a = abs(ga) <= abs(gb)
                c = a if use_a else b
                f = f_a if use_a else f_b
                c = c if on else c_old
                s[_C, k] = c
                s[_FA_C, k] = f if on else fc_old
                s[_F, k] = f if on else f_old
                hi = c + h
                idx[_I_B_LO, k], s[_W_B_LO, k] = _point_at(dn - c, top, step_m, start[_START_B, k], last)
                idx[_I_A_HI, k], s[_W_A_HI, k] = _point_at(hi, top, step_m, start[_START_A, k], last)
                idx[_I_B_HI, k], s[_W_B_HI, k] = _point_at(dn - hi, top, step_m, start[_START_B, k], last)
            for k in range(n_pairs):
                c_a[first[base + k], i] = s[_C, k]
                force[first[base + k], i] = s[_F, k]
    for r in range(row_of_pair.size):
        k = row_of_pair[r]
        if first[k] != r:
            force[r, :] = force[first[k], :]
            c_a[r, :] = c_a[first[k], :]
