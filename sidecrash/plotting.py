"""Figures of the study and of the example collision (matplotlib, Agg backend, PNG).

Study figures (from ``results/simulations.parquet`` and the fitted coefficients):

* :func:`fig17a_energy_shares` - energy balance at t_END as % of E_SI versus E_SI: E_KB*,
  W_DB, W_DA and the dissipated work W_TAB + W_FA + W_FB (inter-body friction and tyres; the
  numerical remainder E_R is not included).
* :func:`fig17b_zone_shares` - the work of each struck-car zone W_DB_Bs as % of E_SI versus E_SI.
* :func:`fig_risk` - per-scenario risks (points coloured by the mass ratio) and the fitted
  eq.-27 curves over their data span, one panel per AIS level (Fig. 18 torso, Fig. 19 head); with the configured crash tests (dark squares) and
  their own eq.-27 fit (dark dashed), and the literature values the paper cites (refs. [22] and
  [28]) as reference marks of their own (blue stars and hatched boxes, labelled "not a
  measurement").

Example-collision figures (from its time histories and summary, see
:func:`sidecrash.study.write_example`): :func:`fig12b_energy_time`,
:func:`fig13a_summed_deformation` (decrease of the CG distance, as the paper),
:func:`fig13b_crush_contour` (the side's crush along the car at several instants),
:func:`fig14_occupant`, :func:`fig15_zone_depth_force`, :func:`fig16_zone_work` and
:func:`fig_top_view` (both cars and their zones at first contact and at t_END). A zone's crush
is shown only where the striking car has covered at least :data:`MIN_COVERED_FRACTION` of the
zone's width (:func:`zone_coverage`, :func:`defined_crush_m`).

Study figures colour their points by the mass ratio m_A/m_B (colour bar). Fitted curves are
drawn only over the E_SI their data span; beyond, a shaded "no model data" band and no line.

Every function returns a :class:`matplotlib.figure.Figure`; :func:`save_figure` writes it
atomically.
"""
from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import shapely  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Polygon as PolygonPatch  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from . import riskfit  # noqa: E402
from .atomic import atomic_write  # noqa: E402
from .columns import ok_rows  # noqa: E402
from .units import M_PER_MM  # noqa: E402
from .errors import InputError  # noqa: E402
from .scenario import Scenario  # noqa: E402

__all__ = [
    "STUDY_FIGURES",
    "EXAMPLE_FIGURES",
    "DEFAULT_PLOTS",
    "save_figure",
    "energy_shares",
    "fig17a_energy_shares",
    "fig17b_zone_shares",
    "fig_risk",
    "fig12b_energy_time",
    "fig13a_summed_deformation",
    "fig13b_crush_contour",
    "zone_coverage",
    "defined_crush_m",
    "summed_deformation_m",
    "fig14_occupant",
    "fig15_zone_depth_force",
    "fig16_zone_work",
    "fig_top_view",
    "plot_study",
    "plot_example",
]

#: Seconds per millisecond [s/ms] (time axes are in ms).
S_PER_MS = 1.0e-3

#: Newtons per kilonewton [N/kN] (force axes are in kN).
N_PER_KN = 1.0e3

#: Percent per unit fraction [%].
PERCENT = 100.0

#: Default resolution of the PNG files [dots per inch].
DEFAULT_DPI = 150

#: Figure sizes [inch]: one panel, two panels side by side, three panels side by side.
SIZE_ONE, SIZE_TWO, SIZE_THREE = (7.0, 4.6), (11.0, 4.4), (14.0, 4.4)

#: Figure size of the energy-share plots (room for the legend) [inch].
SIZE_SHARES = (8.0, 5.6)

#: Figure size of the top view (two equal-aspect panels) [inch].
SIZE_TOP_VIEW = (9.0, 6.0)

#: Points of a fitted risk curve [-].
CURVE_POINTS = 200

#: Marker size of scatter points [pt^2] and line width of curves [pt].
MARKER_SIZE, LINE_WIDTH = 28.0, 1.8

#: Thin lines (reference lines, zone edges) [pt].
THIN_LINE_WIDTH = 0.7

#: Size of the CG crosses in the top view [pt].
CG_MARKER = 10.0

#: Opacity of the grid lines and of the zone fills [-].
GRID_ALPHA, ZONE_ALPHA = 0.3, 0.45

#: Offset of the t_END label from the top of its line [points].
T_END_LABEL_OFFSET = (3, -12)

#: Colours of the risk figures: model points and curve, crash tests, cited reference marks.
MODEL_COLOUR, MODEL_CURVE_COLOUR, EXPERIMENT_COLOUR, REFERENCE_COLOUR = "tab:red", "darkred", "0.1", "tab:blue"

#: Marker and size [pt^2] of a cited literature reference point (distinct from every data point).
REFERENCE_MARKER, REFERENCE_MARKER_SIZE = "*", 160.0

#: Height of the risk figures (room for the legends below the panels) [inch].
RISK_FIGURE_HEIGHT = 7.0

#: Offset of the "[n]" citation next to a reference mark [points].
REFERENCE_LABEL_OFFSET = (4, 3)

#: Colours in the qualitative colour map used for the struck car's zones.
ZONE_COLOURS = 10

#: Margin around the cars in the top view [m].
TOP_VIEW_MARGIN_M = 0.5

#: Zone work below this share of the total is not plotted in the example figures [-].
ZONE_MIN_SHARE = 1.0e-6

#: A zone's crush c_Bs is shown only where the striking car's outline has covered at least this
#: fraction of the zone's width b_s (largest covered width up to that instant): c_Bs = p / w is
#: the mean depth over the covered width w, and over a thin sliver of a wide zone (the front
#: wing's edge) it is no measure of the zone's crush [-].
MIN_COVERED_FRACTION = 0.5

#: Colour map of the striking-car mass in the study figures and of the crush in the animation.
MASS_CMAP, CRUSH_CMAP = "viridis", "inferno_r"

#: Fill and label of the E_SI ranges without model data in the risk figures.
NO_DATA_COLOUR, NO_DATA_ALPHA, NO_DATA_LABEL = "0.6", 0.25, "no model data (no fitted curve)"

#: Instants of the side crush contour (Fig. 13b) as fractions of t_END, then t_END and the end.
CONTOUR_FRACTIONS = (0.25, 0.5, 0.75)

#: E_SI of the paper's crossover statement for Fig. 17a [kJ].
CROSSOVER_kJ = 90.0

