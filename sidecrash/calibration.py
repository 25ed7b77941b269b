"""Calibration and validation of a parameter set against the paper's statements (its sect. 2.3).

The paper's Tables 1 and 2 are lost. Following its categories, measurable and computable
parameters come from published data (the *prior* parameter set), and the estimated ones are
fitted here:

* stage 1, **structure**: the side-zone and front-zone characteristics, through five shape
  parameters (door stiffness, rear-door and pillar ratios, progression depth, front stiffness;
  see the spec file ``sidecrash/data/calibration/<name>.yaml``), by weighted least squares
  (:func:`scipy.optimize.least_squares`, trust-region reflective, bounds, log-scaled
  parameters) on the collision targets;
* stage 2, **occupant**: the door-to-torso contact stiffness on the torso-risk targets, with
  the fitted structure (bounded scalar minimisation in log space).

Both stages are deterministic (finite-difference Jacobians, fixed starts); the fitted set is
written with a provenance entry per fitted value naming the run. :func:`validate` recomputes
every target for any parameter set and marks pass or fail.
"""
from __future__ import annotations

import copy
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from .columns import E_KB0_kJ, E_KB_END_kJ, E_SI_kJ, W_DA_kJ, W_DB_kJ
from .errors import InputError
from .params import PARAMS_DIR, load_parameter_set
from .scenario import Scenario
from . import schema
from .yamlio import read_yaml_file

__all__ = [
    "write_parameter_set", "write_fit_report", "write_validation",
    "CALIBRATION_DIR", "CalibrationSpec", "CalibrationResult", "load_spec", "apply_parameters",
    "calibrate", "validate", "sensitivity", "probe_metrics", "achieved_value", "dump_parameter_set",
]

#: Folder of the bundled calibration specs and priors.
CALIBRATION_DIR = Path(__file__).resolve().parent / "data" / "calibration"

#: E_SI levels [kJ] at which the energy-dependent statements are checked.
CHECK_ENERGIES_kJ = (60.0, 100.0, 150.0)
#: Link of the door-to-torso contact whose stiffness stage 2 fits (the padding at thorax height).
TORSO_DOOR_LINK = "thorax_padding"

#: E_SI [kJ] of the paper's torso-risk statement (sect. 4).
TORSO_RISK_ENERGY_kJ = 75.0
#: Struck-car mass [kg] and Delta-V values [km/h] of the paper's Table 6.
DELTA_V_STRUCK_MASS_kg = 1500.0
DELTA_V_VALUES_kmh = (32.0, 40.0)
#: Relative step of the finite-difference Jacobian in log parameter space [-].
_FD_STEP = 1e-3
#: Iteration limits and tolerances of the structure fit (tight, so that reruns land on the same
#: optimum to the written precision).
_MAX_NFEV = 80
_XTOL, _FTOL = 1e-8, 1e-10
_MAX_ITER_SCALAR = 40
#: Significant digits kept for fitted numbers in the written parameter set.
_DIGITS = 6


@dataclass(frozen=True)
class Parameter:
    """A shape parameter: initial value, bounds, log scaling and meaning (units in the name).

    A ``fixed`` parameter keeps its initial value (it shapes the zones but is not fitted,
    e.g. because the targets do not determine it)."""

    name: str
    initial: float
    lower: float
    upper: float
    log: bool
    description: str
    fixed: bool = False


@dataclass(frozen=True)
class Target:
    """A calibration or validation target taken from the paper."""

    name: str
    description: str
    source: str
    expected: float | None
    tolerance: float | None
    low: float | None
    high: float | None
    weight: float
    required: bool
    stage: str

    def residual(self, achieved: float) -> float:
        """Weighted, tolerance-scaled residual for least squares (0 inside a range)."""
        if not math.isfinite(achieved):
            return 10.0 * self.weight
        if self.expected is not None:
            return self.weight * (achieved - self.expected) / self.tolerance
        if achieved < self.low:
            return self.weight * (achieved - self.low) / max(abs(self.low), 1e-9)
        if achieved > self.high:
            return self.weight * (achieved - self.high) / max(abs(self.high), 1e-9)
        return 0.0

    def passed(self, achieved: float) -> bool:
        """Whether ``achieved`` meets the target."""
        if not math.isfinite(achieved):
            return False
        if self.expected is not None:
            return abs(achieved - self.expected) <= self.tolerance
        return self.low <= achieved <= self.high

    @property
    def expected_text(self) -> str:
        """The expected value or range as text."""
        if self.expected is not None:
            return f"{self.expected:g}"
        return f"[{self.low:g}, {self.high:g}]"

    @property
    def tolerance_text(self) -> str:
        """The tolerance as text ('range' for a range target)."""
        return f"+-{self.tolerance:g}" if self.tolerance is not None else "range"


@dataclass
class CalibrationSpec:
    """A calibration spec (see ``sidecrash/data/calibration/sedan-2001.yaml``)."""

    path: Path
    prior: str
    output: str
    probes: dict[str, dict[str, float]]
    side_zones: dict[str, str]
    front_zone_factors: dict[str, float]
    structure: list[Parameter]
    occupant: list[Parameter]
    targets: list[Target]
    side_test_probes: dict[str, dict[str, Any]] = field(default_factory=dict)

    def target(self, name: str) -> Target:
        return next(t for t in self.targets if t.name == name)


