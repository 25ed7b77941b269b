"""End-to-end test of the Snakemake workflow on the CI grid (config/ci.yaml).

The workflow (Snakefile, workflow/, config/) is copied into a temporary folder and run there
with the venv's snakemake: once uninterrupted, and once killed midway (SIGKILL to the whole
process group after a few chunks are written) and restarted; both must end with byte-identical
``simulations.parquet``, ``risk_coefficients.csv`` and ``delta_v_table.csv``. The CI grid has
no crash tests (the default); one more short run on a copy adds a SYNTHETIC metrics table and
reruns only the experiment rules and the study figures.

After a SIGKILL Snakemake leaves its lock and marks the jobs that were running as incomplete,
so the restart is ``snakemake --unlock`` followed by the run with ``--rerun-incomplete`` (a
SIGTERM or Ctrl-C lets Snakemake clean up, and a plain rerun suffices).
"""
from __future__ import annotations

import hashlib
import json
import os
import shutil
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest
import yaml
from PIL import Image

import sidecrash
from sidecrash import literature, plotting, provenance, reporting
from sidecrash.plotting import animation
from sidecrash.analysis import delta_v, riskfit
from sidecrash.analysis.energy_balance import ENERGY_BALANCE_COLUMNS
from sidecrash.columns import STATUS_OK
from sidecrash.crashtest import EXPERIMENT_METRICS
from sidecrash.study.gather import DAMAGED_FOLDER
from sidecrash.study.grid import INPUT_COLUMNS

from workflow_runs import CI_ARGS, ROOT, SNAKEMAKE, XDIST_GROUP
from workflow_runs import copy_workflow as _copy_workflow
from workflow_runs import git as _git

pytestmark = [pytest.mark.slow, pytest.mark.xdist_group(XDIST_GROUP)]

#: Scenarios and chunks of the CI grid (4 speeds x 3 masses, 3 per chunk).
CI_SCENARIOS, CI_CHUNKS = 12, 4

#: Time limits [s]: one whole run, and waiting for the chunks before the kill.
RUN_TIMEOUT_S, KILL_WAIT_TIMEOUT_S = 300, 240

#: Chunk outputs to wait for before killing the run.
CHUNKS_BEFORE_KILL = 2

#: Poll interval while waiting for the chunk outputs [s].
POLL_S = 0.1

#: Limits of the example animation: frames and bytes (small enough for the report).
MIN_ANIMATION_FRAMES, MAX_ANIMATION_FRAMES, MAX_ANIMATION_BYTES = 10, 60, 3_000_000

COMPARED = ("results/ci/simulations.parquet", "results/ci/risk_coefficients.csv", "results/ci/delta_v_table.csv")


