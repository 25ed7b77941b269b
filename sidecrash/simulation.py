"""One collision from scenario to result: ``sidecrash.simulate(scenario)``.

Builds the cars, contact and tyres from the scenario's parameter set, integrates the collision
(:mod:`sidecrash.collision`), books the energies (:mod:`sidecrash.energy`), runs the dummy
(:mod:`sidecrash.occupant`) and the injury criteria (:mod:`sidecrash.injury`).
"""
from __future__ import annotations

import functools
import json
import math
from collections import OrderedDict
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import shapely

from . import energy, injury, schema
from . import tyre as tyre_model
from .collision import (CAR_A, CAR_B, N_BODY, OMEGA, PSI, VX, VY, X, Y, CollisionModel, CollisionRun, StateLayout,
                        TyreSet, integrate_collision)
from .units import KMH_TO_M_S
from .contact import ContactModel
from .errors import InputError
from .limits import check_model
from .pillars import bent_for
from .occupant import EDGE_BLEND_m, Dummy, OccupantInput, dummy_from_params, simulate_dummy, station_depth
from .classes import collision_parameter_set
from .scenario import Scenario, data_fingerprint
from .vehicle import Vehicle, rotation, vehicle_from_params

__all__ = ["SimulationResult", "simulate", "build_model", "collision_key", "dummy_of", "forget_collision_runs",
           "outline_polygons", "region_intrusion"]

#: Schema of the two cars a collision takes (``$defs/collision_cars`` of the parameter-set schema).
COLLISION_CARS_SCHEMA = schema.subschema("params", "collision_cars")

_CARS = ("A", "B")


@dataclass
class SimulationResult:
    """Result of :func:`simulate`.

    Attributes
    ----------
    summary : dict
        Flat mapping of scalars (names carry units), see ``docs/glossary.md``.
    timeseries : pandas.DataFrame
        One row per time step (column ``t_s``), names carry units. Built on first access from
        the columns :func:`simulate` computed (:func:`sidecrash.energy.frame_of`, the same
        table): a batch that keeps only the summaries never pays for it (0.2 ms alone for the
        default run's 122 columns of 301 steps, 0.8 ms inside a study's loop).
    scenario : Scenario
    zone_names : list of str
        The struck car's zones B1, B2, ... in the order of its columns.
    polygons : dict
        Outlines and zones of both cars in their own frames (:func:`outline_polygons`), what
        the top view draws at the poses of the time histories; JSON-ready. Built on first
        access when :func:`simulate` made the result (0.4 ms a collision, which a batch keeping
        only the summaries does not pay).

    Parameters
    ----------
    summary, scenario, zone_names
        As the attributes.
    polygons : dict, callable or None
        The outlines, or a function of no arguments that returns them when first asked for.
    timeseries : pandas.DataFrame or mapping of str to ndarray
        The table, or its equally long columns in table order.
    """

    def __init__(self, summary: dict[str, float], timeseries: pd.DataFrame | Mapping[str, np.ndarray],
                 scenario: Scenario, zone_names: list[str] | None = None,
                 polygons: dict[str, dict[str, list]] | Callable[[], dict[str, dict[str, list]]] | None = None):
        self.summary = summary
        self._timeseries = timeseries if isinstance(timeseries, pd.DataFrame) else dict(timeseries)
        self.scenario = scenario
        self.zone_names = list(zone_names) if zone_names is not None else []
        self._polygons = polygons if polygons is not None else {}

    @property
    def polygons(self) -> dict[str, dict[str, list]]:
        if callable(self._polygons):
            self._polygons = self._polygons()
        return self._polygons

    @polygons.setter
    def polygons(self, outlines: dict[str, dict[str, list]]) -> None:
        self._polygons = outlines

    @property
    def timeseries(self) -> pd.DataFrame:
        if not isinstance(self._timeseries, pd.DataFrame):
            self._timeseries = energy.frame_of(self._timeseries)
        return self._timeseries

    @timeseries.setter
    def timeseries(self, frame: pd.DataFrame) -> None:
        self._timeseries = frame

    def __repr__(self) -> str:  # pragma: no cover - cosmetic
        return f"SimulationResult(summary={len(self.summary)} values, scenario={self.scenario!r})"


@dataclass
class _Setup:
    scenario: Scenario
    params: dict[str, Any]
    striking: Vehicle
    struck: Vehicle
    model: CollisionModel
    y0: np.ndarray
    side_sign: float
    #: The parameter set's dummy (:func:`dummy_of`; None where the occupant does not run).
    dummy: Dummy | None = None


