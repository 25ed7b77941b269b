"""Figures and the animation: honest curves (no fitted line beyond its data), Figs. 13a/13b,
the zone-crush definition, colour by mass, the animation's frames, the quick look."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from matplotlib.collections import PathCollection
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle

from sidecrash import animation, plotting, riskfit

#: E_SI span of the synthetic study's scenarios [kJ] (the fit window is 30-350 kJ).
DATA_LO_kJ, DATA_HI_kJ = 31.0, 155.0


def _study(n=24, seed=3):
    """A synthetic study table: E_SI over DATA_LO..DATA_HI, risks from known logit curves."""
    rng = np.random.default_rng(seed)
    e_si = np.linspace(DATA_LO_kJ, DATA_HI_kJ, n)
    mass = np.tile([1000.0, 1750.0, 2500.0], n // 3 + 1)[:n]
    frame = pd.DataFrame({"status": "ok", "E_SI_kJ": e_si, "striking_mass_kg": mass, "struck_mass_kg": 1500.0,
                          "impact_energy_kJ": 2 * e_si, "E_KB0_kJ": 0.0, "E_KB_END_kJ": 0.45 * e_si,
                          "W_DB_kJ": 0.55 * e_si, "W_DA_kJ": 0.3 * e_si, "W_TAB_kJ": 0.01 * e_si,
                          "W_FA_kJ": 0.0, "W_FB_kJ": 0.01 * e_si, "W_DB_B3_kJ": 0.3 * e_si, "W_DB_B4_kJ": 0.25 * e_si})
    for column, a, b in (("P_head_AIS2", -6.0, 0.04), ("P_head_AIS3", -8.0, 0.045), ("P_torso_AIS3", -1.5, 0.01),
                         ("P_torso_AIS4", -2.5, 0.01)):
        frame[column] = np.clip(riskfit.logit_risk(a, b, e_si) + rng.normal(0, 0.01, n), 0, 1)
    config = dict(riskfit.DEFAULT_FIT, head_ais_levels=[2, 3], torso_ais_levels=[3, 4])
    return frame, riskfit.fit_coefficients(frame, config)


@pytest.mark.parametrize("region", ["head", "torso"])
def test_no_fitted_line_beyond_the_data(region):
    simulations, coefficients = _study()
    fig = plotting.fig_risk(simulations, coefficients, region)
    curves = 0
    for ax in fig.axes:
        for line in ax.get_lines():
            x = np.asarray(line.get_xdata(), dtype=float)
            if np.ptp(x) == 0:  # vertical reference lines only
                continue
            curves += 1
            assert x.min() >= DATA_LO_kJ - 1e-9 and x.max() <= DATA_HI_kJ + 1e-9, line.get_label()
        if ax.get_ylabel().endswith("injury risk [%]"):
            # beyond the data: a shaded band, labelled, reaching the right edge of the panel
            bands = [p for p in ax.patches if isinstance(p, Rectangle) and p.get_x() >= DATA_HI_kJ - 1e-6]
            assert bands and max(b.get_x() + b.get_width() for b in bands) >= ax.get_xlim()[1] - 1e-6
            assert any(t.get_text() == "no model data" for t in ax.texts)
    assert curves == len(coefficients.loc[coefficients["region"] == region])
    assert any(t.get_text() == plotting.style.NO_DATA_LABEL for t in fig.legends[0].get_texts())


def test_study_points_are_coloured_by_mass_ratio():
    simulations, coefficients = _study()
    for fig in (plotting.fig17a_energy_shares(simulations), plotting.fig17b_zone_shares(simulations),
                plotting.fig_risk(simulations, coefficients, "torso")):
        bars = [ax for ax in fig.axes if ax.get_ylabel() == plotting.study.MASS_RATIO_LABEL]
        assert len(bars) == 1
        scatters = [c for ax in fig.axes for c in ax.collections if isinstance(c, PathCollection)]
        coloured = [c for c in scatters if c.get_array() is not None]
        assert coloured
        np.testing.assert_allclose(np.unique(np.concatenate([c.get_array() for c in coloured])),
                                   np.array([1000.0, 1750.0, 2500.0]) / 1500.0, rtol=1e-12)


def test_fig17a_title_counts_the_crossover():
    simulations, _ = _study()
    title = plotting.fig17a_energy_shares(simulations)._suptitle.get_text()
    below = int((simulations["E_SI_kJ"] < 90).sum())
    assert f"E_KB* > W_DB in 0 of {below} scenarios below 90 kJ (paper: all)" in title


def test_summed_deformation_is_the_decrease_of_the_cg_distance(default_result):
    ts = default_result.timeseries
    d = np.hypot(ts["x_A_m"] - ts["x_B_m"], ts["y_A_m"] - ts["y_B_m"]).to_numpy()
    np.testing.assert_allclose(plotting.summed_deformation_m(ts), d[0] - d, atol=1e-12)
    # its maximum lies near t_END (the paper's definition of the end of compression)
    k = int(np.argmax(plotting.summed_deformation_m(ts)))
    assert ts["t_s"].iloc[k] == pytest.approx(default_result.summary["t_END_s"], abs=2e-3)
    fig = plotting.fig13a_summed_deformation(ts, default_result.summary)
    line = fig.axes[0].get_lines()[0]
    contact = ts["t_s"].to_numpy() <= default_result.summary["t_sep_s"]
    assert contact.sum() < len(ts)  # the cars separate within the run: the rest is dotted, not deformation
    np.testing.assert_allclose(line.get_ydata(), (d[0] - d)[contact] * 1e3, atol=1e-9)


def test_zone_crush_is_defined_only_where_covered(default_result):
    ts = default_result.timeseries
    coverage = plotting.zone_coverage(default_result.scenario, ts)
    widths = coverage.attrs["width_m"]
    final = {z: coverage[f"w_max_{z}_m"].iloc[-1] / widths[z] for z in widths}
    # the striking car's front (1.8 m wide, centred on B3) covers the front door, only the edge of the wing
    assert final["B3"] == pytest.approx(1.0, abs=1e-6) and final["B1"] < plotting.style.MIN_COVERED_FRACTION
    assert final["B7"] == 0.0
    crush = plotting.defined_crush_m(ts, coverage)
    assert np.isnan(crush["c_B1_m"]).all() and np.isnan(crush["c_B7_m"]).all()
    np.testing.assert_array_equal(crush["c_B3_m"].to_numpy()[-1], ts["c_B3_m"].to_numpy()[-1])
    assert (np.diff(coverage["w_max_B3_m"]) >= 0).all()


def test_crush_contour_shows_every_zone(default_result):
    fig = plotting.fig13b_crush_contour(default_result.scenario, default_result.timeseries, default_result.summary)
    ax = fig.axes[0]
    labels = {t.get_text() for t in ax.texts}
    assert set(default_result.zone_names) <= labels
    def spread(line):
        x = np.asarray(line.get_xdata(), float)
        return np.nanmax(x) - np.nanmin(x)

    lines = [line for line in ax.get_lines() if isinstance(line, Line2D) and spread(line) > 0]
    assert len(lines) == len(plotting.style.CONTOUR_FRACTIONS) + 2
    lo, hi = sorted(ax.get_xlim())
    u = np.concatenate([np.asarray(line.get_xdata(), float) for line in lines])
    assert lo <= np.nanmin(u) and np.nanmax(u) <= hi
    # undefined zones (B1 wing edge, B6, B7) are shaded, labelled once in the legend
    assert sum("crush not defined" in t.get_text() for t in fig.legends[0].get_texts()) == 1


def test_animation_frames_and_quick_look(default_result, tmp_path):
    ts, summary = default_result.timeseries, default_result.summary
    index = animation.frame_indices(ts, summary, frames=20)
    assert 2 <= index.size <= 20 and (np.diff(index) > 0).all() and index[0] == 0
    anim = animation.animate(default_result.scenario, ts, summary, frames=6)
    path = animation.write_gif(anim, tmp_path / "a.gif", fps=5, dpi=40)
    from PIL import Image

    with Image.open(path) as image:
        assert image.n_frames == 6 and image.size == tuple(round(40 * x) for x in animation.SIZE_ANIMATION)
    page = animation.write_gif_page(path, tmp_path / "a.html", "title", "caption")
    assert "data:image/gif;base64," in page.read_text()
    out = animation.quick_look(default_result, tmp_path / "quick.png", dpi=40)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_simulation_result_plot(tmp_path, default_result):
    """SimulationResult.plot(): a Figure without a path, the PNG with one."""
    import matplotlib.figure

    fig = default_result.plot()
    assert isinstance(fig, matplotlib.figure.Figure)
    out = default_result.plot(tmp_path / "quick.png", dpi=50)
    assert Path(out).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
