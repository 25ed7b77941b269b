"""Uncertainty and sensitivity: risk curves with bands from what is not known, global
sensitivity indices, and whether E_SI alone predicts the risk.

What is not known is data: a YAML file of distributions (``sidecrash/data/uncertainty/``,
checked against ``sidecrash/data/schemas/uncertainty.schema.yaml``), each with the parameter-set values or scenario keys it
acts on and a source or a stated reason. From it:

* **sensitivity** at fixed impact conditions: a Saltelli design (SALib's scrambled Sobol'
  sequence, seeded) and first-order and total Sobol indices (:func:`sobol_indices`, SALib;
  tested on the Ishigami function against its closed form) of E_SI, W_DB, HIC36, rib
  deflection and every body region's risk, at the design's base sample N and at the smaller N
  of ``nested_n_base``: the first n base points of a Saltelli design of N are the Saltelli
  design of n with the same seed (a Sobol' sequence's first 2^m points are a net of their
  own), so the convergence costs no extra collision (:func:`sensitivity_table`). With
  ``replicates`` r > 1 the design is r independently scrambled Sobol' designs of N / r base
  points each (:func:`sensitivity_sample`), and the intervals are those of randomised
  quasi-Monte Carlo: the replicates' mean and its Student-t interval
  (:func:`replicate_indices`). SALib's bootstrap, which resamples the rows as if they were
  independent random draws, is given beside it; on a Sobol' design of enough points it
  overstates a smooth output's error (tested on the Ishigami function). A replicate needs
  enough points of its own: for 25 inputs, 256 or more (README; ``tools/sobol_design_study.py``);
* **risk bands**: a Latin hypercube of parameter draws (seeded), each simulated on a grid of
  impact conditions (striking and struck vehicle classes, masses and speeds, spanning the
  default study's E_SI) and fitted with eq. 27 on its own (:func:`draw_fits`: the collisions in
  the fit interval and the nearest one below it, so that a draw's data straddle the
  interval's lower end); the bands are the pointwise 5/25/50/75/95 % quantiles of the fitted
  curves, drawn only inside the fit interval and over the E_SI that at least
  :data:`BAND_COVERAGE` of the draws' data span (:func:`risk_bands`);
* **sufficiency of E_SI**: on the deterministic study, the eq.-27 GLM in E_SI alone against
  one with E_SI and the mass ratio m_A/m_B, by a quasi-likelihood F test (deviance change over
  the dispersion of the larger model) and the AIC (:func:`sufficiency_test`).

The design is a table (one row per collision, the scenario as canonical JSON), simulated in
chunks like the study grid and gathered, so the same config and seed give byte-identical
tables. The scenarios of a design are written by patching one template per impact condition
(:func:`_Template`; equal to :func:`apply_sample`, tested), so that building the design costs
little beside the collisions.
"""
from __future__ import annotations

import contextlib
import copy
import json
import logging
import math
import re
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .columns import E_SI_kJ, W_DB_kJ
from .analysis import riskfit
from .atomic import atomic_write, atomic_write_csv, atomic_write_parquet
from .errors import InputError
from .params import load_parameter_set
from .scenario import Scenario
from . import schema
from .studyconfig import section_defaults
from .yamlio import read_yaml_file

__all__ = [
    "UNCERTAINTY_DIR", "DEFAULT_UNCERTAINTY", "SENSITIVITY_OUTPUTS", "BAND_COVERAGE", "UncertainInput",
    "InputSet", "load_inputs", "salib_problem", "central_values", "apply_sample", "band_conditions", "design", "design_size",
    "run_design_chunk", "sensitivity_sizes",
    "sobol_indices", "sensitivity_sample", "replicate_seed", "replicate_indices", "pairing_correlation", "sensitivity_table", "fitted_targets", "draw_rows", "draw_fits", "risk_bands", "bands_at", "energy_bands", "mass_ratio", "sufficiency_test",
    "write_design", "read_design_chunk", "write_design_chunk", "gather_runs", "write_analysis", "write_sufficiency",
]

#: Folder of the bundled input-uncertainty files (their schema:
#: ``sidecrash/data/schemas/uncertainty.schema.yaml``).
UNCERTAINTY_DIR = Path(__file__).resolve().parent / "data" / "uncertainty"

#: Defaults of the ``uncertainty`` configuration section: the workflow config schema's
#: (``sidecrash/data/schemas/config.schema.yaml``), stated there once.
DEFAULT_UNCERTAINTY: dict[str, Any] = section_defaults("uncertainty")

#: Outputs whose Sobol indices are computed (summary names): the energy, the criteria and the
#: risks, and the struck side's spring-back (restitution and residual crush), on which the
#: recovery inputs act after the largest crush.
SENSITIVITY_OUTPUTS = (E_SI_kJ, W_DB_kJ, "HIC36", "rib_deflection_mm", "P_head_AIS3", "P_torso_AIS3",
                       "P_abdomen_AIS3", "P_pelvis_AIS3", "P_joint_AIS4", "restitution", "intrusion_residual_m")

#: Seed step between the scrambled Sobol' replicates of the sensitivity design: replicate k is
#: seeded ``seed + k * REPLICATE_SEED_STEP`` (k = 0 is the seed itself, so that one replicate is
#: the single design of earlier versions), clear of the bands' ``seed + 1`` and the bootstrap's
#: ``seed + 10 + k``.
REPLICATE_SEED_STEP = 1000

#: An input's A and B columns count as paired when the rank correlation between them, in one
#: replicate's n base points, exceeds this many standard errors of independent columns
#: (1 / sqrt(n)) [-]: 4 is exceeded by independent columns with a probability of about 6e-5
#: per input, and by the Sobol' designs of 25 inputs at 32-64 points (0.75 at 64, where the
#: limit is 0.5; README).
PAIRING_LIMIT_SIGMAS = 4.0

log = logging.getLogger(__name__)

#: A band is drawn at an E_SI only where at least this share of the draws have data around it [-].
BAND_COVERAGE = 0.9
#: Quantiles of the bands [-].
BAND_QUANTILES = (0.05, 0.25, 0.5, 0.75, 0.95)

_DISTRIBUTIONS = {  # name -> (SALib code, parameter names in SALib's order)
    "uniform": ("unif", ("low", "high")),
    "normal": ("norm", ("mean", "sd")),
    "truncnormal": ("truncnorm", ("low", "high", "mean", "sd")),
    "lognormal": ("lognorm", ("median", "sigma")),
}


@dataclass(frozen=True)
class UncertainInput:
    """One uncertain input: a distribution and the values it sets or scales."""

    name: str
    distribution: str
    parameters: Mapping[str, float]
    mode: str
    targets: tuple[str, ...]
    source: str


@dataclass(frozen=True)
class InputSet:
    """A file of uncertain inputs: its name, the parameter set it applies to and its inputs."""

    name: str
    params: str
    inputs: tuple[UncertainInput, ...]

    @property
    def names(self) -> list[str]:
        return [i.name for i in self.inputs]


