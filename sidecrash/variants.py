"""Weighting variants of a calibration, fitted and compared by what they give.

Where the calibration's targets conflict (docs/calibration.md), the bundled parameter set is one
weighting among several defensible ones. A *variants file*
(``sidecrash/data/calibration/variants/<spec>.yaml``, schema
``calibration_variants.schema.yaml``) names them as edits of the bundled spec: target weights,
parameter bounds or starts, parameters freed, targets added. :func:`run_variants` writes each
edited spec, fits it (:func:`sidecrash.calibration.calibrate`, deterministic) and compares the
fitted sets on

* every probe metric of the calibration (:func:`sidecrash.calibration.probe_metrics`): the NCAP
  and IIHS side-test kinematics, the paper's example, the restitution, the occupant probes; each
  with whether the base spec's target of that name passes;
* the product's answer: logit risk curves (:func:`sidecrash.analysis.riskfit.fit_coefficients`,
  eq. 27) fitted over a grid of collisions of the set's own cars, read at fixed side impact
  energies inside their data.

So the cost of a trade-off is measured in the quantity the study reports (risk at an energy),
not only in the calibration's residuals. Run by ``tools/calibration_variants.py``.
"""
from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from . import schema
from .calibration import CALIBRATION_DIR, SPEC_SCHEMA, calibrate, load_spec, probe_metrics, write_parameter_set
from .errors import InputError
from .params import load_parameter_set
from .yamlio import read_yaml_file

__all__ = ["VARIANTS_DIR", "load_variants", "variant_spec", "write_variant_spec", "risk_at_energies",
           "compare_parameter_sets", "run_variants", "comparison_markdown", "COMPARED_METRICS"]

#: Folder of the bundled variants files (one per calibration spec).
VARIANTS_DIR = CALIBRATION_DIR / "variants"

#: Schema of a variants file.
VARIANTS_SCHEMA = schema.load_schema("calibration_variants")

#: Probe metrics shown in the Markdown comparison (all of them are in the CSV): issue 20's
#: criteria, the paper's example, the restitution and the occupant at the NCAP test.
COMPARED_METRICS = (
    "ncap_first_peak_g", "ncap_first_peak_cfc60_g", "ncap_t_half_delta_v_ms", "ncap_v50_over_peak",
    "ncap_peak_delta_v_m_s", "ncap_t_separation_ms", "ncap_static_crush_mm", "ncap_t_max_crush_accel_ms",
    "ncap_residual_crush_B4_mm", "ncap_v50_m_s", "ncap_barrier_peak_decel_cfc60_g",
    "ncap_t_barrier_peak_decel_cfc60_ms", "ncap_barrier_delta_v_150ms_m_s", "ncap_yaw_150ms_deg",
    "iihs_b_pillar_to_seat_centreline_cm", "iihs_delta_v_B_kmh", "iihs_max_crush_cm",
    "E_SI_example_kJ", "W_DB_B3_example_kJ", "W_DB_B5_example_kJ", "B3_over_B4_example",
    "restitution_30kmh", "restitution_60kmh", "restitution_drop_30_60kmh",
    "HIC36_ncap", "rib_deflection_ncap_mm", "abdominal_force_ncap_N", "pubic_force_ncap_N", "P_torso_AIS3_75kJ",
)

def load_variants(name_or_path: str | Path = "sedan-2001") -> dict[str, Any]:
    """A variants file by spec name (``VARIANTS_DIR/<name>.yaml``) or path, checked against its
    schema (defaults filled) and for unique names.

    Raises
    ------
    InputError
        A schema violation (named ``<file>: <key>``) or a repeated variant name.
    """
    path = schema.bundled_path(name_or_path, VARIANTS_DIR, "variants", "a calibration-variants file")
    data = read_yaml_file(path, "variants")
    schema.validate(data, VARIANTS_SCHEMA, f"{path.name}:")
    out = {**schema.defaults(VARIANTS_SCHEMA), **data}
    names = [v["name"] for v in out["variants"]]
    for k, name in enumerate(names):
        if name in names[:k]:
            raise InputError(f"{path.name}: variants[{k}].name", name, "a name no earlier variant has")
    out["variants"] = [{"parameters": {}, "targets": {}, **v} for v in out["variants"]]
    out["path"] = path
    return out


