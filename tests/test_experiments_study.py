"""Crash tests in the study: the experiments table, its eq.-27 fit, the Table-5 comparison, the
cited literature reference marks of Figs. 18-19 and the ``experiments`` configuration.

Inputs:

* SYNTHETIC metrics tables written into ``tmp_path`` (``source`` = "SYNTHETIC ...", a comment
  line saying so; NOT crash-test data): risks that follow eq. 27 exactly with known a, b, and
  energies whose split E_KB* / W_DB is known;
* SYNTHETIC study tables (no simulation): E_KB* and W_DB as known functions of E_SI;
* the bundled literature file (its reference marks in Figs. 18-19);
* the REAL frontal NHTSA test 10146 at ``$SIDECRASH_NHTSA_DATA`` (default
  ``<repo>/../shared/data``), which an ``nhtsa`` entry must record as failed (not a side test).
"""
from __future__ import annotations

import copy
import math
import os
from pathlib import Path

import jsonschema
import numpy as np
import pandas as pd
import pytest
import yaml
from matplotlib.collections import PathCollection
from matplotlib.patches import Rectangle
from scipy.special import expit

from sidecrash import experiment, literature, plotting
from sidecrash.analysis import energy_balance, riskfit
from sidecrash.study import experiments as study
from sidecrash.study.grid import INPUT_COLUMNS
from sidecrash.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
NHTSA_DATA = Path(os.environ.get("SIDECRASH_NHTSA_DATA", ROOT.parent / "shared" / "data"))

SYNTHETIC = "SYNTHETIC fixture of tests/test_experiments_study.py, not a crash test"

#: Known eq.-27 coefficients of the synthetic tests, per risk column: a [-], b [1/kJ].
TRUE_AB = {"P_head_AIS2": (-6.5, 0.032), "P_head_AIS3": (-8.5, 0.036), "P_head_AIS4": (-10.5, 0.041),
           "P_torso_AIS3": (-1.4, 0.021), "P_torso_AIS4": (-2.9, 0.024)}

#: Energies of the synthetic tests [kJ] (within the default fit interval 30-350 kJ).
TEST_E_SI = np.array([45.0, 60.0, 80.0, 95.0, 120.0, 150.0, 180.0, 220.0])

#: Struck-car mass of the synthetic tests [kg] and their share of E_KB* in E_SI [-].
TEST_MASS_KG, TEST_KB_SHARE = 1560.0, 0.45

#: Synthetic study: E_KB* = MODEL_KB_SHARE E_SI, W_DA = MODEL_DA_SHARE E_SI for struck mass
#: 1500 kg over 30-300 kJ; a decoy class of 1100 kg with other shares that must be ignored.
MODEL_KB_SHARE, MODEL_DA_SHARE, MODEL_MASS_KG = 0.4, 0.15, 1500.0


def synthetic_metrics_csv(path: Path, energies=TEST_E_SI, masses=None, drop=()) -> Path:
    """A SYNTHETIC table of derived metrics (CSV) whose risks follow eq. 27 exactly."""
    masses = [TEST_MASS_KG] * len(energies) if masses is None else masses
    frame = pd.DataFrame({"source": [f"{SYNTHETIC} #{k}" for k in range(len(energies))],
                          "struck_mass_kg": masses, "E_SI_kJ": energies, "E_KB0_kJ": 0.0,
                          "E_KB_END_kJ": TEST_KB_SHARE * np.asarray(energies),
                          "W_DB_kJ": (1.0 - TEST_KB_SHARE) * np.asarray(energies)})
    for column, (a, b) in TRUE_AB.items():
        frame[column] = expit(a + b * np.asarray(energies))
    frame = frame.drop(columns=list(drop))
    path.write_text(f"# {SYNTHETIC}: risks exact eq. 27 with known a, b\n" + frame.to_csv(index=False, float_format="%.17g"),
                    encoding="utf-8")
    return path