def load_inputs(name_or_path: str | Path = "sedan-2001") -> InputSet:
    """Load an input-uncertainty file by bundled name or path (checked by its schema)."""
    path = schema.bundled_path(name_or_path, UNCERTAINTY_DIR, "uncertainty.inputs", "an input-uncertainty file")
    data = read_yaml_file(path, "uncertainty.inputs")
    schema.validate(data, "uncertainty", "uncertainty.inputs")
    inputs = []
    for k, entry in enumerate(data["inputs"]):
        dist = entry["distribution"]
        par = entry["parameters"]
        # Cross-field rule: the bounds in order (and the mean between them).
        order = {"truncnormal": ("low", "mean", "high"), "uniform": ("low", "high")}.get(dist, ())
        if any(not par[lo] < par[hi] for lo, hi in zip(order, order[1:])):
            raise InputError(f"uncertainty.inputs.inputs[{k}].parameters", par, " < ".join(order))
        inputs.append(UncertainInput(entry["name"], dist, dict(par), entry["mode"], tuple(entry["targets"]), entry["source"]))
    schema.require_unique("uncertainty.inputs.inputs", [i.name for i in inputs], "unique input names")
    return InputSet(data["name"], data["params"], tuple(inputs))


def salib_problem(inputs: InputSet | Sequence[UncertainInput]) -> dict[str, Any]:
    """The SALib problem (names, distribution codes and their parameters) of the inputs."""
    items = inputs.inputs if isinstance(inputs, InputSet) else tuple(inputs)
    bounds, dists = [], []
    for i in items:
        code, order = _DISTRIBUTIONS[i.distribution]
        values = [float(i.parameters[k]) for k in order]
        if i.distribution == "lognormal":  # SALib: mean and sd of ln(x)
            values = [math.log(values[0]), values[1]]
        bounds.append(values)
        dists.append(code)
    return {"num_vars": len(items), "names": [i.name for i in items], "bounds": bounds, "dists": dists}


#: Central value (median) of each distribution, from its parameters.
_CENTRES = {"uniform": lambda p: 0.5 * (p["low"] + p["high"]), "normal": lambda p: p["mean"],
            "truncnormal": lambda p: p["mean"], "lognormal": lambda p: p["median"]}


def central_values(inputs: InputSet) -> list[float]:
    """The median of every input's distribution (the value a deterministic run would use)."""
    return [float(_CENTRES[i.distribution](i.parameters)) for i in inputs.inputs]


def _locations(node: Any, parts: Sequence[str]) -> Iterator[tuple[Any, Any]]:
    """The (container, key or index) of every value at a dotted path (``*``: every key or list
    entry; a list entry is chosen by its ``name``)."""
    head, rest = parts[0], parts[1:]
    if isinstance(node, list):
        for i, child in enumerate(node):
            if isinstance(child, Mapping) and (head == "*" or child.get("name") == head):
                yield from _locations(child, rest) if rest else [(node, i)]
    elif isinstance(node, dict):
        for key in list(node) if head == "*" else ([head] if head in node else []):
            yield from _locations(node[key], rest) if rest else [(node, key)]


def apply_sample(params: Mapping[str, Any], overrides: Mapping[str, Any], inputs: InputSet,
                 values: Sequence[float]) -> Scenario:
    """The scenario of one sample: ``params`` and scenario ``overrides`` with the inputs applied.

    Parameters
    ----------
    params : mapping
        The base parameter set (loaded).
    overrides : mapping
        Dotted scenario keys of the impact conditions (``{"striking.speed_kmh": 48.0}``).
    inputs : InputSet
    values : sequence of float
        One value per input, in the order of ``inputs.inputs``.
    """
    p = copy.deepcopy(dict(params))
    scenario_keys: dict[str, Any] = dict(overrides)
    base = Scenario.default(**overrides)
    for item, value in zip(inputs.inputs, values):
        for target in item.targets:
            kind, _, path = target.partition(".")
            if kind == "params":
                found = list(_locations(p, path.split(".")))
                if not all(not isinstance(c[k], bool) and isinstance(c[k], (int, float)) for c, k in found):
                    raise InputError("uncertainty target", target, "a path that ends at numbers in the parameter set")
                if not found:
                    raise InputError(f"uncertainty input {item.name}", target, "a path to values of the parameter set")
                for container, key in found:
                    old = container[key]
                    container[key] = float(old) * float(value) if item.mode == "scale" else float(value)
            else:
                section, _, key = path.partition(".")
                old = base[section][key]
                scenario_keys[path] = float(old) * float(value) if item.mode == "scale" else float(value)
    return Scenario.default(params=p, **scenario_keys)


def band_conditions(bands: Mapping[str, Any]) -> list[dict[str, Any]]:
    """The impact conditions of every draw of the bands: each vehicle pair x struck mass x speed.

    A vehicle pair (``bands.vehicles``) names the striking and the struck car's class
    (parameter sets, :mod:`sidecrash.classes`; null: the input file's set) and the striking
    mass [kg] (null: its set's); a struck mass of null is the struck set's own. Returns dotted
    scenario keys (``striking.params``, ``struck.params``, ``striking.mass_kg``,
    ``struck.mass_kg``, ``striking.speed_kmh``) with the nulls left out.
    """
    out = []
    for pair in bands.get("vehicles", [{}]):
        for mass in bands.get("struck_mass_kg", [None]):
            for speed in bands["striking_speed_kmh"]:
                cond = {"striking.params": pair.get("striking_class"), "struck.params": pair.get("struck_class"),
                        "striking.mass_kg": pair.get("striking_mass_kg"), "struck.mass_kg": mass,
                        "striking.speed_kmh": speed}
                out.append({k: (v if isinstance(v, str) else float(v)) for k, v in cond.items() if v is not None})
    return out


def design_size(config: Mapping[str, Any], n_inputs: int) -> int:
    """Number of collisions of a design: Saltelli N (D + 2) plus draws x conditions."""
    sens, bands = config["sensitivity"], config["bands"]
    return int(sens["n_base"]) * (n_inputs + 2) + int(bands["n_draws"]) * len(band_conditions(bands))