#: Schema of a calibration spec (``sidecrash/data/schemas/calibration.schema.yaml``).
SPEC_SCHEMA = schema.load_schema("calibration")

#: Defaults of a parameter's and a target's optional keys, from the schema.
PARAMETER_DEFAULTS: dict[str, Any] = schema.defaults(SPEC_SCHEMA["$defs"]["parameter"])
TARGET_DEFAULTS: dict[str, Any] = schema.defaults(SPEC_SCHEMA["$defs"]["target"])


def _parameter(name: str, spec: Mapping[str, Any], where: str) -> Parameter:
    """A fitted parameter; the schema has checked the keys, the bounds are checked here."""
    spec = {**PARAMETER_DEFAULTS, **spec}
    lower, upper = spec["bounds"]
    if not (lower < upper and (lower > 0 or not spec["log"])):
        raise InputError(f"{where}.{name}.bounds", spec["bounds"],
                         "[lower, upper] with lower < upper (and lower > 0 for a log-scaled parameter)")
    if not lower <= spec["initial"] <= upper:
        raise InputError(f"{where}.{name}.initial", spec["initial"], f"a number within the bounds {spec['bounds']}")
    return Parameter(name, float(spec["initial"]), float(lower), float(upper), spec["log"], spec["description"],
                     spec["fixed"])


def _target(entry: Mapping[str, Any], where: str) -> Target:
    """A calibration target; the schema has checked the keys, the range order is checked here."""
    entry = {**TARGET_DEFAULTS, **entry}
    if "expected" in entry:
        lo = hi = None
        exp, tol = float(entry["expected"]), float(entry["tolerance"])
    else:
        if not entry["range"][0] < entry["range"][1]:
            raise InputError(f"{where}[{entry['name']}].range", entry["range"],
                             "[low, high] with low < high, or expected and tolerance")
        exp = tol = None
        lo, hi = float(entry["range"][0]), float(entry["range"][1])
    return Target(str(entry["name"]), entry["description"], entry["source"], exp, tol, lo, hi,
                  float(entry["weight"]), entry["required"], entry["stage"])


def load_spec(name_or_path: str | Path = "sedan-2001") -> CalibrationSpec:
    """Load a calibration spec by name (``sidecrash/data/calibration/<name>.yaml``) or path,
    checked against :data:`SPEC_SCHEMA` (a violation is named ``<file>: <key>``).

    Its ``prior`` is a prior beside the spec (``<prior>.yaml``), else a bundled prior of that name
    (so that a copied spec, a weighting variant, still finds it), else a parameter set's name or
    path."""
    path = schema.bundled_path(name_or_path, CALIBRATION_DIR, "spec", "a calibration spec file",
                               listed=sorted(p.stem for p in CALIBRATION_DIR.glob("*.yaml") if not p.stem.endswith("-prior")))
    data = read_yaml_file(path, "spec")
    schema.validate(data, SPEC_SCHEMA, f"{path.name}:")
    prior = str(data["prior"])
    beside, bundled = path.parent / f"{prior}.yaml", CALIBRATION_DIR / f"{prior}.yaml"
    prior_path = beside if beside.exists() else bundled
    for stage in ("structure_parameters", "occupant_parameters"):
        for name in data[stage]:
            if name not in KNOWN_PARAMETERS:
                raise InputError(f"{path.name}: {stage}.{name}", name,
                                 "a parameter the calibration applies: " + ", ".join(sorted(KNOWN_PARAMETERS)))
    return CalibrationSpec(
        path=path,
        prior=str(prior_path if prior_path.exists() else prior),
        output=str(data["output"]),
        probes={k: dict(v) for k, v in data["probes"].items()},
        side_zones=dict(data["side_zones"]),
        front_zone_factors={k: float(v) for k, v in data["front_zone_factors"].items()},
        structure=[_parameter(k, v, "structure_parameters") for k, v in data["structure_parameters"].items()],
        occupant=[_parameter(k, v, "occupant_parameters") for k, v in data["occupant_parameters"].items()],
        targets=[_target(t, "targets") for t in data["targets"]],
        side_test_probes={k: dict(v) for k, v in data.get("side_test_probes", {}).items()},
    )


def _zone_width(zone: Mapping[str, Any], edge: str) -> float:
    poly = np.asarray(zone["polygon_m"], dtype=float)
    axis = 1 if edge == "front" else 0
    return float(np.ptp(poly[:, axis]))


#: Fitted values that set one key of a car's parameter set: name -> (car, key). The recovery
#: keys are those of the saturating law e(c) = eps0 c / (1 + eps0 c / e_max) and its power-law
#: unloading (sidecrash.contact); the order is that of the provenance entries written.
CAR_VALUES = {
    "side_recovery_ratio": ("struck", "elastic_fraction"),
    "side_elastic_limit_m": ("struck", "elastic_limit_m"),
    "side_unloading_exponent": ("struck", "unloading_exponent"),
    "sharing_length_m": ("struck", "sharing_length_m"),
    "front_recovery_ratio": ("striking", "elastic_fraction"),
    "front_elastic_limit_m": ("striking", "elastic_limit_m"),
    "front_unloading_exponent": ("striking", "unloading_exponent"),
}


