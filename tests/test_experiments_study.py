"""Crash tests in the study beside the model: the eq.-27 fit of the experiments table, the Table-5
comparison, the cited literature reference marks of Figs. 18-19 and the figures.  (The experiments
table and the ``experiments`` configuration are tested in ``tests/crashtest/test_experiments.py``.)

Inputs:

* SYNTHETIC metrics tables written into ``tmp_path`` (:mod:`experiments_synthetic`; ``source`` =
  "SYNTHETIC ...", a comment line saying so; NOT crash-test data): risks that follow eq. 27 exactly
  with known a, b, and energies whose split E_KB* / W_DB is known;
* SYNTHETIC study tables (no simulation): E_KB* and W_DB as known functions of E_SI;
* the bundled literature file and the paper's text at ``$SIDECRASH_PAPER`` (default
  ``<repo>/../shared/paper``) for the quotes (skipped when absent).
"""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from matplotlib.collections import PathCollection
from matplotlib.patches import Rectangle
from scipy.special import expit

from sidecrash import crashtest, literature, plotting, riskfit, study
from sidecrash.errors import InputError

from experiments_synthetic import (MODEL_DA_SHARE, MODEL_KB_SHARE, MODEL_MASS_KG, TEST_E_SI, TEST_KB_SHARE,
                                   TEST_MASS_KG, TRUE_AB, synthetic_metrics_csv, synthetic_simulations)

ROOT = Path(__file__).resolve().parents[1]
PAPER = Path(os.environ.get("SIDECRASH_PAPER", ROOT.parent / "shared" / "paper"))


# --------------------------------------------------------------------------------------------
# Eq.-27 fit of the experiments
# --------------------------------------------------------------------------------------------


def test_fit_on_experiments_recovers_known_a_b(tmp_path):
    synthetic_metrics_csv(tmp_path / "synthetic.csv")
    crashtest.write_experiments([{"table": str(tmp_path / "synthetic.csv")}], tmp_path / "experiments.parquet")
    table = riskfit.write_fit_experiments(tmp_path / "experiments.parquet", riskfit.DEFAULT_FIT, 5,
                                          tmp_path / "coefficients.csv")
    stored = riskfit.read_coefficients(tmp_path / "coefficients.csv")
    assert list(stored.columns) == [*riskfit.COEFFICIENT_COLUMNS, *riskfit.EXPERIMENT_FIT_COLUMNS]
    assert list(zip(stored["region"], stored["ais_level"])) == [("head", 2), ("head", 3), ("head", 4),
                                                                ("torso", 3), ("torso", 4)]
    for row in stored.itertuples():
        a, b = TRUE_AB[riskfit.risk_column(row.region, row.ais_level)]
        assert row.status == riskfit.FIT_FITTED and row.n == TEST_E_SI.size
        assert row.a == pytest.approx(a, rel=1e-6) and row.b == pytest.approx(b, rel=1e-6)
        assert row.a_ci_low <= row.a <= row.a_ci_high
    assert len(riskfit.fitted_rows(table)) == len(table)