def _override(spec: dict[str, Any], section: Mapping[str, Any]) -> dict[str, Any]:
    """Apply a scenario's mass and inertia overrides to a vehicle entry.

    A mass given without an inertia scales the parameter set's yaw inertia by the mass ratio
    (same radius of gyration), so a heavier car is not given a sedan's inertia.
    """
    spec = dict(spec)
    mass = section.get("mass_kg")
    if mass is not None:
        base_mass, base_inertia = spec.get("mass_kg"), spec.get("yaw_inertia_kg_m2")
        if isinstance(base_mass, (int, float)) and isinstance(base_inertia, (int, float)) and base_mass > 0:
            spec["yaw_inertia_kg_m2"] = base_inertia * mass / base_mass
        spec["mass_kg"] = mass
    if section.get("yaw_inertia_kg_m2") is not None:
        spec["yaw_inertia_kg_m2"] = section["yaw_inertia_kg_m2"]
    return spec


def _initial_state(striking: Vehicle, struck: Vehicle, sc: Scenario, side_sign: float) -> np.ndarray:
    """Place A with its front centre at the impact point on B's struck side, just touching."""
    impact = sc["impact"]
    half_len_b = struck.length_m / 2
    offset = impact["offset_m"]
    if abs(offset) > half_len_b:
        raise InputError("impact.offset_m", offset, f"an offset within +-{half_len_b:g} m (half the struck car's length)")
    psi_b = 0.0
    psi_a = psi_b - side_sign * math.radians(impact["angle_deg"])
    heading_a = np.array([math.cos(psi_a), math.sin(psi_a)])
    front_centre = np.array([striking.outline_m[:, 0].max(), 0.0])
    target = np.array([offset, side_sign * struck.width_m / 2])
    rot_a = rotation(psi_a)
    origin_a = target - rot_a @ front_centre
    outline_b = shapely.Polygon(struck.outline_m)
    # Back A off along its heading until the outlines are `initial_gap_m` apart.
    gap = impact["initial_gap_m"]
    corners = origin_a + striking.outline_m @ rot_a.T
    # Penetration of A's corners into B's struck half-plane, measured along B's side normal.
    penetration = np.max(side_sign * (target[1] - corners[:, 1]) * (np.abs(corners[:, 0]) <= half_len_b), initial=0.0)
    approach = -side_sign * heading_a[1]  # normal speed component of A per unit speed (> 0)
    origin_a = origin_a - heading_a * (penetration + gap) / approach
    poly_a = shapely.Polygon(origin_a + striking.outline_m @ rot_a.T)
    if poly_a.intersection(outline_b).area > 1e-9:
        raise InputError("impact", dict(impact), "an impact geometry in which the cars do not overlap at t = 0")
    v_a = KMH_TO_M_S * sc["striking"]["speed_kmh"]
    v_b = KMH_TO_M_S * sc["struck"]["speed_kmh"]
    cg_a = origin_a + rot_a @ striking.cg_m
    cg_b = rotation(psi_b) @ struck.cg_m
    # Crab angle: A travels at crab_angle_deg from its heading, turned toward B's rear (as the
    # crabbed wheels of the FMVSS 214 barrier make it move).
    crab = math.radians(sc["striking"]["crab_angle_deg"])
    sideways = np.array([-heading_a[1], heading_a[0]])
    if sideways[0] > 0:  # the perpendicular with a rearward component along B's u axis
        sideways = -sideways
    travel = math.cos(crab) * heading_a + math.sin(crab) * sideways
    y0 = np.zeros(2 * N_BODY)
    body_a, body_b = y0[StateLayout.body(CAR_A)], y0[StateLayout.body(CAR_B)]
    body_a[X], body_a[Y], body_a[PSI] = cg_a[0], cg_a[1], psi_a
    body_a[VX], body_a[VY], body_a[OMEGA] = v_a * travel[0], v_a * travel[1], 0.0
    body_b[X], body_b[Y], body_b[PSI] = cg_b[0], cg_b[1], psi_b
    body_b[VX], body_b[VY], body_b[OMEGA] = v_b * math.cos(psi_b), v_b * math.sin(psi_b), 0.0
    return y0


def dummy_of(spec: Any) -> Dummy:
    """The dummy of a parameter set's ``dummy`` entry (:func:`sidecrash.occupant.dummy_from_params`,
    validated), built once per distinct entry in a process: a study's collisions share the
    parameter set's dummy (the schema check costs more than the dummy's whole run)."""
    return _dummy_of_text(json.dumps(spec))  # in the entry's order: the order of parts and links matters