def synthetic_simulations() -> pd.DataFrame:
    """A SYNTHETIC study table (no simulation): known energy split, two struck-mass classes."""
    e_si = np.linspace(30.0, 300.0, 28)
    main = pd.DataFrame({"status": "ok", "struck_mass_kg": MODEL_MASS_KG, "E_SI_kJ": e_si, "E_KB0_kJ": 0.0,
                         "E_KB_END_kJ": MODEL_KB_SHARE * e_si, "W_DB_kJ": (1 - MODEL_KB_SHARE) * e_si,
                         "W_DA_kJ": MODEL_DA_SHARE * e_si})
    decoy = main.assign(struck_mass_kg=1100.0, E_KB_END_kJ=0.7 * e_si, W_DB_kJ=0.3 * e_si, W_DA_kJ=0.5 * e_si)
    failed = main.iloc[:1].assign(status="failed", E_SI_kJ=100.0, E_KB_END_kJ=np.nan, W_DB_kJ=np.nan, W_DA_kJ=np.nan)
    return pd.concat([main, decoy, failed], ignore_index=True)


def experiments_config(**changes):
    cfg = copy.deepcopy(study.DEFAULT_EXPERIMENTS)
    cfg.update(changes)
    return cfg


# --------------------------------------------------------------------------------------------
# Experiments table
# --------------------------------------------------------------------------------------------


def test_experiments_table_from_a_synthetic_metrics_table(tmp_path, default_result):
    synthetic_metrics_csv(tmp_path / "synthetic.csv")
    out = tmp_path / "results" / "experiments.parquet"
    # a relative path is resolved against the working directory (here: cwd=tmp_path)
    frame = study.write_experiments([{"table": "synthetic.csv"}], out, cwd=tmp_path)
    stored = pd.read_parquet(out)
    pd.testing.assert_frame_equal(stored, frame, check_dtype=False)
    assert len(stored) == TEST_E_SI.size
    assert list(stored.columns[:len(study.EXPERIMENT_COLUMNS)]) == list(study.EXPERIMENT_COLUMNS)
    assert (stored["status"] == "ok").all() and stored["error"].isna().all()
    assert stored["source"].str.startswith("SYNTHETIC").all()
    assert stored["experiment"].tolist() == list(range(TEST_E_SI.size))
    assert set(stored["input_kind"]) == {"table"} and set(stored["input_path"]) == {"synthetic.csv"}
    np.testing.assert_allclose(stored["E_SI_kJ"], TEST_E_SI)
    np.testing.assert_allclose(stored["P_torso_AIS3"], expit(-1.4 + 0.021 * TEST_E_SI), rtol=1e-12)
    # same column names as the study table: its summary and input columns (plus source and the
    # bookkeeping columns)
    assert set(study.EXPERIMENT_METRICS) <= set(default_result.summary) | set(INPUT_COLUMNS)
    # the table written twice is byte-identical
    study.write_experiments([{"table": "synthetic.csv"}], tmp_path / "again.parquet", cwd=tmp_path)
    assert (tmp_path / "again.parquet").read_bytes() == out.read_bytes()


def test_empty_experiments_give_an_empty_table_with_the_columns(tmp_path):
    frame = study.write_experiments([], tmp_path / "experiments.parquet")
    stored = pd.read_parquet(tmp_path / "experiments.parquet")
    assert len(frame) == len(stored) == 0
    assert [*study.EXPERIMENT_COLUMNS, *study.EXPERIMENT_METRICS] == list(stored.columns[:-1])
    coefficients = riskfit.fit_coefficients_experiments(stored, riskfit.DEFAULT_FIT, 5)
    assert (coefficients["status"] == riskfit.FIT_TOO_FEW).all() and (coefficients["n"] == 0).all()
    table = energy_balance.energy_balance_comparison(synthetic_simulations(), stored)
    assert list(table.columns) == list(energy_balance.ENERGY_BALANCE_COLUMNS) and table.empty


