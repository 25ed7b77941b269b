"""The compiled series tables (sidecrash.seriestable, SeriesTable.tabulate) against the readable
reference bisection (SeriesTable.reference): the same table.

The reference bisects [0, d] 50 times, so its root is known to 2^-50 of the depth; Newton's
root lies within that. Equal means: c_A within 1e-12 of the table's depth range and f within
1e-12 of its largest force (issue 26), for the bundled parameter sets (cubic zones only; load
paths, load sharing and power-law unloading; a barrier face with honeycomb layers; the class
sets). Pairs that are not monotone are bisected with the reference's arithmetic: bit for bit.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import sidecrash
from sidecrash.contact import SeriesTable
from sidecrash.simulation import build_model

TABLE_RTOL = 1e-12

#: Parameter sets: the calibrated sedan (its side a structure whose sill softens: the tables
#: are marched, SeriesTable._irreversible_split), the FMVSS 214 and IIHS barriers (faced
#: strikers), three vehicle classes.
PARAMETER_SETS = ("sedan-2001", "large-car", "fmvss214-mdb", "iihs-side-mdb", "suv", "small-car")


def _cars(params: str):
    setup = build_model(sidecrash.Scenario.default(params=params))
    return setup.striking, setup.struck


def _without_softening(struck):
    """The struck car with its load paths elastic-plastic (r_j = 1): monotone characteristics,
    so the tables come from the solvers (Newton or bisection), not from the march."""
    paths = tuple(dataclasses.replace(p, residual_fraction=1.0) for p in struck.load_paths)
    return dataclasses.replace(struck, load_paths=paths)


def _zones_only(struck):
    """The struck car without load paths: the zones' own characteristics alone."""
    return dataclasses.replace(struck, load_paths=())


def _assert_same_table(fast: SeriesTable, ref: SeriesTable, rtol: float) -> None:
    assert fast.force_N_per_m.shape == ref.force_N_per_m.shape
    assert fast.d_step_m == ref.d_step_m
    d_range = ref.d_step_m * (ref.c_a_m.shape[1] - 1)
    assert np.max(np.abs(fast.c_a_m - ref.c_a_m)) <= rtol * d_range
    assert np.max(np.abs(fast.force_N_per_m - ref.force_N_per_m)) <= rtol * np.max(np.abs(ref.force_N_per_m))
    for name in ("elastic_a", "elastic_b", "elastic_limit_a_m", "elastic_limit_b_m", "unloading_exponent_a",
                 "unloading_exponent_b"):
        assert getattr(fast, name) == getattr(ref, name)


@pytest.mark.parametrize("params", PARAMETER_SETS)
def test_compiled_table_equals_reference(params):
    striking, struck = _cars(params)
    ref = SeriesTable.reference(striking, struck)
    assert np.max(ref.force_N_per_m) > 1e5  # a real characteristic [N/m]
    _assert_same_table(SeriesTable.tabulate(striking, struck), ref, TABLE_RTOL)


@pytest.mark.parametrize("params", ["sedan-2001", "fmvss214-mdb"])
def test_compiled_table_equals_reference_with_load_paths_that_do_not_soften(params):
    # The load paths engaged (eta_j > 0) but elastic-plastic: Newton's method on the path terms.
    striking, struck = _cars(params)
    struck = _without_softening(struck)
    assert struck.load_paths
    _assert_same_table(SeriesTable.tabulate(striking, struck), SeriesTable.reference(striking, struck), TABLE_RTOL)


def test_the_table_solves_the_series_split():
    # f_A(c_A) = f_B(d - c_A) at every grid point (the definition, without either solver).
    striking, struck = _cars("sedan-2001")
    struck = _zones_only(struck)
    table = SeriesTable.tabulate(striking, struck)
    d = table.d_step_m * np.arange(table.c_a_m.shape[1])
    k = 0
    for zone_a in striking.zones:
        for zone_b in struck.zones:
            c_a = table.c_a_m[k]
            f_a, f_b = zone_a.force_per_width_N_per_m(c_a), zone_b.force_per_width_N_per_m(d - c_a)
            assert np.max(np.abs(f_a - f_b)) <= 1e-11 * np.max(f_a)
            assert np.array_equal(table.force_N_per_m[k], f_a)
            k += 1