def _snakemake(cwd: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    proc = subprocess.run([SNAKEMAKE, *args], cwd=cwd, capture_output=True, text=True, timeout=RUN_TIMEOUT_S)
    if check and proc.returncode != 0:
        pytest.fail(f"snakemake {' '.join(args)} failed ({proc.returncode}):\n{proc.stderr[-4000:]}")
    return proc


@pytest.fixture(scope="module")
def clean_run(ci_workflow_run):
    """The CI workflow run once from scratch, uninterrupted (its folder; the session's run,
    shared with tests/test_slurm.py)."""
    return ci_workflow_run


def test_simulations_table(clean_run):
    frame = pd.read_parquet(clean_run / "results" / "ci" / "simulations.parquet")
    assert len(frame) == CI_SCENARIOS
    assert list(frame.columns[:len(INPUT_COLUMNS)]) == list(INPUT_COLUMNS)
    for column in ("status", "error", "scenario_json", "E_SI_kJ", "W_DB_kJ", "W_DB_B3_kJ", "E_KB_END_kJ",
                   "W_DA_kJ", "W_TAB_kJ", "W_FB_kJ", "HIC36", "rib_deflection_mm", "P_head_AIS2",
                   "P_head_AIS4", "P_torso_AIS3", "P_torso_AIS4", "P_joint_AIS4"):
        assert column in frame.columns, column
    assert (frame["status"] == STATUS_OK).all(), frame.loc[frame["status"] != STATUS_OK, "error"].tolist()
    assert frame["scenario_id"].is_unique
    assert sorted(frame["chunk"].unique()) == list(range(CI_CHUNKS))
    # NaN is allowed only where it means "did not happen": event times and the restitution
    # (no separation within t_max).
    numeric = frame.select_dtypes("number")
    # A dummy contact that never closes (the head and the window at low speed) has no closing
    # speed at its first touch either: v_<contact>_contact_m_s is NaN with its t_<contact>_contact_s.
    numeric = numeric.loc[:, ~numeric.columns.str.match(r"^(t_\w+_s|v_\w+_contact_m_s|restitution)$")]
    # The permanent crush is left once the cars have separated: NaN in a run that ends with the
    # cars still touching (separated = 0; the structure default's slow spring-back at low speed),
    # finite in every run that separates.
    permanent = numeric.columns[numeric.columns.str.match(r"^(permanent_crush_\w+_m|intrusion_permanent_m)$")]
    assert len(permanent) > 1
    apart = frame["separated"] == 1
    assert np.isfinite(numeric.loc[apart, permanent].to_numpy()).all()
    assert numeric.loc[~apart, permanent].isna().all().all()
    numeric = numeric.drop(columns=permanent)
    bad = numeric.columns[~np.isfinite(numeric.to_numpy()).all(axis=0)].tolist()
    assert not bad, bad
    assert {"E_SI_kJ", "W_DB_kJ", "HIC36", "P_torso_AIS3"} <= set(numeric.columns)
    assert np.isfinite(frame["t_END_s"]).all()
    assert (frame["E_SI_kJ"] > 0).all()
    risks = frame.filter(regex=r"^P_(head|torso|joint)_AIS\d$")
    assert ((risks >= 0) & (risks <= 1)).all().all()
    assert frame["impact_energy_kJ"].between(30.0, 350.0).all()
    grid = json.loads((clean_run / "results" / "ci" / "grid.json").read_text())
    assert grid["n_chunks"] == CI_CHUNKS and len(grid["scenarios"]) == CI_SCENARIOS


def test_risk_coefficients(clean_run):
    table = pd.read_csv(clean_run / "results" / "ci" / "risk_coefficients.csv")
    assert list(table.columns) == list(riskfit.COEFFICIENT_COLUMNS)
    # The configured head and torso levels, then the registry's other regions at their curves' levels.
    assert list(zip(table["region"], table["ais_level"])) == [("head", 2), ("head", 3), ("head", 4),
                                                              ("torso", 3), ("torso", 4), ("abdomen", 3),
                                                              ("pelvis", 3)]
    numbers = table.drop(columns=["region"])
    assert np.isfinite(numbers.to_numpy(dtype=float)).all()
    assert (table["b"] > 0).all()
    assert (table["se_a"] > 0).all() and (table["se_b"] > 0).all()
    assert ((table["b_ci_low"] < table["b"]) & (table["b"] < table["b_ci_high"])).all()
    assert (table["n"] >= riskfit.MIN_FIT_POINTS).all() and (table["n"] <= CI_SCENARIOS).all()


def test_delta_v_table(clean_run):
    table = pd.read_csv(clean_run / "results" / "ci" / "delta_v_table.csv")
    config = yaml.safe_load((clean_run / "config" / "ci.yaml").read_text())["delta_v"]
    assert table["delta_v_kmh"].tolist() == config["delta_v_kmh"]
    for column in ("E_KB_star_kJ", "W_DB_kJ", "E_SI_kJ", "P_head_AIS3", "P_torso_AIS4", "P_joint_AIS3",
                   "P_joint_AIS4", "extrapolated"):
        assert column in table.columns, column
    np.testing.assert_allclose(table["E_SI_kJ"], table["E_KB_star_kJ"] + table["W_DB_kJ"], rtol=1e-9)
    risks = table.filter(regex=r"^P_")
    inside = ~table["extrapolated"].astype(bool)
    assert inside.any()
    assert ((risks[inside] >= 0) & (risks[inside] <= 1)).all().all()
    # a row beyond the model data gives no risk, and says why
    assert risks[~inside].isna().all().all()
    assert table.loc[~inside, "note"].str.startswith("beyond the model data").all()
    assert (table["W_DB_kJ"].dropna() > 0).all()


def test_figures_example_and_report(clean_run):
    for name in (*plotting.STUDY_FIGURES, *plotting.EXAMPLE_FIGURES):
        path = clean_run / "reports" / "ci" / "figures" / f"{name}.png"
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
    summary = json.loads((clean_run / "results" / "ci" / "example" / "summary.json").read_text())
    assert summary["scenario"]["striking"]["speed_kmh"] == 48.0
    example = pd.read_parquet(clean_run / "results" / "ci" / "example" / "timeseries.parquet")
    assert {"t_s", "E_KA_kJ", "W_DB_kJ", "rib_deflection_mm", "a_head_g"} <= set(example.columns)
    _snakemake(clean_run, *CI_ARGS, "--report", "reports/ci/report.html")
    report = (clean_run / "reports" / "ci" / "report.html").read_text(encoding="utf-8")
    # the front page (paper versus model, provenance) and the HTML tables are in the report
    assert "Paper versus model" in report and "Provenance" in report
    for page in ("paper_vs_model", "risk_coefficients", "delta_v_table", "provenance", "example_animation"):
        assert f"tables/{page}.html" in report, page


def test_ci_run_leaves_git_status_clean(clean_run):
    """The CI config writes only into results/ci/ and reports/ci/ (git-ignored): the committed
    figures of the default study (reports/study/figures/) are untouched."""
    assert (clean_run / "reports" / "ci" / "report.html").exists()  # after test_figures_example_and_report
    assert _git(clean_run, "status", "--porcelain", "--untracked-files=all") == ""
    committed = sorted((clean_run / "reports" / "study" / "figures").glob("*"))
    assert committed and all(p.stat().st_mtime_ns < (clean_run / "results" / "ci" / "grid.json").stat().st_mtime_ns
                             for p in committed)


def _undocumented_columns(results: Path, prefix: str = "") -> list[str]:
    """Columns of the tables under ``results`` (a results folder, or its sub-folder ``prefix``)
    that docs/columns.md (sidecrash.columns) does not document for their file, and tables it
    does not know."""
    from sidecrash import columns

    missing = []
    for path in sorted([*results.rglob("*.csv"), *results.rglob("*.parquet")]):
        relative = prefix + path.relative_to(results).as_posix()
        key = columns.output_file(relative)
        if key is None:
            missing.append(f"{relative}: a table docs/columns.md does not list")
            continue
        names = pd.read_csv(path, nrows=0).columns if path.suffix == ".csv" else pq.read_schema(path).names
        missing += [f"{relative}: {name}" for name in names if columns.describe_column(key, name) is None]
    return missing


def test_every_output_column_is_documented(clean_run):
    results = clean_run / "results" / "ci"
    assert (results / "simulations.parquet").exists() and len(list(results.rglob("*.csv"))) >= 5
    missing = _undocumented_columns(results)
    assert not missing, "not in docs/columns.md (sidecrash.columns.COLUMN_GROUPS):\n" + "\n".join(missing)


def test_report_in_a_browser(clean_run, tmp_path):
    """The report's front page and every result opened in it (one load of the report, each result
    with its own time limit), and every table page on its own (its own time limit), rendered by
    headless Chromium (tests/report_browser.py): no JavaScript error, no blank page, no result
    that does not show, no table wider than the window."""
    import report_browser as rb

    browser = rb.find_chromium()
    if browser is None:
        if os.environ.get("SIDECRASH_REQUIRE_CHROMIUM") == "1":
            pytest.fail("SIDECRASH_REQUIRE_CHROMIUM=1 but no chromium on PATH (.ci/provision-chromium installs it)")
        pytest.skip("no chromium on PATH (apt-get install chromium; CI provisions it with .ci/provision-chromium)")
    report = clean_run / "reports" / "ci" / "report.html"
    if not report.exists():
        _snakemake(clean_run, *CI_ARGS, "--report", "reports/ci/report.html")
    problems = rb.check_report(browser, report, tmp_path)
    assert len(rb.report_results(report)) >= 10, "the report lists its results"
    tables = sorted((clean_run / "reports" / "ci" / "tables").glob("*.html"))
    assert tables, "no table pages"
    pages = []
    for table in tables:
        page = tmp_path / f"table_{table.name}"
        page.write_text(rb.instrument(table.read_text(encoding="utf-8")), encoding="utf-8")
        pages.append(page)
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=2) as pool:
        checks = list(pool.map(lambda page: rb.render(browser, page, page.name.removeprefix("table_")), pages))
    for check in checks:
        problems += check.problems()
    assert not problems, "\n".join(problems)


