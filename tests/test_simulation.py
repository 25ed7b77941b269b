"""sidecrash.simulation: ``simulate()`` and its result (names, overrides, the saved polygons),
the initial state (just touching) and the model builder's refusals."""
from __future__ import annotations

import copy
import json

import numpy as np
import pytest
import shapely

import sidecrash
from sidecrash.collision import CAR_A, CAR_B, PSI, X
from sidecrash.contact import place
from sidecrash.errors import InputError
from sidecrash.simulation import build_model, outline_polygons


REQUIRED_SUMMARY = [
    "E_SI_kJ", "t_END_s", "E_KA0_kJ", "E_KB0_kJ", "E_KA_END_kJ", "E_KB_END_kJ", "W_DA_kJ",
    "W_DB_kJ", *[f"W_DB_B{s}_kJ" for s in range(1, 8)], "W_TAB_kJ", "W_FA_kJ", "W_FB_kJ",
    "E_R_kJ", "max_crush_B_m", "delta_v_B_kmh", "t_sep_s",
]


def test_summary_names(default_result):
    missing = [k for k in REQUIRED_SUMMARY if k not in default_result.summary]
    assert not missing
    cols = default_result.timeseries.columns
    for name in ("t_s", "x_A_m", "y_B_m", "psi_B_rad", "vx_B_m_s", "omega_B_rad_s", "ax_B_m_s2",
                 "a_lat_B_m_s2", "a_long_A_m_s2", "F_contact_N", "c_B3_m", "R_B3_N"):
        assert name in cols


def test_overrides_are_applied_and_kept(default_result):
    r = sidecrash.simulate(striking__speed_kmh=30.0, occupant__enabled=False)
    assert r.scenario["striking"]["speed_kmh"] == 30.0
    assert r.summary["E_KA0_kJ"] < default_result.summary["E_KA0_kJ"]
    assert "HIC36" not in r.summary and "HIC36" in default_result.summary
    assert list(r.summary) == sorted(r.summary)


def test_cars_start_just_apart():
    setup = build_model(sidecrash.Scenario.default())
    gap = setup.scenario["impact"]["initial_gap_m"]
    poses = [setup.model.body(setup.y0, k)[X:PSI + 1] for k in (CAR_A, CAR_B)]
    outline_a, outline_b = setup.model.contact.outlines(*poses)
    assert outline_a.intersection(outline_b).area <= 1e-9  # rounding of the touching edges [m^2]
    assert outline_a.distance(outline_b) == pytest.approx(gap, rel=1e-6, abs=1e-9)
    for gap in (0.05, 0.2):
        setup = build_model(sidecrash.Scenario.default(impact__initial_gap_m=gap))
        outlines = setup.model.contact.outlines(*[setup.model.body(setup.y0, k)[X:PSI + 1] for k in (CAR_A, CAR_B)])
        assert outlines[0].distance(outlines[1]) == pytest.approx(gap, rel=1e-6)


def test_offset_beyond_the_struck_car_is_refused():
    with pytest.raises(InputError, match="impact.offset_m"):
        build_model(sidecrash.Scenario.default(impact__offset_m=9.0))


@pytest.mark.parametrize("side", ["left", "right"])
def test_saved_polygons_are_the_contact_models_exactly(side):
    """The polygons of the result, through JSON and placed at a pose, are the contact model's."""
    setup = build_model(sidecrash.Scenario.default(impact__side=side))
    saved = json.loads(json.dumps(outline_polygons(setup.model)))
    assert saved["B"]["zone_names"] == list(setup.struck.zone_names)
    pose_a, pose_b = (0.3, -1.2, 0.7), (0.1, 0.2, -0.4)
    outline_a, outline_b = setup.model.contact.outlines(pose_a, pose_b)
    zones_a, zones_b = setup.model.contact.zone_polygons(pose_a, pose_b)
    for car, pose, outline, zones in (("A", pose_a, outline_a, zones_a), ("B", pose_b, outline_b, zones_b)):
        ring = place(np.asarray(saved[car]["outline_m"], dtype=float), *pose)
        np.testing.assert_array_equal(ring, shapely.get_coordinates(outline))
        placed = shapely.polygons(place(np.asarray(saved[car]["zones_m"], dtype=float), *pose))
        assert all(shapely.equals_exact(placed, zones, tolerance=0.0))