#: Line styles cycled over zones so that coinciding curves stay visible.
ZONE_LINESTYLES = ("-", "--", "-.", ":")

_ZONE_WORK_RE = re.compile(r"^W_DB_(B\d+)_kJ$")

#: Defaults of the ``plots`` configuration section (the same as the workflow schema's).
DEFAULT_PLOTS: dict[str, Any] = {"dpi": DEFAULT_DPI, "reference_points": "literature_reference_points"}

#: Names of the study figures (output keys of :func:`plot_study`).
STUDY_FIGURES = ("fig17a_energy_shares", "fig17b_zone_shares", "fig18_torso_risk", "fig19_head_risk")

#: Names of the example-collision figures (output keys of :func:`plot_example`).
EXAMPLE_FIGURES = ("fig12b_energy_time", "fig13a_summed_deformation", "fig13b_crush_contour", "fig14_occupant",
                   "fig15_zone_depth_force", "fig16_zone_work", "fig_top_view")


def save_figure(fig: Figure, path: str | Path, dpi: int = DEFAULT_DPI) -> Path:
    """Write a figure as PNG atomically and close it.

    Parameters
    ----------
    fig : Figure
    path : str or Path
        Destination ``.png`` file.
    dpi : int
        Resolution [dots per inch].
    """
    try:
        return atomic_write(path, lambda p: fig.savefig(p, format="png", dpi=dpi, metadata={"Software": None}))
    finally:
        plt.close(fig)


def _ok(simulations: pd.DataFrame) -> pd.DataFrame:
    rows = ok_rows(simulations)
    if rows.empty:
        raise InputError("simulations", "no successful scenario", "at least one row with status ok")
    return rows.sort_values("E_SI_kJ", kind="stable")


def _zones_of(frame: pd.DataFrame) -> list[str]:
    """Struck-car zone names B1, B2, ... present as ``W_DB_<zone>_kJ`` columns, in order."""
    zones = [m.group(1) for c in frame.columns if (m := _ZONE_WORK_RE.match(c))]
    return sorted(zones, key=lambda z: int(z[1:]))


def _style(ax, xlabel: str, ylabel: str, title: str | None = None) -> None:
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=GRID_ALPHA)


# --------------------------------------------------------------------------------------------
# Study figures
# --------------------------------------------------------------------------------------------


def energy_shares(simulations: pd.DataFrame) -> pd.DataFrame:
    """Energy-balance components at t_END as % of E_SI, per successful scenario.

    Returns
    -------
    pandas.DataFrame
        ``E_SI_kJ`` [kJ] and the shares [%] ``E_KB_star``, ``W_DB``, ``W_DA`` and
        ``dissipated`` (= W_TAB + W_FA + W_FB), sorted by E_SI.
    """
    rows = _ok(simulations)
    e_si = rows["E_SI_kJ"].to_numpy(dtype=float)
    e_kb = (rows["E_KB_END_kJ"] - rows["E_KB0_kJ"]).to_numpy(dtype=float)
    dissipated = (rows["W_TAB_kJ"] + rows["W_FA_kJ"] + rows["W_FB_kJ"]).to_numpy(dtype=float)
    return pd.DataFrame({
        "E_SI_kJ": e_si,
        "E_KB_star": PERCENT * e_kb / e_si,
        "W_DB": PERCENT * rows["W_DB_kJ"].to_numpy(dtype=float) / e_si,
        "W_DA": PERCENT * rows["W_DA_kJ"].to_numpy(dtype=float) / e_si,
        "dissipated": PERCENT * dissipated / e_si,
    })


def _striking_mass(simulations: pd.DataFrame) -> np.ndarray:
    """Mass ratio m_A / m_B [-] of the successful rows in E_SI order, the colour of the study's
    points: it sets the share of E_KB* at equal E_SI whichever car's mass the grid varies (NaN
    when the masses are not recorded; a null mass is the parameter set's)."""
    from .uncertainty import mass_ratio

    rows = _ok(simulations)
    if "striking_mass_kg" not in rows or "struck_mass_kg" not in rows:
        return np.full(len(rows), np.nan)
    return mass_ratio(rows)


def _mass_norm(mass: np.ndarray):
    """Colour normalisation of the mass ratio (a 0.01 span for a single ratio)."""
    from matplotlib.colors import Normalize

    finite = mass[np.isfinite(mass)]
    lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
    return Normalize(lo - 0.005, hi + 0.005) if hi <= lo else Normalize(lo, hi)


def _mass_colorbar(fig, axes, norm) -> None:
    from matplotlib.cm import ScalarMappable

    bar = fig.colorbar(ScalarMappable(norm=norm, cmap=MASS_CMAP), ax=axes, shrink=0.9, pad=0.02)
    bar.set_label(MASS_RATIO_LABEL)


#: Colour-bar label of the study's points.
MASS_RATIO_LABEL = "mass ratio $m_A/m_B$ [-]"


def fig17a_energy_shares(simulations: pd.DataFrame) -> Figure:
    """Fig. 17a: energy-balance components at t_END as % of E_SI versus E_SI.

    One panel per component (E_KB*, W_DB, W_DA, dissipated work), points coloured by the
    mass ratio m_A/m_B (colour bar); the title counts the scenarios below and above the
    paper's 90 kJ crossover where E_KB* > W_DB, so a contradiction of the paper is visible.
    """
    shares = energy_shares(simulations)
    mass = _striking_mass(simulations)
    norm = _mass_norm(mass)
    labels = {
        "E_KB_star": "$E_{KB}^*$ kinetic energy gained by car B",
        "W_DB": "$W_{DB}$ deformation work, car B side",
        "W_DA": "$W_{DA}$ deformation work, car A front",
        "dissipated": "$W_{TAB}+W_{FA}+W_{FB}$ friction between cars, tyres",
    }
    fig, axes = plt.subplots(2, 2, figsize=(10.0, 7.4), layout="constrained", sharex=True)
    e_si = shares["E_SI_kJ"].to_numpy()
    for ax, (column, label) in zip(axes.flat, labels.items()):
        ax.scatter(e_si, shares[column], s=MARKER_SIZE, c=mass, cmap=MASS_CMAP, norm=norm, edgecolors="0.2",
                   linewidths=0.3)
        ax.axhline(PERCENT / 2, color="0.5", lw=THIN_LINE_WIDTH, ls=":")
        if column in ("E_KB_star", "W_DB"):
            ax.axvline(CROSSOVER_kJ, color="tab:red", lw=THIN_LINE_WIDTH, ls="--")
            ax.annotate("paper: crossover at 90 kJ", (CROSSOVER_kJ, 0.02), xycoords=("data", "axes fraction"),
                        xytext=(3, 0), textcoords="offset points", fontsize="small", color="tab:red")
        _style(ax, "side impact energy $E_{SI}$ [kJ]", "share of $E_{SI}$ [%]", label)
        ax.title.set_fontsize("medium")
        ax.set_ylim(bottom=0)
    _mass_colorbar(fig, axes, norm)
    kb, db = shares["E_KB_star"].to_numpy(), shares["W_DB"].to_numpy()
    below, above = e_si < CROSSOVER_kJ, e_si > CROSSOVER_kJ
    verdict = (f"E_KB* > W_DB in {int((kb > db)[below].sum())} of {int(below.sum())} scenarios below 90 kJ "
               f"(paper: all); W_DB > E_KB* in {int((db > kb)[above].sum())} of {int(above.sum())} above")
    fig.suptitle(f"Energy balance at $t_{{END}}$ (Fig. 17a)\n{verdict}", fontsize="medium")
    return fig