def apply_parameters(params: Mapping[str, Any], spec: CalibrationSpec, values: Mapping[str, float]) -> dict[str, Any]:
    """A copy of ``params`` with the zone and dummy values implied by the fitted parameters.

    Side zone s of family F gets f(c) = kappa_F c (1 + (c/c_p)^2), i.e. (eq. 10 with p = b c)
    k3 = kappa_F, k2 = 0, k1 = kappa_F / (c_p^2 b^2); front zone r gets k3 = kappa_front
    * factor_r, k1 = k2 = 0. Keys of ``values`` that are not given keep the prior's effect.
    """
    out = copy.deepcopy(dict(params))
    v = dict(values)
    # Every zone the fitted values act on needs its family (side) or factor (front) in the spec.
    families = SPEC_SCHEMA["properties"]["side_zones"]["additionalProperties"]["enum"]
    for zone in out["vehicles"]["struck"]["zones"] if "kappa_door_N_per_m2" in v else ():
        if spec.side_zones.get(zone["name"]) not in families:
            raise InputError(f"side_zones.{zone['name']}", spec.side_zones.get(zone["name"]),
                             "one of: " + ", ".join(families))
    for zone in out["vehicles"]["striking"]["zones"] if "kappa_front_N_per_m2" in v else ():
        if zone["name"] not in spec.front_zone_factors:
            raise InputError(f"front_zone_factors.{zone['name']}", None, "a factor for every front zone")
    if "kappa_door_N_per_m2" in v:
        door = v["kappa_door_N_per_m2"]
        kappa = {"door": door, "rear_door": door * v["rear_door_ratio"], "pillar": door * v["pillar_ratio"]}
        c_p = v["progression_depth_m"]
        for zone in out["vehicles"]["struck"]["zones"]:
            family = spec.side_zones[zone["name"]]
            b = _zone_width(zone, "side")
            zone["k1_N_per_m6"] = kappa[family] / (c_p * c_p * b * b)
            zone["k2_N_per_m4"] = 0.0
            zone["k3_N_per_m2"] = kappa[family]
    if "kappa_front_N_per_m2" in v:
        for zone in out["vehicles"]["striking"]["zones"]:
            factor = spec.front_zone_factors[zone["name"]]
            zone["k1_N_per_m6"] = 0.0
            zone["k2_N_per_m4"] = 0.0
            zone["k3_N_per_m2"] = v["kappa_front_N_per_m2"] * factor
    struck = out["vehicles"]["struck"]
    if "sill_collapse_N_per_m" in v or "door_beam_collapse_N_per_m" in v:
        # Load paths: elastic-plastic min(k c, q) with k = q / c_y (sidecrash.loadpaths).
        for path in ("sill", "door_beam"):
            key = f"{path}_collapse_N_per_m"
            if key in v and path in struck.get("load_paths", {}):
                entry = struck["load_paths"][path]
                entry["collapse_N_per_m"] = v[key]
                entry["stiffness_N_per_m2"] = v[key] / v["path_yield_crush_m"]
    # The paths' softening branch past their collapse (sidecrash.loadpaths, Kecman 1983).
    for path in ("sill", "door_beam"):
        for field_name in ("residual_fraction", "softening_crush_m"):
            if f"{path}_{field_name}" in v and path in struck.get("load_paths", {}):
                struck["load_paths"][path][field_name] = v[f"{path}_{field_name}"]
    for key, (car, field_name) in CAR_VALUES.items():
        if key in v:
            out["vehicles"][car][field_name] = v[key]
    if "torso_door_stiffness_N_per_m" in v:
        out["dummy"]["links"][TORSO_DOOR_LINK]["k_N_per_m"] = v["torso_door_stiffness_N_per_m"]
    return out


#: Every parameter name :func:`apply_parameters` reads: a spec's parameter of another name would
#: be fitted without effect, so :func:`load_spec` refuses it.
KNOWN_PARAMETERS = frozenset({
    "kappa_door_N_per_m2", "rear_door_ratio", "pillar_ratio", "progression_depth_m", "kappa_front_N_per_m2",
    "sill_collapse_N_per_m", "door_beam_collapse_N_per_m", "path_yield_crush_m",
    *(f"{path}_{name}" for path in ("sill", "door_beam") for name in ("residual_fraction", "softening_crush_m")),
    *CAR_VALUES, "torso_door_stiffness_N_per_m"})


def achieved_value(metrics: Mapping[str, float], target: Target) -> float:
    """A target's achieved value among the probe metrics; a name no probe computes is an
    :class:`InputError` naming it (instead of a KeyError deep in a fit)."""
    if target.name not in metrics:
        raise InputError(f"targets[{target.name}].name", target.name, "a probe metric: " + ", ".join(sorted(metrics)))
    return metrics[target.name]