def variant_spec(spec_data: Mapping[str, Any], variant: Mapping[str, Any]) -> dict[str, Any]:
    """The spec's data with a variant's edits (the input is not changed).

    Parameters
    ----------
    spec_data : mapping
        A calibration spec as read from its YAML file.
    variant : mapping
        ``parameters``: per parameter name, keys that replace those of its entry
        (``structure_parameters`` or ``occupant_parameters``), or a complete entry added to
        ``structure_parameters``; ``targets``: per target name, keys that replace those of the
        target, or a complete target (without its name) appended. The fitted set is named
        ``<spec output>-<variant name>``.

    Raises
    ------
    InputError
        The edited spec violates the spec schema (e.g. a new parameter without ``initial``),
        named ``variant <name>: <key>``.
    """
    out = copy.deepcopy(dict(spec_data))
    out["output"] = f"{out['output']}-{variant['name']}"
    for name, edit in variant.get("parameters", {}).items():
        stage = next((s for s in ("structure_parameters", "occupant_parameters") if name in out[s]),
                     "structure_parameters")
        out[stage][name] = {**out[stage].get(name, {}), **copy.deepcopy(dict(edit))}
    targets = out["targets"]
    for name, edit in variant.get("targets", {}).items():
        k = next((i for i, t in enumerate(targets) if t["name"] == name), None)
        if k is None:
            targets.append({"name": name, **copy.deepcopy(dict(edit))})
        else:
            targets[k] = {**targets[k], **copy.deepcopy(dict(edit))}
    schema.validate(out, SPEC_SCHEMA, f"variant {variant.get('name', '?')}:")
    return out


def write_variant_spec(spec_name: str | Path, variant: Mapping[str, Any], path: str | Path) -> Path:
    """Write the edited spec of a variant as YAML (atomically); its prior keeps its name, which
    :func:`sidecrash.calibration.load_spec` finds among the bundled priors."""
    from .atomic import atomic_write_text

    spec_path = load_spec(spec_name).path
    data = variant_spec(read_yaml_file(spec_path, "spec"), variant)
    header = (f"# Calibration spec {spec_path.stem} with the edits of variant {variant['name']}: "
              f"{variant['description']}\n# Written by sidecrash.variants (tools/calibration_variants.py); "
              "the bundled spec and the variants file are the sources.\n")
    return atomic_write_text(path, header + yaml.safe_dump(data, sort_keys=False, width=200, allow_unicode=True))


def risk_at_energies(params: Mapping[str, Any], grid: Mapping[str, Sequence[float]],
                     energies_kJ: Sequence[float]) -> list[dict[str, Any]]:
    """Risks of the logit curves fitted over a grid of the parameter set's own collisions.

    Parameters
    ----------
    params : mapping
        Parameter set (its striking car, struck car and dummy).
    grid : mapping
        ``striking_speed_kmh`` [km/h] and ``struck_mass_kg`` [kg]: every combination is simulated.
    energies_kJ : sequence of float
        Side impact energies E_SI [kJ] at which each fitted curve is read; an energy outside the
        E_SI its scenarios span is left out (a curve is not read beyond its data).

    Returns
    -------
    list of dict
        ``metric`` (``P_<region>_AIS<n>_at_<E>kJ``), ``value`` [-] and ``E_SI_data_kJ`` (the span).
    """
    from .analysis.riskfit import fit_coefficients, logit_risk
    from .batch import simulate_many
    from .scenario import Scenario
    from .studyconfig import section_defaults

    cases = [Scenario.default(params=params, **{"striking.speed_kmh": v, "struck.mass_kg": m})
             for v in grid["striking_speed_kmh"] for m in grid["struck_mass_kg"]]
    table = simulate_many(cases, progress=False)
    coefficients = fit_coefficients(table, section_defaults("fit"))  # the study's fit, E_SI 30-350 kJ
    rows = []
    for c in coefficients.to_dict(orient="records"):
        span = f"{c['E_SI_data_min_kJ']:.0f}-{c['E_SI_data_max_kJ']:.0f}"
        for e in energies_kJ:
            if np.isfinite(c["a"]) and c["E_SI_data_min_kJ"] <= e <= c["E_SI_data_max_kJ"]:
                rows.append({"metric": f"P_{c['region']}_AIS{int(c['ais_level'])}_at_{e:g}kJ",
                             "value": float(logit_risk(c["a"], c["b"], e)), "E_SI_data_kJ": span})
    return rows