class _Template:
    """One impact condition's scenario as a mapping, with the places every input acts on.

    :meth:`text` writes the canonical JSON of the scenario of one sample: the values are set
    or scaled from the template's own (the base); the result equals ``apply_sample`` (tested)
    without copying and validating the parameter set per sample. The scenario of the central
    sample is validated once, when the template is made. The JSON is dumped once too, with a
    mark at every place, and a sample's text is that text with its numbers at the marks: the
    bytes of dumping the patched scenario (:meth:`dumped_text`, tested), in a small part of
    the time.
    """

    def __init__(self, params: Mapping[str, Any], condition: Mapping[str, Any], inputs: InputSet):
        overrides = {k: v for k, v in condition.items() if not k.endswith(".params")}
        names = {k.partition(".")[0]: v for k, v in condition.items() if k.endswith(".params")}
        if names:
            from .classes import collision_parameter_set

            params = collision_parameter_set({"params": params, **{car: {"params": name} for car, name in names.items()},
                                              **{car: {} for car in ("striking", "struck") if car not in names}})
        apply_sample(params, overrides, inputs, central_values(inputs))  # checks every target once
        self.data = Scenario.default(params=copy.deepcopy(dict(params)), **overrides).to_dict()
        self.places: list[list[tuple[Any, Any, float]]] = []
        for item in inputs.inputs:
            places = []
            for target in item.targets:
                kind, _, path = target.partition(".")
                if kind == "params":
                    found = list(_locations(self.data["params"], path.split(".")))
                else:
                    section, _, key = path.partition(".")
                    found = [(self.data[section], key)]
                places.extend((c, k, float(c[k])) for c, k in found)
            self.places.append(places)
        self.modes = [i.mode for i in inputs.inputs]
        self._segments, self._holes = self._marked_text()

    def _marked_text(self) -> tuple[list[str] | None, list[tuple[tuple[int, ...], float]]]:
        """The scenario's JSON split at the places: its segments and, per mark between two, the
        inputs (in the inputs' order) and base value that fill it. A place that several inputs
        act on (the side's stiffness and the B-pillar's on the pillar zone) gets each in turn,
        as :func:`apply_sample` applies them; the scenario is left as it was. Segments None: a
        mark occurs twice (its text was in the data), and :meth:`text` dumps each sample
        instead."""
        marks: dict[str, int] = {}
        saved = []
        slot_of: dict[tuple[int, Any], int] = {}
        chains: list[tuple[list[int], float]] = []
        for i, places in enumerate(self.places):
            for container, key, base in places:
                slot = slot_of.get((id(container), key))
                if slot is None:
                    slot = slot_of[(id(container), key)] = len(saved)
                    mark = f"\x00place{slot}\x00"  # the schemas refuse NUL in any text
                    saved.append((container, key, container[key]))
                    container[key] = mark
                    marks[json.dumps(mark)] = slot
                    chains.append(([], base))
                chains[slot][0].append(i)
        text = json.dumps(self.data, sort_keys=True, separators=(",", ":"))
        for container, key, old in reversed(saved):
            container[key] = old
        segments, holes, start, seen = [], [], 0, set()
        if marks:
            for found in re.finditer("|".join(re.escape(m) for m in marks), text):
                if found.group() in seen:  # a mark's text in the data itself: dump per sample
                    return None, []
                seen.add(found.group())
                segments.append(text[start:found.start()])
                inputs, base = chains[marks[found.group()]]
                holes.append((tuple(inputs), base))
                start = found.end()
        segments.append(text[start:])
        return segments, holes

    def _value(self, inputs: Sequence[int], base: float, values: Sequence[float]) -> float:
        """A place's value: its base with each of its inputs applied in turn (set or scaled)."""
        x = base
        for i in inputs:
            x = x * float(values[i]) if self.modes[i] == "scale" else float(values[i])
        return x

    def text(self, values: Sequence[float]) -> str:
        """Canonical JSON of the scenario of one sample (one value per input)."""
        if self._segments is None:
            return self.dumped_text(values)
        parts = [self._segments[0]]
        for (inputs, base), segment in zip(self._holes, self._segments[1:]):
            parts.append(_json_float(self._value(inputs, base, values)))
            parts.append(segment)
        return "".join(parts)

    def texts(self, samples: np.ndarray) -> list[str]:
        """:meth:`text` of every row of ``samples`` (one column per input), the same bytes: the
        places' values computed for all rows at once (the same float64 products in the same
        order) and each row's numbers put into the marked text by one ``%`` format (``%r`` is
        the float's repr). Rows with a non-finite value, and a template without marks, go
        through :meth:`text`."""
        samples = np.asarray(samples, dtype=float)
        if self._segments is None or not len(samples):
            return [self.text(row) for row in samples]
        columns = []
        for inputs, base in self._holes:
            column = np.full(len(samples), float(base))
            for i in inputs:
                column = column * samples[:, i] if self.modes[i] == "scale" else samples[:, i].copy()
            columns.append(column)
        values = np.column_stack(columns) if columns else np.empty((len(samples), 0))
        finite = np.isfinite(values).all(axis=1)
        form = "%r".join(segment.replace("%", "%%") for segment in self._segments)
        return [form % tuple(row) if ok else self.text(sample)
                for row, ok, sample in zip(values.tolist(), finite.tolist(), samples)]

    def dumped_text(self, values: Sequence[float]) -> str:
        """:meth:`text` by setting the values in the scenario and dumping it (the reference):
        every place back to its base, then each input applied in turn."""
        for places in self.places:
            for container, key, base in places:
                container[key] = base
        for places, mode, value in zip(self.places, self.modes, values):
            for container, key, _ in places:
                container[key] = container[key] * float(value) if mode == "scale" else float(value)
        return json.dumps(self.data, sort_keys=True, separators=(",", ":"))


def _json_float(x: float) -> str:
    """A float as :func:`json.dumps` writes it (its repr; NaN and the infinities by name)."""
    return repr(x) if math.isfinite(x) else json.dumps(x)


def design(config: Mapping[str, Any]) -> pd.DataFrame:
    """The seeded design: one row per collision.

    Columns: ``kind`` (sensitivity or bands), ``sample`` (row of the sensitivity sample,
    :func:`sensitivity_sample`, or the draw of a bands row), ``replicate`` (the scrambled Sobol'
    replicate of a sensitivity row, -1 for bands), ``draw`` and ``condition`` (bands), the
    input values (one column per input), the condition's scenario keys (``condition.<key>``)
    and ``scenario_json``.
    """
    parts = _DesignParts(config)
    frame = parts.frame.copy()
    frame.insert(parts.text_position, "scenario_json", _text_column(parts.texts(0, len(frame))))
    return frame


class _DesignParts:
    """A design without its scenario texts (:attr:`frame`, small) and the texts of any range
    of its rows (:meth:`texts`), so that a writer can hold one row group's texts at a time:
    each is the scenario with its parameter set inline, about 20 kB, 1.2 GB for the default's
    60 192 rows."""

    def __init__(self, config: Mapping[str, Any]):
        from SALib.sample import latin

        inputs = load_inputs(config["inputs"])
        problem = salib_problem(inputs)
        params = load_parameter_set(inputs.params)
        seed = int(config["seed"])
        sens, bands = config["sensitivity"], config["bands"]
        sensitivity_sizes(sens)  # n_base and replicates checked before the sample is drawn
        rows = []
        x_sens, replicate = sensitivity_sample(problem, int(sens["n_base"]), int(sens.get("replicates", 1)), seed)
        sens_condition = dict(sens["condition"])
        for k, (x, r) in enumerate(zip(x_sens, replicate)):
            rows.append(("sensitivity", k, int(r), -1, -1, x, sens_condition))
        x_bands = latin.sample(problem, int(bands["n_draws"]), seed=seed + 1)
        conditions = band_conditions(bands)
        for d, x in enumerate(x_bands):
            for c, cond in enumerate(conditions):
                rows.append(("bands", d, -1, d, c, x, cond))
        self.templates: dict[str, _Template] = {}
        self.keys: list[str] = []
        records = []
        for kind, sample, rep, draw, cond_id, x, cond in rows:
            key = json.dumps(cond, sort_keys=True)
            if key not in self.templates:
                self.templates[key] = _Template(params, cond, inputs)
            self.keys.append(key)
            record = {"kind": kind, "sample": sample, "replicate": rep, "draw": draw, "condition": cond_id}
            record.update({name: float(v) for name, v in zip(inputs.names, x)})
            record.update({f"condition.{k}": v for k, v in cond.items()})
            records.append(record)
        self.samples = np.array([row[5] for row in rows], dtype=float).reshape(len(rows), len(inputs.names))
        self.frame = pd.DataFrame.from_records(records)
        self.frame.insert(0, "row", np.arange(len(self.frame)))
        #: Where the texts go: after the first row's keys (and the row number), as before.
        self.text_position = 1 + (len(records[0]) if records else 0)

    def texts(self, lo: int, hi: int) -> list[str]:
        """The scenario texts of rows lo ... hi - 1, each condition's samples at once
        (:meth:`_Template.texts`)."""
        out: list[str] = [""] * (hi - lo)
        by_key: dict[str, list[int]] = {}
        for k in range(lo, hi):
            by_key.setdefault(self.keys[k], []).append(k)
        for key, members in by_key.items():
            for k, text in zip(members, self.templates[key].texts(self.samples[members])):
                out[k - lo] = text
        return out


