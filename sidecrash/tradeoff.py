"""Where calibration targets conflict: a grid of fitted parameters scored on a spec's targets.

A fit (:func:`sidecrash.calibration.calibrate`) returns one point, the least weighted squares
from its start. When two targets cannot hold together, that point says which one gave, not
how far apart they are. A scan varies some of the spec's fitted parameters on a grid around
the parameter set, keeps every other value as the set has it, and scores each point on every
target of the chosen stages with the spec's own definitions
(:func:`sidecrash.calibration.probe_metrics`, :meth:`sidecrash.calibration.Target.passed`). The
table then shows the frontier between two targets: the best one reaches while the other holds.

``tools/tradeoff_scan.py`` runs the scan of the side's spring-back (docs/calibration.md,
"The derived time of maximum crush against the peak Delta-V").
"""
from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from .errors import InputError

__all__ = ["frontier", "parameter_scan", "scan_markdown"]

#: Column of a scan row: which point it is ("parameter set": the set as it is; "grid").
POINT_COLUMN = "point"
#: Columns of a scan row: targets met and targets scored among the chosen stages.
MET_COLUMN, COUNTED_COLUMN = "targets_met", "targets_counted"
#: Suffix of a target's pass column.
PASSED_SUFFIX = "_passed"


def _checked_axes(axes: Mapping[str, Sequence[float]], spec) -> dict[str, list[float]]:
    """The axes as lists of floats, each a fitted parameter of ``spec`` with values inside its
    bounds; anything else is one :class:`InputError` naming the axis."""
    parameters = {p.name: p for p in [*spec.structure, *spec.occupant]}
    if not isinstance(axes, Mapping) or not axes:
        raise InputError("axes", axes, "a mapping of at least one spec parameter to a list of values")
    out: dict[str, list[float]] = {}
    for name, values in axes.items():
        if name not in parameters:
            raise InputError(f"axes.{name}", name, "a parameter of the spec: " + ", ".join(sorted(parameters)))
        par = parameters[name]
        if isinstance(values, (str, bytes)) or not isinstance(values, Sequence) or not values:
            raise InputError(f"axes.{name}", values, "a non-empty list of numbers")
        for v in values:
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) \
                    or not par.lower <= v <= par.upper:
                raise InputError(f"axes.{name}", v, f"numbers within the spec's bounds [{par.lower:g}, {par.upper:g}]")
        out[name] = [float(v) for v in values]
    return out


def _current(params: Mapping[str, Any], name: str) -> float:
    """The value a parameter set holds for a spec parameter that sits on one car field
    (:data:`sidecrash.calibration.CAR_VALUES`), else NaN."""
    from .calibration import CAR_VALUES

    if name not in CAR_VALUES:
        return float("nan")
    car, field_name = CAR_VALUES[name]
    value = params["vehicles"][car].get(field_name)
    return float(value) if value is not None else float("nan")


def parameter_scan(axes: Mapping[str, Sequence[float]], params: str | Path | Mapping[str, Any] = "sedan-2001",
                   spec: Any = "sedan-2001", stages: Sequence[str] = ("structure",)) -> pd.DataFrame:
    """Score a grid of fitted parameters on a calibration spec's targets.

    Parameters
    ----------
    axes : mapping
        Spec parameter -> values (within the parameter's bounds); the grid is their product,
        in the mapping's order.
    params : str, path or mapping
        The parameter set the grid varies (every other value stays as it is there).
    spec : CalibrationSpec, str or path
        The spec whose parameters and targets are used.
    stages : sequence of str
        Which targets are scored (the spec's ``stage`` of a target: structure, occupant, check).

    Returns
    -------
    DataFrame
        One row per point: :data:`POINT_COLUMN` ("parameter set" for the set itself, first,
        then "grid"), one column per axis, each scored target's achieved value (its name) and
        ``<name>_passed``, :data:`MET_COLUMN` and :data:`COUNTED_COLUMN`.
    """
    from .calibration import CalibrationSpec, achieved_value, apply_parameters, load_spec, probe_metrics
    from .params import load_parameter_set

    if not isinstance(spec, CalibrationSpec):
        spec = load_spec(spec)
    grid = _checked_axes(axes, spec)
    base = load_parameter_set(params)
    targets = [t for t in spec.targets if t.stage in stages]
    points = [("parameter set", {name: _current(base, name) for name in grid}, base)]
    for values in itertools.product(*grid.values()):
        chosen = dict(zip(grid, values))
        points.append(("grid", chosen, apply_parameters(base, spec, chosen)))
    rows = []
    for label, chosen, candidate in points:
        metrics = probe_metrics(candidate, spec, stages=tuple(stages))
        row: dict[str, Any] = {POINT_COLUMN: label, **chosen}
        met = 0
        for t in targets:
            achieved = float(achieved_value(metrics, t))
            passed = t.passed(achieved)
            row[t.name] = achieved
            row[t.name + PASSED_SUFFIX] = passed
            met += passed
        row[MET_COLUMN], row[COUNTED_COLUMN] = met, len(targets)
        rows.append(row)
    return pd.DataFrame(rows)


def frontier(scan: pd.DataFrame, objective: str, constraint: str, maximise: bool = True) -> dict[str, Any]:
    """The frontier of two targets in a scan: the best ``objective`` among the points where
    ``constraint`` passes, and whether any point passes both.

    Returns
    -------
    dict
        ``best`` (the objective's best value where the constraint holds, NaN if it never does),
        ``best_row`` (that row's index, or None), ``both`` (points passing both targets) and
        ``points`` (points scored).
    """
    for name in (objective, constraint):
        if name not in scan or name + PASSED_SUFFIX not in scan:
            raise InputError("target", name, "a target scored in the scan")
    held = scan[scan[constraint + PASSED_SUFFIX].astype(bool) & scan[objective].notna()]
    if held.empty:
        best, best_row = float("nan"), None
    else:
        best_row = held[objective].idxmax() if maximise else held[objective].idxmin()
        best = float(held.loc[best_row, objective])
    both = int((scan[objective + PASSED_SUFFIX].astype(bool) & scan[constraint + PASSED_SUFFIX].astype(bool)).sum())
    return {"best": best, "best_row": best_row, "both": both, "points": len(scan)}


def scan_markdown(scan: pd.DataFrame, columns: Sequence[str], digits: int = 3) -> str:
    """A scan as a markdown table of its point, axis and chosen target columns, a failed
    target's value marked with ``*``, and the targets met."""
    header = [POINT_COLUMN, *columns, MET_COLUMN]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for _, row in scan.iterrows():
        cells = [str(row[POINT_COLUMN])]
        for c in columns:
            value = row[c]
            text = f"{value:.{digits}g}" if isinstance(value, float) and math.isfinite(value) else str(value)
            if c + PASSED_SUFFIX in scan and not bool(row[c + PASSED_SUFFIX]):
                text += "*"
            cells.append(text)
        cells.append(f"{row[MET_COLUMN]} of {row[COUNTED_COLUMN]}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