@functools.lru_cache(maxsize=64)
def _dummy_of_text(spec_json: str) -> Dummy:
    """:func:`dummy_of` of the entry's JSON text (floats and the keys' order round-trip exactly;
    a bad entry raises each time, as it is not cached)."""
    return dummy_from_params(json.loads(spec_json))


def build_model(scenario: Scenario) -> _Setup:
    """Build the cars, contact, tyres and initial state for a scenario (validates everything)."""
    params = collision_parameter_set(scenario)
    vehicles = params.get("vehicles")
    schema.validate(vehicles, COLLISION_CARS_SCHEMA, "vehicles")
    striking = vehicle_from_params(_override(vehicles["striking"], scenario["striking"]), "striking")
    # The struck car as it meets this front: a pillar bends by the front's height (sidecrash.pillars).
    struck = bent_for(vehicle_from_params(_override(vehicles["struck"], scenario["struck"]), "struck"), striking)
    dummy = dummy_of(params.get("dummy")) if scenario["occupant"]["enabled"] else None
    check_model(scenario, striking, struck, dummy)
    side_sign = 1.0 if scenario["impact"]["side"] == "left" else -1.0
    if side_sign < 0:
        struck = struck.mirrored()
    c = scenario["contact"]
    contact = ContactModel(striking, struck, c["friction"], c["friction_speed_m_s"], c["damping_N_s_per_m2"], side_sign)
    road = scenario["road"]
    tyres = None
    if road["tyres"]:
        groups = []
        cars = ((striking, scenario["striking"]), (struck, scenario["struck"]))
        for name in sorted({car.tyre for car, _ in cars if car.tyre is not None}):
            members = [(k, car, section) for k, (car, section) in enumerate(cars) if car.tyre == name]
            loads = np.concatenate([car.wheel_load_N for _, car, _ in members])
            tyre_params = tyre_model.load_tyre(name, float(np.mean(loads)))
            groups.append(TyreSet(
                characteristic=tyre_model.at_load(tyre_params, loads, road["friction"]),
                car=np.concatenate([np.full(len(car.wheel_load_N), k) for k, car, _ in members]),
                wheels_m=np.concatenate([car.wheels_m - car.cg_m for _, car, _ in members]),
                locked=np.concatenate([np.full(len(car.wheel_load_N), section["wheels"] == "locked")
                                       for _, car, section in members]),
                fictitious_speed_m_s=road["fictitious_speed_m_s"],
            ))
        tyres = tuple(groups) or None
    model = CollisionModel(striking, struck, contact, tyres)
    y0_kin = _initial_state(striking, struck, scenario, side_sign)
    y0 = np.zeros(model.layout.n_states)  # work integrals and crushes start at zero
    y0[: model.layout.n_kinematic] = y0_kin
    return _Setup(scenario, params, striking, struck, model, y0, side_sign, dummy)


def simulate(scenario: Scenario | Mapping[str, Any] | None = None, **overrides: Any) -> SimulationResult:
    """Simulate one front-to-side collision and its occupant.

    Parameters
    ----------
    scenario : Scenario, mapping or None
        The scenario (None: :meth:`Scenario.default`).
    **overrides
        Keyword overrides applied on top (``striking__speed_kmh=50``).

    Returns
    -------
    SimulationResult
        ``summary`` (flat scalars, units in the names) and ``timeseries`` (DataFrame).
    """
    if scenario is None:
        scenario = Scenario.default()
    elif not isinstance(scenario, Scenario):
        scenario = Scenario.from_dict(scenario)
    if overrides:
        scenario = scenario.replace(**overrides)
    setup = build_model(scenario)
    compiled = scenario["solver"]["backend"] == "compiled"
    run, books = _collision(setup, compiled)
    columns = dict(books.columns)
    summary = dict(books.summary)
    if scenario["occupant"]["enabled"]:
        occ_columns, occ_summary = _occupant(setup, run, books, compiled)
        clash = sorted(set(columns) & set(occ_columns))
        if clash:  # pragma: no cover - a guard for a future column name
            raise RuntimeError(f"occupant columns {clash} would replace the collision's")
        columns.update(occ_columns)
        summary.update(occ_summary)
    summary = {k: summary[k] for k in sorted(summary)}
    return SimulationResult(summary, columns, scenario, setup.struck.zone_names,
                            functools.partial(outline_polygons, setup.model))


