"""Figures of the standard side tests (:mod:`sidecrash.sidetests`): the model on the published
ranges, and the model's joint risk versus Delta-V beside field data.
"""
from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from ..columns import STATUS_COLUMN, STATUS_OK
from ..errors import InputError
from ..sidetests import load_published
from .style import PERCENT, RISK_UNIT, plt, save_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["plot_side_tests", "plot_field_risk", "field_overlap"]


def plot_side_tests(comparison: pd.DataFrame, path: str | Path | None, dpi: int = 150) -> Path | Figure:
    """Figure: every compared quantity with a published range, model value on that range.

    Each panel is one quantity of one test: the published range as a grey bar (its mean as a
    tick), the model as a dot with the barrier face's sensitivity as an error bar (the values
    with the face half and twice as stiff: a honeycomb's strengths, a stand-in's zone
    coefficients); a hollow dot marks a quantity that depends on a stand-in face.
    """

    rows = comparison.loc[np.isfinite(comparison["published_low"].to_numpy(dtype=float))].reset_index(drop=True)
    if rows.empty:
        raise InputError("side_test_comparison", "no rows", "at least one quantity with a published range")
    fig, axes = plt.subplots(len(rows), 1, figsize=(7.5, 1.15 * len(rows) + 0.9), squeeze=False)
    for ax, (_, r) in zip(axes[:, 0], rows.iterrows()):
        lo, hi = r["published_low"], r["published_high"]
        finite = [x for x in (r["model"], r["model_face_half"], r["model_face_double"], lo) if np.isfinite(x)]
        if not np.isfinite(hi):  # an open end: draw the bar past every value shown
            hi = max(finite) + 0.25 * (max(finite) - min(finite) or abs(max(finite)) or 1.0)
        values = [*finite, hi]
        span = max(values) - min(values)
        pad = 0.15 * span if span > 0 else 1.0
        ax.barh(0, hi - lo, left=lo, height=0.5, color="0.8", label="published range")
        if np.isfinite(r["published_mean"]):
            ax.plot([r["published_mean"]] * 2, [-0.25, 0.25], color="0.3", lw=1.5, label="published mean")
        shown = [x for x in (r["model"], r["model_face_half"], r["model_face_double"]) if np.isfinite(x)]
        err = [[r["model"] - min(shown)], [max(shown) - r["model"]]]  # a variant without a value: no bar end
        face = "none" if r["stand_in_sensitive"] else "C3"
        ax.errorbar(r["model"], 0, xerr=err, fmt="o", color="C3", mfc=face, capsize=4,
                    label="model (bar: barrier face x0.5 / x2)")
        ax.set_xlim(min(values) - pad, max(values) + pad)
        ax.set_yticks([])
        flag = "in range" if r["within_range"] == 1.0 else "out of range"
        sens = ", depends on the stand-in face" if r["stand_in_sensitive"] else ""
        missing = [name for name, x in (("x0.5", r["model_face_half"]), ("x2", r["model_face_double"])) if not np.isfinite(x)]
        if missing and np.isfinite(r["model"]):
            sens += f" (no value with the face {' / '.join(missing)})"
        ax.set_title(f"{r['test']}: {r['quantity']} [{r['unit']}] - {flag}{sens}", fontsize=9, loc="left")
        ax.grid(axis="x", alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="upper right", ncols=3, bbox_to_anchor=(1.0, 1.9))
    fig.suptitle("Standard side tests: model (dot) on the published ranges (grey); hollow dot: depends on the stand-in barrier face",
                 fontsize=9)
    fig.tight_layout()
    return fig if path is None else save_figure(fig, path, dpi)


def field_overlap(delta_v_kmh: np.ndarray, field_from_kmh: float) -> tuple[float, float, bool]:
    """The model's Delta-V span [km/h] and whether it reaches the field data (which begin at
    ``field_from_kmh``): (lowest, highest, overlaps); NaNs and False without model points."""
    dv = np.asarray(delta_v_kmh, dtype=float)
    dv = dv[np.isfinite(dv)]
    if not dv.size:
        return float("nan"), float("nan"), False
    return float(dv.min()), float(dv.max()), bool(dv.max() >= field_from_kmh)