def fig17b_zone_shares(simulations: pd.DataFrame) -> Figure:
    """Fig. 17b: deformation work of each struck-car zone W_DB_Bs as % of E_SI versus E_SI.

    One panel per zone with work (the others are named in the title), points coloured by the
    mass ratio m_A/m_B, common axes.
    """
    rows = _ok(simulations)
    e_si = rows["E_SI_kJ"].to_numpy(dtype=float)
    mass = _striking_mass(simulations)
    norm = _mass_norm(mass)
    zones = _zones_of(rows)
    shares = {z: PERCENT * rows[f"W_DB_{z}_kJ"].to_numpy(dtype=float) / e_si for z in zones}
    active = [z for z in zones if np.nanmax(shares[z]) > PERCENT * ZONE_MIN_SHARE] or zones
    idle = [z for z in zones if z not in active]
    ncol = min(4, len(active))
    nrow = int(np.ceil(len(active) / ncol))
    # Same axes limits everywhere, tick labels on every panel (a panel may have none below it).
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.2 * ncol + 1.4, 2.9 * nrow + 0.8), layout="constrained",
                             squeeze=False)
    span = float(np.ptp(e_si)) or 1.0
    top = max(float(np.nanmax(shares[z])) for z in active)
    for ax, zone in zip(axes.flat, active):
        ax.scatter(e_si, shares[zone], s=MARKER_SIZE * 0.8, c=mass, cmap=MASS_CMAP, norm=norm, edgecolors="0.2",
                   linewidths=0.3)
        _style(ax, "$E_{SI}$ [kJ]", "$W_{DB,s}$ / $E_{SI}$ [%]", f"zone {zone}")
        ax.set_ylim(0, 1.05 * top)
        ax.set_xlim(float(e_si.min()) - 0.05 * span, float(e_si.max()) + 0.05 * span)
    for ax in list(axes.flat)[len(active):]:
        ax.set_visible(False)
    _mass_colorbar(fig, axes, norm)
    title = "Deformation work per side zone at $t_{END}$ (Fig. 17b)"
    if idle:
        title += f"\nzones with no work in any scenario (not shown): {', '.join(idle)}"
    fig.suptitle(title, fontsize="medium")
    return fig


def _risk_rows(frame: pd.DataFrame | None, column: str) -> tuple[np.ndarray, np.ndarray]:
    """E_SI [kJ] and risk [-] of the successful rows with both finite (crash tests)."""
    if frame is None or frame.empty or column not in frame.columns:
        return np.array([]), np.array([])
    rows = ok_rows(frame)
    e_si, risk = rows["E_SI_kJ"].to_numpy(dtype=float), rows[column].to_numpy(dtype=float)
    keep = np.isfinite(e_si) & np.isfinite(risk)
    return e_si[keep], risk[keep]


def _coefficient_row(coefficients: pd.DataFrame | None, region: str, level: int):
    if coefficients is None or coefficients.empty:
        return None
    match = coefficients.loc[(coefficients["region"] == region) & (coefficients["ais_level"].astype(int) == int(level))]
    return None if match.empty else match.iloc[0]


def _draw_experiments(ax, experiments: pd.DataFrame | None, coefficients: pd.DataFrame | None,
                      region: str, level: int, lo: float, hi: float) -> None:
    """Crash tests (dark squares, hollow outside the fit interval) and their fitted curve (dashed)."""
    e_si, risk = _risk_rows(experiments, riskfit.risk_column(region, level))
    row = _coefficient_row(coefficients, region, level)
    fitted = row is not None and len(riskfit.fitted_rows(pd.DataFrame([row]))) == 1
    if e_si.size:
        label = f"crash tests (n = {e_si.size})"
        if row is not None and not fitted:
            label += f", no eq.-27 fit: {str(row.get('status', 'not fitted')).replace('_', ' ')}"
        inside = (e_si >= lo) & (e_si <= hi)
        ax.scatter(e_si[inside], PERCENT * risk[inside], s=MARKER_SIZE, marker="s", color=EXPERIMENT_COLOUR, label=label)
        if (~inside).any():
            ax.scatter(e_si[~inside], PERCENT * risk[~inside], s=MARKER_SIZE, marker="s", facecolors="none",
                       edgecolors=EXPERIMENT_COLOUR, label="crash tests outside fit interval" if inside.any() else label)
    if fitted:
        e_lo = max(lo, float(e_si.min())) if e_si.size else lo
        e_hi = min(hi, float(e_si.max())) if e_si.size else hi
        curve_e = np.linspace(e_lo, e_hi, CURVE_POINTS)
        ax.plot(curve_e, PERCENT * riskfit.logit_risk(row["a"], row["b"], curve_e), color=EXPERIMENT_COLOUR, lw=LINE_WIDTH,
                ls="--", label=f"crash tests, eq. 27: a = {row['a']:.3g}, b = {row['b']:.3g} 1/kJ (n = {int(row['n'])})")