def compare_parameter_sets(sets: Mapping[str, Mapping[str, Any]], spec_name: str | Path,
                           grid: Mapping[str, Sequence[float]], energies_kJ: Sequence[float]) -> pd.DataFrame:
    """The long comparison table of parameter sets: one row per set and quantity.

    Columns ``variant``, ``metric``, ``value``, ``target`` (the base spec's expected value or
    range of that metric, empty if none), ``passed`` (against it, NaN if none) and
    ``E_SI_data_kJ`` (for a risk: the E_SI span of its fit). The probe metrics come from
    :func:`sidecrash.calibration.probe_metrics` with the base spec, the risks from
    :func:`risk_at_energies`.
    """
    spec = load_spec(spec_name)
    targets = {t.name: t for t in spec.targets}
    rows = []
    for name, params in sets.items():
        metrics = probe_metrics(params, spec)
        for metric in sorted(metrics):
            t = targets.get(metric)
            value = float(metrics[metric])
            rows.append({"variant": name, "metric": metric, "value": value,
                         "target": t.expected_text if t else "", "passed": float(t.passed(value)) if t else np.nan,
                         "E_SI_data_kJ": ""})
        for r in risk_at_energies(params, grid, energies_kJ):
            rows.append({"variant": name, "target": "", "passed": np.nan, **r})
    return pd.DataFrame(rows, columns=["variant", "metric", "value", "target", "passed", "E_SI_data_kJ"])


def comparison_markdown(table: pd.DataFrame, metrics: Sequence[str] = COMPARED_METRICS) -> str:
    """Markdown of the comparison: the chosen probe metrics and every risk, one column per
    variant (a value that misses its target is marked with an asterisk), and per variant the
    count of the base spec's targets it meets."""
    variants = list(dict.fromkeys(table["variant"]))
    risks = sorted(m for m in set(table["metric"]) if m.startswith("P_") and "_at_" in m)
    wanted = [m for m in metrics if m in set(table["metric"])] + risks
    cell = {(r.variant, r.metric): r for r in table.itertuples(index=False)}
    lines = ["| quantity | target | " + " | ".join(variants) + " |", "|---|---|" + "---|" * len(variants)]
    for metric in wanted:
        first = cell.get((variants[0], metric))
        values = []
        for v in variants:
            r = cell.get((v, metric))
            if r is None or not np.isfinite(r.value):
                values.append("-")
            else:
                values.append(f"{r.value:.3g}" + ("*" if r.passed == 0.0 else ""))
        lines.append(f"| {metric} | {first.target if first is not None else ''} | " + " | ".join(values) + " |")
    met = table[table["passed"].notna()].groupby("variant", sort=False)["passed"]
    lines.append("| targets of the base spec met | | " + " | ".join(
        f"{int(met.get_group(v).sum())} of {met.get_group(v).size}" for v in variants) + " |")
    return "\n".join(lines) + "\n"


def run_variants(name_or_path: str | Path, out_dir: str | Path, only: Sequence[str] | None = None) -> pd.DataFrame:
    """Fit and compare the variants of a variants file.

    Writes, in ``out_dir``: ``spec-<variant>.yaml`` (the edited spec), ``<variant>.yaml`` (its
    fitted parameter set), ``comparison.csv`` (:func:`compare_parameter_sets`) and
    ``comparison.md`` (:func:`comparison_markdown`), each atomically. ``only`` restricts the
    run to the named variants (an unknown name is an :class:`InputError`). Every chosen
    variant's edits are checked first: a bad one is an :class:`InputError` before anything is
    written.
    """
    from .atomic import atomic_write_csv, atomic_write_text

    data = load_variants(name_or_path)
    chosen = data["variants"]
    if only:
        known = [v["name"] for v in chosen]
        for name in only:
            if name not in known:
                raise InputError("variants", name, "one of: " + ", ".join(known))
        chosen = [v for v in chosen if v["name"] in only]
    # Every variant's edits are checked before the first fit, so that a bad one further down
    # the file stops the run before anything is written.
    spec_data = read_yaml_file(load_spec(data["spec"]).path, "spec")
    for variant in chosen:
        variant_spec(spec_data, variant)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    sets = {}
    for variant in chosen:
        spec_path = write_variant_spec(data["spec"], variant, out / f"spec-{variant['name']}.yaml")
        spec = load_spec(spec_path)
        result = calibrate(spec)
        write_parameter_set(result, spec, out / f"{variant['name']}.yaml")
        sets[variant["name"]] = load_parameter_set(out / f"{variant['name']}.yaml")
    table = compare_parameter_sets(sets, data["spec"], data["grid"], data["energies_kJ"])
    atomic_write_csv(out / "comparison.csv", table)
    atomic_write_text(out / "comparison.md", comparison_markdown(table))
    return table