def test_fit_records_why_a_curve_is_not_fitted(tmp_path):
    synthetic_metrics_csv(tmp_path / "few.csv", energies=TEST_E_SI[:4], drop=("P_head_AIS2",))
    frame = crashtest.experiments_table([{"table": str(tmp_path / "few.csv")}])
    table = riskfit.fit_coefficients_experiments(frame, riskfit.DEFAULT_FIT, 5).set_index(["region", "ais_level"])
    assert (table["status"] == riskfit.FIT_TOO_FEW).all()
    assert table.loc[("torso", 3), "n"] == 4 and table.loc[("head", 2), "n"] == 0
    assert "4 successful test(s)" in table.loc[("torso", 3), "reason"]
    assert "experiments.min_tests_fit = 5" in table.loc[("torso", 3), "reason"]
    assert table[["a", "b", "se_a", "deviance"]].isna().all().all()
    assert riskfit.fitted_rows(table.reset_index()).empty
    # enough tests at one energy only: a failed fit with the reason, not an exception
    synthetic_metrics_csv(tmp_path / "flat.csv", energies=[100.0] * 5)
    flat = crashtest.experiments_table([{"table": str(tmp_path / "flat.csv")}])
    table = riskfit.fit_coefficients_experiments(flat, riskfit.DEFAULT_FIT, 5)
    assert (table["status"] == riskfit.FIT_FAILED).all()
    assert table["reason"].str.contains("distinct energies").all()
    # tests outside the fit interval and failed tests do not count
    synthetic_metrics_csv(tmp_path / "wide.csv", energies=[10.0, 20.0, *TEST_E_SI[:4], 400.0])
    wide = crashtest.experiments_table([{"table": str(tmp_path / "wide.csv")}])
    assert (riskfit.fit_coefficients_experiments(wide, riskfit.DEFAULT_FIT, 3)["n"] == 4).all()
    with pytest.raises(InputError, match="min_tests_fit"):
        riskfit.fit_coefficients_experiments(wide, riskfit.DEFAULT_FIT, 2)


# --------------------------------------------------------------------------------------------
# Table 5: energy balance of the tests beside the model's
# --------------------------------------------------------------------------------------------


def test_synthetic_table_flows_through_the_fit_and_the_table_5_comparison(tmp_path):
    energies = [*TEST_E_SI, 25.0, 120.0]  # 25 kJ: below the study's E_SI range
    masses = [TEST_MASS_KG] * (len(energies) - 1) + [2000.0]  # 2000 kg: no mass class
    synthetic_metrics_csv(tmp_path / "synthetic.csv", energies=energies, masses=masses)
    synthetic_simulations().to_parquet(tmp_path / "simulations.parquet")
    crashtest.write_experiments([{"table": "synthetic.csv"}], tmp_path / "experiments.parquet", cwd=tmp_path)
    riskfit.write_fit_experiments(tmp_path / "experiments.parquet", riskfit.DEFAULT_FIT, 5, tmp_path / "coef.csv")
    assert (pd.read_csv(tmp_path / "coef.csv")["status"] == riskfit.FIT_FITTED).all()
    study.write_energy_balance_comparison(tmp_path / "simulations.parquet", tmp_path / "experiments.parquet", 250.0,
                                          tmp_path / "table5.csv")
    table = pd.read_csv(tmp_path / "table5.csv", keep_default_na=False, na_values=[""])
    assert list(table.columns) == list(study.ENERGY_BALANCE_COLUMNS)
    assert len(table) == len(energies)
    inside = table.iloc[:TEST_E_SI.size]
    # the tests' own balance
    np.testing.assert_allclose(inside["E_KB_star_kJ"], TEST_KB_SHARE * TEST_E_SI, rtol=1e-12)
    np.testing.assert_allclose(inside["W_DB_kJ"], (1 - TEST_KB_SHARE) * TEST_E_SI, rtol=1e-12)
    assert inside["W_DAB_kJ"].isna().all() and inside["notes"].str.contains("W_DA not given").all()
    # the model at the same E_SI, from the 1500 kg class only (linear in E_SI, so exact)
    assert (inside["model_struck_mass_kg"] == MODEL_MASS_KG).all() and (inside["model_n_scenarios"] == 28).all()
    np.testing.assert_allclose(inside["model_E_KB_star_kJ"], MODEL_KB_SHARE * TEST_E_SI, rtol=1e-12)
    np.testing.assert_allclose(inside["model_W_DB_kJ"], (1 - MODEL_KB_SHARE) * TEST_E_SI, rtol=1e-12)
    np.testing.assert_allclose(inside["model_W_DAB_kJ"], (1 - MODEL_KB_SHARE + MODEL_DA_SHARE) * TEST_E_SI, rtol=1e-12)
    np.testing.assert_allclose(inside["diff_E_KB_star_kJ"], (MODEL_KB_SHARE - TEST_KB_SHARE) * TEST_E_SI, rtol=1e-9)
    assert inside["method"].str.contains("linearly interpolated in E_SI").all()
    below, heavy = table.iloc[-2], table.iloc[-1]
    assert math.isnan(below["model_E_KB_star_kJ"]) and "not extrapolated" in below["notes"]
    assert math.isnan(heavy["model_struck_mass_kg"]) and "no mass class" in heavy["notes"]