def _text_column(texts: list[str]) -> pd.Series:
    """A column of long texts as pandas' string dtype, built by pyarrow in one pass (for 60 000
    texts of 20 kB, 4.9 s against 6.7 s for pandas' own conversion, measured 2026-12-25)."""
    import pyarrow as pa

    return pd.Series(pd.arrays.ArrowStringArray(pa.chunked_array([pa.array(texts, type=pa.large_string())])),
                     dtype=pd.StringDtype("pyarrow", na_value=np.nan))


#: Summary columns kept per design row (the Sobol outputs and the other fitted risks).
RUN_COLUMNS = (*SENSITIVITY_OUTPUTS, "P_torso_AIS4", "P_head_AIS2", "P_head_AIS4", "P_joint_AIS3", "delta_v_B_kmh")


def run_design_chunk(frame: pd.DataFrame, chunk: int, chunk_size: int) -> pd.DataFrame:
    """Simulate rows ``chunk * chunk_size ...`` of a design (:func:`sidecrash.simulate_many`,
    in this process); a failing row is recorded with its error."""
    rows = frame.iloc[int(chunk) * int(chunk_size):(int(chunk) + 1) * int(chunk_size)]
    if rows.empty:
        raise InputError("chunk", chunk, f"a chunk of the {len(frame)}-row design ({chunk_size} rows each)")
    return _simulate_rows(rows)


#: Design rows parsed and simulated at a time in a chunk job [-]: a parsed scenario with its
#: parameter set inline holds about 40 kB, and a chunk's 1620 parsed at once made its peak
#: 758 MB instead of 690 MB (measured 2026-12-25).
PARSE_BATCH_ROWS = 100


def _simulate_rows(rows: pd.DataFrame) -> pd.DataFrame:
    """The design rows simulated (:func:`run_design_chunk`), :data:`PARSE_BATCH_ROWS` at a time."""
    from .batch import PROGRESS_MIN_SCENARIOS, simulate_many
    from .columns import ERROR_COLUMN, STATUS_COLUMN
    from .progress import Progress

    texts = rows["scenario_json"].tolist()
    tables = []
    show = len(texts) >= PROGRESS_MIN_SCENARIOS
    with Progress("uncertainty chunk", total=len(texts), unit="collisions") if show else contextlib.nullcontext() as bar:
        for start in range(0, len(texts), PARSE_BATCH_ROWS):
            batch = [json.loads(text) for text in texts[start:start + PARSE_BATCH_ROWS]]
            # The design keeps each row's scenario text: the table need not write it again.
            tables.append(simulate_many(batch, processes=1, identify=False, progress=False))
            if bar is not None:
                bar.update(len(batch))
    table = pd.concat(tables, ignore_index=True)
    out = rows.drop(columns=["scenario_json"]).reset_index(drop=True)
    out[STATUS_COLUMN] = table[STATUS_COLUMN].to_numpy()
    out[ERROR_COLUMN] = table[ERROR_COLUMN].to_numpy()
    for column in RUN_COLUMNS:
        out[column] = table[column].to_numpy(dtype=float) if column in table else np.nan
    return out


def sobol_indices(problem: Mapping[str, Any], y: np.ndarray, seed: int, bootstrap: int = 200,
                  confidence_level: float = 0.95) -> pd.DataFrame:
    """First-order and total Sobol indices with bootstrap intervals (SALib, Saltelli design).

    Returns one row per input: ``input``, ``S1``, ``S1_low``, ``S1_high``, ``ST``, ``ST_low``,
    ``ST_high`` (the interval is the index +- SALib's bootstrap half-width at the level).
    """
    from SALib.analyze import sobol

    y = np.asarray(y, dtype=float)
    if not np.all(np.isfinite(y)):
        raise InputError("sensitivity output", "non-finite values", "finite outputs for every sample")
    r = sobol.analyze(dict(problem), y, calc_second_order=False, num_resamples=int(bootstrap),
                      conf_level=float(confidence_level), seed=int(seed))
    return pd.DataFrame({"input": list(problem["names"]), "S1": r["S1"], "S1_low": r["S1"] - r["S1_conf"],
                         "S1_high": r["S1"] + r["S1_conf"], "ST": r["ST"], "ST_low": r["ST"] - r["ST_conf"],
                         "ST_high": r["ST"] + r["ST_conf"]})


def sensitivity_sizes(sensitivity: Mapping[str, Any]) -> list[int]:
    """The base sample sizes N of the Sobol table: ``nested_n_base`` below ``n_base``, then
    ``n_base`` (ascending, each once).

    Each N is r times a power of 2 of at least 2, r = ``replicates`` (1 when absent): N / r base
    points per scrambled Sobol' replicate, a balanced size of the sequence."""
    r = int(sensitivity.get("replicates", 1))
    n = int(sensitivity["n_base"])
    if r < 1:
        raise InputError("uncertainty.sensitivity.replicates", r, "a whole number of at least 1")
    if not _balanced(n, r):
        field = "uncertainty.sensitivity.n_base" if r == 1 else "uncertainty.sensitivity.replicates"
        value = n if r == 1 else f"{r} replicates of n_base = {n}"
        raise InputError(field, value, "n_base = replicates x a power of 2 of at least 2 (each replicate a balanced "
                                       "size of the Sobol' sequence)")
    nested = sorted({int(m) for m in sensitivity.get("nested_n_base", [])})
    bad = [m for m in nested if not (m < n and _balanced(m, r))]
    if bad:
        raise InputError("uncertainty.sensitivity.nested_n_base", bad,
                         f"sizes below n_base = {n} of {r} x a power of 2 of at least 2 (first points of each "
                         "replicate's design)" if r > 1 else
                         f"powers of 2 from 2 to below n_base = {n} (first points of its design)")
    return [*nested, n]


