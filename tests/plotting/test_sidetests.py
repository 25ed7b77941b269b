"""sidecrash.plotting.sidetests: the side-test figure and the field-risk figure."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from sidecrash.errors import InputError
from sidecrash.plotting import sidetests

PNG = b"\x89PNG\r\n\x1a\n"


def _comparison() -> pd.DataFrame:
    # SYNTHETIC comparison table (not model output): one quantity in range, one out of range and
    # sensitive to the stand-in face, one without a published range (not drawn).
    return pd.DataFrame({
        "test": ["fmvss214-mdb", "fmvss214-mdb", "iihs-side"], "quantity": ["delta_v_B_kmh", "HIC36", "E_SI_kJ"],
        "unit": ["km/h", "-", "kJ"], "model": [25.0, 900.0, 80.0], "model_face_half": [24.0, 600.0, 79.0],
        "model_face_double": [26.0, 1200.0, 81.0], "face_sensitivity_pct": [8.0, 66.0, 2.5],
        "stand_in_sensitive": [False, True, False], "published_low": [20.0, 100.0, np.nan],
        "published_high": [30.0, 500.0, np.nan], "published_mean": [25.0, np.nan, np.nan],
        "within_range": [1.0, 0.0, np.nan], "source": ["s", "s", "none"], "note": ["", "", ""]})


def test_side_test_figure_draws_every_quantity_with_a_range(tmp_path):
    out = sidetests.plot_side_tests(_comparison(), tmp_path / "side.png", dpi=40)
    assert out.read_bytes()[:8] == PNG
    fig = sidetests.plot_side_tests(_comparison(), None)
    titles = [ax.get_title(loc="left") for ax in fig.axes]
    assert len(titles) == 2 and "out of range, depends on the stand-in face" in titles[1]
    sidetests.plt.close(fig)


def test_side_test_figure_bars_only_the_face_variants_with_a_value():
    """SYNTHETIC: a quantity without a value for the half-strength face (a derivation that finds no
    end) is barred to the other variant alone, and its title says which variant has none."""
    table = _comparison()
    table.loc[0, "model_face_half"] = np.nan
    fig = sidetests.plot_side_tests(table, None)
    ax = fig.axes[0]
    assert "(no value with the face x0.5)" in ax.get_title(loc="left")
    bar = [c for c in ax.collections if c.get_segments()][0].get_segments()[0]
    assert sorted(x for x, _ in bar) == pytest.approx([25.0, 26.0])
    sidetests.plt.close(fig)


def test_side_test_figure_without_a_published_range():
    with pytest.raises(InputError, match="side_test_comparison"):
        sidetests.plot_side_tests(_comparison().iloc[2:], None)


def test_field_risk_figure(tmp_path):
    # SYNTHETIC study table for the field-risk figure (not model output).
    dv = np.linspace(10.0, 40.0, 20)
    sims = pd.DataFrame({"status": "ok", "delta_v_B_kmh": dv, "P_joint_AIS4": 0.05 + 0.004 * dv})
    out = sidetests.plot_field_risk(sims, tmp_path / "field.png", dpi=40)
    assert out.read_bytes()[:8] == PNG


def test_field_risk_says_when_model_and_field_data_do_not_overlap():
    published = sidetests.load_published()
    start = float(published["field"]["nass_cds_mais4"]["delta_v_min_kmh"])
    # SYNTHETIC study tables (not model output): one ending below the field data, one reaching them.
    low = pd.DataFrame({"status": "ok", "delta_v_B_kmh": np.linspace(10.0, 40.0, 20), "P_joint_AIS4": 0.1})
    high = pd.DataFrame({"status": "ok", "delta_v_B_kmh": np.linspace(30.0, start + 5.0, 20), "P_joint_AIS4": 0.3})
    assert sidetests.field_overlap(low["delta_v_B_kmh"], start) == (10.0, 40.0, False)
    assert sidetests.field_overlap(high["delta_v_B_kmh"], start)[2]
    fig = sidetests.plot_field_risk(low, None, published)
    ax = fig.axes[0]
    assert f"no overlap: the model covers 10-40 km/h, the field risks begin at {start:g} km/h" in ax.get_title()
    assert any("cannot compare them" in t.get_text() for t in ax.texts)
    assert ax.get_ylabel() == "risk of AIS 4+ [%]" and ax.get_ylim() == (0.0, 100.0)
    # risk in percent: the model's points are 10 % here
    np.testing.assert_allclose(ax.collections[0].get_offsets()[:, 1], 10.0)
    sidetests.plt.close(fig)
    fig = sidetests.plot_field_risk(high, None, published)
    assert "no overlap" not in fig.axes[0].get_title()
    assert not any("cannot compare" in t.get_text() for t in fig.axes[0].texts)
    sidetests.plt.close(fig)