#: Collision runs kept per process (:func:`_collision`) [-]: the rows of one base point of a
#: Saltelli design (D + 2 = 27 with the default inputs) follow each other, and a row that
#: changes an occupant input finds its base row's run among them. A default run and its books
#: take about 1.3 MB, so at most about 42 MB.
COLLISION_CACHE_SIZE = 32

#: The last collision runs and their books by :func:`collision_key`, newest last.
_RUNS: OrderedDict[bytes, tuple[CollisionRun, energy.Books]] = OrderedDict()


def forget_collision_runs() -> None:
    """Drop the kept collision runs (:func:`_collision`): the next call of any scenario
    integrates anew (a benchmark of the integration calls this before each timed call)."""
    _RUNS.clear()


def collision_key(setup: _Setup) -> bytes | None:
    """What a collision run depends on, as a fingerprint (:func:`sidecrash.scenario.data_fingerprint`):
    the parameter set as resolved (class sets merged) without its ``dummy``, and every scenario
    section but ``occupant``. None when the data has no fingerprint (the run is not kept).

    The occupant does not act back on the cars (the dummy is driven by the struck car's motion
    and the side's intrusion, one way, docs/model.md), so two scenarios with equal keys have
    the same collision run, bit for bit.
    """
    params = {k: v for k, v in setup.params.items() if k != "dummy"}
    sections = {k: v for k, v in setup.scenario.data.items() if k not in ("params", "occupant")}
    return data_fingerprint({"params": params, "scenario": sections})


def _freeze(*arrays: Any) -> None:
    for a in arrays:
        if isinstance(a, np.ndarray):
            a.flags.writeable = False


def _collision(setup: _Setup, compiled: bool) -> tuple[CollisionRun, energy.Books]:
    """The collision run of a built model and its energy books, or those of an earlier run
    with the same :func:`collision_key` (the last :data:`COLLISION_CACHE_SIZE` are kept; their
    arrays are made read-only, so a caller cannot change a kept run). An uncertainty design's
    rows that change only the occupant's inputs (13 of its 27 per base point by default) pay
    for the dummy alone."""
    key = collision_key(setup)
    if key is not None and key in _RUNS:
        _RUNS.move_to_end(key)
        return _RUNS[key]
    solver = setup.scenario["solver"]
    history = setup.model.contact.new_history(setup.y0[StateLayout.index(CAR_B, PSI)])
    if compiled:
        from . import kernel

        run = kernel.integrate(setup.model, setup.y0, solver["time_step_s"], solver["t_max_s"], history.normal,
                               t_limit_s=solver["t_limit_s"])
    else:
        run = integrate_collision(setup.model, setup.y0, solver["time_step_s"], solver["t_max_s"], history,
                                  t_limit_s=solver["t_limit_s"])
    books = energy.book(setup.model, run)
    if key is not None:
        series = run.contact_series()
        _freeze(run.t_s, run.y, run.dy, series.pairs, series.point_m, series.force_N, series.application_point_m,
                series.normal, books.zone_depth_m, *books.columns.values())
        _RUNS[key] = (run, books)
        while len(_RUNS) > COLLISION_CACHE_SIZE:
            _RUNS.popitem(last=False)
    return run, books


def outline_polygons(model: CollisionModel) -> dict[str, dict[str, list]]:
    """Outlines and zones of both cars in their own frames, as JSON-ready lists.

    Placed at a car's pose (CG position and heading from the time histories) with
    :func:`sidecrash.contact.place`, they are the polygons the contact model intersects, exactly
    (JSON keeps every float64), so a figure drawn from them needs no model.

    Parameters
    ----------
    model : CollisionModel
        The run's model (its struck car mirrored for a right-side impact).

    Returns
    -------
    dict
        ``{"A": {...}, "B": {...}}``, each with ``outline_m`` (closed ring, (n + 1) points
        [u, v] relative to the car's CG in its axes [m]), ``zones_m`` (closed zone rings, padded
        to one length by repeating their closing point [m]), ``zone_names``, ``zone_width_m``
        (each zone's width b [m], eq. 24) and ``zone_u_m`` (each zone's extent (u_front, u_rear)
        along the car in its own frame [m]).
    """
    contact = model.contact
    rings = ((contact.outline_a_m, contact.zones_a_m), (contact.outline_b_m, contact.zones_b_m))
    return {name: {"outline_m": outline.tolist(), "zones_m": zones.tolist(), "zone_names": list(car.zone_names),
                   "zone_width_m": [float(z.width_m) for z in car.zones],
                   "zone_u_m": [[float(z.polygon_m[:, 0].max()), float(z.polygon_m[:, 0].min())] for z in car.zones]}
            for name, car, (outline, zones) in zip(("A", "B"), model.cars, rings)}