def test_table_5_interpolates_between_scenarios_of_the_class():
    sims = pd.DataFrame({"status": "ok", "struck_mass_kg": 1500.0, "E_SI_kJ": [50.0, 100.0, 100.0, 200.0],
                         "E_KB0_kJ": 0.0, "E_KB_END_kJ": [30.0, 40.0, 50.0, 60.0], "W_DB_kJ": [20.0, 60.0, 50.0, 140.0],
                         "W_DA_kJ": [5.0, 10.0, 12.0, 20.0]})
    tests = pd.DataFrame({"experiment": [0, 1], "status": "ok", "source": "SYNTHETIC", "struck_mass_kg": [1500.0, np.nan],
                          "E_SI_kJ": [75.0, 150.0], "E_KB0_kJ": 0.0, "E_KB_END_kJ": [30.0, 60.0], "W_DB_kJ": [45.0, 90.0],
                          "W_DA_kJ": [8.0, np.nan]})
    table = study.energy_balance_comparison(sims, tests)
    # equal E_SI averaged (100 kJ: E_KB* 45, W_DB 55, W_DA 11), then linear in E_SI
    assert table["model_E_KB_star_kJ"].tolist() == pytest.approx([37.5, 52.5])
    assert table["model_W_DB_kJ"].tolist() == pytest.approx([37.5, 97.5])
    assert table["model_W_DAB_kJ"].tolist() == pytest.approx([37.5 + 8.0, 97.5 + 15.5])
    assert table["W_DAB_kJ"].iloc[0] == 53.0 and table["diff_W_DAB_kJ"].iloc[0] == pytest.approx(45.5 - 53.0)
    assert "struck mass not given" in table["notes"].iloc[1]
    # a test that could not be derived is listed with its error
    failed = pd.DataFrame({"experiment": [0], "status": "failed", "error": "InputError: no lateral acceleration",
                           "source": "nhtsa v1", "E_SI_kJ": np.nan})
    row = study.energy_balance_comparison(sims, pd.concat([failed, tests.assign(experiment=[1, 2])])).iloc[0]
    assert row["notes"] == "test not derived: InputError: no lateral acceleration" and math.isnan(row["E_SI_kJ"])


# --------------------------------------------------------------------------------------------
# Literature reference marks
# --------------------------------------------------------------------------------------------


def _normalised(text: str) -> str:
    return " ".join(text.replace("\u2013", "-").split())


def test_literature_points_are_loaded_by_name_with_their_provenance():
    refs = literature.load_reference_points("literature_reference_points")
    assert Path(refs.source).name == "literature_reference_points.yaml"
    assert sorted(p.reference for p in refs.points) == [22, 28]
    for point in refs.points:
        assert literature.NOT_A_MEASUREMENT in point.label and f"[{point.reference}]" in point.label
        assert point.quote and point.paper_section.startswith("4 Discussion") and point.what
    (ref28,) = refs.by_reference(28)
    assert ref28.mark == "point" and ref28.conversion == {
        "method": "kinetic_energy", "mass_kg": 1500.0, "speed_kmh": 36.0, "paper_E_SI_kJ": 75.0,
        "note": ref28.conversion["note"]}
    assert [(r.quantity, r.ais_level, r.risk_low) for r in ref28.risks] == [("torso", 3, 0.91), ("torso", 4, 0.80)]
    (ref22,) = refs.by_reference(22)
    assert ref22.mark == "interval" and ref22.conversion["delta_v_kmh"] == (32.0, 40.0)
    assert [(r.quantity, r.ais_level, r.risk_low, r.risk_high, r.panels) for r in ref22.risks] == \
        [("joint", 4, 0.05, 0.13, ("torso", "head"))]
    papers = sorted(PAPER.glob("*.txt"))
    if not papers:
        pytest.skip(f"paper text not found at {PAPER} (set SIDECRASH_PAPER)")
    text = _normalised(papers[0].read_text(encoding="utf-8"))
    for point in refs.points:  # every quote is the paper's text (spacing and dashes normalised)
        assert _normalised(point.quote) in text, point.id