#: Worker processes of the probe batches (:func:`sidecrash.simulate_many`): a batch holds 2-9
#: collisions of about 20 ms each, less than a process pool costs to start, so in-process.
PROBE_PROCESSES = 1


def _case(params, mass_kg: float, speed_kmh: float, occupant: bool, struck_mass_kg: float | None = None) -> Scenario:
    overrides = {"striking.mass_kg": mass_kg, "striking.speed_kmh": speed_kmh, "occupant.enabled": occupant}
    if struck_mass_kg is not None:
        overrides["struck.mass_kg"] = struck_mass_kg
    return Scenario.default(params=params, **overrides)


def _runs(cases: list[Scenario]) -> list[dict[str, float]]:
    """Summaries of probe collisions (one batch of :func:`sidecrash.simulate_many`); a probe that
    fails raises, as a single simulation would."""
    from .batch import simulate_many
    from .columns import ERROR_COLUMN, ID_COLUMN, SCENARIO_COLUMN, STATUS_COLUMN, STATUS_OK

    table = simulate_many(cases, processes=PROBE_PROCESSES)
    failed = table[table[STATUS_COLUMN] != STATUS_OK]
    if len(failed):
        raise RuntimeError(f"calibration probe failed: {failed[ERROR_COLUMN].iloc[0]}")
    summary_columns = [c for c in table.columns if c not in (ID_COLUMN, STATUS_COLUMN, ERROR_COLUMN, SCENARIO_COLUMN)]
    return [{k: float(row[k]) for k in summary_columns} for row in table.to_dict(orient="records")]


def _speeds_for_energies(params, mass_kg: float, ref_speed_kmh: float, ref_esi_kJ: float, targets_kJ, occupant: bool):
    """Summaries of the probes whose E_SI is close to each target (E_SI ~ v^2, one secant step),
    the probes of one step in one batch."""
    speeds = [ref_speed_kmh * math.sqrt(target / ref_esi_kJ) for target in targets_kJ]
    first = _runs([_case(params, mass_kg, v, occupant) for v in speeds])
    again = [k for k, s in enumerate(first) if math.isfinite(s[E_SI_kJ]) and s[E_SI_kJ] > 0]
    for k in again:
        speeds[k] *= math.sqrt(targets_kJ[k] / first[k][E_SI_kJ])
    second = _runs([_case(params, mass_kg, speeds[k], occupant) for k in again])
    out = list(first)
    for k, s in zip(again, second):
        out[k] = s
    return out


#: Probes of the restitution's trend with the closing speed, low speed first (spec ``probes``,
#: optional): each probe's restitution is the target of its name, and their difference (low less
#: high speed) the target ``restitution_drop_30_60kmh``.
RESTITUTION_PROBES = ("restitution_30kmh", "restitution_60kmh")


def probe_metrics(params: Mapping[str, Any], spec: CalibrationSpec, stages=("structure", "occupant", "check")) -> dict[str, float]:
    """Compute the achieved value of every target of the given stages for a parameter set."""
    m: dict[str, float] = {}
    ex = spec.probes["example"]
    need_occupant = "occupant" in stages or "check" in stages
    structure = "structure" in stages or "check" in stages
    p50 = spec.probes["intrusion_50"]
    cases = [_case(params, ex["striking_mass_kg"], ex["striking_speed_kmh"], False)]
    # The restitution's trend with speed (RESTITUTION_PROBES, optional): the example's striking
    # car at a low and a high speed.
    speeds = [name for name in RESTITUTION_PROBES if name in spec.probes] if structure else []
    if structure:
        cases.append(_case(params, p50["striking_mass_kg"], p50["striking_speed_kmh"], False))
        cases += [_case(params, spec.probes[n]["striking_mass_kg"], spec.probes[n]["striking_speed_kmh"], False)
                  for n in speeds]
    s_ex, *rest = _runs(cases)
    if structure:
        s50 = rest[0]
        for name, s in zip(speeds, rest[1:]):
            m[name] = s["restitution"]
        if len(speeds) == len(RESTITUTION_PROBES):
            low, high = (m[n] for n in RESTITUTION_PROBES)
            m["restitution_drop_30_60kmh"] = low - high
        m["E_SI_example_kJ"] = s_ex[E_SI_kJ]
        m["W_DB_B3_example_kJ"] = s_ex["W_DB_B3_kJ"]
        m["W_DB_B5_example_kJ"] = s_ex["W_DB_B5_kJ"]
        m["B3_over_B4_example"] = s_ex["W_DB_B3_kJ"] / s_ex["W_DB_B4_kJ"] if s_ex["W_DB_B4_kJ"] > 0 else float("nan")
        m["t_END_example_s"] = s_ex["t_END_s"]
        m["intrusion_permanent_50kmh_m"] = s50["intrusion_residual_m"]
        m["restitution_example"] = s_ex["restitution"]
        m["W_DAB_share_example"] = (s_ex[W_DA_kJ] + s_ex[W_DB_kJ]) / (s_ex["E_KA0_kJ"] + s_ex[E_KB0_kJ])
    if structure and spec.side_test_probes:
        m.update(side_test_metrics(params, spec))
    if need_occupant:
        energies = [TORSO_RISK_ENERGY_kJ, *(CHECK_ENERGIES_kJ if "check" in stages else ())]
        s75, *runs = _speeds_for_energies(params, ex["striking_mass_kg"], ex["striking_speed_kmh"], s_ex[E_SI_kJ],
                                          energies, True)
        m["E_SI_torso_probe_kJ"] = s75[E_SI_kJ]
        m["P_torso_AIS3_75kJ"] = s75["P_torso_AIS3"]
        m["P_torso_AIS4_75kJ"] = s75["P_torso_AIS4"]
    if "check" in stages:
        low, mid, high = runs
        m["crossover_below_90kJ"] = low[E_KB_END_kJ] - low[W_DB_kJ]
        m["crossover_above_90kJ"] = high[W_DB_kJ] - high[E_KB_END_kJ]
        shares = [r[W_DA_kJ] / r[E_SI_kJ] for r in runs]
        m["W_DA_share_spread"] = max(shares) - min(shares)
        m["torso_over_head_AIS3"] = min(r["P_torso_AIS3"] - r["P_head_AIS3"] for r in runs + [s75])
        joint = _joint_at_delta_v(params, ex["striking_mass_kg"], DELTA_V_VALUES_kmh)
        m["P_joint_AIS4_dv32"], m["P_joint_AIS4_dv40"] = joint
        # The range target holds when both values are inside: report the one farther out.
        target = spec.target("P_joint_AIS4_dv32_40")
        m["P_joint_AIS4_dv32_40"] = max(joint, key=lambda p: abs(p - 0.5 * (target.low + target.high)))
        m["peak_a_T12_example_g"] = s75["peak_a_T12_g"]
        (ncap,) = _runs([ncap_case(params)])
        for name, limit in NCAP_LIMIT_TARGETS.items():
            m[limit] = ncap[name]
        m["peak_a_T12_ncap_g"] = ncap["peak_a_T12_g"]
        m["peak_door_force_thorax_ncap_N"] = ncap["peak_door_force_thorax_N"]
    return m