def test_provenance_file_and_parquet_metadata(clean_run):
    record = json.loads((clean_run / "results" / "ci" / "provenance.json").read_text())
    assert record["sidecrash_version"] == sidecrash.__version__
    assert record["git_commit"] == provenance.NOT_A_GIT_CHECKOUT or len(record["git_commit"]) == 40
    assert record["config"]["output"]["name"] == "ci" and record["config"]["study"]["chunk_size"] == 3
    assert record["config_sha256"] == provenance.config_hash(record["config"])
    assert [s["name"] for s in record["parameter_sets"]] == ["sedan-2001"]
    expected = hashlib.sha256((ROOT / "sidecrash" / "data" / "params" / "sedan-2001.yaml").read_bytes()).hexdigest()
    assert record["parameter_sets"][0]["sha256"] == expected
    assert record["packages"]["numpy"] == np.__version__ and record["packages"]["pandas"] == pd.__version__
    for name in ("simulations.parquet", "chunks/chunk_0000.parquet", "example/timeseries.parquet", "experiments.parquet"):
        meta = pq.read_schema(clean_run / "results" / "ci" / name).metadata
        assert meta[b"sidecrash.config_sha256"].decode() == record["config_sha256"], name
        assert meta[b"sidecrash.sidecrash_version"].decode() == sidecrash.__version__
        assert meta[b"sidecrash.parameter_set"] == b"sedan-2001"
        assert provenance.read_parquet_provenance(clean_run / "results" / "ci" / name) == {
            k: record[k] for k in record}, name