def test_yaml_table_without_E_SI_gets_it_from_eq_2(tmp_path):
    rows = [{"source": f"{SYNTHETIC} A", "E_KB0_kJ": 1.0, "E_KB_END_kJ": 31.0, "W_DB_kJ": 40.0},
            {"source": f"{SYNTHETIC} B", "E_KB_END_kJ": 20.0, "W_DB_kJ": 25.0}]
    (tmp_path / "parts.yaml").write_text(yaml.safe_dump(rows))
    frame = study.experiments_table([{"table": str(tmp_path / "parts.yaml")}])
    assert frame["E_SI_kJ"].tolist() == [70.0, 45.0]
    assert "eq. 2" in frame["notes"].iloc[0] and "E_KB0_kJ = 0" in frame["notes"].iloc[1]


def test_nhtsa_entry_passes_its_options_and_records_failures(tmp_path, monkeypatch):
    download = tmp_path / "v99999"
    download.mkdir()
    calls = []

    def fake(path, **options):
        calls.append((Path(path), options))
        if options.get("seat") == "02":
            raise InputError("seat", "02", "a seat with a dummy")
        return {"source": "NHTSA test 99999 (SYNTHETIC stand-in)", "test_no": 99999.0, "E_SI_kJ": 90.0,
                "E_KB0_kJ": 0.0, "E_KB_END_kJ": 40.0, "W_DB_kJ": 50.0, "P_torso_AIS3": 0.3, "notes": "",
                "W_DB_method": "profile"}

    monkeypatch.setattr(experiment, "metrics_from_test", fake)
    tests = [{"nhtsa": "v99999", "options": {"seat": "01", "side": "left", "params": "sedan-2001",
                                             "crush": {"crush_mm": [100, 200, 100], "width_m": 1.2, "source": "SYNTHETIC"},
                                             "crash3": None, "elastic_fraction": 0.1, "t_end_s": 0.06,
                                             "kinematics_channels": [7], "assume_es2re": True}},
             {"nhtsa": str(download), "options": {"seat": "02"}}]
    frame = study.experiments_table(tests, cwd=tmp_path)
    assert calls[0][0] == download and calls[1][0] == download
    options = calls[0][1]
    assert isinstance(options["crush"], experiment.CrushProfile)
    assert options["crush"].crush_m == pytest.approx((0.1, 0.2, 0.1)) and options["crush"].width_m == 1.2
    assert {k: options[k] for k in ("seat", "side", "elastic_fraction", "t_end_s", "kinematics_channels")} == \
        {"seat": "01", "side": "left", "elastic_fraction": 0.1, "t_end_s": 0.06, "kinematics_channels": [7]}
    assert frame["status"].tolist() == ["ok", "failed"]
    assert frame["E_SI_kJ"].iloc[0] == 90.0 and math.isnan(frame["E_SI_kJ"].iloc[1])
    assert frame["error"].iloc[1].startswith("InputError: seat") and frame["error"].iloc[0] is None
    assert frame["W_DB_method"].tolist() == ["profile", ""]


def test_real_frontal_nhtsa_test_is_recorded_as_failed():
    folder = NHTSA_DATA / "nhtsa-v10146-frontal-subset"
    if not folder.is_dir():
        pytest.skip(f"real NHTSA data not found at {folder} (set SIDECRASH_NHTSA_DATA)")
    frame = study.experiments_table([{"nhtsa": str(folder)}])
    assert frame["status"].tolist() == ["failed"]
    assert "TSTCFN" in frame["error"].iloc[0] and "not a side test" in frame["error"].iloc[0]


# --------------------------------------------------------------------------------------------
# Eq.-27 fit of the experiments
# --------------------------------------------------------------------------------------------