def _draw_marks(ax, marks: pd.DataFrame | None, coefficients: pd.DataFrame, region: str, level: int,
                curve_e: np.ndarray) -> None:
    """Cited literature reference marks (hollow blue stars / hatched boxes, legend from the data)."""
    if marks is None or marks.empty:
        return
    rows = marks.loc[(marks["panel_region"] == region) & (marks["ais_level"].astype(int) == int(level))]
    joint_drawn = False
    for mark in rows.to_dict(orient="records"):
        e_lo, e_hi = float(mark["E_SI_low_kJ"]), float(mark["E_SI_high_kJ"])
        r_lo, r_hi = PERCENT * float(mark["risk_low"]), PERCENT * float(mark["risk_high"])
        label = str(mark["label"])
        if mark["quantity"] != region:
            label += f" [{mark['quantity']} risk]"
        if mark["mark"] == "interval" and (e_hi > e_lo or r_hi > r_lo):
            ax.add_patch(Rectangle((e_lo, r_lo), e_hi - e_lo, r_hi - r_lo, facecolor="none", edgecolor=REFERENCE_COLOUR,
                                   hatch="////", lw=THIN_LINE_WIDTH * 1.5, label=label))
            anchor = (e_hi, r_hi)
        else:
            ax.scatter([0.5 * (e_lo + e_hi)], [0.5 * (r_lo + r_hi)], s=REFERENCE_MARKER_SIZE, marker=REFERENCE_MARKER,
                       facecolors="none", edgecolors=REFERENCE_COLOUR, linewidths=LINE_WIDTH * 0.7, label=label, zorder=5)
            anchor = (0.5 * (e_lo + e_hi), 0.5 * (r_lo + r_hi))
        ax.annotate(f"[{int(mark['reference'])}]", anchor, xytext=REFERENCE_LABEL_OFFSET, textcoords="offset points",
                    fontsize="x-small", color=REFERENCE_COLOUR)
        if mark["quantity"] == "joint" and not joint_drawn:
            head, torso = _coefficient_row(coefficients, "head", level), _coefficient_row(coefficients, "torso", level)
            if head is not None and torso is not None:
                joint = 1.0 - (1.0 - riskfit.logit_risk(head["a"], head["b"], curve_e)) * (
                    1.0 - riskfit.logit_risk(torso["a"], torso["b"], curve_e))
                ax.plot(curve_e, PERCENT * joint, color=MODEL_CURVE_COLOUR, lw=LINE_WIDTH / 2, ls="-.",
                        label=f"model, joint AIS{level}+ (eq. 28 of the head and torso curves)")
                joint_drawn = True


def fig_risk(simulations: pd.DataFrame, coefficients: pd.DataFrame, region: str,
             levels: Sequence[int] | None = None, figure_number: str = "",
             experiments: pd.DataFrame | None = None, experiment_coefficients: pd.DataFrame | None = None,
             marks: pd.DataFrame | None = None) -> Figure:
    """Risk versus E_SI: model scenarios, crash tests, cited reference marks, eq.-27 curves.

    Parameters
    ----------
    simulations : pandas.DataFrame
        The study table.
    coefficients : pandas.DataFrame
        The fitted coefficients (:func:`sidecrash.riskfit.fit_coefficients`).
    region : str
        ``head`` or ``torso``.
    levels : sequence of int, optional
        AIS levels (default: every level fitted for the region), one panel each.
    figure_number : str
        Paper figure number for the title (``"18"``).
    experiments : pandas.DataFrame, optional
        Crash tests (:func:`sidecrash.crashtest.experiments_table`): dark squares.
    experiment_coefficients : pandas.DataFrame, optional
        Their eq.-27 fit (:func:`sidecrash.riskfit.fit_coefficients_experiments`): a dark
        dashed curve where fitted; the legend says why not otherwise.
    marks : pandas.DataFrame, optional
        Cited literature reference marks (:func:`sidecrash.literature.place_reference_points`):
        hollow blue stars (a single E_SI and risk) or hatched blue boxes (ranges), with the
        data file's legend text, which says they are not measurements; a joint-risk mark comes
        with the model's joint curve of eq. 28 for comparison.

    Notes
    -----
    Model points are coloured by the mass ratio m_A/m_B (colour bar; hollow grey: outside the
    fit window); the model's curve (dark red) is drawn only over the E_SI its fitted scenarios
    span, and the E_SI ranges beyond are shaded "no model data" with no line in them. The
    legend, common to the panels, sits below them.
    """
    rows = _ok(simulations)
    fitted = coefficients.loc[coefficients["region"] == region]
    if levels is None:
        levels = sorted(fitted["ais_level"].astype(int))
    if not levels:
        raise InputError("region", region, "a region with fitted coefficients")
    width = (SIZE_ONE if len(levels) == 1 else (SIZE_TWO if len(levels) == 2 else SIZE_THREE))[0]
    fig, axes = plt.subplots(1, len(levels), figsize=(width + 1.0, RISK_FIGURE_HEIGHT), layout="constrained",
                             squeeze=False, sharey=True)
    e_si = rows["E_SI_kJ"].to_numpy(dtype=float)
    mass = _striking_mass(simulations)
    norm = _mass_norm(mass)
    x_right = float(np.nanmax(e_si))
    if marks is not None and not marks.empty:
        x_right = max(x_right, float(marks["E_SI_high_kJ"].max()))
    e_exp, _ = _risk_rows(experiments, riskfit.risk_column(region, levels[0]))
    if e_exp.size:
        x_right = max(x_right, float(e_exp.max()))
    x_right *= 1.15
    for ax, level in zip(axes[0], levels):
        row = fitted.loc[fitted["ais_level"] == level].iloc[0]
        lo, hi = float(row["E_SI_min_kJ"]), float(row["E_SI_max_kJ"])
        risk = rows[riskfit.risk_column(region, level)].to_numpy(dtype=float)
        inside = (e_si >= lo) & (e_si <= hi)
        ax.scatter(e_si[inside], PERCENT * risk[inside], s=MARKER_SIZE, c=mass[inside], cmap=MASS_CMAP, norm=norm,
                   edgecolors="0.2", linewidths=0.3, label="model scenarios (colour: mass ratio)", zorder=3)
        if (~inside).any():
            ax.scatter(e_si[~inside], PERCENT * risk[~inside], s=MARKER_SIZE, facecolors="none",
                       edgecolors="0.45", label="model scenarios outside the fit window", zorder=3)
        d_lo = float(row.get("E_SI_data_min_kJ", e_si[inside].min()))
        d_hi = float(row.get("E_SI_data_max_kJ", e_si[inside].max()))
        curve_e = np.linspace(d_lo, d_hi, CURVE_POINTS)
        label = (f"model, eq. 27 over its data {d_lo:.0f}-{d_hi:.0f} kJ")
        ax.plot(curve_e, PERCENT * riskfit.logit_risk(row["a"], row["b"], curve_e), color=MODEL_CURVE_COLOUR,
                lw=LINE_WIDTH, label=label, zorder=4)
        ax.axvspan(0.0, d_lo, color=NO_DATA_COLOUR, alpha=NO_DATA_ALPHA, lw=0, label=NO_DATA_LABEL, zorder=0)
        ax.axvspan(d_hi, x_right, color=NO_DATA_COLOUR, alpha=NO_DATA_ALPHA, lw=0, zorder=0)
        ax.annotate("no model data", (0.5 * (d_hi + x_right), 0.97), xycoords=("data", "axes fraction"),
                    ha="center", va="top", fontsize="small", color="0.3")
        _draw_experiments(ax, experiments, experiment_coefficients, region, level, lo, hi)
        _draw_marks(ax, marks, coefficients, region, level, curve_e)
        _style(ax, "side impact energy $E_{SI}$ [kJ]", f"{region} injury risk [%]",
               f"{region} AIS{level}+: a = {row['a']:.3g}, b = {row['b']:.3g} 1/kJ")
        ax.title.set_fontsize("medium")
        ax.set_xlim(0.0, x_right)
        ax.set_ylim(0, PERCENT)
    _mass_colorbar(fig, axes, norm)
    handles, labels = {}, []
    for ax in axes[0]:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            if label not in handles:
                handles[label] = handle
                labels.append(label)
    fig.legend([handles[k] for k in labels], labels, loc="outside lower center", ncol=2, fontsize="small")
    title = f"{region.capitalize()} injury risk versus side impact energy"
    fig.suptitle(f"{title} (Fig. {figure_number})" if figure_number else title)
    return fig