def test_animation_frames_and_size(clean_run):
    gif = clean_run / "reports" / "ci" / "figures" / "example_animation.gif"
    assert gif.stat().st_size <= MAX_ANIMATION_BYTES
    with Image.open(gif) as image:
        assert image.format == "GIF" and image.is_animated
        assert MIN_ANIMATION_FRAMES <= image.n_frames <= MAX_ANIMATION_FRAMES
        ci = yaml.safe_load((clean_run / "config" / "ci.yaml").read_text())
        assert image.n_frames == ci["plots"]["animation_frames"]  # the config's, not the default
        assert image.size == tuple(round(animation.DEFAULT_DPI * x) for x in animation.SIZE_ANIMATION)
    page = (clean_run / "reports" / "ci" / "tables" / "example_animation.html").read_text()
    assert "data:image/gif;base64," in page


def test_paper_vs_model_table(clean_run):
    table = pd.read_csv(clean_run / "results" / "ci" / "paper_vs_model.csv", keep_default_na=False)
    assert list(table.columns) == list(reporting.PAPER_VS_MODEL_COLUMNS)
    assert set(table["status"]) <= {reporting.PASS, reporting.MISS, reporting.NOT_COMPUTED}
    # every miss has a reason and a link into docs/calibration.md; validation is off in CI
    misses = table.loc[table["status"] == reporting.MISS]
    assert len(misses) and (misses["reason"].str.len() > 0).all() and misses["docs"].str.startswith("docs/calibration.md").all()
    assert table.loc[table["id"] == "validation", "status"].item() == reporting.NOT_COMPUTED
    # the fit interval stated is the data's: the span of the fitted scenarios in the coefficient table
    coefficients = pd.read_csv(clean_run / "results" / "ci" / "risk_coefficients.csv")
    span = table.loc[table["id"] == "fit_interval", "model"].item()
    assert f"{coefficients['E_SI_data_min_kJ'].min():.3g}-{coefficients['E_SI_data_max_kJ'].max():.3g} kJ" in span
    page = (clean_run / "reports" / "ci" / "tables" / "paper_vs_model.html").read_text()
    assert page.count("<tr class=") == len(table)