def test_fit_on_experiments_recovers_known_a_b(tmp_path):
    synthetic_metrics_csv(tmp_path / "synthetic.csv")
    study.write_experiments([{"table": str(tmp_path / "synthetic.csv")}], tmp_path / "experiments.parquet")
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
    frame = study.experiments_table([{"table": str(tmp_path / "few.csv")}])
    table = riskfit.fit_coefficients_experiments(frame, riskfit.DEFAULT_FIT, 5).set_index(["region", "ais_level"])
    assert (table["status"] == riskfit.FIT_TOO_FEW).all()
    assert table.loc[("torso", 3), "n"] == 4 and table.loc[("head", 2), "n"] == 0
    assert "4 successful test(s)" in table.loc[("torso", 3), "reason"]
    assert "experiments.min_tests_fit = 5" in table.loc[("torso", 3), "reason"]
    assert table[["a", "b", "se_a", "deviance"]].isna().all().all()
    assert riskfit.fitted_rows(table.reset_index()).empty
    # enough tests at one energy only: a failed fit with the reason, not an exception
    synthetic_metrics_csv(tmp_path / "flat.csv", energies=[100.0] * 5)
    flat = study.experiments_table([{"table": str(tmp_path / "flat.csv")}])
    table = riskfit.fit_coefficients_experiments(flat, riskfit.DEFAULT_FIT, 5)
    assert (table["status"] == riskfit.FIT_FAILED).all()
    assert table["reason"].str.contains("distinct energies").all()
    # tests outside the fit interval and failed tests do not count
    synthetic_metrics_csv(tmp_path / "wide.csv", energies=[10.0, 20.0, *TEST_E_SI[:4], 400.0])
    wide = study.experiments_table([{"table": str(tmp_path / "wide.csv")}])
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
    study.write_experiments([{"table": "synthetic.csv"}], tmp_path / "experiments.parquet", cwd=tmp_path)
    riskfit.write_fit_experiments(tmp_path / "experiments.parquet", riskfit.DEFAULT_FIT, 5, tmp_path / "coef.csv")
    assert (pd.read_csv(tmp_path / "coef.csv")["status"] == riskfit.FIT_FITTED).all()
    energy_balance.write_energy_balance_comparison(tmp_path / "simulations.parquet", tmp_path / "experiments.parquet", 250.0,
                                          tmp_path / "table5.csv")
    table = pd.read_csv(tmp_path / "table5.csv", keep_default_na=False, na_values=[""])
    assert list(table.columns) == list(energy_balance.ENERGY_BALANCE_COLUMNS)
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
    experiments = study.experiments_table([{"table": str(tmp_path / "synthetic.csv")}])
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
    empty = study.experiments_table([])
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
    study.write_experiments([{"table": str(tmp_path / "synthetic.csv")}], tmp_path / "exp.parquet")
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