def test_result_carries_its_polygons(default_result):
    assert default_result.polygons == outline_polygons(build_model(default_result.scenario).model)


def test_dummy_of_builds_a_parameter_set_dummy_once():
    from sidecrash.occupant import dummy_from_params
    from sidecrash.params import load_parameter_set
    from sidecrash.simulation import dummy_of

    spec = load_parameter_set("sedan-2001")["dummy"]
    first = dummy_of(spec)
    assert first == dummy_from_params(spec)
    assert dummy_of(load_parameter_set("sedan-2001")["dummy"]) is first  # an equal entry: the same dummy
    changed = copy.deepcopy(spec)
    name = next(iter(changed["links"]))
    changed["links"][name]["k_N_per_m"] = 2.0 * float(changed["links"][name]["k_N_per_m"])
    assert dummy_of(changed) != first
    bad = copy.deepcopy(spec)
    bad["links"][name]["k_N_per_m"] = "stiff"
    for _ in range(2):  # a bad entry is refused every time (not cached)
        with pytest.raises(InputError):
            dummy_of(bad)


def test_hic36_and_its_window_are_those_of_the_head_signal(default_result):
    # The summary's HIC36 and its window (one window search, sidecrash.simulation) against the
    # reference search on the saved head acceleration.
    from sidecrash import injury

    frame = default_result.timeseries
    ref = injury.hic_reference(frame["t_s"].to_numpy(), frame["a_head_g"].to_numpy(), injury.HIC36_WINDOW_S)
    assert default_result.summary["HIC36"] == pytest.approx(ref.value, rel=1e-9, abs=0.0)
    assert (default_result.summary["HIC36_t1_s"], default_result.summary["HIC36_t2_s"]) == (ref.t1_s, ref.t2_s)


def test_timeseries_is_built_on_first_access_and_once():
    """The result keeps the per-step columns and builds its table when first asked (a batch of
    summaries never builds one): the table is the columns side by side, the same object after."""
    import pandas as pd

    from sidecrash.energy import frame_of

    result = sidecrash.simulate()
    columns = result._timeseries
    assert isinstance(columns, dict) and "t_s" in columns
    frame = result.timeseries
    assert frame is result.timeseries
    pd.testing.assert_frame_equal(frame, frame_of(columns))
    assert len(frame) == len(columns["t_s"]) and frame["t_s"].iloc[-1] == pytest.approx(result.summary["t_final_s"])
    given = sidecrash.simulation.SimulationResult({}, frame, result.scenario)
    assert given.timeseries is frame


# -- The collision run kept per process (simulation._collision) ---------------------------------

def _with_rib_stiffness(factor: float, **overrides):
    """The default scenario (impact offset 37.5 mm: data no other test builds) with the rib
    module's stiffness scaled: an occupant input, which does not act on the cars."""
    from sidecrash.params import load_parameter_set

    params = copy.deepcopy(dict(load_parameter_set("sedan-2001")))
    params["dummy"]["links"]["rib_module"]["k_N_per_m"] *= factor
    return sidecrash.Scenario.default(params=params, impact__offset_m=0.0375, **overrides)


def _same(a, b) -> bool:
    """Equal summaries, NaN equal to NaN, and equal time-series tables, to the bit."""
    same_summary = list(a.summary) == list(b.summary) and all(
        (x == y) or (np.isnan(x) and np.isnan(y)) for x, y in zip(a.summary.values(), b.summary.values()))
    return same_summary and a.timeseries.equals(b.timeseries)


