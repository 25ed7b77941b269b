"""Figures of the uncertainty and sensitivity study (:mod:`sidecrash.uncertainty`): the risk
curves with their bands over the parameter draws, the Sobol indices, and the sufficiency of E_SI.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from ..analysis import riskfit
from ..columns import E_SI_kJ, STATUS_COLUMN, STATUS_OK
from ..uncertainty import mass_ratio
from .style import MASS_RATIO_LABEL, PERCENT, RISK_UNIT, plt, quantity_label, save_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["plot_risk_bands", "plot_sensitivity", "plot_sufficiency"]

def plot_risk_bands(bands: pd.DataFrame, coefficients: pd.DataFrame | None, path: str | Path | None, dpi: int = 150) -> Path | Figure:
    """Figure: each fitted risk curve as its median with 50 % and 90 % bands over the draws,
    beside the deterministic fit (drawn over its own data span only)."""

    order = {region: k for k, region in enumerate(riskfit.REGIONS)}
    pairs = sorted(bands.groupby(["region", "ais_level"], sort=True), key=lambda item: (order.get(item[0][0], 99), item[0][1]))
    ncols = min(4, len(pairs))
    nrows = -(-len(pairs) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.2 * ncols, 3.1 * nrows + 0.4), squeeze=False, sharey=True)
    for ax in list(axes.flat)[len(pairs):]:
        fig.delaxes(ax)
    for ax, ((region, level), g) in zip(axes.flat, pairs):
        e = g[E_SI_kJ].to_numpy()
        ax.fill_between(e, PERCENT * g["q05"], PERCENT * g["q95"], color="C0", alpha=0.2, label="90 % band")
        ax.fill_between(e, PERCENT * g["q25"], PERCENT * g["q75"], color="C0", alpha=0.4, label="50 % band")
        ax.plot(e, PERCENT * g["q50"], color="C0", lw=2, label="median of the draws")
        if coefficients is not None:
            row = coefficients.loc[(coefficients["region"] == region) & (coefficients["ais_level"] == level)]
            if len(row) == 1 and np.isfinite(row["a"].iloc[0]):
                r = row.iloc[0]
                ed = np.linspace(r["E_SI_data_min_kJ"], r["E_SI_data_max_kJ"], 61)
                ax.plot(ed, PERCENT * riskfit.logit_risk(r["a"], r["b"], ed), color="k", ls="--", lw=1.2, label="deterministic fit")
        ax.set_title(f"{region} AIS{level}+", fontsize=10)
        ax.set_xlabel(quantity_label(E_SI_kJ))
        ax.set_ylim(0, PERCENT)
        ax.grid(alpha=0.3)
    for row in axes:
        row[0].set_ylabel(f"injury risk [{RISK_UNIT}]")
    axes[0, 0].legend(fontsize=7, loc="upper left")
    fig.suptitle("Risk curves (eq. 27) with bands from the input uncertainty; drawn only over the draws' data", fontsize=10)
    fig.tight_layout()
    return fig if path is None else save_figure(fig, path, dpi)


def plot_sensitivity(table: pd.DataFrame, path: str | Path | None, dpi: int = 150) -> Path | Figure:
    """Figure: total Sobol indices at every base sample size N of the table (column ``N``;
    one size when absent) and first-order indices at the largest, with their intervals (the
    table's ``interval``: the replicates' Student-t interval or SALib's bootstrap), one panel
    per output."""

    if "N" not in table:
        table = table.assign(N=0)
    sizes = sorted(set(int(n) for n in table["N"]))
    outputs = list(dict.fromkeys(table["output"]))
    ncols = min(3, len(outputs))
    nrows = -(-len(outputs) // ncols)
    n_inputs = table.loc[table["output"] == outputs[0], "input"].nunique()
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.4 * ncols, 1.2 + (0.22 * n_inputs + 0.9) * nrows),
                             squeeze=False, sharey=True)
    bars = [(f"total ST, N = {n}" if n else "total ST", "ST", n, "C1") for n in sizes]
    bars.append((f"first order S1, N = {sizes[-1]}" if sizes[-1] else "first order S1", "S1", sizes[-1], "C0"))
    height = 0.8 / len(bars)
    shades = np.linspace(0.35, 1.0, len(sizes))
    for ax, output in zip(axes.flat, outputs):
        for j, (label, key, n, color) in enumerate(bars):
            t = table.loc[(table["output"] == output) & (table["N"] == n)]
            y = np.arange(len(t)) - 0.4 + height * (j + 0.5)
            err = np.vstack([t[key] - t[f"{key}_low"], t[f"{key}_high"] - t[key]])
            alpha = shades[j] if key == "ST" else 1.0
            ax.barh(y, t[key], height=height, xerr=err, color=color, alpha=alpha, capsize=1.5,
                    error_kw={"lw": 0.8}, label=label)
        names = list(dict.fromkeys(table.loc[table["output"] == output, "input"]))
        ax.set_yticks(np.arange(len(names)), [quantity_label(name) for name in names], fontsize=7)
        ax.set_title(quantity_label(output).replace(" [", "\n["), fontsize=9)
        ax.set_xlim(-0.05, 1.05)
        ax.axvline(0, color="0.5", lw=0.8)
        ax.grid(axis="x", alpha=0.3)
    for ax in list(axes.flat)[len(outputs):]:
        fig.delaxes(ax)
    axes[0, 0].invert_yaxis()
    axes[0, ncols - 1].legend(fontsize=7, loc="lower right")
    methods = sorted(set(table["interval"])) if "interval" in table else ["bootstrap"]
    what = {"replicate-t": "Student-t intervals of the scrambled replicates' mean",
            "bootstrap": "bootstrap intervals"}
    r = int(table["replicates"].max()) if "replicates" in table else 1
    replicates = f", {r} replicates" if r > 1 else ""
    fig.suptitle("Sobol sensitivity indices at the example's impact conditions, by base sample size N"
                 f"{replicates} (bars: 95 % " + " / ".join(what.get(m, m) for m in methods) + ")", fontsize=10)
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 1.0 - 0.45 / fig.get_figheight()))  # room for the suptitle
    return fig if path is None else save_figure(fig, path, dpi)


def plot_sufficiency(simulations: pd.DataFrame, tests: pd.DataFrame, path: str | Path | None, dpi: int = 150) -> Path | Figure:
    """Figure: torso AIS3+ risk against E_SI coloured by the mass ratio, with the F-test result."""

    ok = simulations.loc[simulations[STATUS_COLUMN] == STATUS_OK]
    ratio = mass_ratio(ok)
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    sc = ax.scatter(ok[E_SI_kJ], PERCENT * ok["P_torso_AIS3"], c=ratio, cmap="viridis", s=16)
    fig.colorbar(sc, ax=ax, label=MASS_RATIO_LABEL)
    row = tests.loc[(tests["region"] == "torso") & (tests["ais_level"] == 3)]
    if len(row) == 1:
        r = row.iloc[0]
        verdict = "sufficient" if r["E_SI_sufficient"] else "not sufficient"
        ax.set_title(f"Torso AIS3+ risk versus side impact energy: $E_{{SI}}$ alone {verdict}\n"
                     f"(F test against $E_{{SI}}$ and the mass ratio: F = {r['F']:.3g}, p = {r['p_value']:.2g})", fontsize=10)
    ax.set_xlabel(quantity_label(E_SI_kJ))
    ax.set_ylabel(quantity_label("P_torso_AIS3"))
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig if path is None else save_figure(fig, path, dpi)
