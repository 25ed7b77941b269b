"""Uncertainty and sensitivity (sidecrash.uncertainty): inputs as data, a reproducible design,
Sobol indices checked on the Ishigami function, bands, and the E_SI sufficiency test."""
from __future__ import annotations

import json
import math
import re

import numpy as np
import pandas as pd
import pytest

from sidecrash import uncertainty
from sidecrash.analysis import riskfit
from sidecrash.atomic import atomic_write_parquet
from sidecrash.errors import InputError
from sidecrash.params import load_parameter_set

SMALL = {**uncertainty.DEFAULT_UNCERTAINTY,
         "sensitivity": {**uncertainty.DEFAULT_UNCERTAINTY["sensitivity"], "n_base": 4, "nested_n_base": [2]},
         "bands": {"n_draws": 2, "vehicles": [{}], "striking_speed_kmh": [40.0, 60.0], "struck_mass_kg": [1500.0]}}


def _ishigami(x: np.ndarray, a: float = 7.0, b: float = 0.1) -> np.ndarray:
    """The Ishigami function f = sin x1 + a sin^2 x2 + b x3^4 sin x1 (Saltelli et al. 2008, sect. 4.9)."""
    return np.sin(x[:, 0]) + a * np.sin(x[:, 1]) ** 2 + b * x[:, 2] ** 4 * np.sin(x[:, 0])


def _ishigami_indices(a: float = 7.0, b: float = 0.1) -> tuple[list[float], list[float]]:
    """Closed-form S1 and ST of the Ishigami function for x_i uniform on [-pi, pi]:
    V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2, V1 = (1 + b pi^4/5)^2 / 2, V2 = a^2/8, V3 = 0,
    V13 = b^2 pi^8 (1/18 - 1/50) = 8 b^2 pi^8 / 225 (the only interaction)."""
    v = a**2 / 8 + b * math.pi**4 / 5 + b**2 * math.pi**8 / 18 + 0.5
    v1, v2, v13 = (1 + b * math.pi**4 / 5) ** 2 / 2, a**2 / 8, 8 * b**2 * math.pi**8 / 225
    return [v1 / v, v2 / v, 0.0], [(v1 + v13) / v, v2 / v, v13 / v]


ISHIGAMI = {"num_vars": 3, "names": ["x1", "x2", "x3"], "bounds": [[-math.pi, math.pi]] * 3, "dists": ["unif"] * 3}


def test_bundled_inputs_have_sources_and_valid_distributions():
    inputs = uncertainty.load_inputs("sedan-2001")
    assert len(inputs.inputs) >= 10
    for item in inputs.inputs:
        assert len(item.source) > 20
    problem = uncertainty.salib_problem(inputs)
    assert problem["num_vars"] == len(inputs.inputs)
    lognormal = [b for b, d in zip(problem["bounds"], problem["dists"]) if d == "lognorm"]
    assert all(b[0] == 0.0 for b in lognormal)  # median 1 -> ln(1) = 0