def test_a_pair_that_is_not_monotone_is_bisected_like_the_reference():
    # A negative k2 (the characteristic may then have several roots): the compiled bisection with
    # the reference's arithmetic, bit for bit.
    striking, struck = _cars("sedan-2001")
    struck = _zones_only(struck)
    zones = list(struck.zones)
    zones[2] = dataclasses.replace(zones[2], k2_N_per_m4=-0.5 * zones[2].k3_N_per_m2)
    struck = dataclasses.replace(struck, zones=tuple(zones))
    fast, ref = SeriesTable.tabulate(striking, struck), SeriesTable.reference(striking, struck)
    rows = [r * len(zones) + 2 for r in range(len(striking.zones))]  # the pairs with that zone
    assert np.array_equal(fast.c_a_m[rows], ref.c_a_m[rows])
    assert np.array_equal(fast.force_N_per_m[rows], ref.force_N_per_m[rows])
    _assert_same_table(fast, ref, TABLE_RTOL)  # the others by Newton's method


def test_build_caches_the_compiled_table():
    striking, struck = _cars("sedan-2001")
    built = SeriesTable.build(striking, struck)
    assert SeriesTable.build(striking, struck) is built
    assert np.array_equal(built.c_a_m, SeriesTable.tabulate(striking, struck).c_a_m)


def test_cars_that_differ_only_in_recovery_share_the_rows():
    # The rows solve the loading curves alone: another recovery (elastic fraction, limit,
    # unloading exponent of either car) gives the same rows, shared, and its own recovery; a
    # changed loading curve gives its own rows.
    striking, struck = _cars("sedan-2001")
    built = SeriesTable.build(striking, struck)
    other = dataclasses.replace(struck, elastic_fraction=0.5 * struck.elastic_fraction,
                                elastic_limit_m=2.0 * struck.elastic_limit_m,
                                unloading_exponent=struck.unloading_exponent + 1.0)
    softer = dataclasses.replace(striking, elastic_fraction=0.3)
    for a, b in ((striking, other), (softer, struck)):
        table = SeriesTable.build(a, b)
        fresh = SeriesTable.tabulate(a, b)
        assert table.force_N_per_m is built.force_N_per_m and table.c_a_m is built.c_a_m
        assert np.array_equal(table.force_N_per_m, fresh.force_N_per_m) and np.array_equal(table.c_a_m, fresh.c_a_m)
        assert (table.elastic_a, table.elastic_b, table.elastic_limit_a_m, table.elastic_limit_b_m,
                table.unloading_exponent_a, table.unloading_exponent_b) == (
                    fresh.elastic_a, fresh.elastic_b, fresh.elastic_limit_a_m, fresh.elastic_limit_b_m,
                    fresh.unloading_exponent_a, fresh.unloading_exponent_b)
    zones = list(struck.zones)
    zones[3] = dataclasses.replace(zones[3], k3_N_per_m2=1.1 * zones[3].k3_N_per_m2)
    stiffer = dataclasses.replace(struck, zones=tuple(zones))
    assert SeriesTable.build(striking, stiffer).force_N_per_m is not built.force_N_per_m


@pytest.mark.parametrize("params", ["sedan-2001", "fmvss214-mdb"])
def test_compiled_table_equals_reference_for_scaled_stiffnesses(params):
    # Draws like the uncertainty study's (front and side stiffness factors, lognormal, sigma
    # 0.5 here: wider than its 0.2), with one coefficient of each zone scaled on its own.
    rng = np.random.default_rng(70)
    striking, struck = _cars(params)
    for _ in range(3):
        f_a, f_b = np.exp(rng.normal(0.0, 0.5, 2))
        zones_a = tuple(dataclasses.replace(z, k1_N_per_m6=z.k1_N_per_m6 * f_a * rng.uniform(0.5, 2.0),
                                            k2_N_per_m4=z.k2_N_per_m4 * f_a, k3_N_per_m2=z.k3_N_per_m2 * f_a)
                        for z in striking.zones)
        zones_b = tuple(dataclasses.replace(z, k1_N_per_m6=z.k1_N_per_m6 * f_b, k2_N_per_m4=z.k2_N_per_m4 * f_b,
                                            k3_N_per_m2=z.k3_N_per_m2 * f_b * rng.uniform(0.5, 2.0))
                        for z in struck.zones)
        a, b = dataclasses.replace(striking, zones=zones_a), dataclasses.replace(struck, zones=zones_b)
        _assert_same_table(SeriesTable.tabulate(a, b), SeriesTable.reference(a, b), TABLE_RTOL)
        b = _without_softening(b)
        _assert_same_table(SeriesTable.tabulate(a, b), SeriesTable.reference(a, b), TABLE_RTOL)