def test_ref_28_mark_is_the_papers_75_kJ_conversion():
    marks = literature.place_reference_points("literature_reference_points", synthetic_simulations())
    ref28 = marks.loc[marks["reference"] == 28].set_index("ais_level")
    assert (ref28[["E_SI_low_kJ", "E_SI_high_kJ"]] == 0.5 * 1500.0 * (36.0 / 3.6) ** 2 / 1000.0).all().all()
    assert ref28["E_SI_low_kJ"].iloc[0] == 75.0
    assert ref28.loc[3, "risk_low"] == 0.91 and ref28.loc[4, "risk_high"] == 0.80
    assert (ref28["panel_region"] == "torso").all() and (ref28["mark"] == "point").all()
    assert ref28["quote"].str.contains("36 km/h").all()
    # the point needs no study at all
    alone = literature.ReferenceSet("x", "x", "x", literature.load_reference_points().by_reference(28))
    assert len(literature.place_reference_points(alone)) == 2


def test_ref_22_placement_matches_an_independent_computation_from_the_wdb_fit(tmp_path):
    rng = np.random.default_rng(11)
    e_kb = np.linspace(15.0, 110.0, 16)
    w_db = 1.3 * e_kb + 0.0035 * e_kb ** 2 + rng.normal(0.0, 1.5, e_kb.size)
    sims = pd.DataFrame({"status": "ok", "struck_mass_kg": 1500.0, "E_KB0_kJ": 0.0, "E_KB_END_kJ": e_kb, "W_DB_kJ": w_db})
    sims["E_SI_kJ"] = sims["E_KB_END_kJ"] + sims["W_DB_kJ"]
    sims = pd.concat([sims, sims.assign(struck_mass_kg=1000.0, W_DB_kJ=4.0 * e_kb)], ignore_index=True)  # ignored
    sims.to_parquet(tmp_path / "sims.parquet")
    literature.write_reference_marks("literature_reference_points", tmp_path / "sims.parquet", 2, tmp_path / "marks.csv")
    marks = literature.read_reference_marks(tmp_path / "marks.csv")
    ref22 = marks.loc[marks["reference"] == 22]
    assert sorted(ref22["panel_region"]) == ["head", "torso"] and (ref22["quantity"] == "joint").all()
    # independent: least squares W_DB = c1 E + c2 E^2 through the origin over the 1500 kg class
    c, *_ = np.linalg.lstsq(np.column_stack([e_kb, e_kb ** 2]), w_db, rcond=None)
    dv = np.array([32.0, 40.0]) * 1000.0 / 3600.0
    kb = 0.5 * 1500.0 * dv ** 2 / 1000.0
    e_si = kb + c[0] * kb + c[1] * kb ** 2
    np.testing.assert_allclose(ref22["E_SI_low_kJ"], e_si[0], rtol=1e-9)
    np.testing.assert_allclose(ref22["E_SI_high_kJ"], e_si[1], rtol=1e-9)
    np.testing.assert_allclose(ref22["E_KB_star_low_kJ"], 59.259259259, rtol=1e-9)
    assert (ref22["risk_low"] == 0.05).all() and (ref22["risk_high"] == 0.13).all()
    assert (ref22["W_DB_fit_struck_mass_kg"] == 1500.0).all() and (ref22["W_DB_fit_n"] == 16).all()
    assert not ref22["extrapolated"].any()
    # the same numbers as the study's Table 6 (riskfit.delta_v_table)
    coefficients = pd.DataFrame({"region": ["head", "torso"], "ais_level": [4, 4], "a": [-10.0, -2.5], "b": [0.04, 0.02],
                                 "E_SI_min_kJ": 30.0, "E_SI_max_kJ": 350.0})
    table6 = riskfit.delta_v_table(sims, coefficients, riskfit.DEFAULT_DELTA_V)
    np.testing.assert_allclose(table6["E_SI_kJ"], e_si, rtol=1e-9)
    with pytest.raises(InputError, match="delta_v_wdb"):
        literature.place_reference_points("literature_reference_points")  # ref. [22] needs the study