#: The barrier's parameter set of the NCAP plausibility targets and the scenario's sections
#: (those of config/scenarios/fmvss214-mdb.yaml, tested: the 1368 kg MDB at 62 km/h crabbed
#: 27 degrees into the standing car's driver side).
NCAP_PARAMS = "fmvss214-mdb"
NCAP_SCENARIO = {"striking": {"speed_kmh": 62.0, "crab_angle_deg": 27.0}, "struck": {"speed_kmh": 0.0, "mass_kg": 1641.0},
                 "impact": {"side": "left", "offset_m": 0.19, "angle_deg": 90.0}}

#: FMVSS 214 criterion -> the check target that holds it within its limit in the NCAP scenario.
NCAP_LIMIT_TARGETS = {"HIC36": "HIC36_ncap", "rib_deflection_mm": "rib_deflection_ncap_mm",
                      "abdominal_force_N": "abdominal_force_ncap_N", "pubic_symphysis_force_N": "pubic_force_ncap_N"}


def ncap_case(params: Mapping[str, Any]) -> Scenario:
    """The NCAP side MDB scenario (``config/scenarios/fmvss214-mdb.yaml``) with ``params``'s struck
    car and dummy in the barrier's parameter set (the barrier keeps its own honeycomb face)."""
    barrier = copy.deepcopy(load_parameter_set(NCAP_PARAMS))
    barrier.pop("base", None)
    barrier["vehicles"]["struck"] = copy.deepcopy(params["vehicles"]["struck"])
    barrier["dummy"] = copy.deepcopy(params["dummy"])
    return Scenario.from_dict({**copy.deepcopy(NCAP_SCENARIO), "params": barrier})


def side_test_scenario(params: Mapping[str, Any], probe: Mapping[str, Any]) -> Scenario:
    """The standard side test of a probe (``side_test_probes`` of the spec): its barrier's
    parameter set with the struck car and dummy of ``params``, the probe's speed, crab angle,
    struck-car mass and offset, without the occupant."""
    barrier = copy.deepcopy(load_parameter_set(probe["barrier"]))
    barrier.pop("base", None)
    barrier["vehicles"]["struck"] = copy.deepcopy(params["vehicles"]["struck"])
    barrier["dummy"] = copy.deepcopy(params["dummy"])
    if not barrier["vehicles"]["striking"].get("face"):
        # A STAND-IN face (the IIHS barrier) is the fitted striking front: the candidate's own
        # front zones, so the fit does not depend on the bundled set it will replace.
        barrier["vehicles"]["striking"]["zones"] = copy.deepcopy(params["vehicles"]["striking"]["zones"])
    overrides = {"striking.speed_kmh": probe["striking_speed_kmh"],
                 "striking.crab_angle_deg": probe.get("crab_angle_deg", 0.0),
                 "impact.offset_m": probe.get("offset_m", 0.0), "occupant.enabled": False}
    if "struck_mass_kg" in probe:
        overrides["struck.mass_kg"] = probe["struck_mass_kg"]
    return Scenario.default(params=barrier, **overrides)