#: Parameter sets whose struck side softens (their tables are marched).
SOFTENING_SETS = ("sedan-2001", "large-car", "fmvss214-mdb", "iihs-side-mdb", "suv", "small-car")


@pytest.mark.parametrize("params", SOFTENING_SETS)
def test_the_compiled_march_is_the_reference_march_bit_for_bit(params):
    # The march of SeriesTable.tabulate (sidecrash.seriestable.irreversible_rows) keeps the curve
    # values it has computed and stops the regula falsi at its fixed point: the same operations on
    # the same numbers as the reference march (SeriesTable._irreversible_split), so the same bits.
    from sidecrash.contact import _softens

    striking, struck = _cars(params)
    assert _softens(struck)
    fast, ref = SeriesTable.tabulate(striking, struck), SeriesTable.reference(striking, struck)
    assert np.array_equal(fast.c_a_m, ref.c_a_m)
    assert np.array_equal(fast.force_N_per_m, ref.force_N_per_m)


def test_the_compiled_curves_are_the_numpy_curves_bit_for_bit():
    # sample_curves against the characteristics the reference samples (contact._zone_forces):
    # zones, face layers (a barrier striker), engaged load paths softening or not.
    from sidecrash.contact import _series_setup, _zone_forces
    from sidecrash.seriestable import sample_curves

    for params in ("sedan-2001", "fmvss214-mdb", "suv"):
        striking, struck = _cars(params)
        for side in (struck, _without_softening(struck)):
            d, engaged, eta = _series_setup(striking, side)
            grid = np.linspace(-0.01, d[-1], 8 * (d.size - 1) + 1)  # a negative crush too (clipped)
            fa, fb = sample_curves(striking, side, grid, engaged, eta)
            striking_force, struck_force = _zone_forces(striking, side, engaged, eta)
            assert np.array_equal(fa, np.array([striking_force(z, grid) for z in striking.zones]))
            assert np.array_equal(fb, np.array([struck_force(z, grid) for z in side.zones]))


def test_the_compiled_march_is_the_reference_march_for_varied_load_paths():
    # Draws like the uncertainty study's: the load paths' stiffness, collapse load, residual share
    # and softening crush scaled, and the zones' stiffnesses; a path that falls to zero at once
    # (d_j = 0, r_j = 0) included.
    rng = np.random.default_rng(26)
    for params in ("sedan-2001", "suv"):
        striking, struck = _cars(params)
        for draw in range(3):
            paths = tuple(dataclasses.replace(
                p, stiffness_N_per_m2=p.stiffness_N_per_m2 * rng.uniform(0.5, 2.0),
                collapse_N_per_m=p.collapse_N_per_m * rng.uniform(0.5, 2.0),
                residual_fraction=0.0 if draw == 2 else rng.uniform(0.05, 0.95),
                softening_crush_m=0.0 if draw == 2 else p.softening_crush_m * rng.uniform(0.5, 2.0))
                for p in struck.load_paths)
            f_b = np.exp(rng.normal(0.0, 0.3))
            zones = tuple(dataclasses.replace(z, k1_N_per_m6=z.k1_N_per_m6 * f_b, k2_N_per_m4=z.k2_N_per_m4 * f_b,
                                              k3_N_per_m2=z.k3_N_per_m2 * f_b) for z in struck.zones)
            side = dataclasses.replace(struck, load_paths=paths, zones=zones)
            fast, ref = SeriesTable.tabulate(striking, side), SeriesTable.reference(striking, side)
            assert np.array_equal(fast.c_a_m, ref.c_a_m)
            assert np.array_equal(fast.force_N_per_m, ref.force_N_per_m)


def _march_inputs(params: str):
    """The march's inputs for a parameter set, as SeriesTable.tabulate builds them: the depth grid,
    the curves sampled 8 times finer, the distinct pairs and the split at d = 0."""
    from sidecrash.contact import _series_setup
    from sidecrash.seriestable import distinct_pairs, sample_curves

    striking, struck = _cars(params)
    d, engaged, eta = _series_setup(striking, struck)
    grid = np.linspace(0.0, d[-1], 8 * (d.size - 1) + 1)
    fa, fb = sample_curves(striking, struck, grid, engaged, eta)
    _, ia, ib = distinct_pairs(striking, struck)
    return d, float(grid[1] - grid[0]), fa, fb, ia, ib


