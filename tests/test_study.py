"""Unit tests of the study layer: grid building, chunk runs, the eq.-27 logit fit, Table 6."""
from __future__ import annotations

import copy
import json
import math
from pathlib import Path
from types import SimpleNamespace

import jsonschema
import numpy as np
import pandas as pd
import pytest
import yaml
from scipy.optimize import minimize
from scipy.stats import norm
from scipy.special import expit

import sidecrash
from sidecrash import crashtest, literature, paths, plotting, riskfit, study
from sidecrash.units import J_PER_KJ, KMH_TO_M_S
from sidecrash.errors import InputError
from sidecrash.params import load_parameter_set
from sidecrash.scenario import Scenario

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
CONFIGS = [ROOT / "config" / "config.yaml", ROOT / "config" / "ci.yaml", ROOT / "config" / "paper-striking-mass.yaml"]

#: Coefficients of the synthetic logit checks: a [-], b [1/kJ].
TRUE_A, TRUE_B = -4.0, 0.03


def study_config(**changes):
    """The default study section with top-level keys replaced."""
    cfg = copy.deepcopy(study.DEFAULT_STUDY)
    cfg.update(changes)
    return cfg


SMALL = dict(striking_speed_kmh={"min": 30.0, "max": 60.0, "step": 10.0},
             striking_mass_kg={"min": 1000.0, "max": 3500.0, "step": 500.0})


# --------------------------------------------------------------------------------------------
# Grid
# --------------------------------------------------------------------------------------------


def test_grid_keeps_exactly_the_points_within_the_energy_bounds():
    cfg = study_config(**SMALL, impact_energy_kJ={"min": 50.0, "max": 300.0})
    grid = study.build_grid(cfg)
    speeds = [30.0, 40.0, 50.0, 60.0]
    masses = [1000.0, 1500.0, 2000.0, 2500.0, 3000.0, 3500.0]
    expected = {(v, m) for v in speeds for m in masses
                if 50.0 <= 0.5 * m * (v * KMH_TO_M_S) ** 2 / J_PER_KJ <= 300.0}
    assert set(zip(grid["striking_speed_kmh"], grid["striking_mass_kg"])) == expected
    assert len(grid) == len(expected) < len(speeds) * len(masses)
    energy = 0.5 * grid["striking_mass_kg"] * (grid["striking_speed_kmh"] * KMH_TO_M_S) ** 2 / J_PER_KJ
    np.testing.assert_allclose(grid["impact_energy_kJ"], energy, rtol=1e-12)
    assert list(grid.columns) == [*study.INPUT_COLUMNS, "scenario_json"]


def test_paper_bounds_drop_the_heavy_fast_corner():
    grid = study.build_grid(study_config())  # 30-60 km/h x 1000-3500 kg, 30-350 kJ
    assert grid["impact_energy_kJ"].between(30.0, 350.0).all()
    assert not ((grid["striking_speed_kmh"] == 60.0) & (grid["striking_mass_kg"] == 3500.0)).any()
    assert ((grid["striking_speed_kmh"] == 30.0) & (grid["striking_mass_kg"] == 1000.0)).any()


def test_range_includes_the_end_and_has_no_float_noise():
    cfg = study_config(striking_speed_kmh={"min": 30.0, "max": 31.0, "step": 0.1},
                       striking_mass_kg={"min": 2000.0, "max": 2000.0, "step": 1.0})
    grid = study.build_grid(cfg)
    assert grid["striking_speed_kmh"].tolist() == [round(30.0 + 0.1 * k, 9) for k in range(11)]
    assert grid["striking_speed_kmh"].iloc[3] == 30.3