def _counting_kernel(monkeypatch) -> list[int]:
    from sidecrash import kernel

    calls, original = [], kernel.integrate

    def counting(*args, **kwargs):
        calls.append(1)
        return original(*args, **kwargs)

    monkeypatch.setattr(kernel, "integrate", counting)
    return calls


def test_an_occupant_change_reuses_the_collision_run_bit_for_bit(monkeypatch):
    from sidecrash import simulation

    calls = _counting_kernel(monkeypatch)
    simulation.forget_collision_runs()
    fresh = sidecrash.simulate(_with_rib_stiffness(1.25))
    simulation.forget_collision_runs()
    base = sidecrash.simulate(_with_rib_stiffness(1.0))
    reused = sidecrash.simulate(_with_rib_stiffness(1.25))
    assert len(calls) == 2  # the stiffer ribs rode on the base row's collision
    assert _same(reused, fresh)
    # The dummy did run anew: stiffer ribs deflect less under the same car motion.
    assert reused.summary["rib_deflection_mm"] < base.summary["rib_deflection_mm"]
    assert reused.summary["E_SI_kJ"] == base.summary["E_SI_kJ"]


def test_a_collision_input_or_the_solver_is_a_new_run(monkeypatch):
    from sidecrash import simulation

    calls = _counting_kernel(monkeypatch)
    simulation.forget_collision_runs()
    sidecrash.simulate(_with_rib_stiffness(1.0))
    sidecrash.simulate(_with_rib_stiffness(1.0, contact__friction=0.25))
    sidecrash.simulate(_with_rib_stiffness(1.0, solver__time_step_s=0.00025))
    sidecrash.simulate(_with_rib_stiffness(1.0, struck__mass_kg=1500.0))
    assert len(calls) == 4
    # The occupant's own section is not part of the collision: a far-side dummy rides along.
    sidecrash.simulate(_with_rib_stiffness(1.0, occupant__position="far"))
    assert len(calls) == 4
    # Dropped runs are integrated anew.
    simulation.forget_collision_runs()
    assert not simulation._RUNS
    sidecrash.simulate(_with_rib_stiffness(1.0))
    assert len(calls) == 5


def test_the_collision_key_leaves_out_only_the_dummy_and_the_occupant():
    from sidecrash.simulation import collision_key

    key = collision_key(build_model(_with_rib_stiffness(1.0)))
    assert key == collision_key(build_model(_with_rib_stiffness(2.0, occupant__position="far")))
    assert key != collision_key(build_model(_with_rib_stiffness(1.0, road__friction=0.8)))
    params = copy.deepcopy(dict(_with_rib_stiffness(1.0).data["params"]))
    params["vehicles"]["struck"]["zones"][3]["k3_N_per_m2"] *= 1.01
    assert key != collision_key(build_model(sidecrash.Scenario.default(params=params, impact__offset_m=0.0375)))
    cap = sidecrash.simulation.COLLISION_CACHE_SIZE
    assert cap >= 27  # one Saltelli base point of the default inputs (D + 2 rows) fits


def test_a_kept_run_cannot_be_changed_through_a_result():
    from sidecrash import simulation

    simulation.forget_collision_runs()
    result = sidecrash.simulate(_with_rib_stiffness(1.0))
    run, books = next(iter(simulation._RUNS.values()))
    for array in (run.y, run.t_s, books.zone_depth_m, *books.columns.values()):
        assert not array.flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        books.columns["t_s"][0] = 1.0
    frame = result.timeseries  # the table is the result's own copy
    assert frame.columns[0] == "t_s"
    frame.iloc[0, 0] = 1.0
    again = sidecrash.simulate(_with_rib_stiffness(1.0))
    assert run.t_s[0] == 0.0 and again.timeseries.iloc[0, 0] == 0.0
    result.timeseries.iloc[0, 0] = 0.0
    assert _same(again, result)


def test_outlines_are_built_when_first_read():
    result = sidecrash.simulate(_with_rib_stiffness(1.0))
    assert callable(result._polygons)
    assert result.polygons == outline_polygons(build_model(result.scenario).model)
    assert not callable(result._polygons)