def test_bad_input_file_gives_one_clear_error(tmp_path):
    good = (uncertainty.UNCERTAINTY_DIR / "sedan-2001.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(good.replace("distribution: lognormal", "distribution: cauchy", 1))
    with pytest.raises(InputError, match="distribution"):
        uncertainty.load_inputs(bad)
    bad.write_text(good.replace("parameters: {low: 0.8, high: 1.0}", "parameters: {low: 0.8}", 1))
    with pytest.raises(InputError, match="parameters"):
        uncertainty.load_inputs(bad)
    with pytest.raises(InputError, match="one of: sedan-2001"):
        uncertainty.load_inputs("nope")


def test_apply_sample_sets_and_scales():
    inputs = uncertainty.load_inputs("sedan-2001")
    base = load_parameter_set(inputs.params)
    values = [1.5 if i.mode == "scale" else
              {"elastic_fraction": 0.1, "elastic_limit_m": 0.005, "door_damping_s_per_m": 0.07,
               "side_recovery_ratio": 0.3, "side_elastic_limit_m": 0.05, "sill_residual_fraction": 0.6,
               "inter_body_friction": 0.3, "road_friction": 0.85, "impact_offset_m": 0.1,
               "impact_angle_deg": 85.0}[i.name] for i in inputs.inputs]
    sc = uncertainty.apply_sample(base, {"striking.speed_kmh": 50.0}, inputs, values)
    p = sc["params"]
    for zb, zp in zip(base["vehicles"]["struck"]["zones"], p["vehicles"]["struck"]["zones"]):
        # The B-pillar's own factor acts after the side's: 1.5 x 1.5 on B4.
        factor = 1.5 * 1.5 if zb["name"] == "B4" else 1.5
        assert zp["k3_N_per_m2"] == pytest.approx(factor * zb["k3_N_per_m2"], rel=1e-12)
        assert zp["k1_N_per_m6"] == pytest.approx(factor * zb["k1_N_per_m6"], rel=1e-12)
    assert p["dummy"]["links"]["thorax_padding"]["clearance_m"] == pytest.approx(1.5 * base["dummy"]["links"]["thorax_padding"]["clearance_m"])
    assert p["vehicles"]["striking"]["elastic_limit_m"] == 0.005 and p["vehicles"]["striking"]["elastic_fraction"] == 0.1
    assert p["vehicles"]["struck"]["elastic_fraction"] == 0.3 and p["vehicles"]["struck"]["elastic_limit_m"] == 0.05
    assert p["vehicles"]["struck"]["load_paths"]["sill"]["residual_fraction"] == 0.6
    assert sc["contact"]["friction"] == 0.3 and sc["impact"]["angle_deg"] == 85.0 and sc["striking"]["speed_kmh"] == 50.0
    assert base == load_parameter_set(inputs.params)  # the base is not modified


def test_design_is_reproducible_and_sized():
    inputs = uncertainty.load_inputs(SMALL["inputs"])
    a, b = uncertainty.design(SMALL), uncertainty.design(SMALL)
    pd.testing.assert_frame_equal(a, b)
    assert len(a) == uncertainty.design_size(SMALL, len(inputs.inputs)) == 4 * (len(inputs.inputs) + 2) + 2 * 2
    assert (a["kind"] == "sensitivity").sum() == 4 * (len(inputs.inputs) + 2)
    other = uncertainty.design({**SMALL, "seed": SMALL["seed"] + 1})
    assert not np.allclose(other[inputs.names].to_numpy(), a[inputs.names].to_numpy())
    # The values respect the distributions' supports.
    offset = a["impact_offset_m"]
    assert offset.between(-0.6, 0.6).all()
    assert a["road_friction"].between(0.8, 1.0).all()
    sc = json.loads(a["scenario_json"].iloc[-1])
    assert sc["striking"]["speed_kmh"] == 60.0 and sc["struck"]["mass_kg"] == 1500.0


def test_ishigami_closed_form_values():
    """The closed forms give the published values (a = 7, b = 0.1): S1 = 0.3139, 0.4424, 0 and
    ST = 0.5576, 0.4424, 0.2437 (Saltelli et al. 2008, Global Sensitivity Analysis: The Primer)."""
    s1, st = _ishigami_indices()
    np.testing.assert_allclose(s1, [0.3139, 0.4424, 0.0], atol=1e-4)
    np.testing.assert_allclose(st, [0.5576, 0.4424, 0.2437], atol=1e-4)


def test_sobol_indices_of_the_ishigami_function_converge_as_n_grows():
    """Through the function the study's table uses, on nested designs (the first N (D + 2) rows
    of one seeded design, as the study's table): the largest error against the closed form falls
    as N grows 16-fold twice, ends within 0.02, and the intervals narrow about as 1/sqrt(N)."""
    from SALib.sample import sobol

    s1, st = _ishigami_indices()
    x = sobol.sample(ISHIGAMI, 8192, calc_second_order=False, seed=7)
    y = _ishigami(x)
    step = ISHIGAMI["num_vars"] + 2
    errors, widths = [], []
    for n in (32, 512, 8192):
        t = uncertainty.sobol_indices(ISHIGAMI, y[:n * step], seed=3, bootstrap=200).set_index("input")
        errors.append(max(np.max(np.abs(t["S1"] - s1)), np.max(np.abs(t["ST"] - st))))
        widths.append(float(np.max(t["ST_high"] - t["ST_low"])))
        assert (t["S1_low"] <= t["S1"]).all() and (t["ST_high"] >= t["ST"]).all()
    assert errors[0] > errors[1] > errors[2], errors
    assert errors[2] < 0.02, errors
    # 16 times the sample: the interval about 4 times narrower (between 2.5 and 6.5 times).
    assert 2.5 < widths[0] / widths[1] < 6.5 and 2.5 < widths[1] / widths[2] < 6.5, widths


def test_nested_designs_are_the_designs_of_smaller_n():
    """SALib's Saltelli rows go base point by base point, so the first n (D + 2) rows of the design
    at N are the design at n with the same seed: the N = 128, 256 and 512 indices of the study
    come from its N = 1024 collisions."""
    from SALib.sample import sobol

    big = sobol.sample(ISHIGAMI, 1024, calc_second_order=False, seed=11)
    for n in (128, 256, 512):
        small = sobol.sample(ISHIGAMI, n, calc_second_order=False, seed=11)
        np.testing.assert_array_equal(small, big[:n * (ISHIGAMI["num_vars"] + 2)])
    assert uncertainty.sensitivity_sizes({"n_base": 512, "nested_n_base": [256, 128]}) == [128, 256, 512]
    with pytest.raises(InputError, match="nested_n_base"):
        uncertainty.sensitivity_sizes({"n_base": 256, "nested_n_base": [256]})


def test_replicated_design_is_scrambled_sobol_designs_interleaved():
    """One replicate is SALib's single design at the seed (earlier versions' design). With r,
    replicate k's rows, in order, are SALib's design of N / r base points at seed + 1000 k, and
    the first N' (D + 2) rows hold the first N' / r base points of every replicate (each one's
    design at that size), so the nested sizes are replicated designs too."""
    from SALib.sample import sobol

    step = ISHIGAMI["num_vars"] + 2
    x1, rep1 = uncertainty.sensitivity_sample(ISHIGAMI, 64, 1, 5)
    np.testing.assert_array_equal(x1, sobol.sample(ISHIGAMI, 64, calc_second_order=False, seed=5))
    assert (rep1 == 0).all()
    x, rep = uncertainty.sensitivity_sample(ISHIGAMI, 256, 4, 5)
    assert x.shape == (256 * step, 3) and np.bincount(rep).tolist() == [64 * step] * 4
    for k in range(4):
        own = sobol.sample(ISHIGAMI, 64, calc_second_order=False, seed=5 + 1000 * k)
        np.testing.assert_array_equal(x[rep == k], own)
        head = x[: 128 * step][rep[: 128 * step] == k]  # N' = 128: 32 base points of each
        np.testing.assert_array_equal(head, sobol.sample(ISHIGAMI, 32, calc_second_order=False, seed=5 + 1000 * k))
    # Independent scramblings: no two replicates share a row.
    assert not np.isin(x[rep == 0][:, 0], x[rep == 1][:, 0]).any()


def test_replicate_intervals_cover_the_ishigami_closed_form_at_their_level():
    """Randomised QMC: over 40 independently seeded designs (N = 256 in 8 replicates), the 95 %
    Student-t intervals of the six Ishigami indices hold the closed form in 0.95 +- 0.05 of
    the 240 cases (a binomial 95 % range of 240 draws at 0.95 is 0.92-0.98), and at N = 1024 in
    every case of the seed used below."""
    s1, st = _ishigami_indices()
    hits = []
    for seed in range(40):
        x, rep = uncertainty.sensitivity_sample(ISHIGAMI, 256, 8, 100 + seed)
        t = uncertainty.replicate_indices(ISHIGAMI, _ishigami(x), rep)
        hits += list((t["S1_low"] <= s1) & (s1 <= t["S1_high"])) + list((t["ST_low"] <= st) & (st <= t["ST_high"]))
    assert 0.90 <= np.mean(hits) <= 1.0, np.mean(hits)
    x, rep = uncertainty.sensitivity_sample(ISHIGAMI, 1024, 8, 7)
    t = uncertainty.replicate_indices(ISHIGAMI, _ishigami(x), rep)
    assert ((t["S1_low"] <= s1) & (s1 <= t["S1_high"]) & (t["ST_low"] <= st) & (st <= t["ST_high"])).all()


def test_replicate_intervals_narrow_faster_than_the_bootstrap_on_a_sobol_design():
    """The bootstrap resamples a Sobol' design's rows as if they were independent, so its
    intervals shrink as 1/sqrt(N); the scrambled sequence's error shrinks faster on a smooth
    function, and the replicates' spread sees it. On the Ishigami function, N = 1024 -> 8192
    (8 replicates): the replicate half-width of ST falls by more than sqrt(8) = 2.8 (the
    1/sqrt(N) of independent draws), the error against the closed form falls with it, and at
    8192 the replicate interval is the narrower of the two while the closed form stays
    inside it."""
    s1, st = _ishigami_indices()
    widths, boot, errors = [], [], []
    for n in (1024, 8192):
        x, rep = uncertainty.sensitivity_sample(ISHIGAMI, n, 8, 7)
        y = _ishigami(x)
        t = uncertainty.replicate_indices(ISHIGAMI, y, rep)
        b = uncertainty.sobol_indices(ISHIGAMI, y, seed=3, bootstrap=200)
        widths.append(float(np.max(t["ST_high"] - t["ST_low"]) / 2))
        boot.append(float(np.max(b["ST_high"] - b["ST_low"]) / 2))
        errors.append(max(np.max(np.abs(t["S1"] - s1)), np.max(np.abs(t["ST"] - st))))
        inside = (t["ST_low"] <= st) & (st <= t["ST_high"]) & (t["S1_low"] <= s1) & (s1 <= t["S1_high"])
    assert widths[0] / widths[1] > math.sqrt(8), widths
    assert errors[0] > errors[1], errors
    assert widths[1] < boot[1], (widths, boot)
    assert inside.all()


def test_pairing_correlation_is_the_rank_correlation_of_the_a_and_b_columns():
    """Closed forms: B = A gives 1, B reversed gives 1 (absolute), B a monotone transform of A
    gives 1 (ranks); independent columns of 4096 points stay within the limit's 4 / sqrt(n)."""
    rng = np.random.default_rng(3)
    n, d = 50, 2
    a = rng.random((n, d))
    for b in (a, 1.0 - a, np.exp(5 * a)):
        blocks = np.stack([a, a, a, b], axis=1).reshape(-1, d)  # A, AB_1, AB_2, B
        np.testing.assert_allclose(uncertainty.pairing_correlation(blocks, np.zeros(len(blocks)), d), 1.0, rtol=1e-12)
    a, b = rng.random((4096, d)), rng.random((4096, d))
    blocks = np.stack([a, a, a, b], axis=1).reshape(-1, d)
    assert (uncertainty.pairing_correlation(blocks, np.zeros(len(blocks)), d) < uncertainty.PAIRING_LIMIT_SIGMAS / 64).all()


def test_small_sobol_designs_of_25_inputs_pair_a_and_b_columns():
    """Why a replicate needs 256 base points or more for the study's 25 inputs (README, the
    schema's ``replicates``): the design takes A and B from dimensions 1-25 and 26-50 of one
    scrambled Sobol' sequence, and at 64 points some input's A and B columns are rank-correlated
    beyond the pairing limit (4 / sqrt(64) = 0.5) in most seeds, at 256 points in none of the
    eight seeds (limit 0.25)."""
    problem = {"num_vars": 25, "names": [f"x{i}" for i in range(25)], "bounds": [[0.0, 1.0]] * 25}

    def paired(n: int) -> list[bool]:
        out = []
        for seed in range(8):
            x, rep = uncertainty.sensitivity_sample(problem, n, 1, seed)
            c = uncertainty.pairing_correlation(x, rep, 25)
            out.append(bool(np.max(c) > uncertainty.PAIRING_LIMIT_SIGMAS / math.sqrt(n)))
        return out

    assert sum(paired(64)) >= 5
    assert not any(paired(256))


def test_a_paired_input_is_named_in_a_warning(caplog):
    """The study's own design at N = 64 (one replicate, its seed): the inputs whose A and B
    columns are paired beyond the limit are named in one warning, with the size, and no
    warning comes where none is."""
    import logging

    config = {**SMALL, "sensitivity": {**SMALL["sensitivity"], "n_base": 64, "replicates": 1, "nested_n_base": []}}
    frame = uncertainty.design(config)
    inputs = uncertainty.load_inputs(config["inputs"])
    runs = frame.drop(columns=["scenario_json"]).assign(status="ok", error="")
    for output in uncertainty.SENSITIVITY_OUTPUTS:
        runs[output] = runs[inputs.names[0]] + 0.5 * runs[inputs.names[1]] ** 2
    with caplog.at_level(logging.WARNING, logger="sidecrash.uncertainty"):
        table = uncertainty.sensitivity_table(runs, config)
    first = table.loc[table["output"] == uncertainty.SENSITIVITY_OUTPUTS[0]]
    flagged = first.loc[first["pairing_correlation"] > first["pairing_limit"], "input"].tolist()
    assert flagged  # 64 points are too few for 25 inputs (the test above, and this seed)
    warnings = [r.getMessage() for r in caplog.records if r.levelno == logging.WARNING]
    assert len(warnings) == 1 and "N = 64" in warnings[0]
    named = re.findall(r"(\w+) \((\d\.\d\d)\)", warnings[0])
    assert [name for name, _ in named] == flagged


def test_replicate_indices_need_two_replicates_and_finite_outputs():
    x, rep = uncertainty.sensitivity_sample(ISHIGAMI, 16, 1, 7)
    with pytest.raises(InputError) as info:
        uncertainty.replicate_indices(ISHIGAMI, _ishigami(x), rep)
    assert info.value.field == "uncertainty.sensitivity.replicates"
    x, rep = uncertainty.sensitivity_sample(ISHIGAMI, 16, 2, 7)
    y = _ishigami(x)
    y[3] = np.nan
    with pytest.raises(InputError, match="finite"):
        uncertainty.replicate_indices(ISHIGAMI, y, rep)


@pytest.mark.parametrize("sensitivity, field", [
    ({"n_base": 1024, "replicates": 3, "nested_n_base": []}, "uncertainty.sensitivity.replicates"),  # 1024 / 3
    ({"n_base": 96, "replicates": 4, "nested_n_base": []}, "uncertainty.sensitivity.replicates"),    # 24 each
    ({"n_base": 1024, "replicates": 8, "nested_n_base": [8]}, "uncertainty.sensitivity.nested_n_base"),  # 1 each
    ({"n_base": 1024, "replicates": 8, "nested_n_base": [100]}, "uncertainty.sensitivity.nested_n_base"),
    ({"n_base": 1024, "replicates": 0, "nested_n_base": []}, "uncertainty.sensitivity.replicates"),
])
def test_replicated_sizes_are_named_in_full(sensitivity, field):
    with pytest.raises(InputError) as info:
        uncertainty.sensitivity_sizes(sensitivity)
    assert info.value.field == field
    assert uncertainty.sensitivity_sizes({"n_base": 1024, "replicates": 8, "nested_n_base": [512, 128, 256]}) == \
        [128, 256, 512, 1024]
    assert uncertainty.sensitivity_sizes({"n_base": 96, "replicates": 3, "nested_n_base": [48, 6]}) == [6, 48, 96]


def test_sensitivity_table_of_a_replicated_design():
    """The table of a replicated design: at every N the replicates' mean and Student-t interval
    of each index from the first N (D + 2) rows, the pooled bootstrap half-widths beside them.
    The outputs are a closed-form function of two inputs (no collision): an output that does
    not depend on an input has its ST at 0 with a zero-width interval."""
    config = {**SMALL, "sensitivity": {**SMALL["sensitivity"], "n_base": 16, "replicates": 4, "nested_n_base": [8]}}
    frame = uncertainty.design(config)
    inputs = uncertainty.load_inputs(config["inputs"])
    sens = frame.loc[frame["kind"] == "sensitivity"]
    assert sorted(set(sens["replicate"])) == [0, 1, 2, 3] and (frame.loc[frame["kind"] == "bands", "replicate"] == -1).all()
    runs = frame.drop(columns=["scenario_json"]).assign(status="ok", error="")
    a, b = inputs.names[0], inputs.names[1]
    for output in uncertainty.SENSITIVITY_OUTPUTS:
        runs[output] = runs[a] + 0.5 * runs[b] ** 2
    table = uncertainty.sensitivity_table(runs, config)
    # SALib's analyses on two processes: the same table to the bit (each carries its seed).
    pd.testing.assert_frame_equal(uncertainty.sensitivity_table(runs, config, processes=2), table, check_exact=True)
    assert sorted(set(table["N"])) == [8, 16] and set(table["interval"]) == {"replicate-t"}
    assert (table["replicates"] == 4).all()
    np.testing.assert_allclose(table["ST_half_width"], 0.5 * (table["ST_high"] - table["ST_low"]), rtol=1e-12)
    assert (table["ST_bootstrap_half_width"] >= 0).all()
    np.testing.assert_allclose(table["pairing_limit"], uncertainty.PAIRING_LIMIT_SIGMAS / np.sqrt(table["N"] / 4))
    # Two base points per replicate at N = 8 give no rank correlation; four at N = 16 do.
    assert table.loc[table["N"] == 8, "pairing_correlation"].isna().all()
    assert table.loc[table["N"] == 16, "pairing_correlation"].between(0, 1).all()
    step = len(inputs.names) + 2
    one = table.loc[(table["output"] == uncertainty.SENSITIVITY_OUTPUTS[0]) & (table["N"] == 8)].set_index("input")
    rows = runs.loc[runs["kind"] == "sensitivity"].sort_values("sample").iloc[:8 * step]
    expected = uncertainty.replicate_indices(uncertainty.salib_problem(inputs), rows[uncertainty.SENSITIVITY_OUTPUTS[0]].to_numpy(),
                                             rows["replicate"].to_numpy()).set_index("input")
    np.testing.assert_array_equal(one["ST"], expected["ST"])
    unused = [name for name in inputs.names if name not in (a, b)]
    assert (one.loc[unused, "ST"] == 0).all() and (one.loc[unused, "ST_half_width"] == 0).all()
    assert (one.loc[[a, b], "ST"] > 0.05).all()


@pytest.mark.parametrize("sensitivity, field", [
    ({"n_base": 512, "nested_n_base": [96]}, "uncertainty.sensitivity.nested_n_base"),  # not a power of 2
    ({"n_base": 500, "nested_n_base": []}, "uncertainty.sensitivity.n_base"),
])
def test_sobol_sizes_are_powers_of_two_named_in_full(sensitivity, field):
    # The first N points of a Sobol sequence are balanced only for N a power of 2.
    with pytest.raises(InputError) as info:
        uncertainty.sensitivity_sizes(sensitivity)
    assert info.value.field == field


def test_design_rows_are_the_scenarios_of_apply_sample():
    """The design writes its scenarios by patching one template per condition: each row equals
    apply_sample of its values, for the sensitivity condition and for a class-pair band condition."""
    from sidecrash.classes import collision_parameter_set

    config = {**SMALL, "bands": {"n_draws": 2, "vehicles": [{"striking_class": "van-3500", "striking_mass_kg": 3000.0,
                                                             "struck_class": "small-car"}],
                                 "striking_speed_kmh": [30.0, 60.0], "struck_mass_kg": [None]}}
    frame = uncertainty.design(config)
    inputs = uncertainty.load_inputs(config["inputs"])
    base = load_parameter_set(inputs.params)
    pair = collision_parameter_set({"params": inputs.params, "striking": {"params": "van-3500"},
                                    "struck": {"params": "small-car"}})
    for k in (0, 5, len(frame) - 1):
        row = frame.iloc[k]
        values = [row[name] for name in inputs.names]
        if row["kind"] == "sensitivity":
            expected = uncertainty.apply_sample(base, dict(config["sensitivity"]["condition"]), inputs, values)
        else:
            expected = uncertainty.apply_sample(pair, {"striking.speed_kmh": row["condition.striking.speed_kmh"],
                                                       "striking.mass_kg": 3000.0}, inputs, values)
        assert json.loads(row["scenario_json"]) == expected.to_dict()
    last = json.loads(frame["scenario_json"].iloc[-1])
    assert last["striking"]["mass_kg"] == 3000.0 and last["striking"]["speed_kmh"] == 60.0
    assert last["params"]["vehicles"]["struck"]["mass_kg"] == load_parameter_set("small-car")["vehicles"]["struck"]["mass_kg"]


def test_template_text_is_the_dumped_scenario_byte_for_byte():
    """A template's text (its JSON dumped once with marks, the numbers put in per sample) is the
    JSON of the patched scenario dumped whole, byte for byte, for random samples, the sensitivity
    condition and a class pair; an input given the same place twice keeps the last one."""
    inputs = uncertainty.load_inputs(SMALL["inputs"])
    params = load_parameter_set(inputs.params)
    rng = np.random.default_rng(26)
    conditions = [{"striking.speed_kmh": 48.0},
                  {"striking.params": "van-3500", "struck.params": "small-car", "striking.speed_kmh": 31.25}]
    central = np.array(uncertainty.central_values(inputs))
    for condition in conditions:
        template = uncertainty._Template(params, condition, inputs)
        samples = [central, *(central * rng.uniform(0.5, 1.5, central.size) for _ in range(5))]
        for values in samples:
            assert template.text(values) == template.dumped_text(values)
        assert json.loads(template.text(central)) == json.loads(template.dumped_text(central))
        # All rows at once (the design's path): the same bytes, a non-finite value included
        # (JSON's NaN, by the one-row path), and a per cent sign in the data kept as it is.
        odd = central.copy()
        odd[0] = np.nan
        rows = np.array([*samples, odd])
        assert template.texts(rows) == [template.dumped_text(v) for v in rows]
        assert "NaN" in template.texts(rows)[-1] and template.texts(rows[:0]) == []
    twice = uncertainty.InputSet(name="twice", params=inputs.params, inputs=(inputs.inputs[0], inputs.inputs[0]))
    template = uncertainty._Template(params, conditions[0], twice)
    assert template.text([1.5, 0.5]) == template.dumped_text([1.5, 0.5])
    # A text in the data that reads like a mark: the template dumps each sample instead.
    template = uncertainty._Template(params, conditions[0], inputs)
    template.data["params"]["description"] = "\x00place0\x00"
    template._segments, template._holes = template._marked_text()
    assert template._segments is None
    assert template.text(central) == template.dumped_text(central)
    assert template.texts(np.array([central, central * 1.1])) == [template.dumped_text(central),
                                                                   template.dumped_text(central * 1.1)]
    template.data["params"]["description"] = "100 % of the set"
    template._segments, template._holes = template._marked_text()
    assert template.texts(np.array([central * 0.9])) == [template.dumped_text(central * 0.9)]


def test_default_bands_reach_the_default_study_extremes():
    """The default bands' grid holds the default study's lowest- and highest-energy collisions
    (the smallest striking class at its lowest mass into the smallest struck class at the lowest
    speed; the heaviest into the heaviest at the highest), so its E_SI spans the study's."""
    from sidecrash.studyconfig import load_study_config

    config = load_study_config(["config/config.yaml"])
    study, bands = config["study"], config["uncertainty"]["bands"]
    conditions = uncertainty.band_conditions(bands)
    speeds = [c["striking.speed_kmh"] for c in conditions]
    low = {"striking.params": study["striking_class"][0], "struck.params": study["struck_class"][0],
           "striking.speed_kmh": study["striking_speed_kmh"]["min"]}
    high = {"striking.params": study["striking_class"][-1], "struck.params": study["struck_class"][-1],
            "striking.speed_kmh": study["striking_speed_kmh"]["max"]}
    # The bands' grid may reach below the study's lowest speed (points just above the fit's lower
    # E_SI for every draw) and above its highest; it holds both extreme conditions themselves.
    assert min(speeds) <= low["striking.speed_kmh"] and max(speeds) >= high["striking.speed_kmh"]
    for want in (low, high):
        assert any(all(c.get(k) == v for k, v in want.items()) for c in conditions), want
    masses = [c["striking.mass_kg"] for c in conditions if c["striking.params"] == study["striking_class"][-1]]
    assert max(masses) == study["striking_mass_kg"]["max"]


def test_risk_bands_are_quantiles_over_the_common_span():
    # SYNTHETIC fits (not model output): 11 draws with b from 0.02 to 0.04, spans 30-100 to 40-110 kJ.
    draws = np.arange(11)
    fits = pd.DataFrame({"draw": draws, "region": "torso", "ais_level": 3, "a": -2.0, "b": 0.02 + 0.002 * draws,
                         "n": 10, "E_SI_min_kJ": 30.0 + draws, "E_SI_max_kJ": 100.0 + draws})
    bands = uncertainty.risk_bands(fits, n_points=5)
    assert bands["E_SI_kJ"].min() == pytest.approx(np.quantile(30.0 + draws, 0.9))
    assert bands["E_SI_kJ"].max() == pytest.approx(np.quantile(100.0 + draws, 0.1))
    e = bands["E_SI_kJ"].to_numpy()
    median = riskfit.logit_risk(-2.0, 0.03, e)  # the median draw's b is 0.03
    np.testing.assert_allclose(bands["q50"], median, rtol=1e-12)
    assert ((bands["q05"] <= bands["q25"]) & (bands["q25"] <= bands["q50"]) & (bands["q75"] <= bands["q95"])).all()


def test_risk_bands_are_clipped_to_the_fit_interval():
    # SYNTHETIC fits: the draws' data reach below and above the interval; the band stays inside it.
    draws = np.arange(11)
    fits = pd.DataFrame({"draw": draws, "region": "torso", "ais_level": 3, "a": -2.0, "b": 0.03, "n": 10,
                         "E_SI_min_kJ": 25.0 + 0.1 * draws, "E_SI_max_kJ": 360.0 + draws})
    bands = uncertainty.risk_bands(fits, n_points=5, span_kJ=(30.0, 350.0))
    assert bands["E_SI_kJ"].min() == 30.0 and bands["E_SI_kJ"].max() == 350.0
    unclipped = uncertainty.risk_bands(fits, n_points=5)
    assert unclipped["E_SI_kJ"].min() == pytest.approx(np.quantile(25.0 + 0.1 * draws, 0.9))


def test_draw_rows_straddle_the_fit_intervals_lower_end():
    # SYNTHETIC collisions of one draw: the fit takes those inside [30, 350] kJ and the nearest
    # one below, so that the draw's data reach past the lower end; none above the upper.
    e = np.array([10.0, 28.0, 29.5, 31.0, 100.0, 349.0, 352.0, 370.0])
    group = pd.DataFrame({"E_SI_kJ": e, "P": np.linspace(0.0, 1.0, e.size)}, index=np.arange(e.size) + 40)
    taken = uncertainty.draw_rows(group, 30.0, 350.0)
    assert taken["E_SI_kJ"].tolist() == [29.5, 31.0, 100.0, 349.0]
    inside_only = group.loc[(group["E_SI_kJ"] > 29.6) & (group["E_SI_kJ"] < 351.0)]  # nothing below
    assert uncertainty.draw_rows(inside_only, 30.0, 350.0)["E_SI_kJ"].tolist() == [31.0, 100.0, 349.0]


def _synthetic_study(depends_on_ratio: bool):
    # SYNTHETIC study table: risks from a logit in E_SI (and the mass ratio) with small noise.
    rng = np.random.default_rng(11)
    n = 120
    e = rng.uniform(30.0, 150.0, n)
    struck = rng.choice([1000.0, 1500.0, 2500.0, 3500.0], n)
    ratio = 1532.0 / struck
    eta = -2.0 + 0.02 * e + (1.5 * ratio if depends_on_ratio else 0.0) + rng.normal(0, 0.05, n)
    p = 1 / (1 + np.exp(-eta))
    frame = pd.DataFrame({"status": "ok", "E_SI_kJ": e, "striking_mass_kg": 1532.0, "struck_mass_kg": struck})
    for col in ("P_head_AIS2", "P_head_AIS3", "P_head_AIS4", "P_torso_AIS3", "P_torso_AIS4"):
        frame[col] = p
    return frame


def test_sufficiency_test_tells_the_two_cases_apart():
    fit = {"E_SI_min_kJ": 30.0, "E_SI_max_kJ": 350.0, "head_ais_levels": [3], "torso_ais_levels": [3]}
    alone = uncertainty.sufficiency_test(_synthetic_study(False), fit).set_index("region")
    assert alone.loc["torso", "E_SI_sufficient"] and alone.loc["torso", "p_value"] > 0.05
    both = uncertainty.sufficiency_test(_synthetic_study(True), fit).set_index("region")
    assert not both.loc["torso", "E_SI_sufficient"] and both.loc["torso", "p_value"] < 1e-6
    assert both.loc["torso", "c_mass_ratio_low"] < 1.5 < both.loc["torso", "c_mass_ratio_high"]
    assert both.loc["torso", "QAIC_E_SI_mass_ratio"] < both.loc["torso", "QAIC_E_SI"]


def test_small_design_runs_and_analyses(tmp_path):
    inputs = uncertainty.load_inputs(SMALL["inputs"])
    frame = uncertainty.design(SMALL)
    n = len(frame)
    chunk = uncertainty.run_design_chunk(frame, 0, n)
    assert (chunk["status"] == "ok").all() and len(chunk) == n
    assert np.isfinite(chunk["E_SI_kJ"]).all()
    table = uncertainty.sensitivity_table(chunk, SMALL)
    assert set(table["output"]) == set(uncertainty.SENSITIVITY_OUTPUTS)
    assert sorted(set(table["N"])) == [2, 4]
    assert len(table) == 2 * len(uncertainty.SENSITIVITY_OUTPUTS) * len(inputs.inputs)
    np.testing.assert_allclose(table["ST_half_width"], 0.5 * (table["ST_high"] - table["ST_low"]), rtol=1e-12)


def test_a_chunk_reads_its_own_rows(tmp_path):
    """A chunk job reads its rows alone (the design is written in row groups of the chunk
    size): the same rows as slicing the whole design, whatever the file's row groups; a chunk
    past the end is refused with the design's size."""
    import pyarrow.parquet as pq

    config = {**SMALL, "chunk_size": 7}
    path = uncertainty.write_design(config, tmp_path / "design.parquet")
    frame = uncertainty.design(config)
    meta = pq.ParquetFile(path).metadata
    assert meta.num_row_groups == math.ceil(len(frame) / 7)
    for chunk_size in (7, 5):  # aligned with the row groups, and not
        for chunk in range(math.ceil(len(frame) / chunk_size)):
            rows = uncertainty.read_design_chunk(path, chunk, chunk_size)
            expected = frame.iloc[chunk * chunk_size:(chunk + 1) * chunk_size].reset_index(drop=True)
            pd.testing.assert_frame_equal(rows.reset_index(drop=True), expected, check_exact=True)
    with pytest.raises(InputError, match=f"{len(frame)}-row design"):
        uncertainty.read_design_chunk(path, math.ceil(len(frame) / 7), 7)
    # Written a row group at a time (each group's texts made just before it), the file has the
    # bytes of the whole frame written at once.
    atomic_write_parquet(tmp_path / "whole.parquet", frame, row_group_size=7)
    assert path.read_bytes() == (tmp_path / "whole.parquet").read_bytes()


def test_same_seed_same_bytes(tmp_path):
    """The same config and seed give byte-identical design, sensitivity and band tables."""
    a, b = tmp_path / "a.parquet", tmp_path / "b.parquet"
    uncertainty.write_design(SMALL, a)
    uncertainty.write_design(SMALL, b)
    assert a.read_bytes() == b.read_bytes()
    # SYNTHETIC runs table (model outputs replaced by a closed form of the inputs) for the analysis.
    frame = pd.read_parquet(a)
    runs = frame.drop(columns=["scenario_json"]).copy()
    runs["status"], runs["error"] = "ok", None
    x = runs["side_stiffness_factor"].to_numpy()
    for k, col in enumerate(uncertainty.SENSITIVITY_OUTPUTS):
        runs[col] = 0.2 + 0.1 * x + 0.01 * k * runs["road_friction"]
    for col in ("P_torso_AIS4", "P_head_AIS2", "P_head_AIS4", "P_joint_AIS3"):
        runs[col] = 0.1 + 0.05 * x
    runs["E_SI_kJ"] = np.where(runs["kind"] == "bands", 30.0 + 10.0 * runs["condition"] + runs["draw"], runs["E_SI_kJ"])
    runs_path = tmp_path / "runs.parquet"
    runs.to_parquet(runs_path)
    fit = {"E_SI_min_kJ": 30.0, "E_SI_max_kJ": 350.0, "cov_type": "HC0", "head_ais_levels": [2], "torso_ais_levels": [3]}
    out = []
    for tag in ("1", "2"):
        paths = [tmp_path / f"{name}{tag}.csv" for name in ("sens", "fits", "bands")]
        uncertainty.write_analysis(runs_path, SMALL, fit, *paths)
        out.append([p.read_bytes() for p in paths])
    assert out[0] == out[1]


def test_bands_at_interpolates_inside_and_refuses_outside():
    # SYNTHETIC band table (not model output): linear quantiles over 50-100 kJ.
    e = np.linspace(50.0, 100.0, 11)
    bands = pd.DataFrame({"region": "torso", "ais_level": 3, "E_SI_kJ": e, "q05": e / 1000, "q25": e / 800,
                          "q50": e / 600, "q75": e / 500, "q95": e / 400, "n_draws": 10})
    t = uncertainty.bands_at(bands, [75.0, 120.0])
    inside, outside = t.iloc[0], t.iloc[1]
    assert inside["within_bands"] and inside["q50"] == pytest.approx(75.0 / 600, rel=1e-12)
    assert not outside["within_bands"] and math.isnan(outside["q50"])


def test_energy_bands_invert_the_quantile_curves():
    # SYNTHETIC bands (not model output): q = E / c with c = 1000 (q05), 600 (q50), 400 (q95).
    e = np.linspace(50.0, 100.0, 11)
    bands = pd.DataFrame({"region": "torso", "ais_level": 3, "E_SI_kJ": e, "q05": e / 1000, "q25": e / 800,
                          "q50": e / 600, "q75": e / 500, "q95": e / 400, "n_draws": 10})
    r = uncertainty.energy_bands(bands, "torso", 3, 0.09)
    assert r["E_SI_q50_kJ"] == pytest.approx(54.0, rel=1e-12)
    assert math.isnan(r["E_SI_q95_kJ"])  # 0.09 * 400 = 36 kJ lies below the band: not extrapolated
    assert r["E_SI_q05_kJ"] == pytest.approx(90.0, rel=1e-12)


def test_risk_and_energy_commands_report_the_bands(tmp_path, capsys):
    """With an uncertainty study's bands beside the coefficients, `sidecrash risk` and
    `sidecrash energy --from-risk` add them. SYNTHETIC coefficient and band tables."""
    from sidecrash import cli

    coef = {c: 0.0 for c in riskfit.COEFFICIENT_COLUMNS}
    coef.update({"region": "torso", "ais_level": 3, "a": -2.0, "b": 0.02, "se_a": 0.1, "se_b": 0.001, "n": 20,
                 "deviance": 0.1, "E_SI_min_kJ": 30.0, "E_SI_max_kJ": 350.0, "E_SI_data_min_kJ": 40.0,
                 "E_SI_data_max_kJ": 120.0, "a_ci_low": -2.2, "a_ci_high": -1.8, "b_ci_low": 0.018, "b_ci_high": 0.022})
    coef_path = tmp_path / "coef.csv"
    pd.DataFrame([coef]).to_csv(coef_path, index=False)
    e = np.linspace(50.0, 100.0, 11)
    bands = pd.DataFrame({"region": "torso", "ais_level": 3, "E_SI_kJ": e, "q05": e / 1000, "q25": e / 800,
                          "q50": e / 600, "q75": e / 500, "q95": e / 400, "n_draws": 10})
    bands_path = tmp_path / "bands.csv"
    bands.to_csv(bands_path, index=False)
    assert cli.main(["risk", "--esi", "75", "--coefficients", str(coef_path), "--bands", str(bands_path)]) == 0
    out = capsys.readouterr().out
    assert "bands from the input uncertainty" in out and "0.125" in out  # q50 at 75 kJ = 75/600
    bands.assign(q05=e / 400, q25=e / 300, q50=e / 250, q75=e / 220, q95=e / 180).to_csv(bands_path, index=False)
    assert cli.main(["energy", "--from-risk", "torso", "3", "0.3", "--coefficients", str(coef_path),
                     "--bands", str(bands_path)]) == 0
    assert "median curve reaches the risk at 75 kJ; the 90 % band at 54-nan kJ" in capsys.readouterr().out
    # Without the bands file: no band lines.
    assert cli.main(["risk", "--esi", "75", "--coefficients", str(coef_path), "--bands", str(tmp_path / "none.csv")]) == 0
    assert "bands" not in capsys.readouterr().out


def test_bad_bands_file_is_one_clear_error(tmp_path, capsys):
    from sidecrash import cli

    bad = tmp_path / "bands.csv"
    bad.write_bytes(b"\xff\xfe\x00garbage")
    coef = tmp_path / "coef.csv"
    coef.write_text(",".join(riskfit.COEFFICIENT_COLUMNS) + "\n")
    # A coefficient table without rows, and a band table that is not text: one line each, exit 2.
    assert cli.main(["risk", "--esi", "75", "--coefficients", str(coef), "--bands", str(bad)]) == 2
    assert "no rows" in capsys.readouterr().err
    row = {c: 0.0 for c in riskfit.COEFFICIENT_COLUMNS}
    row.update({"region": "torso", "ais_level": 3, "a": -2.0, "b": 0.02, "n": 20, "E_SI_min_kJ": 30.0,
                "E_SI_max_kJ": 350.0, "E_SI_data_min_kJ": 40.0, "E_SI_data_max_kJ": 120.0})
    pd.DataFrame([row]).to_csv(coef, index=False)
    assert cli.main(["risk", "--esi", "75", "--coefficients", str(coef), "--bands", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "--bands" in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_default_band_grid_has_a_point_just_above_the_fit_interval():
    """The default bands' dense low speeds (config/config.yaml) give a draw at the central input
    values a collision within 1.5 kJ above the fit's lowest E_SI (the config's design: points
    "within about 1.5 kJ either side of the fit's lower end") and one below it, so that a
    draw's data straddle the fit interval's lower end (uncertainty.draw_rows)."""
    from sidecrash.batch import simulate_many
    from sidecrash.studyconfig import load_study_config

    config = load_study_config(["config/config.yaml"])
    unc = config["uncertainty"]
    inputs = uncertainty.load_inputs(unc["inputs"])
    params = load_parameter_set(inputs.params)
    central = uncertainty.central_values(inputs)
    scenarios = [json.loads(uncertainty._Template(params, c, inputs).text(central))
                 for c in uncertainty.band_conditions(unc["bands"])]
    table = simulate_many(scenarios, processes=1)
    e_si = table["E_SI_kJ"].to_numpy(dtype=float)
    low = float(config["fit"]["E_SI_min_kJ"])
    assert 0.0 <= e_si[e_si >= low].min() - low < 1.5
    assert (e_si < low).any()  # the grid reaches below the fit interval: its first point is not the grid's edge