# --------------------------------------------------------------------------------------------
# Example-collision figures
# --------------------------------------------------------------------------------------------


def _time_ms(timeseries: pd.DataFrame) -> np.ndarray:
    return timeseries["t_s"].to_numpy(dtype=float) / S_PER_MS


def _mark_t_end(ax, summary: Mapping[str, float]) -> None:
    t_end = summary.get("t_END_s")
    if t_end is not None and np.isfinite(t_end):
        ax.axvline(t_end / S_PER_MS, color="0.3", ls="--", lw=THIN_LINE_WIDTH)
        ax.annotate("$t_{END}$", (t_end / S_PER_MS, 1.0), xycoords=("data", "axes fraction"),
                    xytext=T_END_LABEL_OFFSET, textcoords="offset points", fontsize="small")


def _active_zones(timeseries: pd.DataFrame) -> list[str]:
    zones = _zones_of(timeseries)
    total = max(float(np.abs(timeseries[[f"W_DB_{z}_kJ" for z in zones]].to_numpy()).max()), 0.0)
    active = [z for z in zones if float(np.abs(timeseries[f"c_{z}_m"]).max()) > 0
              or float(np.abs(timeseries[f"W_DB_{z}_kJ"]).max()) > ZONE_MIN_SHARE * total]
    return active or zones


def fig12b_energy_time(timeseries: pd.DataFrame, summary: Mapping[str, float]) -> Figure:
    """Fig. 12b: kinetic energies E_KA, E_KB and deformation works W_DA, W_DB versus time."""
    t = _time_ms(timeseries)
    fig, ax = plt.subplots(figsize=SIZE_ONE, layout="constrained")
    # The paper's colours (E_KA red, E_KB blue), the same as the animation's.
    for column, label, colour in (("E_KA_kJ", "$E_{KA}$ kinetic energy, car A", "tab:red"),
                                  ("E_KB_kJ", "$E_{KB}$ kinetic energy, car B", "tab:blue"),
                                  ("W_DA_kJ", "$W_{DA}$ deformation work, car A", "tab:orange"),
                                  ("W_DB_kJ", "$W_{DB}$ deformation work, car B", "tab:green")):
        ax.plot(t, timeseries[column], lw=LINE_WIDTH, color=colour, label=label)
    _mark_t_end(ax, summary)
    _style(ax, "time $t$ [ms]", "energy [kJ]", "Energy balance of the example collision (Fig. 12b)")
    ax.legend(fontsize="small")
    return fig


def summed_deformation_m(timeseries: pd.DataFrame) -> np.ndarray:
    """Summed deformation of both cars: the decrease of the distance between their CGs since
    t = 0 [m] (the paper's Fig. 13a definition), one value per time step."""
    d = np.hypot(timeseries["x_A_m"].to_numpy(dtype=float) - timeseries["x_B_m"].to_numpy(dtype=float),
                 timeseries["y_A_m"].to_numpy(dtype=float) - timeseries["y_B_m"].to_numpy(dtype=float))
    return d[0] - d


def fig13a_summed_deformation(timeseries: pd.DataFrame, summary: Mapping[str, float]) -> Figure:
    """Fig. 13a: summed deformation of both cars (decrease of the CG distance) versus time."""
    t = _time_ms(timeseries)
    deformation = summed_deformation_m(timeseries) / M_PER_MM
    k = int(np.argmax(deformation))
    t_sep = summary.get("t_sep_s")
    contact = (np.full(t.size, True) if t_sep is None or not np.isfinite(t_sep)
               else timeseries["t_s"].to_numpy(dtype=float) <= float(t_sep))
    fig, ax = plt.subplots(figsize=SIZE_ONE, layout="constrained")
    ax.plot(t[contact], deformation[contact], lw=LINE_WIDTH, color="tab:blue",
            label="decrease of the distance between the CGs (contact phase)")
    if not contact.all():
        # After separation the CG distance still changes, but that is motion, not deformation.
        after = np.flatnonzero(~contact)
        after = np.concatenate([[after[0] - 1], after])
        ax.plot(t[after], deformation[after], lw=THIN_LINE_WIDTH, ls=":", color="0.4",
                label="after separation: motion, not deformation")
        ax.axvline(float(t_sep) / S_PER_MS, color="0.6", lw=THIN_LINE_WIDTH)
    ax.plot(t[k], deformation[k], "o", color="tab:blue")
    ax.annotate(f"max {deformation[k]:.0f} mm at {t[k]:.1f} ms", (t[k], deformation[k]), xytext=(8, -24),
                textcoords="offset points", fontsize="small")
    _mark_t_end(ax, summary)
    _style(ax, "time $t$ [ms]", "summed deformation of cars A and B [mm]",
           "Summed dynamic deformation of both cars (Fig. 13a)")
    ax.legend(fontsize="small", loc="lower right")
    return fig