def side_test_metrics(params: Mapping[str, Any], spec: CalibrationSpec) -> dict[str, float]:
    """The side-test targets' achieved values: for each probe ``p`` of ``side_test_probes``,
    ``p_<quantity>`` of :func:`sidecrash.sidetests.model_quantities` (which includes
    :func:`sidecrash.sidetests.struck_lateral_kinematics`)."""
    from .simulation import simulate
    from .sidetests import model_quantities

    m: dict[str, float] = {}
    for name, probe in spec.side_test_probes.items():
        result = simulate(side_test_scenario(params, probe))
        m.update({f"{name}_{k}": float(v) for k, v in model_quantities(result, params).items()})
    return m


def _joint_at_delta_v(params, mass_kg: float, delta_v_kmh) -> list[float]:
    """Joint AIS4+ risk of the probes whose struck car (1500 kg) reaches each ``delta_v_kmh``.

    The striking speed is found by secant steps on Delta-V, which is close to proportional to it
    (the probes of one step in one batch).
    """
    speeds = [2.0 * dv for dv in delta_v_kmh]
    going = list(range(len(speeds)))
    for _ in range(3):
        if not going:
            break
        runs = _runs([_case(params, mass_kg, speeds[k], False, DELTA_V_STRUCK_MASS_kg) for k in going])
        still = []
        for k, s in zip(going, runs):
            if s["delta_v_B_kmh"] > 0:
                speeds[k] *= delta_v_kmh[k] / s["delta_v_B_kmh"]
                still.append(k)
        going = still
    runs = _runs([_case(params, mass_kg, v, True, DELTA_V_STRUCK_MASS_kg) for v in speeds])
    return [s["P_joint_AIS4"] for s in runs]


def _to_x(par: Parameter, value: float) -> float:
    return math.log(value) if par.log else value


def _from_x(par: Parameter, x: float) -> float:
    return math.exp(x) if par.log else x


@dataclass
class CalibrationResult:
    """Fitted parameter values, the fitted parameter set and the fit report."""

    values: dict[str, float]
    params: dict[str, Any]
    report: pd.DataFrame
    nfev: int
    notes: list[str] = field(default_factory=list)


def _round(x: float) -> float:
    return float(f"{x:.{_DIGITS}g}")


def calibrate(spec: CalibrationSpec | str | Path = "sedan-2001") -> CalibrationResult:
    """Fit the spec's structure and occupant parameters (deterministic)."""
    from scipy.optimize import least_squares, minimize_scalar  # here, not at import (about 0.4 s CPU)

    if not isinstance(spec, CalibrationSpec):
        spec = load_spec(spec)
    prior = load_parameter_set(spec.prior)
    structure_targets = [t for t in spec.targets if t.stage == "structure" and t.weight > 0]
    free = [p for p in spec.structure if not p.fixed]
    fixed = {p.name: p.initial for p in spec.structure if p.fixed}
    nfev = 0

    def structure_values(x) -> dict[str, float]:
        return {**fixed, **{p.name: _from_x(p, xi) for p, xi in zip(free, x)}}

    def structure_residuals(x):
        nonlocal nfev
        nfev += 1
        m = probe_metrics(apply_parameters(prior, spec, structure_values(x)), spec, stages=("structure",))
        return np.array([t.residual(achieved_value(m, t)) for t in structure_targets])

    x0 = np.array([_to_x(p, p.initial) for p in free])
    lo = np.array([_to_x(p, p.lower) for p in free])
    hi = np.array([_to_x(p, p.upper) for p in free])
    fit = least_squares(structure_residuals, x0, bounds=(lo, hi), method="trf", diff_step=_FD_STEP,
                        x_scale=1.0, max_nfev=_MAX_NFEV, xtol=_XTOL, ftol=_FTOL)
    values = {name: _round(v) for name, v in structure_values(fit.x).items()}
    values = {p.name: values[p.name] for p in spec.structure}
    fitted = apply_parameters(prior, spec, values)

    occupant_targets = [t for t in spec.targets if t.stage == "occupant" and t.weight > 0]
    (par,) = spec.occupant  # stage 2 fits one parameter

    def occupant_cost(x):
        nonlocal nfev
        nfev += 1
        m = probe_metrics(apply_parameters(fitted, spec, {par.name: _from_x(par, x)}), spec, stages=("occupant",))
        return float(sum(t.residual(achieved_value(m, t)) ** 2 for t in occupant_targets))

    res = minimize_scalar(occupant_cost, bounds=(_to_x(par, par.lower), _to_x(par, par.upper)), method="bounded",
                          options={"xatol": 1e-3, "maxiter": _MAX_ITER_SCALAR})
    values[par.name] = _round(_from_x(par, res.x))
    fitted = apply_parameters(fitted, spec, {par.name: values[par.name]})
    fitted = _rounded_params(fitted)
    fitted["name"] = spec.output
    fitted["description"] = (str(prior.get("description", "")).rstrip(". ") + ". Estimated parameters fitted by "
                             f"`sidecrash calibrate --spec {spec.path.stem}` (docs/calibration.md).")
    _record_provenance(fitted, spec, values)
    rows = [{"parameter": p.name, "initial": p.initial, "lower": p.lower, "upper": p.upper,
             "fitted": values[p.name], "fixed": p.fixed,
             "at_bound": (not p.fixed) and bool(np.isclose(values[p.name], [p.lower, p.upper], rtol=1e-3).any()),
             "description": p.description} for p in spec.structure + spec.occupant]
    notes = [f"structure fit: {fit.message} (cost {fit.cost:.4g})",
             f"occupant fit: {'converged' if res.success else res.message}"]
    return CalibrationResult(values, fitted, pd.DataFrame(rows), nfev, notes)


