"""Weighting variants of the calibration (sidecrash.variants): edits of the bundled spec that
load as specs, and a comparison that reads risk curves only inside their data."""
from __future__ import annotations

import copy
import math

import numpy as np
import pandas as pd
import pytest
import yaml

from sidecrash.calibration import load_spec
from sidecrash.errors import InputError
from sidecrash.params import load_parameter_set
from sidecrash.variants import (comparison_markdown, load_variants, risk_at_energies, run_variants, variant_spec,
                                write_variant_spec)
from sidecrash.yamlio import read_yaml_file


@pytest.fixture(scope="module")
def spec_data():
    return read_yaml_file(load_spec("sedan-2001").path, "spec")


def _target(data, name):
    return next(t for t in data["targets"] if t["name"] == name)


def test_every_bundled_variant_is_a_spec(tmp_path):
    data = load_variants("sedan-2001")
    names = [v["name"] for v in data["variants"]]
    assert "R" in names and len(names) == len(set(names))
    for variant in data["variants"]:
        spec = load_spec(write_variant_spec(data["spec"], variant, tmp_path / f"spec-{variant['name']}.yaml"))
        assert spec.output == f"sedan-2001-{variant['name']}"
        assert spec.prior.endswith("sedan-2001-prior.yaml")  # the bundled prior, found by name


def test_the_unedited_variant_is_the_spec(spec_data):
    out = variant_spec(spec_data, {"name": "R", "description": "as it is"})
    assert out.pop("output") == spec_data["output"] + "-R"
    assert out == {k: v for k, v in spec_data.items() if k != "output"}


def test_a_weight_edit_changes_that_weight_only(spec_data):
    before = copy.deepcopy(spec_data)
    out = variant_spec(spec_data, {"name": "W", "description": "d",
                                   "targets": {"iihs_b_pillar_to_seat_centreline_cm": {"weight": 10.0}}})
    assert spec_data == before  # the input is not changed
    assert _target(out, "iihs_b_pillar_to_seat_centreline_cm")["weight"] == 10.0
    assert {**_target(out, "iihs_b_pillar_to_seat_centreline_cm"), "weight": 1.0} == \
        _target(spec_data, "iihs_b_pillar_to_seat_centreline_cm")
    others = [t for t in out["targets"] if t["name"] != "iihs_b_pillar_to_seat_centreline_cm"]
    assert others == [t for t in spec_data["targets"] if t["name"] != "iihs_b_pillar_to_seat_centreline_cm"]
    assert out["structure_parameters"] == spec_data["structure_parameters"]


def test_parameter_edits_replace_keys_or_add_a_parameter(spec_data):
    new = {"initial": 0.1, "bounds": [0.02, 0.6], "log": True, "description": "front recovery"}
    out = variant_spec(spec_data, {"name": "P", "description": "d", "parameters": {
        "rear_door_ratio": {"bounds": [0.5, 8.0]}, "front_recovery_ratio": new}})
    assert out["structure_parameters"]["rear_door_ratio"] == {**spec_data["structure_parameters"]["rear_door_ratio"],
                                                             "bounds": [0.5, 8.0]}
    assert out["structure_parameters"]["front_recovery_ratio"] == new
    assert "front_recovery_ratio" not in spec_data["structure_parameters"]
    occupant = next(iter(spec_data["occupant_parameters"]))
    out = variant_spec(spec_data, {"name": "O", "description": "d", "parameters": {occupant: {"initial": 2.0e4}}})
    assert out["occupant_parameters"][occupant]["initial"] == 2.0e4  # edited where it is
    assert occupant not in out["structure_parameters"]


def test_a_new_target_is_appended(spec_data):
    entry = {"description": "separation", "source": "issue 20", "range": [100.0, math.inf], "weight": 1.0,
             "stage": "structure"}
    out = variant_spec(spec_data, {"name": "T", "description": "d", "targets": {"ncap_t_separation_ms": entry}})
    assert out["targets"][:-1] == spec_data["targets"]
    assert out["targets"][-1] == {"name": "ncap_t_separation_ms", **entry}


def test_an_incomplete_new_parameter_is_one_input_error(spec_data):
    with pytest.raises(InputError) as err:
        variant_spec(spec_data, {"name": "bad", "description": "d", "parameters": {"no_such_ratio": {"bounds": [1, 2]}}})
    assert "variant bad:" in str(err.value) and "no_such_ratio" in str(err.value)


def test_repeated_names_and_unknown_choices_are_input_errors(tmp_path):
    path = tmp_path / "v.yaml"
    path.write_text(yaml.safe_dump({"spec": "sedan-2001", "variants": [
        {"name": "A", "description": "a"}, {"name": "A", "description": "again"}]}))
    with pytest.raises(InputError, match=r"variants\[1\]\.name"):
        load_variants(path)
    path.write_text(yaml.safe_dump({"spec": "sedan-2001", "variants": [{"name": "A", "description": "a"}]}))
    with pytest.raises(InputError, match="one of: A"):
        run_variants(path, tmp_path / "out", only=["B"])
    assert not (tmp_path / "out").exists()  # nothing written for a bad choice