def region_intrusion(setup: _Setup, books, dummy, region: str, u_station_m: float) -> np.ndarray:
    """Intrusion of the inner side surface at a body region's height and station [m].

    The seam with the side structure: here the crush depth of the struck side's zone at the
    station (:func:`sidecrash.occupant.station_depth`) times the region's intrusion factor
    (the crush at that height per unit crush, ``dummy.links.<link>.intrusion_factor``); a side
    model with load paths by height gives its crush at that height instead.
    """
    struck = setup.struck
    zone_u = np.array([[z.polygon_m[:, 0].max(), z.polygon_m[:, 0].min()] for z in struck.zones])
    order = np.argsort(-zone_u[:, 0])
    depth = station_depth(u_station_m, zone_u[order], books.zone_depth_m[:, order], EDGE_BLEND_m)
    return dummy.intrusion_factor(region) * depth


def _occupant(setup: _Setup, run, books, compiled: bool):
    from . import regions

    dummy = setup.dummy
    struck = setup.struck
    body, rate = setup.model.states(run, CAR_B), setup.model.rates(run, CAR_B)
    intrusion = {}
    for region in dummy.drivers:
        link = next(k for k in dummy.links if k.outer == f"side:{region}")
        intrusion[region] = region_intrusion(setup, books, dummy, region, dummy.part(link.inner).u_m)
    integrators = None
    if compiled:
        from . import kernel

        integrators = kernel.DUMMY_INTEGRATORS
    car = OccupantInput(run.t_s, body.psi_rad, body.omega_rad_s, rate.alpha_rad_s2,
                        np.column_stack([rate.ax_m_s2, rate.ay_m_s2]), struck.cg_m, setup.side_sign, intrusion)
    res = simulate_dummy(dummy, car, near_side=setup.scenario["occupant"]["position"] == "near",
                         integrators=integrators)
    frame: dict[str, np.ndarray] = {}
    summary: dict[str, float] = {}
    for k, name in enumerate(res.parts):
        frame[f"u_{name}_m"] = res.u_m[:, k]
        frame[f"v_{name}_m"] = res.v_m[:, k]
        frame[f"a_{name}_g"] = res.acceleration_g[:, k]
    for region, eta in res.side_eta_m.items():
        frame[f"v_Bc_{region}_m"] = setup.side_sign * eta
    for region, depth in intrusion.items():
        summary[f"max_intrusion_{region}_m"] = float(np.max(depth))
        summary[f"peak_intrusion_rate_{region}_m_s"] = float(np.max(np.gradient(depth, run.t_s)))
    for k, link in enumerate(dummy.links):
        frame[f"force_{link.name}_N"] = res.force_N[:, k]
        if link.kind == "contact":
            summary[f"t_{link.name}_contact_s"] = res.contact_time_s(link.name)
            # Closing speed of the contact at its first touch (nan if it never touches), from the
            # outward coordinates of its ends.
            ends = [res.side_eta_m[end[5:]] if end.startswith("side:")
                    else setup.side_sign * res.v_m[:, res.parts.index(end)] for end in (link.outer, link.inner)]
            rate = -np.gradient(ends[0] - ends[1], run.t_s)
            on = np.flatnonzero(res.force_N[:, k] > 0)
            summary[f"v_{link.name}_contact_m_s"] = float(rate[on[0]]) if on.size else float("nan")
    # HIC36 and its window from one window search: the value is the HIC36 criterion's
    # (regions.hic36 computes it from the same samples), the window is the summary's.
    hic = injury.hic(res.t_s, res.part_acceleration_g("head"), window_s=injury.HIC36_WINDOW_S)
    values = {}
    for c in regions.criteria():
        value, history = (float(hic.value), None) if c.function is regions.hic36 else c.function(res)
        summary[c.name] = value
        values[c.name] = value
        if history is not None:
            frame[c.name.removeprefix("peak_")] = history
    summary["HIC36_t1_s"] = float(hic.t1_s)
    summary["HIC36_t2_s"] = float(hic.t2_s)
    curves = setup.scenario["occupant"]["risk_curves"]
    by_region = {region: values[name] for region, name in regions.body_regions().items()}
    summary.update({k: float(v) for k, v in injury.region_risks(by_region, curves=curves).items()})
    summary.update(injury.ncap_risks(by_region, curves=curves))
    summary.update(injury.fmvss214_check(values, curves=curves))
    return frame, summary