def test_experiment_outputs_without_tests(clean_run):
    results = clean_run / "results" / "ci"
    experiments = pd.read_parquet(results / "experiments.parquet")
    assert experiments.empty and set(EXPERIMENT_METRICS) <= set(experiments.columns)
    fit = pd.read_csv(results / "risk_coefficients_experiments.csv")
    assert len(fit) == 5 and (fit["status"] == riskfit.FIT_TOO_FEW).all() and fit["reason"].str.len().gt(0).all()
    table5 = pd.read_csv(results / "energy_balance_comparison.csv")
    assert table5.empty and list(table5.columns) == list(ENERGY_BALANCE_COLUMNS)
    marks = literature.read_reference_marks(results / "literature_reference_marks.csv")
    assert set(marks["reference"]) == {22, 28} and marks["label"].str.contains("not a measurement").all()
    assert (marks.loc[marks["reference"] == 28, "E_SI_low_kJ"] == 75.0).all()
    ref22 = marks.loc[marks["reference"] == 22]
    # ref. [22] sits where Table 6 puts 32-40 km/h; the committed Table 6 gives no value beyond the
    # model data, the mark is placed there anyway and flagged extrapolated (it is a citation)
    table6 = delta_v.delta_v_table(pd.read_parquet(results / "simulations.parquet"),
                                   pd.read_csv(results / "risk_coefficients.csv"), delta_v.DEFAULT_DELTA_V,
                                   extrapolate=True)
    np.testing.assert_allclose(ref22["E_SI_low_kJ"], table6["E_SI_kJ"].min(), rtol=1e-9)
    np.testing.assert_allclose(ref22["E_SI_high_kJ"], table6["E_SI_kJ"].max(), rtol=1e-9)
    committed = pd.read_csv(results / "delta_v_table.csv")
    assert ref22["extrapolated"].all() == bool(committed["E_SI_kJ"].isna().any())


def test_synthetic_metrics_table_reruns_only_the_experiment_rules(clean_run, tmp_path):
    work = tmp_path / "with_tests"
    shutil.copytree(clean_run, work, symlinks=True)
    energies = [40.0, 55.0, 70.0, 85.0, 100.0]  # inside the CI grid's E_SI span for the 1500 kg class
    rows = "".join(f"SYNTHETIC workflow test {k},1500,{e},0,{0.45 * e},{0.55 * e},{1 / (1 + np.exp(1.5 - 0.02 * e))}\n"
                   for k, e in enumerate(energies))
    (work / "synthetic.csv").write_text("# SYNTHETIC metrics for tests/test_workflow.py, not crash tests\n"
                                        "source,struck_mass_kg,E_SI_kJ,E_KB0_kJ,E_KB_END_kJ,W_DB_kJ,P_torso_AIS3\n" + rows)
    (work / "tests.yaml").write_text("experiments:\n  tests: [{table: synthetic.csv}]\n  min_tests_fit: 5\n")
    before = (work / "results" / "ci" / "simulations.parquet").stat().st_mtime_ns
    proc = _snakemake(work, "--cores", "2", "--configfile", "config/ci.yaml", "tests.yaml", "--workflow-profile", "none")
    assert (work / "results" / "ci" / "simulations.parquet").stat().st_mtime_ns == before
    assert "simulate_chunk" not in proc.stdout + proc.stderr
    experiments = pd.read_parquet(work / "results" / "ci" / "experiments.parquet")
    assert experiments["source"].str.startswith("SYNTHETIC").all() and len(experiments) == len(energies)
    fit = pd.read_csv(work / "results" / "ci" / "risk_coefficients_experiments.csv").set_index(["region", "ais_level"])
    assert fit.loc[("torso", 3), "status"] == riskfit.FIT_FITTED
    assert fit.loc[("torso", 3), "a"] == pytest.approx(-1.5, rel=1e-6) and fit.loc[("torso", 3), "b"] == pytest.approx(0.02, rel=1e-6)
    assert fit.loc[("head", 3), "status"] == riskfit.FIT_TOO_FEW
    table5 = pd.read_csv(work / "results" / "ci" / "energy_balance_comparison.csv")
    assert len(table5) == len(energies) and np.isfinite(table5["model_E_KB_star_kJ"]).all()
    for name in ("fig18_torso_risk", "fig19_head_risk"):
        assert (work / "reports" / "ci" / "figures" / f"{name}.png").stat().st_mtime_ns > before