def _rounded_params(params: dict[str, Any]) -> dict[str, Any]:
    def walk(node):
        if isinstance(node, dict):
            return {k: walk(v) for k, v in node.items()}
        if isinstance(node, list):
            return [walk(v) for v in node]
        if isinstance(node, float):
            return _round(node)
        return node

    return walk(params)


def _record_provenance(params: dict[str, Any], spec: CalibrationSpec, values: Mapping[str, float]) -> None:
    prov = params.setdefault("provenance", {})
    run = f"`sidecrash calibrate --spec {spec.path.stem}` (stage %s, {spec.path.name})"
    text = ", ".join(f"{k} = {v:g}" for k, v in values.items() if k != "torso_door_stiffness_N_per_m")
    prov["vehicles.struck.zones"] = (
        "fitted by " + run % "1" + ": seven bands along the length at the Accord's body stations (front "
        "wing to A-pillar 1.55 m from the front bumper, A-pillar 0.20 m, front door 0.95 m, B-pillar 0.20 m, "
        "rear door 0.80 m, C-pillar 0.25 m, rear quarter; stations estimated from the published length), "
        "coefficients from f(c) = kappa c (1 + (c/c_p)^2) per zone family with " + text)
    prov["vehicles.striking.zones"] = (
        "fitted by " + run % "1" + ": five strips 0.9 m deep across the front, linear f(c) = kappa_front "
        "factor c with the spec's factors; " + text)
    struck = params["vehicles"]["struck"]
    fitted = {k: values[k] for k in ("sill_collapse_N_per_m", "door_beam_collapse_N_per_m", "path_yield_crush_m",
                                     "sill_residual_fraction", "sill_softening_crush_m",
                                     "door_beam_residual_fraction", "door_beam_softening_crush_m",
                                     *CAR_VALUES) if k in values}
    if "load_paths" in struck and "sill_collapse_N_per_m" in fitted:
        prov["vehicles.struck.load_paths"] = (
            "fitted by " + run % "1" + ": the sill under the door openings (B2-B6) and the door beams (B3, B5), "
            "elastic-plastic min(k c, q) with q fitted and k = q / path_yield_crush_m (fixed), the "
            "paths softening past their collapse to residual_fraction q over softening_crush_m (Kecman 1983, key Kecman1983); spread_m "
            "estimated (the door's lower edge closes over the sill flange, about 0.1 m); "
            + ", ".join(f"{k} = {v:g}" for k, v in fitted.items() if "collapse" in k or "yield" in k or "residual" in k or "softening" in k))
    for key, (car, field_name) in CAR_VALUES.items():
        path = f"vehicles.{car}.{field_name}"
        if key in fitted:
            prov[path] = "fitted by " + run % "1" + f": {key} = {fitted[key]:g} (prior: {prov.get(path, 'estimated')})"
    prov[f"dummy.links.{TORSO_DOOR_LINK}.k_N_per_m"] = (
        "fitted by " + run % "2" + f": torso_door_stiffness_N_per_m = {values['torso_door_stiffness_N_per_m']:g}")


def dump_parameter_set(params: Mapping[str, Any], header: str) -> str:
    """YAML text of a parameter set, zones one per line, with a comment header."""
    class _Dumper(yaml.SafeDumper):
        pass

    def mapping(dumper, data):
        # Zones (mappings with a polygon) on one line each; everything else in block style.
        return dumper.represent_mapping("tag:yaml.org,2002:map", data, flow_style="polygon_m" in data)

    _Dumper.add_representer(dict, mapping)

    body = copy.deepcopy(dict(params))
    text = yaml.dump(body, Dumper=_Dumper, sort_keys=False, width=200, allow_unicode=True)
    return "".join(f"# {line}\n" if line else "#\n" for line in header.splitlines()) + text


def write_parameter_set(result: CalibrationResult, spec: CalibrationSpec, output: str | Path | None = None) -> Path:
    """Write the fitted parameter set (atomically) with a header naming its origin.

    Default location: ``sidecrash/data/params/<spec output>.yaml``.
    """
    from .atomic import atomic_write_text

    output = Path(output) if output is not None else PARAMS_DIR / f"{spec.output}.yaml"
    header = (
        f'Parameter set "{spec.output}", written by `sidecrash calibrate --spec {spec.path.stem}`.\n'
        "Do not edit by hand: change the prior or the spec in sidecrash/data/calibration/ and rerun.\n"
        "Frame of each car: origin at the centre of the body outline, u forward, v to the left [m].\n"
        "Zone characteristics: R(p) = k1 p^3 + k2 p^2 + k3 p [N] for a full-width contact of\n"
        "deformation area p [m^2] (the paper's eq. 10). Provenance of every value: section provenance."
    )
    atomic_write_text(output, dump_parameter_set(result.params, header))
    return output