def test_risks_are_read_only_inside_the_fitted_data():
    params = load_parameter_set("sedan-2001")
    # E_SI ~ 0.5 m v^2 scale: 30-60 km/h of the 1532 kg car into 1500 kg spans about 30-120 kJ.
    rows = risk_at_energies(params, {"striking_speed_kmh": [36.0, 48.0, 60.0], "struck_mass_kg": [1500.0]},
                            [1.0, 60.0, 1.0e4])
    assert rows, "the torso curves at least are fitted"
    for r in rows:
        low, high = (float(x) for x in r["E_SI_data_kJ"].split("-"))
        assert r["metric"].endswith("_at_60kJ") and low <= 60.0 <= high  # 1 kJ and 10 MJ are outside
        assert 0.0 <= r["value"] <= 1.0


def test_the_markdown_marks_misses_and_counts_targets():
    # SYNTHETIC table: two variants, one target met by one and missed by the other.
    table = pd.DataFrame([
        {"variant": "R", "metric": "x_mm", "value": 1.0, "target": "[0, 2]", "passed": 1.0, "E_SI_data_kJ": ""},
        {"variant": "V", "metric": "x_mm", "value": 3.0, "target": "[0, 2]", "passed": 0.0, "E_SI_data_kJ": ""},
        {"variant": "R", "metric": "P_torso_AIS3_at_50kJ", "value": 0.25, "target": "", "passed": np.nan,
         "E_SI_data_kJ": "30-120"},
        {"variant": "V", "metric": "P_torso_AIS3_at_50kJ", "value": np.nan, "target": "", "passed": np.nan,
         "E_SI_data_kJ": "30-120"},
    ])
    text = comparison_markdown(table, metrics=("x_mm",))
    assert "| x_mm | [0, 2] | 1 | 3* |" in text
    assert "| P_torso_AIS3_at_50kJ |  | 0.25 | - |" in text
    assert "| targets of the base spec met | | 1 of 1 | 0 of 1 |" in text


def test_a_parameter_the_calibration_does_not_apply_is_refused(tmp_path):
    # A complete entry under a misspelt name would be fitted without any effect.
    variant = {"name": "typo", "description": "d", "parameters": {
        "front_recovery_ratoi": {"initial": 0.1, "bounds": [0.02, 0.6]}}}
    path = write_variant_spec("sedan-2001", variant, tmp_path / "spec-typo.yaml")
    with pytest.raises(InputError, match=r"structure_parameters\.front_recovery_ratoi.*front_recovery_ratio"):
        load_spec(path)


def test_a_target_no_probe_computes_is_one_input_error(tmp_path):
    from sidecrash.calibration import validate

    variant = {"name": "t", "description": "d", "targets": {"no_such_metric_ms": {
        "source": "synthetic", "range": [0.0, 1.0], "stage": "structure"}}}
    path = write_variant_spec("sedan-2001", variant, tmp_path / "spec-t.yaml")
    with pytest.raises(InputError, match=r"targets\[no_such_metric_ms\]\.name.*a probe metric"):
        validate("sedan-2001", path)


@pytest.mark.parametrize("args, field", [(["--variants", "no-such-variants.yaml"], "variants"),
                                         (["NO_SUCH_VARIANT"], "one of: R")])
def test_the_tool_names_bad_input_in_one_line_and_exits_2(tmp_path, args, field):
    import subprocess
    import sys
    from pathlib import Path

    tool = Path(__file__).resolve().parents[1] / "tools" / "calibration_variants.py"
    out = tmp_path / "out"
    run = subprocess.run([sys.executable, str(tool), "--out", str(out), *args], capture_output=True, text=True,
                         cwd=tmp_path, timeout=120)
    assert run.returncode == 2
    assert field in run.stderr and "Traceback" not in run.stderr and len(run.stderr.strip().splitlines()) == 1
    assert not out.exists()  # no partial output


def test_a_bad_variant_further_down_stops_the_run_before_any_fit(tmp_path):
    path = tmp_path / "v.yaml"
    path.write_text(yaml.safe_dump({"spec": "sedan-2001", "variants": [
        {"name": "A", "description": "fine"},
        {"name": "B", "description": "a new parameter without its initial value",
         "parameters": {"front_recovery_ratio": {"bounds": [0.02, 0.6]}}}]}))
    with pytest.raises(InputError, match="variant B:"):
        run_variants(path, tmp_path / "out")
    assert not (tmp_path / "out").exists()