def test_lint_and_config_errors(clean_run):
    lint = _snakemake(clean_run, "--lint", "--configfile", "config/ci.yaml", check=False)
    assert lint.returncode == 0, lint.stdout + lint.stderr
    bad = clean_run / "bad.yaml"
    bad.write_text("study:\n  chunk_sz: 3\n")
    proc = _snakemake(clean_run, "-n", "--configfile", "config/ci.yaml", str(bad), check=False)
    assert proc.returncode != 0
    assert "Invalid configuration: study: Additional properties are not allowed ('chunk_sz' was unexpected)" \
        in proc.stdout + proc.stderr
    bad.write_text("study:\n  striking_speed_kmh: {min: 70.0, max: 60.0, step: 5.0}\n")
    proc = _snakemake(clean_run, "-n", "--configfile", "config/ci.yaml", str(bad), check=False)
    assert proc.returncode != 0 and "study.striking_speed_kmh.max" in proc.stdout + proc.stderr
    bad.write_text("experiments:\n  tests: [{table: no-such-table.csv}]\n")
    proc = _snakemake(clean_run, "-n", "--configfile", "config/ci.yaml", str(bad), check=False)
    assert proc.returncode != 0
    assert "Invalid configuration: experiments.tests[0].table: got 'no-such-table.csv'" in proc.stdout + proc.stderr


def test_killed_run_restarts_to_identical_results(clean_run, tmp_path):
    work = _copy_workflow(tmp_path / "killed")
    chunks = work / "results" / "ci" / "chunks"
    with open(work / "first.log", "w") as log:
        proc = subprocess.Popen([SNAKEMAKE, *CI_ARGS], cwd=work, stdout=log, stderr=subprocess.STDOUT,
                                start_new_session=True)
        try:
            deadline = time.monotonic() + KILL_WAIT_TIMEOUT_S
            while len(list(chunks.glob("chunk_*.parquet"))) < CHUNKS_BEFORE_KILL:
                assert proc.poll() is None, "snakemake ended before it could be killed"
                assert time.monotonic() < deadline, "no chunk outputs in time"
                time.sleep(POLL_S)
        finally:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert not (work / "results" / "ci" / "simulations.parquet").exists(), "the run was not killed midway"
    assert len(list(chunks.glob("chunk_*.parquet"))) < CI_CHUNKS
    _snakemake(work, "--unlock", "--configfile", "config/ci.yaml")
    _snakemake(work, *CI_ARGS, "--rerun-incomplete")
    for name in COMPARED:
        assert (work / name).read_bytes() == (clean_run / name).read_bytes(), name