def zone_coverage(scenario: Scenario | Mapping[str, Any], timeseries: pd.DataFrame) -> pd.DataFrame:
    """Width of each struck-car side zone covered by the striking car's outline, per time step.

    The striking car's undeformed outline at its pose is intersected with each side zone in
    car B's frame; the covered width is the extent of that intersection along B's length.

    Parameters
    ----------
    scenario : Scenario or mapping
        The scenario of the run (rebuilds its cars with :func:`sidecrash.simulation.build_model`).
    timeseries : pandas.DataFrame
        Its time histories (poses ``x_*_m``, ``y_*_m``, ``psi_*_rad``).

    Returns
    -------
    pandas.DataFrame
        ``t_s`` [s] and per zone ``w_<zone>_m`` (covered width at the step) [m] and
        ``w_max_<zone>_m`` (largest covered width up to the step) [m]; the zone widths b_s
        [m] in ``attrs["width_m"]`` and the zones' extents (u_front, u_rear) along B [m] in
        ``attrs["u_m"]``.
    """
    from .simulation import build_model

    scenario = scenario if isinstance(scenario, Scenario) else Scenario.from_dict(scenario)
    setup = build_model(scenario)
    contact = setup.model.contact
    struck = setup.struck
    names = list(struck.zone_names)
    n = len(timeseries)
    covered = np.zeros((n, len(names)))
    for i in range(n):
        pose_a, pose_b = _pose(timeseries, "A", i), _pose(timeseries, "B", i)
        outline_a, _ = contact.outlines(pose_a, pose_b)
        _, zones_b = contact.zone_polygons(pose_a, pose_b)
        axis = np.array([np.cos(pose_b[2]), np.sin(pose_b[2])])
        for k, zone in enumerate(zones_b):
            overlap = shapely.intersection(outline_a, zone)
            if overlap.is_empty or overlap.area <= 0.0:
                continue
            u = shapely.get_coordinates(overlap) @ axis
            covered[i, k] = float(u.max() - u.min())
    frame = pd.DataFrame({"t_s": timeseries["t_s"].to_numpy(dtype=float)})
    for k, name in enumerate(names):
        frame[f"w_{name}_m"] = covered[:, k]
        frame[f"w_max_{name}_m"] = np.maximum.accumulate(covered[:, k])
    frame.attrs["width_m"] = {z.name: float(z.width_m) for z in struck.zones}
    frame.attrs["u_m"] = {z.name: (float(z.polygon_m[:, 0].max()), float(z.polygon_m[:, 0].min()))
                          for z in struck.zones}
    return frame


def defined_crush_m(timeseries: pd.DataFrame, coverage: pd.DataFrame,
                    min_fraction: float = MIN_COVERED_FRACTION) -> pd.DataFrame:
    """Zone crush c_Bs [m] where it is meaningful, NaN elsewhere.

    A zone's crush is defined at a step when the largest width of it covered by the striking
    car so far is at least ``min_fraction`` of its width b_s (:data:`MIN_COVERED_FRACTION`).
    """
    out = pd.DataFrame({"t_s": timeseries["t_s"].to_numpy(dtype=float)})
    for zone, width in coverage.attrs["width_m"].items():
        ok = coverage[f"w_max_{zone}_m"].to_numpy() >= min_fraction * width
        out[f"c_{zone}_m"] = np.where(ok, timeseries[f"c_{zone}_m"].to_numpy(dtype=float), np.nan)
    return out


def _contour_instants(timeseries: pd.DataFrame, summary: Mapping[str, float]) -> list[tuple[str, int]]:
    t = timeseries["t_s"].to_numpy(dtype=float)
    t_end = summary.get("t_END_s")
    t_end = float(t_end) if t_end is not None and np.isfinite(t_end) else float(t[-1])
    t0 = summary.get("t_contact_s")
    t0 = float(t0) if t0 is not None and np.isfinite(t0) else float(t[0])
    instants = [(f"{(t0 + f * (t_end - t0)) / S_PER_MS:.0f} ms", t0 + f * (t_end - t0)) for f in CONTOUR_FRACTIONS]
    instants += [(f"$t_{{END}}$ = {t_end / S_PER_MS:.0f} ms", t_end), (f"end, {t[-1] / S_PER_MS:.0f} ms", float(t[-1]))]
    return [(label, int(np.argmin(np.abs(t - when)))) for label, when in instants]


def fig13b_crush_contour(scenario: Scenario | Mapping[str, Any], timeseries: pd.DataFrame,
                         summary: Mapping[str, float], min_fraction: float = MIN_COVERED_FRACTION) -> Figure:
    """Fig. 13b: contour of the struck side's crush along the car at several instants.

    Each zone's crush c_Bs is drawn as a level over the zone's extent along the car, where it
    is defined (:func:`defined_crush_m`); zones not covered enough are shaded and labelled.
    """
    coverage = zone_coverage(scenario, timeseries)
    crush = defined_crush_m(timeseries, coverage, min_fraction)
    extents = coverage.attrs["u_m"]
    zones = list(extents)
    fig, ax = plt.subplots(figsize=(11.0, 4.8), layout="constrained")
    colours = plt.get_cmap(CRUSH_CMAP)
    instants = _contour_instants(timeseries, summary)
    deepest = 0.0
    for k, (label, i) in enumerate(instants):
        us, cs = [], []
        for zone in zones:
            front, rear = extents[zone]
            value = crush[f"c_{zone}_m"].iloc[i] / M_PER_MM
            us += [front, rear, np.nan]
            cs += [value, value, np.nan]
            if np.isfinite(value):
                deepest = max(deepest, value)
        ax.plot(us, cs, lw=LINE_WIDTH, color=colours(0.25 + 0.7 * k / max(len(instants) - 1, 1)),
                ls="--" if label.startswith("end") else "-", label=label)
    undefined = [z for z in zones if not np.isfinite(crush[f"c_{z}_m"]).any()]
    for zone in zones:
        front, rear = extents[zone]
        ax.axvline(front, color="0.6", lw=THIN_LINE_WIDTH)
        ax.annotate(zone, (0.5 * (front + rear), 1.0), xycoords=("data", "axes fraction"), xytext=(0, 3),
                    textcoords="offset points", ha="center", fontsize="small")
        if zone in undefined:
            ax.axvspan(rear, front, color=NO_DATA_COLOUR, alpha=NO_DATA_ALPHA, lw=0,
                       label=f"covered < {min_fraction:.0%} of the zone width: crush not defined"
                       if zone == undefined[0] else None)
    ax.set_xlim(max(extents[z][0] for z in zones), min(extents[z][1] for z in zones))  # front on the left
    ax.set_ylim(max(deepest * 1.15, 1.0), 0.0)  # crush grows downwards, into the car
    _style(ax, "position along car B, front to rear $u$ [m]", "crush $c_{Bs}$ [mm]", None)
    ax.set_title("Contour of the struck side's crush (Fig. 13b)", pad=16)
    fig.legend(*ax.get_legend_handles_labels(), fontsize="small", loc="outside right upper", title="instant")
    return fig