# --------------------------------------------------------------------------------------------
# Configuration of the experiments
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("changes, field", [
    ({"tests": [{"tabel": "x.csv"}]}, "experiments.tests[0].tabel"),
    ({"tests": [{"table": "missing.csv"}]}, "experiments.tests[0].table"),
    ({"tests": [{"nhtsa": "missing-folder"}]}, "experiments.tests[0].nhtsa"),
    ({"tests": [{"table": "ok.csv", "nhtsa": "folder"}]}, "experiments.tests[0]"),
    ({"tests": [{}]}, "experiments.tests[0]"),
    ({"tests": ["ok.csv"]}, "experiments.tests[0]"),
    ({"tests": [{"table": "ok.csv", "options": {"seat": "01"}}]}, "experiments.tests[0].options"),
    ({"tests": [{"table": "notes.txt"}]}, "experiments.tests[0].table"),
    ({"tests": [{"nhtsa": "folder", "options": {"sede": "01"}}]}, "experiments.tests[0].options.sede"),
    ({"tests": [{"nhtsa": "folder", "options": {"side": "top"}}]}, "experiments.tests[0].options.side"),
    ({"tests": [{"nhtsa": "folder", "options": {"params": "no-such-set"}}]}, "experiments.tests[0].options.params"),
    ({"tests": [{"nhtsa": "folder", "options": {"elastic_fraction": 1.0}}]}, "experiments.tests[0].options.elastic_fraction"),
    ({"tests": [{"nhtsa": "folder", "options": {"crush": "measured"}}]}, "experiments.tests[0].options.crush"),
    ({"tests": [{"nhtsa": "folder", "options": {"crush": {"crush_mm": [100, -1], "width_m": 1.0}}}]},
     "experiments.tests[0].options.crush.crush_mm[1]"),
    ({"tests": [{"nhtsa": "folder", "options": {"crush": {"crush_mm": [100, 200]}}}]}, "experiments.tests[0].options.crush"),
    ({"tests": [{"nhtsa": "folder", "options": {"crash3": {"A_N_per_m": 1.0, "B_N_per_m2": -5.0}}}]},
     "experiments.tests[0].options.crash3.B_N_per_m2"),
    ({"tests": [{"nhtsa": "folder", "options": {"kinematics_channels": [0]}}]},
     "experiments.tests[0].options.kinematics_channels"),
    ({"tests": [{"nhtsa": "folder", "options": {"assume_es2re": "yes"}}]}, "experiments.tests[0].options.assume_es2re"),
    ({"tests": [{"table": "bad.csv"}]}, "experiments.tests[0].table: {bad}:3: column 'P_torso_AIS3'"),
    ({"tests": "ok.csv"}, "experiments.tests"),
    ({"min_tests_fit": 2}, "experiments.min_tests_fit"),
    ({"min_tests_fit": 5.0}, "experiments.min_tests_fit"),
    ({"mass_class_tolerance_kg": 0.0}, "experiments.mass_class_tolerance_kg"),
    ({"bogus": 1}, "experiments.bogus"),
])
def test_bad_experiments_config_names_the_key(tmp_path, changes, field):
    synthetic_metrics_csv(tmp_path / "ok.csv")
    (tmp_path / "notes.txt").write_text("source\nx\n")
    (tmp_path / "bad.csv").write_text("source,P_torso_AIS3\nSYNTHETIC,0.2\nSYNTHETIC,33\n")
    (tmp_path / "folder").mkdir()
    with pytest.raises(InputError) as info:
        study.check_experiments(experiments_config(**changes), cwd=tmp_path)
    assert info.value.field == field.format(bad=tmp_path / "bad.csv")
    assert len(str(info.value).splitlines()) == 1


def test_good_experiments_config(tmp_path):
    synthetic_metrics_csv(tmp_path / "ok.csv")
    (tmp_path / "v1").mkdir()
    entries = study.check_experiments(experiments_config(tests=[
        {"table": "ok.csv"}, {"nhtsa": str(tmp_path / "v1"), "options": {"crush": "test", "seat": 1}}]), cwd=tmp_path)
    assert [(e.kind, e.path, e.resolved) for e in entries] == [("table", "ok.csv", tmp_path / "ok.csv"),
                                                              ("nhtsa", str(tmp_path / "v1"), tmp_path / "v1")]
    assert entries[1].options == {"crush": "test", "seat": 1}
    assert study.experiment_input_files(experiments_config(tests=[{"table": "ok.csv"}]), cwd=tmp_path) == ["ok.csv"]
    assert study.check_experiments(study.DEFAULT_EXPERIMENTS) == []


def test_schema_accepts_the_documented_entries_and_rejects_typos():
    validator = jsonschema.Draft202012Validator(yaml.safe_load(SCHEMA.read_text(encoding="utf-8")))
    good = {"experiments": {"tests": [{"table": "t.csv"}, {"nhtsa": "v1", "options": {
        "params": "sedan-2001", "seat": "01", "side": "left", "crush": {"crush_mm": [1, 2], "width_m": 1.0},
        "crash3": None, "elastic_fraction": None, "crush_centre_u_m": 0.0, "t_end_s": None,
        "kinematics_channels": None, "assume_es2re": False}}], "min_tests_fit": 3, "mass_class_tolerance_kg": 100.0},
        "plots": {"reference_points": None}}
    validator.validate(good)
    assert set(good["experiments"]["tests"][1]["options"]) == set(study.EXPERIMENT_OPTIONS)
    for bad in ({"experiments": {"tests": [{"tabel": "t.csv"}]}}, {"experiments": {"tests": [{}]}},
                {"experiments": {"min_tests_fit": 2}}, {"experiments": {"tests": [{"nhtsa": "v", "options": {"x": 1}}]}},
                {"plots": {"reference_points": ""}}):
        assert not validator.is_valid(bad), bad