def test_uncertainty_target(clean_run, tmp_path):
    """`snakemake uncertainty` on the CI config: a few dozen collisions, every table and figure."""
    from sidecrash import uncertainty

    work = tmp_path / "unc"
    shutil.copytree(clean_run, work, symlinks=True)
    proc = _snakemake(work, "uncertainty", *CI_ARGS)
    assert "simulate_chunk" not in proc.stdout + proc.stderr  # the study's own results are reused
    out = work / "results" / "ci" / "uncertainty"
    runs = pd.read_parquet(out / "runs.parquet")
    config = yaml.safe_load((work / "config" / "ci.yaml").read_text())["uncertainty"]
    n_inputs = len(uncertainty.load_inputs(config["inputs"]).inputs)
    assert len(runs) == uncertainty.design_size(config, n_inputs)
    assert (runs["status"] == "ok").all()
    sens = pd.read_csv(out / "sensitivity.csv")
    sizes = uncertainty.sensitivity_sizes(config["sensitivity"])
    assert set(sens["output"]) == set(uncertainty.SENSITIVITY_OUTPUTS) and sorted(set(sens["N"])) == sizes
    assert len(sens) == len(sizes) * n_inputs * len(uncertainty.SENSITIVITY_OUTPUTS)
    bands = pd.read_csv(out / "risk_bands.csv")
    fits = pd.read_csv(out / "draw_fits.csv")
    for (region, level), band in bands.groupby(["region", "ais_level"]):
        f = fits.loc[(fits["region"] == region) & (fits["ais_level"] == level)]
        assert band["E_SI_kJ"].min() >= f["E_SI_min_kJ"].min() and band["E_SI_kJ"].max() <= f["E_SI_max_kJ"].max()
    suff = pd.read_csv(out / "sufficiency.csv")
    assert {"F", "p_value", "QAIC_E_SI", "QAIC_E_SI_mass_ratio", "E_SI_sufficient"} <= set(suff.columns)
    for name in ("fig_risk_bands", "fig_sensitivity", "fig_sufficiency"):
        assert (work / "reports" / "ci" / "figures" / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    missing = _undocumented_columns(out, prefix="uncertainty/")
    assert not missing, "not in docs/columns.md:\n" + "\n".join(missing)


def test_damaged_and_deleted_intermediates_are_rebuilt(clean_run, tmp_path):
    """Issue 13 cases 5 and 11: a truncated chunk (its mtime kept), a deleted chunk and a
    deleted example run are rebuilt by the next run; the results are the same bytes."""
    work = tmp_path / "recover"
    shutil.copytree(clean_run, work, symlinks=True)
    chunks = work / "results" / "ci" / "chunks"
    damaged, deleted = chunks / "chunk_0001.parquet", chunks / "chunk_0002.parquet"
    stat = damaged.stat()
    damaged.write_bytes(damaged.read_bytes()[:200])
    os.utime(damaged, ns=(stat.st_atime_ns, stat.st_mtime_ns))
    deleted.unlink()
    (work / "results" / "ci" / "example" / "summary.json").unlink()
    figures = sorted((work / "reports" / "ci" / "figures").glob("*.png"))
    before = {path: path.stat().st_mtime_ns for path in figures}
    proc = _snakemake(work, *CI_ARGS)
    output = proc.stdout + proc.stderr
    assert f"Damaged results/ci/chunks/{damaged.name}" in output
    assert (work / "results" / "ci" / DAMAGED_FOLDER / damaged.name).exists()
    assert damaged.exists() and deleted.exists() and (work / "results" / "ci" / "example" / "summary.json").exists()
    for name in COMPARED:
        assert (work / name).read_bytes() == (clean_run / name).read_bytes(), name
    assert figures and all(path.stat().st_mtime_ns > before[path] for path in figures)  # none left stale


def test_config_is_checked_whole_and_missing_keys_take_schema_defaults(clean_run, tmp_path):
    """Issue 13 cases 4, 6 and 8 on the real workflow (dry runs)."""
    partial = tmp_path / "partial.yaml"
    partial.write_text("study:\n  chunk_size: 40\n  struck_mass_kg: [1500.0]\n")
    proc = _snakemake(clean_run, "-n", "--configfile", str(partial), "--workflow-profile", "none")
    assert "results/timeseries/" not in proc.stdout  # schema default false, not config.yaml's true
    (tmp_path / "corrupt").mkdir()
    (tmp_path / "corrupt" / "v1.EV5").write_text("garbage\n")
    for text, field in (("example: {scenario: {params: nope}}", "example.scenario.params"),
                        ("validation: {params: nope}", "validation.params"),
                        ("study: {base_scenario: {occupant: {risk_curves: nope.yaml}}}",
                         "study.base_scenario.occupant.risk_curves"),
                        (f"experiments: {{tests: [{{nhtsa: {tmp_path / 'corrupt'}}}]}}", "experiments.tests[0].nhtsa")):
        bad = tmp_path / "bad.yaml"
        bad.write_text(text + "\n")
        proc = _snakemake(clean_run, "-n", "--configfile", "config/ci.yaml", str(bad), check=False)
        assert proc.returncode != 0
        assert f"Invalid configuration: {field}" in proc.stdout + proc.stderr