def fig14_occupant(timeseries: pd.DataFrame, summary: Mapping[str, float]) -> Figure:
    """Fig. 14: rib deflection [mm] and resultant head acceleration [g] versus time."""
    t = _time_ms(timeseries)
    fig, (ax_rib, ax_head) = plt.subplots(1, 2, figsize=SIZE_TWO, layout="constrained")
    ax_rib.plot(t, timeseries["rib_deflection_mm"], color="tab:purple", lw=LINE_WIDTH)
    ax_head.plot(t, timeseries["a_head_g"], color="tab:green", lw=LINE_WIDTH)
    rib = summary.get("rib_deflection_mm")
    hic = summary.get("HIC36")
    _style(ax_rib, "time $t$ [ms]", "rib deflection [mm]",
           "(a) rib deflection" + (f", max {rib:.1f} mm" if rib is not None else ""))
    _style(ax_head, "time $t$ [ms]", "head acceleration [g]",
           "(b) resultant head acceleration" + (f", HIC36 = {hic:.0f}" if hic is not None else ""))
    for ax in (ax_rib, ax_head):
        _mark_t_end(ax, summary)
    fig.suptitle("Dummy loads in the example collision (Fig. 14)")
    return fig


def fig15_zone_depth_force(timeseries: pd.DataFrame, summary: Mapping[str, float],
                           crush: pd.DataFrame | None = None) -> Figure:
    """Fig. 15: deformation depth c_Bs [mm] and normal force R_Bs [kN] of the loaded zones.

    ``crush`` (:func:`defined_crush_m`) limits the depth to where it is defined; without it
    the raw c_Bs is drawn.
    """
    t = _time_ms(timeseries)
    depth = timeseries if crush is None else crush
    fig, (ax_c, ax_r) = plt.subplots(1, 2, figsize=SIZE_TWO, layout="constrained")
    for k, zone in enumerate(_active_zones(timeseries)):
        style = dict(lw=LINE_WIDTH, ls=ZONE_LINESTYLES[k % len(ZONE_LINESTYLES)], color=f"C{k}")
        values = depth[f"c_{zone}_m"].to_numpy(dtype=float)
        defined = np.isfinite(values).any()
        ax_c.plot(t, values / M_PER_MM, label=zone if defined else f"{zone} (not defined)", **style)
        ax_r.plot(t, timeseries[f"R_{zone}_N"] / N_PER_KN, label=zone, **style)
    note = "" if crush is None else f" (where covered >= {MIN_COVERED_FRACTION:.0%} of the zone width)"
    _style(ax_c, "time $t$ [ms]", "deformation depth $c_{Bs}$ [mm]", "(a) deformation depth" + note)
    _style(ax_r, "time $t$ [ms]", "zone force $R_{Bs}$ [kN]", "(b) zone force")
    for ax in (ax_c, ax_r):
        _mark_t_end(ax, summary)
        ax.legend(fontsize="small", title="zone")
    fig.suptitle("Struck-car side zones in the example collision (Fig. 15)")
    return fig