def test_ids_are_stable_unique_and_independent_of_the_grid():
    cfg = study_config(**SMALL)
    first, second = study.build_grid(cfg), study.build_grid(copy.deepcopy(cfg))
    assert first["scenario_id"].tolist() == second["scenario_id"].tolist()
    assert first["scenario_id"].is_unique
    assert all(len(i) == study.ID_HEX_DIGITS and int(i, 16) >= 0 for i in first["scenario_id"])
    # the id is the hash of the scenario itself, recomputable from the stored JSON ...
    for sid, text in zip(first["scenario_id"], first["scenario_json"]):
        assert study.scenario_id(Scenario.from_dict(json.loads(text))) == sid
    # ... so a bigger grid with other chunks keeps the ids of the shared points
    bigger = study.build_grid(study_config(**SMALL, chunk_size=3, road_friction=[0.9, 0.5]))
    shared = bigger.loc[bigger["road_friction"] == 0.9]
    assert dict(zip(zip(shared["striking_speed_kmh"], shared["striking_mass_kg"]), shared["scenario_id"])) == \
        dict(zip(zip(first["striking_speed_kmh"], first["striking_mass_kg"]), first["scenario_id"]))


def test_grid_is_sorted_and_chunked():
    grid = study.build_grid(study_config(**SMALL, chunk_size=4, angle_deg=[90.0, 75.0]))
    keys = list(zip(*(grid[c] for c in study.AXIS_COLUMNS)))
    assert keys == sorted(keys)
    assert grid["chunk"].tolist() == [k // 4 for k in range(len(grid))]
    assert study.n_chunks(grid) == math.ceil(len(grid) / 4)
    assert study.chunk_label(3) == "0003"


def test_null_struck_mass_is_the_parameter_sets_and_extra_axes_reach_the_scenario():
    grid = study.build_grid(study_config(**SMALL, struck_mass_kg=[None, 1200.0], offset_m=[0.5],
                                         angle_deg=[80.0], road_friction=[0.7]))
    mass = load_parameter_set("sedan-2001")["vehicles"]["struck"]["mass_kg"]
    assert sorted(grid["struck_mass_kg"].unique()) == sorted([1200.0, mass])
    data = json.loads(grid["scenario_json"].iloc[0])
    assert data["impact"]["offset_m"] == 0.5
    assert data["impact"]["angle_deg"] == 80.0
    assert data["road"]["friction"] == 0.7
    assert data["struck"]["mass_kg"] == grid["struck_mass_kg"].iloc[0]


@pytest.mark.parametrize("changes, field", [
    ({"chunk_sz": 3}, "study.chunk_sz"),
    ({"striking_speed_kmh": {"min": 30.0, "max": 60.0, "step": 0.0}}, "study.striking_speed_kmh.step"),
    ({"striking_speed_kmh": {"min": 60.0, "max": 30.0, "step": 5.0}}, "study.striking_speed_kmh.max"),
    ({"striking_mass_kg": {"min": 1000.0, "max": 2000.0}}, "study.striking_mass_kg"),
    ({"striking_mass_kg": {"min": "heavy", "max": 2000.0, "step": 1.0}}, "study.striking_mass_kg.min"),
    ({"struck_mass_kg": [-1500.0]}, "study.struck_mass_kg[0]"),
    ({"struck_mass_kg": []}, "study.struck_mass_kg"),
    ({"offset_m": [float("nan")]}, "study.offset_m[0]"),
    ({"impact_energy_kJ": {"min": 1000.0, "max": 2000.0}}, "study.impact_energy_kJ"),
    ({"impact_energy_kJ": {"min": 300.0, "max": 30.0}}, "study.impact_energy_kJ.max"),
    ({"chunk_size": 0}, "study.chunk_size"),
    ({"chunk_size": True}, "study.chunk_size"),
    ({"timeseries": "yes"}, "study.timeseries"),
    ({"base_scenario": {"striking": {"speed_kmh": 50.0}}}, "study.base_scenario.striking.speed_kmh"),
    ({"base_scenario": {"solver": {"time_step_s": -1.0}}}, "study.base_scenario.solver.time_step_s"),
    ({"base_scenario": {"occupant": {"enabled": False}}}, "study.base_scenario.occupant.enabled"),
    ({"base_scenario": {"impact": {"sid": "left"}}}, "study.base_scenario.impact.sid"),
])
def test_bad_config_value_raises_input_error_naming_it(changes, field):
    with pytest.raises(InputError) as info:
        study.build_grid(study_config(**changes))
    assert info.value.field == field


def test_missing_key_raises_input_error():
    cfg = study_config()
    del cfg["chunk_size"]
    with pytest.raises(InputError, match="study.chunk_size"):
        study.build_grid(cfg)


def test_grid_file_round_trip(tmp_path):
    grid = study.build_grid(study_config(**SMALL, chunk_size=5))
    study.write_grid(grid, tmp_path / "grid.json")
    first = (tmp_path / "grid.json").read_bytes()
    pd.testing.assert_frame_equal(study.read_grid(tmp_path / "grid.json"), grid)
    study.write_grid(study.build_grid(study_config(**SMALL, chunk_size=5)), tmp_path / "grid.json")
    assert (tmp_path / "grid.json").read_bytes() == first


# --------------------------------------------------------------------------------------------
# Chunks
# --------------------------------------------------------------------------------------------


def _fake_simulate(fail_speed_kmh):
    """A stand-in for sidecrash.simulate: instant, raises for one speed."""
    def fake(scenario):
        speed = scenario["striking"]["speed_kmh"]
        if speed == fail_speed_kmh:
            raise RuntimeError(f"solver blew up at {speed} km/h")
        mass = scenario["striking"]["mass_kg"]
        summary = {"E_SI_kJ": speed * mass / J_PER_KJ, "P_head_AIS2": 0.1, "HIC36": speed}
        frame = pd.DataFrame({"t_s": [0.0, 0.1], "E_KA_kJ": [speed, 0.5 * speed]})
        return SimpleNamespace(summary=summary, timeseries=frame, scenario=scenario)
    return fake


def test_failed_scenario_is_recorded_and_does_not_spoil_the_chunk(monkeypatch):
    monkeypatch.setattr(sidecrash, "simulate", _fake_simulate(fail_speed_kmh=40.0))
    grid = study.build_grid(study_config(striking_speed_kmh={"min": 30.0, "max": 50.0, "step": 10.0},
                                         striking_mass_kg={"min": 1500.0, "max": 1500.0, "step": 1.0},
                                         chunk_size=3))
    result = study.run_chunk(grid, 0, keep_timeseries=True)
    rows = result.summary.set_index("striking_speed_kmh")
    assert rows.loc[[30.0, 50.0], "status"].tolist() == [study.STATUS_OK, study.STATUS_OK]
    assert rows.loc[40.0, "status"] == study.STATUS_FAILED
    assert rows.loc[40.0, "error"] == "RuntimeError: solver blew up at 40.0 km/h"
    assert rows.loc[[30.0, 50.0], "error"].isna().all()
    assert math.isnan(rows.loc[40.0, "E_SI_kJ"]) and rows.loc[50.0, "E_SI_kJ"] == 50.0 * 1500.0 / J_PER_KJ
    # the failed scenario keeps its inputs and its full scenario
    assert rows.loc[40.0, "scenario_id"] == grid.loc[grid["striking_speed_kmh"] == 40.0, "scenario_id"].item()
    assert json.loads(rows.loc[40.0, "scenario_json"])["striking"]["speed_kmh"] == 40.0
    assert rows.loc[40.0, "impact_energy_kJ"] > 0
    assert list(result.summary.columns[:len(study.INPUT_COLUMNS)]) == list(study.INPUT_COLUMNS)
    # time histories of the successful scenarios only
    ok_ids = set(result.summary.loc[result.summary["status"] == study.STATUS_OK, "scenario_id"])
    assert set(result.timeseries["scenario_id"]) == ok_ids
    assert len(result.timeseries) == 2 * len(ok_ids)


def test_chunk_of_only_failures_still_writes(monkeypatch, tmp_path):
    monkeypatch.setattr(sidecrash, "simulate", _fake_simulate(fail_speed_kmh=30.0))
    grid = study.build_grid(study_config(striking_speed_kmh={"min": 30.0, "max": 40.0, "step": 10.0},
                                         striking_mass_kg={"min": 1500.0, "max": 1500.0, "step": 1.0},
                                         chunk_size=1))
    study.write_grid(grid, tmp_path / "grid.json")
    for k in range(study.n_chunks(grid)):
        study.write_chunk(tmp_path / "grid.json", study.chunk_label(k), tmp_path / f"c{k}.parquet",
                          tmp_path / "ts" / f"chunk={study.chunk_label(k)}" / "part-0.parquet")
    frame = study.write_simulations(tmp_path / "grid.json", [tmp_path / "c1.parquet", tmp_path / "c0.parquet"],
                                    tmp_path / "simulations.parquet")
    assert frame["striking_speed_kmh"].tolist() == [30.0, 40.0]  # grid order, whatever the input order
    assert frame["status"].tolist() == [study.STATUS_FAILED, study.STATUS_OK]
    stored = pd.read_parquet(tmp_path / "simulations.parquet")
    assert stored["error"].iloc[0].startswith("RuntimeError") and pd.isna(stored["error"].iloc[1])
    series = study.read_timeseries(tmp_path / "ts")
    assert set(series["scenario_id"]) == {frame["scenario_id"].iloc[1]}


def test_gather_is_byte_stable_and_checks_completeness(monkeypatch, tmp_path):
    monkeypatch.setattr(sidecrash, "simulate", _fake_simulate(fail_speed_kmh=None))
    grid = study.build_grid(study_config(**SMALL, chunk_size=5))
    study.write_grid(grid, tmp_path / "grid.json")
    paths = []
    for k in range(study.n_chunks(grid)):
        paths.append(tmp_path / f"c{k}.parquet")
        study.write_chunk(tmp_path / "grid.json", k, paths[-1])
    study.write_simulations(tmp_path / "grid.json", paths, tmp_path / "a.parquet")
    study.write_simulations(tmp_path / "grid.json", paths[::-1], tmp_path / "b.parquet")
    assert (tmp_path / "a.parquet").read_bytes() == (tmp_path / "b.parquet").read_bytes()
    with pytest.raises(InputError, match="chunks"):
        study.gather(grid, [pd.read_parquet(p) for p in paths[1:]])
    with pytest.raises(InputError, match="chunk"):
        study.run_chunk(grid, study.n_chunks(grid))


def test_real_chunk_carries_the_simulation_summary():
    grid = study.build_grid(study_config(striking_speed_kmh={"min": 48.0, "max": 48.0, "step": 1.0},
                                         striking_mass_kg={"min": 1532.0, "max": 1532.0, "step": 1.0}))
    row = study.run_chunk(grid, 0).summary.iloc[0]
    reference = sidecrash.simulate(Scenario.from_dict(json.loads(grid["scenario_json"].iloc[0]))).summary
    assert row["status"] == study.STATUS_OK
    for key, value in reference.items():
        assert row[key] == pytest.approx(value, nan_ok=True, rel=0, abs=0)


# --------------------------------------------------------------------------------------------
# Logit fit (eq. 27)
# --------------------------------------------------------------------------------------------


ENERGY_GRID = np.linspace(30.0, 350.0, 33)


def test_exact_logit_risks_are_recovered():
    risk = expit(TRUE_A + TRUE_B * ENERGY_GRID)
    result = riskfit.fit_logit(ENERGY_GRID, risk)
    a, b = result.params["a"], result.params["b"]
    assert a == pytest.approx(TRUE_A, rel=1e-8)
    assert b == pytest.approx(TRUE_B, rel=1e-8)
    assert result.deviance == pytest.approx(0.0, abs=1e-12)


def _noisy_risks():
    rng = np.random.default_rng(20240611)
    return expit(TRUE_A + TRUE_B * ENERGY_GRID + rng.normal(0.0, 0.4, ENERGY_GRID.size))


def test_glm_matches_an_independent_quasi_likelihood_fit_and_sandwich():
    risk = _noisy_risks()
    design = np.column_stack([np.ones_like(ENERGY_GRID), ENERGY_GRID])

    def negative_quasi_loglik(theta):
        eta = design @ theta
        return -np.sum(risk * eta - np.logaddexp(0.0, eta))

    def gradient(theta):
        return -design.T @ (risk - expit(design @ theta))

    independent = minimize(negative_quasi_loglik, x0=np.zeros(2), jac=gradient, method="BFGS",
                           options={"gtol": 1e-12, "maxiter": 10000})
    n, k = design.shape
    for cov_type, scale in (("HC0", 1.0), ("HC1", n / (n - k))):
        result = riskfit.fit_logit(ENERGY_GRID, risk, cov_type=cov_type)
        np.testing.assert_allclose(result.params[["a", "b"]].to_numpy(), independent.x, rtol=1e-6)
        p = expit(design @ independent.x)
        bread = np.linalg.inv(design.T @ (design * (p * (1 - p))[:, None]))
        meat = design.T @ (design * ((risk - p) ** 2)[:, None])
        se = np.sqrt(np.diag(scale * bread @ meat @ bread))
        np.testing.assert_allclose(result.bse[["a", "b"]].to_numpy(), se, rtol=1e-5)
        ci = result.conf_int(alpha=0.1)
        np.testing.assert_allclose(ci["high"] - ci["low"], 2 * norm.ppf(0.95) * result.bse, rtol=1e-9)
    # and the noisy fit is still close to the truth
    assert result.params["b"] == pytest.approx(TRUE_B, rel=0.1)


def _synthetic_simulations(a_by_column, b_by_column):
    """A study table whose risks follow eq. 27 exactly, plus rows the fit must ignore."""
    frame = pd.DataFrame({"E_SI_kJ": ENERGY_GRID, "status": "ok"})
    for column in a_by_column:
        frame[column] = expit(a_by_column[column] + b_by_column[column] * ENERGY_GRID)
    junk = pd.DataFrame({"E_SI_kJ": [10.0, 500.0, 100.0], "status": ["ok", "ok", "failed"]})
    for column in a_by_column:
        junk[column] = [0.99, 0.01, np.nan]
    return pd.concat([frame, junk], ignore_index=True)


COLUMNS_AB = {"P_head_AIS2": (-6.0, 0.03), "P_head_AIS3": (-8.0, 0.035), "P_head_AIS4": (-10.0, 0.04),
              "P_torso_AIS3": (-1.0, 0.02), "P_torso_AIS4": (-2.5, 0.022)}


def test_fit_coefficients_table():
    simulations = _synthetic_simulations({c: ab[0] for c, ab in COLUMNS_AB.items()},
                                         {c: ab[1] for c, ab in COLUMNS_AB.items()})
    table = riskfit.fit_coefficients(simulations, riskfit.DEFAULT_FIT)
    assert list(table.columns) == list(riskfit.COEFFICIENT_COLUMNS)
    assert list(zip(table["region"], table["ais_level"])) == [("head", 2), ("head", 3), ("head", 4),
                                                              ("torso", 3), ("torso", 4)]
    for row in table.itertuples():
        a, b = COLUMNS_AB[riskfit.risk_column(row.region, row.ais_level)]
        assert row.a == pytest.approx(a, rel=1e-7) and row.b == pytest.approx(b, rel=1e-7)
        assert row.n == ENERGY_GRID.size  # junk rows outside 30-350 kJ and failed rows left out
        assert row.a_ci_low <= row.a <= row.a_ci_high and row.b_ci_low <= row.b <= row.b_ci_high
        assert (row.E_SI_min_kJ, row.E_SI_max_kJ) == (30.0, 350.0)


def test_coefficient_csv_is_byte_stable_and_predict(tmp_path):
    simulations = _synthetic_simulations({"P_torso_AIS3": -1.0}, {"P_torso_AIS3": 0.02})
    cfg = dict(riskfit.DEFAULT_FIT, head_ais_levels=[], torso_ais_levels=[3])
    for name in ("a.csv", "b.csv"):
        riskfit.write_coefficients(riskfit.fit_coefficients(simulations, cfg), tmp_path / name)
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
    table = riskfit.read_coefficients(tmp_path / "a.csv")
    value = riskfit.predict(table, "torso", 3, 75.0)
    assert isinstance(value, float) and value == pytest.approx(expit(-1.0 + 0.02 * 75.0), rel=1e-8)
    np.testing.assert_allclose(riskfit.predict(table, "torso", 3, [30.0, 60.0]), expit(-1.0 + 0.02 * np.array([30.0, 60.0])),
                               rtol=1e-8)
    with pytest.raises(InputError):
        riskfit.predict(table, "head", 3, 75.0)


@pytest.mark.parametrize("changes, field", [
    ({"cov_type": "HC3"}, "fit.cov_type"),
    ({"E_SI_max_kJ": 10.0}, "fit.E_SI_max_kJ"),
    ({"confidence_level": 1.5}, "fit.confidence_level"),
    ({"torso_ais_levels": [2]}, "fit.torso_ais_levels"),
    ({"bogus": 1}, "fit.bogus"),
])
def test_bad_fit_config_raises(changes, field):
    with pytest.raises(InputError) as info:
        riskfit.check_config(dict(riskfit.DEFAULT_FIT, **changes), riskfit.DEFAULT_DELTA_V)
    assert info.value.field == field


def test_fit_with_too_few_points_raises():
    with pytest.raises(InputError, match="at least"):
        riskfit.fit_logit([40.0, 50.0], [0.1, 0.2])


# --------------------------------------------------------------------------------------------
# Table 6 (Delta-V)
# --------------------------------------------------------------------------------------------


C1, C2 = 1.2, 0.004  # W_DB = C1 E + C2 E^2 [kJ], E = E_KB* [kJ]


def _delta_v_inputs():
    e_kb = np.linspace(10.0, 100.0, 10)
    sims = pd.DataFrame({
        "status": "ok", "struck_mass_kg": 1500.0, "E_KB0_kJ": 0.0, "E_KB_END_kJ": e_kb,
        "W_DB_kJ": C1 * e_kb + C2 * e_kb ** 2,
    })
    decoy = sims.assign(struck_mass_kg=1100.0, W_DB_kJ=5.0 * e_kb)  # another struck mass: ignored
    sims = pd.concat([sims, decoy], ignore_index=True)
    sims["E_SI_kJ"] = sims["E_KB_END_kJ"] + sims["W_DB_kJ"]
    coefficients = pd.DataFrame({
        "region": ["head", "head", "torso", "torso"], "ais_level": [3, 4, 3, 4],
        "a": [-8.0, -10.0, -1.0, -2.5], "b": [0.035, 0.04, 0.02, 0.022],
        "E_SI_min_kJ": 30.0, "E_SI_max_kJ": 350.0,
    })
    return sims, coefficients


def test_delta_v_table_arithmetic():
    sims, coefficients = _delta_v_inputs()
    table = riskfit.delta_v_table(sims, coefficients, dict(riskfit.DEFAULT_DELTA_V, delta_v_kmh=[32.0, 40.0, 60.0]),
                                  extrapolate=True)
    dv = np.array([32.0, 40.0, 60.0]) / 3.6
    e_kb = 0.5 * 1500.0 * dv ** 2 / 1000.0
    np.testing.assert_allclose(table["E_KB_star_kJ"], e_kb, rtol=1e-12)
    assert table["E_KB_star_kJ"].iloc[0] == pytest.approx(59.259259259, rel=1e-9)
    np.testing.assert_allclose(table["W_DB_kJ"], C1 * e_kb + C2 * e_kb ** 2, rtol=1e-9)
    e_si = e_kb + C1 * e_kb + C2 * e_kb ** 2
    np.testing.assert_allclose(table["E_SI_kJ"], e_si, rtol=1e-9)
    for region, level, a, b in coefficients[["region", "ais_level", "a", "b"]].itertuples(index=False):
        np.testing.assert_allclose(table[f"P_{region}_AIS{level}"], expit(a + b * e_si), rtol=1e-9)
    for level in (3, 4):
        expected = 1 - (1 - table[f"P_head_AIS{level}"]) * (1 - table[f"P_torso_AIS{level}"])
        np.testing.assert_allclose(table[f"P_joint_AIS{level}"], expected, rtol=1e-12)
    assert table["W_DB_fit_c1"].iloc[0] == pytest.approx(C1, rel=1e-9)
    assert table["W_DB_fit_c2"].iloc[0] == pytest.approx(C2, rel=1e-9)
    assert table["W_DB_fit_struck_mass_kg"].iloc[0] == 1500.0 and table["W_DB_fit_n"].iloc[0] == 10
    # 60 km/h: E_KB* = 208 kJ lies beyond the fitted 10-100 kJ
    assert table["extrapolated"].tolist() == [False, False, True]
    assert table["note"].iloc[:2].tolist() == ["", ""] and "extrapolated on request" in table["note"].iloc[2]


def test_delta_v_table_gives_no_number_beyond_the_model_data():
    sims, coefficients = _delta_v_inputs()
    table = riskfit.delta_v_table(sims, coefficients, dict(riskfit.DEFAULT_DELTA_V, delta_v_kmh=[32.0, 40.0, 60.0]))
    inside, beyond = table.iloc[:2], table.iloc[2]
    risks = [c for c in table.columns if c.startswith("P_")]
    assert np.isfinite(inside[risks].to_numpy()).all() and np.isfinite(inside["E_SI_kJ"]).all()
    # 60 km/h: E_KB* = 208 kJ beyond the W_DB fit's 10-100 kJ: no W_DB, E_SI or risk, and the note says why
    assert np.isnan(beyond[[*risks, "W_DB_kJ", "E_SI_kJ"]].to_numpy(dtype=float)).all()
    assert beyond["E_KB_star_kJ"] == pytest.approx(208.33333, rel=1e-6)
    assert beyond["note"].startswith("beyond the model data: E_KB* = 208.3 kJ outside the 10-100 kJ")
    assert "no value" in beyond["note"]


def test_bad_delta_v_config_raises():
    with pytest.raises(InputError, match="delta_v.fit_degree"):
        riskfit.check_config(riskfit.DEFAULT_FIT, dict(riskfit.DEFAULT_DELTA_V, fit_degree=7))
    with pytest.raises(InputError, match=r"delta_v.delta_v_kmh\[1\]"):
        riskfit.check_config(riskfit.DEFAULT_FIT, dict(riskfit.DEFAULT_DELTA_V, delta_v_kmh=[32.0, -4.0]))


# --------------------------------------------------------------------------------------------
# Configuration files and schema
# --------------------------------------------------------------------------------------------


def _schema():
    return yaml.safe_load(SCHEMA.read_text(encoding="utf-8"))


@pytest.mark.parametrize("section, defaults", [
    ("study", study.DEFAULT_STUDY), ("fit", riskfit.DEFAULT_FIT), ("delta_v", riskfit.DEFAULT_DELTA_V),
    ("experiments", crashtest.DEFAULT_EXPERIMENTS), ("plots", plotting.DEFAULT_PLOTS), ("output", paths.DEFAULT_OUTPUT),
])
def test_schema_defaults_are_the_library_defaults(section, defaults):
    properties = _schema()["properties"][section]["properties"]
    assert set(properties) == set(defaults)
    assert {key: spec["default"] for key, spec in properties.items()} == defaults
    assert all(spec.get("description") for spec in properties.values())


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_config_files_are_valid_complete_and_build(path):
    config = yaml.safe_load(path.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator(_schema()).validate(config)
    properties = _schema()["properties"]
    assert set(config) == set(properties)
    for section, spec in properties.items():
        assert set(config[section]) == set(spec["properties"]), section
    grid = study.build_grid(config["study"])
    riskfit.check_config(config["fit"], config["delta_v"])
    assert crashtest.check_experiments(config["experiments"], cwd=ROOT) == []  # no crash tests by default
    marks = literature.check_config(config["plots"]["reference_points"])
    # The bundled marks cite the paper's refs. [22] and [28] (its sect. 4).
    assert {p.reference for p in marks.points} == {22, 28}
    assert len(grid) > 0


def test_schema_rejects_unknown_keys():
    validator = jsonschema.Draft202012Validator(_schema())
    assert not validator.is_valid({"study": {"chunk_sz": 3}})
    assert not validator.is_valid({"bogus": 1})
    assert not validator.is_valid({"fit": {"cov_type": "HC9"}})


# --------------------------------------------------------------------------------------------
# Figures (smoke)
# --------------------------------------------------------------------------------------------


def test_study_figures_are_written(tmp_path):
    rng = np.random.default_rng(7)
    energy = np.linspace(35.0, 160.0, 12)
    sims = pd.DataFrame({"status": "ok", "E_SI_kJ": energy, "E_KB0_kJ": 0.0, "E_KB_END_kJ": 0.45 * energy,
                         "W_DB_kJ": 0.55 * energy, "W_DA_kJ": 0.2 * energy, "W_TAB_kJ": 0.01 * energy,
                         "W_FA_kJ": 0.001 * energy, "W_FB_kJ": 0.01 * energy,
                         "W_DB_B1_kJ": 0.05 * energy, "W_DB_B2_kJ": 0.5 * energy, "W_DB_B3_kJ": 0.0 * energy})
    coefficients = []
    for column, (a, b) in COLUMNS_AB.items():
        sims[column] = expit(a + b * energy + rng.normal(0, 0.1, energy.size))
        _, region, level = column.split("_")
        coefficients.append({"region": region, "ais_level": int(level[3:]), "a": a, "b": b,
                             "E_SI_min_kJ": 30.0, "E_SI_max_kJ": 350.0})
    sims.to_parquet(tmp_path / "sims.parquet")
    riskfit.write_coefficients(pd.DataFrame(coefficients).reindex(columns=riskfit.COEFFICIENT_COLUMNS),
                               tmp_path / "coef.csv")
    outputs = {name: tmp_path / f"{name}.png" for name in plotting.STUDY_FIGURES}
    plotting.plot_study(tmp_path / "sims.parquet", tmp_path / "coef.csv", outputs, dpi=40)
    for path in outputs.values():
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_example_figures_are_written(tmp_path, default_result):
    default_result.timeseries.to_parquet(tmp_path / "ts.parquet")
    (tmp_path / "ex.json").write_text(json.dumps({"scenario": default_result.scenario.to_dict(),
                                                  "summary": default_result.summary}))
    outputs = {name: tmp_path / f"{name}.png" for name in plotting.EXAMPLE_FIGURES}
    plotting.plot_example(tmp_path / "ts.parquet", tmp_path / "ex.json", outputs, dpi=40)
    for path in outputs.values():
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_grid_step_too_small_is_refused():
    config = yaml.safe_load((ROOT / "config" / "ci.yaml").read_text())["study"]
    config = {**study.DEFAULT_STUDY, **config, "striking_speed_kmh": {"min": 10.0, "max": 60.0, "step": 1e-9}}
    with pytest.raises(InputError) as exc:
        study.build_grid(config)
    assert "striking_speed_kmh.step" in str(exc.value)


def test_incomplete_grid_file_is_refused(tmp_path):
    path = tmp_path / "grid.json"
    path.write_text(json.dumps({"version": study.GRID_FILE_VERSION}))
    with pytest.raises(InputError):
        study.read_grid(path)