def replicate_seed(seed: int, replicate: int) -> int:
    """Seed of a scrambled Sobol' replicate of the sensitivity design (:data:`REPLICATE_SEED_STEP`)."""
    return int(seed) + int(replicate) * REPLICATE_SEED_STEP


def sensitivity_sample(problem: Mapping[str, Any], n_base: int, replicates: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """The sensitivity design: ``replicates`` independently scrambled Saltelli designs of
    ``n_base / replicates`` base points each (SALib's Sobol' sample, seeded by
    :func:`replicate_seed`), interleaved base point by base point.

    The rows go base point j = 0, 1, ... of replicate 0, 1, ..., r - 1 in turn, each base point
    a block of D + 2 rows (A, the D columns of A with one from B, then B, as SALib's rows), so
    the first N (D + 2) rows hold the first N / r base points of every replicate: each
    replicate's design at N / r with the same seed (a Sobol' sequence's first 2^m points are a
    net of their own). One replicate is SALib's single design at ``seed``.

    Returns
    -------
    (ndarray (n_base (D + 2), D), ndarray (n_base (D + 2),))
        The input values and each row's replicate.
    """
    from SALib.sample import sobol

    r = int(replicates)
    n = int(n_base) // r
    d = int(problem["num_vars"])
    step = d + 2
    blocks = [sobol.sample(dict(problem), n, calc_second_order=False, seed=replicate_seed(seed, k)).reshape(n, step, d)
              for k in range(r)]
    x = np.stack(blocks, axis=1).reshape(n * r * step, d)
    replicate = np.broadcast_to(np.arange(r)[None, :, None], (n, r, step)).reshape(-1)
    return x, replicate.copy()


def replicate_indices(problem: Mapping[str, Any], y: np.ndarray, replicate: np.ndarray,
                      confidence_level: float = 0.95) -> pd.DataFrame:
    """Sobol indices of randomised quasi-Monte Carlo: the mean of the indices of r independently
    scrambled Saltelli designs and its Student-t interval.

    Each replicate's S1 and ST are SALib's estimators on its rows (Saltelli et al. 2010, the
    total index after Jansen 1999). The replicates are independent randomisations of the
    scrambled sequence, their estimates alike in distribution (Owen 1997, "Scrambled net
    variance for integrals of smooth functions", Ann. Stat. 25(4), 1541-1562), so the error of
    their mean is estimated from their spread: mean +- t_{(1 + level) / 2, r - 1} s / sqrt(r),
    with s the replicates' standard deviation (L'Ecuyer and Lemieux 2002, "Recent advances in
    randomized quasi-Monte Carlo methods", in Modeling Uncertainty, Springer, 419-474). A
    bootstrap over the rows (:func:`sobol_indices`) treats them as independent random draws
    instead, which a Sobol' design's are not. The interval does not see a bias the replicates
    share: replicates of too few points for their dimension (for 25 inputs, fewer than 256)
    can all be biased alike (README).

    Parameters
    ----------
    problem : dict
        The SALib problem.
    y : ndarray
        The output of every row [the output's unit].
    replicate : ndarray of int, same length
        Each row's replicate (rows of one replicate in their design order).
    confidence_level : float
        Level of the intervals [-].

    Returns
    -------
    DataFrame
        One row per input: ``input``, ``S1``, ``S1_low``, ``S1_high``, ``ST``, ``ST_low``,
        ``ST_high``.
    """
    from scipy.stats import t as student_t

    y = np.asarray(y, dtype=float)
    replicate = np.asarray(replicate)
    labels = np.unique(replicate)
    if labels.size < 2:
        raise InputError("uncertainty.sensitivity.replicates", int(labels.size),
                         "at least 2 replicates for an interval from their spread")
    # Each replicate's point estimates (sobol_indices also refuses non-finite outputs); its
    # bootstrap, whose size and seed do not enter the estimates, is not kept.
    each = [sobol_indices(problem, y[replicate == label], seed=1, bootstrap=10) for label in labels]
    s1 = np.array([t["S1"].to_numpy(dtype=float) for t in each])
    st = np.array([t["ST"].to_numpy(dtype=float) for t in each])
    k = labels.size
    q = float(student_t.ppf(0.5 + float(confidence_level) / 2, k - 1))
    half_s1 = q * s1.std(axis=0, ddof=1) / math.sqrt(k)
    half_st = q * st.std(axis=0, ddof=1) / math.sqrt(k)
    m1, mt = s1.mean(axis=0), st.mean(axis=0)
    return pd.DataFrame({"input": list(problem["names"]), "S1": m1, "S1_low": m1 - half_s1, "S1_high": m1 + half_s1,
                         "ST": mt, "ST_low": mt - half_st, "ST_high": mt + half_st})


def pairing_correlation(x: np.ndarray, replicate: np.ndarray, n_inputs: int) -> np.ndarray:
    """How far a Saltelli design pairs each input's A and B columns: the largest over the
    replicates of the absolute Spearman rank correlation between them [-].

    The total and first-order estimators compare A with A whose column i comes from B, which
    assumes A_i and B_i independent. Independent columns of n points correlate by about
    1 / sqrt(n); a Sobol' design of too few points for its dimension pairs some far more
    (:data:`PAIRING_LIMIT_SIGMAS`, :func:`sensitivity_table`).

    Parameters
    ----------
    x : ndarray (rows, D)
        The input values of the design's rows in SALib's order (blocks of D + 2 rows, A first
        and B last).
    replicate : ndarray (rows,)
        Each row's replicate.
    n_inputs : int
        D.

    Returns
    -------
    ndarray (D,)
        The largest |rank correlation| of each input's A and B columns over the replicates
        (NaN for a replicate of fewer than 3 base points).
    """
    from scipy.stats import rankdata

    d = int(n_inputs)
    x = np.asarray(x, dtype=float)
    replicate = np.asarray(replicate)
    labels = np.unique(replicate)
    blocks = [x[replicate == label].reshape(-1, d + 2, d) for label in labels]
    if min(len(b) for b in blocks) < 3:
        return np.full(d, np.nan)
    worst = np.zeros(d)
    for rows in blocks:
        a, b = (rankdata(rows[:, j], axis=0) for j in (0, -1))  # A and B, average ranks of ties
        a, b = a - a.mean(axis=0), b - b.mean(axis=0)
        worst = np.maximum(worst, np.abs((a * b).sum(axis=0) / np.sqrt((a * a).sum(axis=0) * (b * b).sum(axis=0))))
    return worst


def _power_of_two(n: int) -> bool:
    return n > 0 and n & (n - 1) == 0


def _balanced(n: int, replicates: int) -> bool:
    """Whether n base points split into ``replicates`` balanced Sobol' designs: n = r 2^m, m >= 1."""
    return n % replicates == 0 and n // replicates >= 2 and _power_of_two(n // replicates)


def _pooled(job: tuple) -> pd.DataFrame:
    """:func:`sobol_indices` of one (problem, outputs, seed, bootstrap, level) job (a pool's task)."""
    return sobol_indices(*job)


def _map(function, jobs: list, processes: int) -> list:
    """``[function(job) for job in jobs]``, on ``processes`` forked processes when more than one
    (the same results in the same order: every job carries its own seed)."""
    if processes <= 1 or len(jobs) < 2:
        return [function(job) for job in jobs]
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    context = multiprocessing.get_context("fork" if "fork" in multiprocessing.get_all_start_methods() else None)
    with ProcessPoolExecutor(max_workers=min(processes, len(jobs)), mp_context=context) as pool:
        return list(pool.map(function, jobs, chunksize=max(1, len(jobs) // (4 * processes))))


def sensitivity_table(runs: pd.DataFrame, config: Mapping[str, Any], processes: int = 1) -> pd.DataFrame:
    """Sobol indices of every :data:`SENSITIVITY_OUTPUTS` from the sensitivity rows of a run,
    at every base sample size of :func:`sensitivity_sizes` (column ``N``): the first N (D + 2)
    rows of the design are its design at N (:func:`sensitivity_sample`).

    With one replicate the indices and intervals are SALib's, the intervals its bootstrap
    (:func:`sobol_indices`); with more, the replicates' mean and Student-t interval
    (:func:`replicate_indices`), column ``interval`` saying which. The half-widths of the
    intervals are ``S1_half_width`` and ``ST_half_width``; SALib's bootstrap half-widths of the
    pooled rows are ``S1_bootstrap_half_width`` and ``ST_bootstrap_half_width`` in both cases.
    ``pairing_correlation`` is :func:`pairing_correlation` of the rows at that N and
    ``pairing_limit`` its limit, :data:`PAIRING_LIMIT_SIGMAS` / sqrt(N / replicates): an input
    above it has biased indices at that N, which is logged as a warning. SALib's analyses (one
    per output and size, each with its bootstrap) run on ``processes`` processes; the table
    does not depend on their number."""
    from .columns import STATUS_COLUMN, STATUS_OK

    inputs = load_inputs(config["inputs"])
    problem = salib_problem(inputs)
    rows = runs.loc[runs["kind"] == "sensitivity"].sort_values("sample")
    if not (rows[STATUS_COLUMN] == STATUS_OK).all():
        raise InputError("uncertainty sensitivity", f"{int((rows[STATUS_COLUMN] != STATUS_OK).sum())} failed rows",
                         "a run whose every sensitivity collision succeeded (Sobol indices need all)")
    sens = config["sensitivity"]
    replicates = int(sens.get("replicates", 1))
    step = problem["num_vars"] + 2
    sizes = sensitivity_sizes(sens)
    jobs = [(problem, rows.iloc[:n * step][output].to_numpy(), int(config["seed"]) + 10 + k, sens["bootstrap"],
             sens["confidence_level"]) for n in sizes for k, output in enumerate(SENSITIVITY_OUTPUTS)]
    analysed = iter(_map(_pooled, jobs, int(processes)))
    tables = []
    for n in sizes:
        part = rows.iloc[:n * step]
        pairing = pairing_correlation(part[list(inputs.names)].to_numpy(), part["replicate"].to_numpy()
                                      if "replicate" in part else np.zeros(len(part)), len(inputs.names))
        limit = PAIRING_LIMIT_SIGMAS / math.sqrt(n // replicates)
        paired = [f"{name} ({c:.2f})" for name, c in zip(inputs.names, pairing) if c > limit]
        if paired:
            log.warning("Sobol design at N = %d (%d base points per replicate): the A and B columns of %s are "
                        "rank-correlated beyond %.2f, so their indices at this N are biased (too few points for "
                        "%d inputs)", n, n // replicates, ", ".join(paired), limit, len(inputs.names))
        for k, output in enumerate(SENSITIVITY_OUTPUTS):
            y = part[output].to_numpy()
            pooled = next(analysed)  # sobol_indices of y with seed + 10 + k
            if replicates > 1:
                t = replicate_indices(problem, y, part["replicate"].to_numpy(), sens["confidence_level"])
            else:
                t = pooled.copy()
            t.insert(0, "N", n)
            t.insert(0, "output", output)
            t.insert(2, "replicates", replicates)
            t["interval"] = "replicate-t" if replicates > 1 else "bootstrap"
            t["S1_half_width"] = 0.5 * (t["S1_high"] - t["S1_low"])
            t["ST_half_width"] = 0.5 * (t["ST_high"] - t["ST_low"])
            t["S1_bootstrap_half_width"] = 0.5 * (pooled["S1_high"] - pooled["S1_low"]).to_numpy()
            t["ST_bootstrap_half_width"] = 0.5 * (pooled["ST_high"] - pooled["ST_low"]).to_numpy()
            t["pairing_correlation"] = pairing
            t["pairing_limit"] = limit
            tables.append(t)
    return pd.concat(tables, ignore_index=True)


def fitted_targets(fit: Mapping[str, Any], columns: Sequence[str]) -> list[tuple[str, int]]:
    """The (region, AIS level) pairs fitted: the levels the ``fit`` section names
    (``<region>_ais_levels``), then for every other body region with risk curves
    (:data:`sidecrash.analysis.riskfit.REGIONS`) the levels the table carries as columns."""
    out = []
    for region in riskfit.REGIONS:
        key = f"{region}_ais_levels"
        levels = fit[key] if key in fit else [lvl for lvl in riskfit.fitted_regions().get(region, ())
                                                 if riskfit.risk_column(region, lvl) in columns]
        out.extend((region, int(level)) for level in sorted(set(levels)))
    return out


def draw_rows(group: pd.DataFrame, lo_kJ: float, hi_kJ: float) -> pd.DataFrame:
    """The collisions of one draw that its eq.-27 fit takes: those with E_SI in [lo, hi] [kJ]
    and the nearest one below lo, where the draw has one.

    The point below makes the draw's data straddle the fit interval's lower end, where the
    study's own points begin (its lowest just above lo; a draw's first point inside the interval
    is as often above it), so that the band reaches lo between data; the curve is shown only
    inside [lo, hi] (:func:`risk_bands`). There is none above hi: the draws' data run past the
    study's highest E_SI inside the interval, and a point beyond hi (at 355-370 kJ on the
    default grid) would move the top of the head curves, which E_SI alone does not fit well, by
    up to a quarter (measured; the point below moves no band by more than 0.003).
    """
    e = group[E_SI_kJ]
    keep = (e >= lo_kJ) & (e <= hi_kJ)
    below = e.loc[e < lo_kJ]
    if not below.empty:
        keep.loc[below.idxmax()] = True
    return group.loc[keep]


def draw_fits(runs: pd.DataFrame, fit: Mapping[str, Any]) -> pd.DataFrame:
    """Eq.-27 fit of every draw's collisions (one row per draw, region and level).

    A draw's fit takes the collisions of :func:`draw_rows`. Columns: ``draw``, ``region``,
    ``ais_level``, ``a``, ``b``, ``n``, ``E_SI_min_kJ``, ``E_SI_max_kJ`` (the span of the data
    fitted).
    """
    from .columns import STATUS_COLUMN, STATUS_OK

    rows = runs.loc[(runs["kind"] == "bands") & (runs[STATUS_COLUMN] == STATUS_OK)]
    lo, hi = float(fit["E_SI_min_kJ"]), float(fit["E_SI_max_kJ"])
    out = []
    for draw, group in rows.groupby("draw", sort=True):
        inside = draw_rows(group, lo, hi)
        for region, level in fitted_targets(fit, rows.columns):
            column = riskfit.risk_column(region, level)
            try:
                f = riskfit.fit_logit(inside[E_SI_kJ].to_numpy(), inside[column].to_numpy(), fit["cov_type"])
                a, b = (float(v) for v in f.params)
            except InputError:
                a = b = float("nan")
            out.append({"draw": int(draw), "region": region, "ais_level": int(level), "a": a, "b": b,
                        "n": int(len(inside)), "E_SI_min_kJ": float(inside[E_SI_kJ].min()),
                        "E_SI_max_kJ": float(inside[E_SI_kJ].max())})
    return pd.DataFrame.from_records(out)


def risk_bands(fits: pd.DataFrame, n_points: int = 61, span_kJ: tuple[float, float] | None = None) -> pd.DataFrame:
    """Pointwise quantiles of the draws' fitted curves over the E_SI their data cover.

    The band of a (region, level) spans from the :data:`BAND_COVERAGE` quantile of the draws'
    lowest E_SI to the (1 - coverage) quantile of their highest E_SI: at every energy drawn, at
    least that share of the draws has data on both sides. ``span_kJ`` (the fit interval [kJ])
    clips it. Columns: ``region``, ``ais_level``, ``E_SI_kJ``, ``q05`` ... ``q95`` (the
    quantiles of :data:`BAND_QUANTILES`), ``n_draws``.
    """
    out = []
    for (region, level), group in fits.groupby(["region", "ais_level"], sort=True):
        g = group.loc[np.isfinite(group["a"]) & np.isfinite(group["b"])]
        if g.empty:
            continue
        e_lo = float(np.quantile(g["E_SI_min_kJ"], BAND_COVERAGE))
        e_hi = float(np.quantile(g["E_SI_max_kJ"], 1.0 - BAND_COVERAGE))
        if span_kJ is not None:
            e_lo, e_hi = max(e_lo, float(span_kJ[0])), min(e_hi, float(span_kJ[1]))
        if not e_hi > e_lo:
            continue
        energy = np.linspace(e_lo, e_hi, n_points)
        curves = riskfit.logit_risk(g["a"].to_numpy()[:, None], g["b"].to_numpy()[:, None], energy[None, :])
        q = np.quantile(curves, BAND_QUANTILES, axis=0)
        frame = pd.DataFrame({"region": region, "ais_level": int(level), E_SI_kJ: energy})
        for k, qq in zip(BAND_QUANTILES, q):
            frame[f"q{int(round(100 * k)):02d}"] = qq
        frame["n_draws"] = len(g)
        out.append(frame)
    return pd.concat(out, ignore_index=True) if out else pd.DataFrame()


def mass_ratio(frame: pd.DataFrame) -> np.ndarray:
    """m_A / m_B of every study row [-]; a null mass (the parameter set's) is read from the set."""
    struck = frame["struck_mass_kg"].astype(float)
    striking = frame["striking_mass_kg"].astype(float)
    if struck.isna().any() or striking.isna().any():
        if "scenario_json" not in frame:
            raise InputError("simulations", "missing masses", "the study's mass columns or scenario_json")
        params = load_parameter_set(json.loads(frame["scenario_json"].iloc[0])["params"])
        struck = struck.fillna(float(params["vehicles"]["struck"]["mass_kg"]))
        striking = striking.fillna(float(params["vehicles"]["striking"]["mass_kg"]))
    return striking.to_numpy() / struck.to_numpy()


def bands_at(bands: pd.DataFrame, E_SI_kJ: Sequence[float] | float) -> pd.DataFrame:
    """The risk bands of an uncertainty study at given side impact energies.

    Linear interpolation of every (region, level) band of :func:`risk_bands` at each energy;
    NaN (with ``within_bands`` false) outside the energies the band covers: the bands are never
    extrapolated. Columns: ``region``, ``ais_level``, ``E_SI_kJ``, ``q05`` ... ``q95``,
    ``within_bands``.
    """
    energies = np.atleast_1d(np.asarray(E_SI_kJ, dtype=float))
    quantiles = [c for c in bands.columns if c.startswith("q")]
    out = []
    for (region, level), g in bands.groupby(["region", "ais_level"], sort=True):
        e = g["E_SI_kJ"].to_numpy()
        inside = (energies >= e.min()) & (energies <= e.max())
        for k, energy in enumerate(energies):
            row = {"region": region, "ais_level": int(level), "E_SI_kJ": float(energy)}
            for q in quantiles:
                row[q] = float(np.interp(energy, e, g[q].to_numpy())) if inside[k] else float("nan")
            row["within_bands"] = bool(inside[k])
            out.append(row)
    return pd.DataFrame.from_records(out)


def energy_bands(bands: pd.DataFrame, region: str, level: int, risk: float) -> dict[str, float]:
    """E_SI at which the band quantile curves of (region, level) reach a risk [kJ].

    The median curve gives ``E_SI_q50_kJ``; the 95 % curve reaches the risk first
    (``E_SI_q95_kJ``, the low end) and the 5 % curve last (``E_SI_q05_kJ``, the high end): the
    energies a reconstruction cannot tell apart given the input uncertainty (90 % band). NaN
    where a curve does not reach the risk within the band's energies (never extrapolated).
    """
    g = bands.loc[(bands["region"] == region) & (bands["ais_level"] == int(level))].sort_values(E_SI_kJ)
    if g.empty:
        raise InputError("region, level", (region, level), "a region and level of the uncertainty study's bands")
    e = g[E_SI_kJ].to_numpy()
    out = {}
    for q in ("q05", "q50", "q95"):
        curve = g[q].to_numpy()
        ok = curve.min() <= risk <= curve.max() and np.all(np.diff(curve) >= 0)
        out[f"E_SI_{q}_kJ"] = float(np.interp(risk, curve, e)) if ok else float("nan")
    return out


def sufficiency_test(simulations: pd.DataFrame, fit: Mapping[str, Any]) -> pd.DataFrame:
    """Is E_SI sufficient? Eq. 27 against eq. 27 plus the mass ratio, per region and level.

    Both are fractional-response binomial GLMs on the study's collisions within the fit
    interval. The quasi-likelihood F test: F = (D_0 - D_1) / phi_1 with one degree of freedom,
    D the deviances and phi_1 = Pearson chi^2 / (n - 3) the dispersion of the larger model
    (McCullagh and Nelder 1989, sect. 9.3); p from the F(1, n - 3) distribution. The
    information criterion is the quasi-AIC of both models with the common dispersion phi_1,
    QAIC = D / phi_1 + 2 k (Burnham and Anderson 2002, sect. 2.5; up to a constant shared by both),
    because the plain binomial AIC of fractional responses ignores the dispersion.

    Returns one row per (region, level): ``n``, ``deviance_E_SI``, ``deviance_E_SI_mass_ratio``,
    ``dispersion``, ``F``, ``p_value``, ``QAIC_E_SI``, ``QAIC_E_SI_mass_ratio``, ``c_mass_ratio``
    (the mass-ratio coefficient [-]), its 95 % interval, and ``E_SI_sufficient`` (p >= 0.05).
    """
    import statsmodels.api as sm
    from scipy import stats

    from .columns import STATUS_COLUMN, STATUS_OK

    ok = simulations.loc[simulations[STATUS_COLUMN] == STATUS_OK].copy()
    ok["mass_ratio"] = mass_ratio(ok)
    lo, hi = float(fit["E_SI_min_kJ"]), float(fit["E_SI_max_kJ"])
    ok = ok.loc[(ok[E_SI_kJ] >= lo) & (ok[E_SI_kJ] <= hi)]
    out = []
    for region, level in fitted_targets(fit, ok.columns):
        y = ok[riskfit.risk_column(region, level)].to_numpy(dtype=float)
        x0 = sm.add_constant(ok[[E_SI_kJ]].to_numpy(dtype=float))
        x1 = sm.add_constant(ok[[E_SI_kJ, "mass_ratio"]].to_numpy(dtype=float))
        f0 = sm.GLM(y, x0, family=sm.families.Binomial()).fit()
        f1 = sm.GLM(y, x1, family=sm.families.Binomial()).fit()
        n = len(y)
        phi = float(f1.pearson_chi2 / (n - 3))
        F = float((f0.deviance - f1.deviance) / phi) if phi > 0 else float("inf")
        p = float(stats.f.sf(F, 1, n - 3))
        se = float(f1.bse[2]) * math.sqrt(phi)
        c = float(f1.params[2])
        z = float(stats.norm.ppf(0.975))
        out.append({"region": region, "ais_level": int(level), "n": n,
                    "deviance_E_SI": float(f0.deviance), "deviance_E_SI_mass_ratio": float(f1.deviance),
                    "dispersion": phi, "F": F, "p_value": p,
                    "QAIC_E_SI": float(f0.deviance / phi + 2 * len(f0.params)),
                    "QAIC_E_SI_mass_ratio": float(f1.deviance / phi + 2 * len(f1.params)), "c_mass_ratio": c,
                    "c_mass_ratio_low": c - z * se, "c_mass_ratio_high": c + z * se,
                    "mass_ratio_min": float(ok["mass_ratio"].min()), "mass_ratio_max": float(ok["mass_ratio"].max()),
                    "E_SI_sufficient": bool(p >= 0.05)})
    return pd.DataFrame.from_records(out)


# --------------------------------------------------------------------------------------------
# Files (workflow steps)
# --------------------------------------------------------------------------------------------


def write_design(config: Mapping[str, Any], output: str | Path) -> Path:
    """Write the design table (Parquet, atomically), in row groups of the chunk size, so that a
    chunk job reads its own rows alone (:func:`read_design_chunk`).

    The row groups are written one after the other, each with its own scenario texts made just
    before: the file is :func:`design`'s frame as :func:`sidecrash.atomic.atomic_write_parquet`
    writes it (the same bytes, tested), without holding every text at once (3.46 GB at the
    peak for the default's 60 192 rows when it did)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    size = int(config.get("chunk_size", DEFAULT_UNCERTAINTY["chunk_size"]))
    parts = _DesignParts(config)
    n = len(parts.frame)

    def group(lo: int) -> pa.Table:
        hi = min(lo + size, n)
        frame = parts.frame.iloc[lo:hi].reset_index(drop=True)
        frame.insert(parts.text_position, "scenario_json", _text_column(parts.texts(lo, hi)))
        return pa.Table.from_pandas(frame, preserve_index=False).replace_schema_metadata(None)

    def _write(path: Path) -> None:
        first = group(0)
        with pq.ParquetWriter(path, first.schema, compression="zstd", write_statistics=True) as writer:
            writer.write_table(first, row_group_size=size)
            for lo in range(size, n, size):
                table = group(lo)
                writer.write_table(table if table.schema == first.schema else table.cast(first.schema),
                                   row_group_size=size)

    return atomic_write(output, _write)


def read_design_chunk(design_path: str | Path, chunk: int, chunk_size: int) -> pd.DataFrame:
    """Rows ``chunk * chunk_size ...`` of a design file (by its ``row`` column), read without the
    rest: of a design written by :func:`write_design` only the chunk's row group is
    decompressed (any row-group layout gives the same rows).

    Raises
    ------
    InputError
        A chunk past the design's end.
    """
    import pyarrow.parquet as pq

    lo = int(chunk) * int(chunk_size)
    rows = pd.read_parquet(design_path, filters=[("row", ">=", lo), ("row", "<", lo + int(chunk_size))])
    if rows.empty:
        n = pq.ParquetFile(design_path).metadata.num_rows
        raise InputError("chunk", chunk, f"a chunk of the {n}-row design ({chunk_size} rows each)")
    return rows


def write_design_chunk(design_path: str | Path, chunk: int, chunk_size: int, output: str | Path) -> Path:
    """Simulate one chunk of the design and write its rows (Parquet, atomically)."""
    return atomic_write_parquet(output, _simulate_rows(read_design_chunk(design_path, chunk, chunk_size)))


def gather_runs(design_path: str | Path, chunk_paths: Sequence[str | Path], output: str | Path) -> Path:
    """Join the chunks in design order; every design row must be there exactly once."""
    n = len(pd.read_parquet(design_path, columns=["row"]))
    runs = pd.concat([pd.read_parquet(p) for p in chunk_paths], ignore_index=True).sort_values("row")
    if runs["row"].tolist() != list(range(n)):
        raise InputError("uncertainty chunks", f"{len(runs)} rows", f"the design's {n} rows, each once")
    return atomic_write_parquet(output, runs.reset_index(drop=True))


def write_analysis(runs_path: str | Path, config: Mapping[str, Any], fit: Mapping[str, Any],
                   sensitivity_path: str | Path, fits_path: str | Path, bands_path: str | Path,
                   processes: int = 1) -> None:
    """Write the Sobol table (its analyses on ``processes`` processes), the draws' fits and the
    risk bands (CSV, atomically)."""
    runs = pd.read_parquet(runs_path)
    atomic_write_csv(sensitivity_path, sensitivity_table(runs, config, processes))
    fits = draw_fits(runs, fit)
    atomic_write_csv(fits_path, fits)
    atomic_write_csv(bands_path, risk_bands(fits, span_kJ=(float(fit["E_SI_min_kJ"]), float(fit["E_SI_max_kJ"]))))


def write_sufficiency(simulations_path: str | Path, fit: Mapping[str, Any], output: str | Path) -> Path:
    """Write :func:`sufficiency_test` of the study's simulations (CSV, atomically)."""
    return atomic_write_csv(output, sufficiency_test(pd.read_parquet(simulations_path), fit))