def _reference_file(tmp_path, change):
    data = yaml.safe_load((ROOT / "sidecrash" / "data" / "literature_reference_points.yaml").read_text(encoding="utf-8"))
    change(data["points"])
    path = tmp_path / "refs.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True), encoding="utf-8")
    return path


@pytest.mark.parametrize("change, field", [
    (lambda p: p[0].update(label="ref. [28], barrier impact"), "points[0].label"),
    (lambda p: p[0].update(label="barrier impact (not a measurement)"), "points[0].label"),
    (lambda p: p[0]["conversion"].update(paper_E_SI_kJ=90.0), "points[0].conversion.paper_E_SI_kJ"),
    (lambda p: p[0]["risks"][0].update(risk=91.0), "points[0].risks[0].risk"),
    (lambda p: p[0]["risks"][0].update(panels=["head"]), "points[0].risks[0].panels"),
    (lambda p: p[1]["risks"][0].update(ais_level=5), "points[1].risks[0].ais_level"),
    (lambda p: p[1]["conversion"].update(method="guess"), "points[1].conversion.method"),
    (lambda p: p[1].pop("quote"), "points[1].quote"),
])
def test_bad_reference_file_names_the_entry(tmp_path, change, field):
    path = _reference_file(tmp_path, change)
    with pytest.raises(InputError) as info:
        literature.load_reference_points(path)
    assert info.value.field == f"{path}: {field}"
    with pytest.raises(InputError) as info:
        literature.check_config(str(path))
    assert info.value.field == f"plots.reference_points: {path}: {field}"


def test_reference_points_config():
    assert literature.check_config(None) is None
    assert len(literature.check_config("literature_reference_points").points) == 2
    with pytest.raises(InputError) as info:
        literature.check_config("no_such_set")
    assert info.value.field == "plots.reference_points"


# --------------------------------------------------------------------------------------------
# Figures 18-19 with crash tests and reference marks
# --------------------------------------------------------------------------------------------


def _study_inputs():
    energy = np.linspace(35.0, 200.0, 12)
    sims = pd.DataFrame({"status": "ok", "struck_mass_kg": 1500.0, "E_SI_kJ": energy, "E_KB0_kJ": 0.0,
                         "E_KB_END_kJ": 0.45 * energy, "W_DB_kJ": 0.55 * energy, "W_DA_kJ": 0.2 * energy,
                         "W_TAB_kJ": 0.01 * energy, "W_FA_kJ": 0.001 * energy, "W_FB_kJ": 0.01 * energy,
                         "W_DB_B1_kJ": 0.05 * energy, "W_DB_B2_kJ": 0.5 * energy})
    for column, (a, b) in TRUE_AB.items():
        sims[column] = expit(a + 0.3 + b * energy)
    return sims, riskfit.fit_coefficients(sims, riskfit.DEFAULT_FIT)


def _legend_labels(ax) -> list[str]:
    """Labels of a panel's artists (the figure shows them in one legend below the panels)."""
    labels = ax.get_legend_handles_labels()[1]
    legend = ax.figure.legends[0]
    assert set(labels) <= {text.get_text() for text in legend.get_texts()}
    return labels