def plot_field_risk(simulations: pd.DataFrame, path: str | Path | None, published: Mapping[str, Any] | None = None,
                    dpi: int = 150) -> Path | Figure:
    """Figure: the model's joint AIS4+ risk versus the struck car's Delta-V, field data beside it.

    The model's points (study grid) and their running median over the Delta-V the grid covers;
    the NASS-CDS MAIS 4+ risks at Delta-V >= 56 km/h as marked intervals (mean +- sd), the IIHS
    test's Delta-V range and the 15 mph mark of the field statistics, all labelled as field data
    (not calibration targets; the field risk counts every body region, the model head and torso).
    The Delta-V beyond the model's points is shaded "no model data"; when the model's points end
    before the field risks begin (:func:`field_overlap`), the figure says so in its title and a
    note: it then cannot compare the two.
    """
    published = load_published() if published is None else published
    field = published["field"]
    ok = simulations.loc[simulations[STATUS_COLUMN] == STATUS_OK]
    dv = ok["delta_v_B_kmh"].to_numpy(dtype=float)
    risk = PERCENT * ok["P_joint_AIS4"].to_numpy(dtype=float)
    order = np.argsort(dv)
    nass = field["nass_cds_mais4"]
    x0 = float(nass["delta_v_min_kmh"])
    dv_lo, dv_hi, overlaps = field_overlap(dv, x0)
    fig, ax = plt.subplots(figsize=(7.5, 4.9))
    ax.scatter(dv, risk, s=12, color="C3", alpha=0.6, label="model, study grid (ES-2re head + torso, eq. 28)")
    if dv.size >= 5:
        k = max(3, dv.size // 10)
        med = pd.Series(risk[order]).rolling(k, center=True, min_periods=k).median().to_numpy()
        ax.plot(dv[order], med, color="C3", lw=2, label="model, running median (within the grid's Delta-V)")
    x_end = max(x0 + 15.0, dv_hi + 5.0 if dv.size else x0 + 15.0)
    for j, (group, v) in enumerate(nass["groups"].items()):
        y, sd = PERCENT * float(v["mean"]), PERCENT * float(v["sd"])
        xs = x0 + 2.0 + 3.0 * j
        ax.errorbar(xs, y, yerr=sd, fmt="s", color=f"C{j}", capsize=4,
                    label=f"field: NASS-CDS MAIS4+, {group}, Delta-V >= {x0:g} km/h")
        ax.annotate("", xy=(x_end, y), xytext=(xs, y), arrowprops={"arrowstyle": "->", "color": f"C{j}", "lw": 0.8})
    lo, hi = field["iihs_severity"]["delta_v_kmh"]
    ax.axvspan(lo, hi, color="0.85", zorder=0, label=f"field: IIHS side-test Delta-V {lo:g}-{hi:g} km/h")
    ax.axvline(field["side_impacts_below_15mph"]["delta_v_kmh"], color="0.4", ls=":", lw=1,
               label="field: 92 % of side impacts below 15 mph (MY 2008-13)")
    if dv.size:
        ax.axvspan(dv_hi, x_end, facecolor="none", edgecolor="0.8", hatch="..", lw=0, zorder=0,
                   label=f"no model data (the grid's Delta-V ends at {dv_hi:.0f} km/h)")
    ax.set_xlim(0, x_end)
    ax.set_ylim(0, PERCENT)
    ax.set_xlabel("struck car's Delta-V [km/h]")
    ax.set_ylabel(f"risk of AIS 4+ [{RISK_UNIT}]")
    title = "Joint AIS4+ risk versus Delta-V: model beside field data (not calibration targets)"
    if not overlaps:
        span = f"{dv_lo:.0f}-{dv_hi:.0f} km/h" if dv.size else "no Delta-V"
        title += f"\nno overlap: the model covers {span}, the field risks begin at {x0:g} km/h"
        ax.text(0.02, 0.40, f"The model's points and the field risks do not overlap in Delta-V:\n"
                f"this figure cannot compare them. A study grid reaching {x0:g} km/h\n"
                f"(higher striking speeds or lighter struck cars) would.", transform=ax.transAxes,
                ha="left", va="center", fontsize=8, color="0.2",
                bbox={"boxstyle": "round", "facecolor": "white", "edgecolor": "0.6"})
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    return fig if path is None else save_figure(fig, path, dpi)