def write_fit_report(result: CalibrationResult, csv_path: str | Path) -> Path:
    """Write the fit report (parameters, bounds, fitted values) as CSV, atomically."""
    from .atomic import atomic_write_csv

    return atomic_write_csv(csv_path, result.report)


def write_validation(parameter_set: str | Path | Mapping[str, Any], spec: CalibrationSpec | str | Path,
                     csv_path: str | Path, markdown_path: str | Path | None = None) -> pd.DataFrame:
    """Compute the validation table and write it as CSV (and Markdown), atomically."""
    from .atomic import atomic_write_csv, atomic_write_text

    table = validate(parameter_set, spec)
    atomic_write_csv(csv_path, table)
    if markdown_path is not None:
        atomic_write_text(markdown_path, table.to_markdown(index=False) + "\n")
    return table


def validate(params: str | Path | Mapping[str, Any] = "sedan-2001", spec: CalibrationSpec | str | Path = "sedan-2001") -> pd.DataFrame:
    """The validation table: every target with its source, expected value, achieved value,
    tolerance and pass/fail (columns target, source, expected, achieved, tolerance, passed,
    required, description)."""
    if not isinstance(spec, CalibrationSpec):
        spec = load_spec(spec)
    from .vehicle import vehicle_from_params

    p = load_parameter_set(params)
    for car in ("striking", "struck"):
        # The cars' cross-field rules (axles, zones, load paths, pillar bending) as one
        # InputError before the first probe, not as a failed collision inside the batch.
        vehicle_from_params(p["vehicles"][car], car)
    m = probe_metrics(p, spec)
    rows = []
    for t in spec.targets:
        achieved = float(achieved_value(m, t))
        rows.append({"target": t.name, "source": t.source, "expected": t.expected_text,
                     "achieved": _round(achieved) if math.isfinite(achieved) else achieved,
                     "tolerance": t.tolerance_text, "passed": t.passed(achieved), "required": t.required,
                     "description": t.description})
    return pd.DataFrame(rows)


#: Parameter groups of the sensitivity table and the dotted keys they scale.
SENSITIVITY_GROUPS = {
    "side zones": ("vehicles.struck.zones", ("k1_N_per_m6", "k2_N_per_m4", "k3_N_per_m2")),
    "front zones": ("vehicles.striking.zones", ("k1_N_per_m6", "k2_N_per_m4", "k3_N_per_m2")),
    "dummy stiffness": ("dummy.links", ("k_N_per_m",)),
    "clearance": ("dummy.links", ("clearance_m",)),
}
SENSITIVITY_OUTPUTS = (E_SI_kJ, "max_crush_B_m", "HIC36", "rib_deflection_mm")


def _scaled(params: Mapping[str, Any], group: str, factor: float) -> dict[str, Any]:
    out = copy.deepcopy(dict(params))
    path, keys = SENSITIVITY_GROUPS[group]
    node: Any = out
    for part in path.split("."):
        node = node[part]
    items = node if isinstance(node, list) else list(node.values())
    for item in items:
        for key in keys:
            if key in item:
                item[key] = item[key] * factor
    return out


def sensitivity(params: str | Path | Mapping[str, Any] = "sedan-2001", change: float = 0.2,
                spec: CalibrationSpec | str | Path = "sedan-2001") -> pd.DataFrame:
    """Relative response of E_SI, max intrusion, HIC36 and rib deflection of the example
    collision to a change of +-``change`` in each parameter group (columns group, change,
    and ``<output>`` and ``d_<output>_pct``)."""
    if not isinstance(spec, CalibrationSpec):
        spec = load_spec(spec)
    p = load_parameter_set(params)
    ex = spec.probes["example"]
    variants = [(group, sign) for group in SENSITIVITY_GROUPS for sign in (-1.0, 1.0)]
    base, *runs = _runs([_case(p, ex["striking_mass_kg"], ex["striking_speed_kmh"], True)]
                        + [_case(_scaled(p, group, 1 + sign * change), ex["striking_mass_kg"], ex["striking_speed_kmh"], True)
                           for group, sign in variants])
    rows = [{"group": "baseline", "change_pct": 0.0, **{k: base[k] for k in SENSITIVITY_OUTPUTS},
             **{f"d_{k}_pct": 0.0 for k in SENSITIVITY_OUTPUTS}}]
    for (group, sign), s in zip(variants, runs):
        row = {"group": group, "change_pct": 100 * sign * change}
        for k in SENSITIVITY_OUTPUTS:
            row[k] = s[k]
            row[f"d_{k}_pct"] = 100 * (s[k] - base[k]) / base[k] if base[k] else float("nan")
        rows.append(row)
    return pd.DataFrame(rows)