def test_risk_figures_show_experiments_and_cited_marks_apart(tmp_path):
    sims, coefficients = _study_inputs()
    marks = literature.place_reference_points("literature_reference_points", sims)
    synthetic_metrics_csv(tmp_path / "synthetic.csv")
    experiments = crashtest.experiments_table([{"table": str(tmp_path / "synthetic.csv")}])
    fitted = riskfit.fit_coefficients_experiments(experiments, riskfit.DEFAULT_FIT, 5)
    fig = plotting.fig_risk(sims, coefficients, "torso", figure_number="18", experiments=experiments,
                            experiment_coefficients=fitted, marks=marks)
    ais3, ais4 = fig.axes[:2]
    labels3, labels4 = _legend_labels(ais3), _legend_labels(ais4)
    assert "ref. [28], barrier impact (not a measurement)" in labels3
    assert any(label.startswith("ref. [22]") and "not a measurement" in label for label in labels4)
    assert not any("[22]" in label for label in labels3)
    assert f"crash tests (n = {TEST_E_SI.size})" in labels3
    assert any(label.startswith("crash tests, eq. 27: a = -1.4") for label in labels3)
    assert any(label.startswith("model, joint AIS4+") for label in labels4)
    # the reference point has its own marker, unlike any data point; ref. [22] is a box
    star = [c for c in ais3.collections if isinstance(c, PathCollection) and c.get_label().startswith("ref. [28]")]
    data = [c for c in ais3.collections if isinstance(c, PathCollection) and not c.get_label().startswith("ref.")]
    assert len(star) == 1 and data
    assert all(c.get_paths()[0].vertices.shape != star[0].get_paths()[0].vertices.shape for c in data)
    boxes = [p for p in ais4.patches if isinstance(p, Rectangle) and p.get_label().startswith("ref. [22]")]
    assert len(boxes) == 1
    ref22 = marks.loc[(marks["reference"] == 22) & (marks["panel_region"] == "torso")].iloc[0]
    assert boxes[0].get_x() == pytest.approx(ref22["E_SI_low_kJ"])
    assert boxes[0].get_width() == pytest.approx(ref22["E_SI_high_kJ"] - ref22["E_SI_low_kJ"])
    assert boxes[0].get_y() == pytest.approx(5.0) and boxes[0].get_height() == pytest.approx(8.0)
    plotting.plt.close(fig)
    # without crash tests: the marks still render, no crash-test entries
    empty = crashtest.experiments_table([])
    fig = plotting.fig_risk(sims, coefficients, "head", experiments=empty,
                            experiment_coefficients=riskfit.fit_coefficients_experiments(empty, riskfit.DEFAULT_FIT, 5),
                            marks=marks)
    labels = [label for ax in fig.axes for label in _legend_labels(ax)]
    assert not any(label.startswith("crash tests") for label in labels)
    assert sum(label.startswith("ref. [22]") for label in labels) == 1  # head AIS4+ only
    plotting.plt.close(fig)


def test_plot_study_writes_the_figures_with_every_input(tmp_path):
    sims, coefficients = _study_inputs()
    sims.to_parquet(tmp_path / "sims.parquet")
    riskfit.write_coefficients(coefficients, tmp_path / "coef.csv")
    synthetic_metrics_csv(tmp_path / "synthetic.csv", energies=TEST_E_SI[:3])  # too few: not fitted
    crashtest.write_experiments([{"table": str(tmp_path / "synthetic.csv")}], tmp_path / "exp.parquet")
    riskfit.write_fit_experiments(tmp_path / "exp.parquet", riskfit.DEFAULT_FIT, 5, tmp_path / "exp_coef.csv")
    literature.write_reference_marks(None, None, 2, tmp_path / "none.csv")
    assert literature.read_reference_marks(tmp_path / "none.csv").empty
    literature.write_reference_marks("literature_reference_points", tmp_path / "sims.parquet", 2, tmp_path / "marks.csv")
    outputs = {name: tmp_path / f"{name}.png" for name in plotting.STUDY_FIGURES}
    plotting.plot_study(tmp_path / "sims.parquet", tmp_path / "coef.csv", outputs, dpi=40,
                        experiments_path=tmp_path / "exp.parquet", experiment_coefficients_path=tmp_path / "exp_coef.csv",
                        marks_path=tmp_path / "marks.csv")
    for path in outputs.values():
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