@pytest.mark.parametrize("params", ["sedan-2001", "fmvss214-mdb", "suv", "van-3500"])
def test_the_interleaved_march_is_the_per_pair_march_bit_for_bit(params):
    # march_split marches the pairs at once (grid steps outside, pairs inside, falsi rounds with
    # selects); contact._march marches one pair after the other. The same operations on the same
    # numbers for each pair: the same bits, for any set of pairs (one; a count that is not a
    # multiple of the vector lanes; repeated pairs, more than one batch of lanes; another
    # order), any start and any cap on the falsi steps (a cap of 1 or 2 stops pairs before
    # their fixed point). fmvss214-mdb has many steps where a zone holds or crushes by a whole
    # step.
    from sidecrash.contact import _compiled_march
    from sidecrash.seriestable import _LANES, march_split

    d, step, fa, fb, ia, ib = _march_inputs(params)
    reference = _compiled_march()
    n = ia.size
    selections = [np.arange(n), np.arange(1), np.arange(min(9, n)), np.arange(n)[::-1],
                  np.tile(np.arange(n), 2 + _LANES // n)]  # more pairs than lanes: two batches
    for sel in selections:
        for falsi_steps, c0 in ((6, 0.0), (1, 0.0), (2, 0.003)):
            a, b = np.ascontiguousarray(ia[sel]), np.ascontiguousarray(ib[sel])
            c_start = np.full(sel.size, c0)
            f_start = fa[a, 0].copy()
            fast = march_split(d, step, fa, fb, a, b, f_start, c_start, falsi_steps)
            ref = reference(d, step, fa, fb, a, b, f_start, c_start, falsi_steps)
            assert np.array_equal(fast[0], ref[0]) and np.array_equal(fast[1], ref[1])


def test_the_march_writes_each_distinct_pair_once_into_its_rows():
    # march_into writes the rows of every pair that shares a distinct pair's march: the same
    # rows as march_split's, indexed by the pairs.
    from sidecrash.seriestable import march_into, march_split

    d, step, fa, fb, ia, ib = _march_inputs("sedan-2001")
    f0, c0 = np.ascontiguousarray(fa[ia, 0]), np.zeros(ia.size)
    row_of_pair = np.array([3, 0, 0, 1, 2, 3, 3] + list(range(4, ia.size)), dtype=np.int64)
    force, c_a = np.full((row_of_pair.size, d.size), np.nan), np.full((row_of_pair.size, d.size), np.nan)
    march_into(d, step, fa, fb, ia, ib, f0, c0, 6, row_of_pair, force, c_a)
    f, c = march_split(d, step, fa, fb, ia, ib, f0, c0, 6)
    assert np.array_equal(force, f[row_of_pair]) and np.array_equal(c_a, c[row_of_pair])


def test_the_march_rejects_a_grid_without_steps():
    # The reference's interpolation divides by the grid step: a zero step is its ZeroDivisionError.
    from sidecrash.seriestable import march_split

    d, step, fa, fb, ia, ib = _march_inputs("sedan-2001")
    with pytest.raises(ZeroDivisionError):
        march_split(d, 0.0, fa, fb, ia, ib, np.zeros(ia.size), np.zeros(ia.size), 6)


def test_the_marched_tables_do_not_depend_on_what_was_tabulated_before_or_beside():
    # irreversible_rows keeps its work arrays (the sampled curves, the fine grid) per thread
    # between calls: a table is the same whatever was tabulated before it in the thread, and in
    # threads at once (the compiled loops release the GIL).
    from concurrent.futures import ThreadPoolExecutor

    sets = ("sedan-2001", "fmvss214-mdb", "suv", "pickup")
    cars = {p: _cars(p) for p in sets}
    alone = {p: SeriesTable.tabulate(*cars[p]) for p in sets}

    def same(p, table):
        return (np.array_equal(table.force_N_per_m, alone[p].force_N_per_m)
                and np.array_equal(table.c_a_m, alone[p].c_a_m))

    for p in sets[::-1] + sets:
        assert same(p, SeriesTable.tabulate(*cars[p]))
    with ThreadPoolExecutor(max_workers=3) as pool:
        tables = list(pool.map(lambda p: SeriesTable.tabulate(*cars[p]), sets * 3))
    assert all(same(p, t) for p, t in zip(sets * 3, tables))