def fig16_zone_work(timeseries: pd.DataFrame, summary: Mapping[str, float]) -> Figure:
    """Fig. 16: deformation work W_DB_Bs per zone [kJ] and its share of the total W_DB [%]."""
    t = _time_ms(timeseries)
    zones = _active_zones(timeseries)
    work = timeseries[[f"W_DB_{z}_kJ" for z in zones]].to_numpy(dtype=float)
    total = timeseries["W_DB_kJ"].to_numpy(dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        share = np.where(total[:, None] > 0, PERCENT * work / total[:, None], np.nan)
    fig, (ax_w, ax_s) = plt.subplots(1, 2, figsize=SIZE_TWO, layout="constrained")
    for k, zone in enumerate(zones):
        style = dict(lw=LINE_WIDTH, ls=ZONE_LINESTYLES[k % len(ZONE_LINESTYLES)], label=zone)
        ax_w.plot(t, work[:, k], **style)
        ax_s.plot(t, share[:, k], **style)
    _style(ax_w, "time $t$ [ms]", "deformation work $W_{DBs}$ [kJ]", "(a) work per zone")
    _style(ax_s, "time $t$ [ms]", "share of $W_{DB}$ [%]", "(b) share of the total side deformation work")
    ax_s.set_ylim(0, PERCENT)
    for ax in (ax_w, ax_s):
        _mark_t_end(ax, summary)
        ax.legend(fontsize="small", title="zone")
    fig.suptitle("Deformation work of the struck car's side zones (Fig. 16)")
    return fig


def _pose(timeseries: pd.DataFrame, car: str, index: int) -> tuple[float, float, float]:
    row = timeseries.iloc[index]
    return float(row[f"x_{car}_m"]), float(row[f"y_{car}_m"]), float(row[f"psi_{car}_rad"])


def _draw_polygon(ax, polygon, **style) -> None:
    if polygon is None or polygon.is_empty:
        return
    ax.add_patch(PolygonPatch(np.asarray(polygon.exterior.coords), closed=True, **style))


def fig_top_view(scenario: Scenario | Mapping[str, Any], timeseries: pd.DataFrame,
                 summary: Mapping[str, float]) -> Figure:
    """Top view of both cars and their zones at first contact and at t_END.

    The zones are drawn undeformed at the cars' poses (CG position and yaw from the time
    histories, the sample nearest to each instant); their overlap shows the crush.
    """
    from .simulation import build_model

    scenario = scenario if isinstance(scenario, Scenario) else Scenario.from_dict(scenario)
    setup = build_model(scenario)
    contact = setup.model.contact
    zone_names = list(setup.struck.zone_names)
    t = timeseries["t_s"].to_numpy(dtype=float)
    instants = (("first contact", summary.get("t_contact_s", t[0])), ("$t_{END}$", summary.get("t_END_s", t[-1])))
    fig, axes = plt.subplots(1, 2, figsize=SIZE_TOP_VIEW, layout="constrained", sharex=True, sharey=True)
    colours = plt.get_cmap("tab10")
    bounds = []
    for ax, (label, when) in zip(axes, instants):
        when = float(when) if when is not None and np.isfinite(when) else float(t[0])
        index = int(np.argmin(np.abs(t - when)))
        pose_a, pose_b = _pose(timeseries, "A", index), _pose(timeseries, "B", index)
        zones_a, zones_b = contact.zone_polygons(pose_a, pose_b)
        outline_a, outline_b = contact.outlines(pose_a, pose_b)
        for k, zone in enumerate(zones_b):
            _draw_polygon(ax, zone, facecolor=colours(k % ZONE_COLOURS), alpha=ZONE_ALPHA, edgecolor="k", lw=THIN_LINE_WIDTH)
            if k < len(zone_names) and not zone.is_empty:
                centre = zone.centroid
                ax.annotate(zone_names[k], (centre.x, centre.y), ha="center", va="center", fontsize="x-small")
        for zone in zones_a:
            _draw_polygon(ax, zone, facecolor="0.75", alpha=ZONE_ALPHA, edgecolor="0.2", lw=THIN_LINE_WIDTH)
        _draw_polygon(ax, outline_a, fill=False, edgecolor="tab:blue", lw=LINE_WIDTH)
        _draw_polygon(ax, outline_b, fill=False, edgecolor="tab:red", lw=LINE_WIDTH)
        ax.plot(*pose_a[:2], "+", color="tab:blue", ms=CG_MARKER)
        ax.plot(*pose_b[:2], "+", color="tab:red", ms=CG_MARKER)
        bounds.append(shapely.union_all([outline_a, outline_b]).bounds)
        _style(ax, "x [m]", "y [m]", f"{label}, t = {t[index] / S_PER_MS:.1f} ms")
        ax.set_aspect("equal")
    x0, y0 = min(b[0] for b in bounds) - TOP_VIEW_MARGIN_M, min(b[1] for b in bounds) - TOP_VIEW_MARGIN_M
    x1, y1 = max(b[2] for b in bounds) + TOP_VIEW_MARGIN_M, max(b[3] for b in bounds) + TOP_VIEW_MARGIN_M
    axes[0].set_xlim(x0, x1)
    axes[0].set_ylim(y0, y1)
    fig.suptitle("Top view: striking car A (blue outline) and struck car B (red outline, zones B1...)")
    return fig


# --------------------------------------------------------------------------------------------
# File-level entry points (used by the workflow scripts)
# --------------------------------------------------------------------------------------------


def plot_study(simulations_path: str | Path, coefficients_path: str | Path, outputs: Mapping[str, str | Path],
               dpi: int = DEFAULT_DPI, experiments_path: str | Path | None = None,
               experiment_coefficients_path: str | Path | None = None,
               marks_path: str | Path | None = None) -> None:
    """Write the study figures named in ``outputs`` (keys from :data:`STUDY_FIGURES`).

    The risk figures (18, 19) also show the crash tests of ``experiments_path`` with their fit
    (``experiment_coefficients_path``) and the cited reference marks of ``marks_path``
    (:func:`sidecrash.literature.write_reference_marks`), each when given.
    """
    from . import literature

    unknown = sorted(set(outputs) - set(STUDY_FIGURES))
    if unknown:
        raise InputError("outputs", unknown, "figure names from: " + ", ".join(STUDY_FIGURES))
    simulations = pd.read_parquet(simulations_path)
    coefficients = riskfit.read_coefficients(coefficients_path)
    experiments = None if experiments_path is None else pd.read_parquet(experiments_path)
    experiment_coefficients = (None if experiment_coefficients_path is None
                               else riskfit.read_coefficients(experiment_coefficients_path))
    marks = None if marks_path is None else literature.read_reference_marks(marks_path)
    extra = dict(experiments=experiments, experiment_coefficients=experiment_coefficients, marks=marks)
    makers = {
        "fig17a_energy_shares": lambda: fig17a_energy_shares(simulations),
        "fig17b_zone_shares": lambda: fig17b_zone_shares(simulations),
        "fig18_torso_risk": lambda: fig_risk(simulations, coefficients, "torso", figure_number="18", **extra),
        "fig19_head_risk": lambda: fig_risk(simulations, coefficients, "head", figure_number="19", **extra),
    }
    for name, path in outputs.items():
        save_figure(makers[name](), path, dpi)


def plot_example(timeseries_path: str | Path, summary_path: str | Path, outputs: Mapping[str, str | Path],
                 dpi: int = DEFAULT_DPI) -> None:
    """Write the example-collision figures named in ``outputs`` (keys from :data:`EXAMPLE_FIGURES`)."""
    unknown = sorted(set(outputs) - set(EXAMPLE_FIGURES))
    if unknown:
        raise InputError("outputs", unknown, "figure names from: " + ", ".join(EXAMPLE_FIGURES))
    timeseries = pd.read_parquet(timeseries_path)
    data = json.loads(Path(summary_path).read_text(encoding="utf-8"))
    summary = data["summary"]
    crush = None
    if "fig15_zone_depth_force" in outputs:
        crush = defined_crush_m(timeseries, zone_coverage(data["scenario"], timeseries))
    makers = {
        "fig12b_energy_time": lambda: fig12b_energy_time(timeseries, summary),
        "fig13a_summed_deformation": lambda: fig13a_summed_deformation(timeseries, summary),
        "fig13b_crush_contour": lambda: fig13b_crush_contour(data["scenario"], timeseries, summary),
        "fig14_occupant": lambda: fig14_occupant(timeseries, summary),
        "fig15_zone_depth_force": lambda: fig15_zone_depth_force(timeseries, summary, crush),
        "fig16_zone_work": lambda: fig16_zone_work(timeseries, summary),
        "fig_top_view": lambda: fig_top_view(data["scenario"], timeseries, summary),
    }
    for name, path in outputs.items():
        save_figure(makers[name](), path, dpi)
