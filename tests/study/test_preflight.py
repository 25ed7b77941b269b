"""The whole study config checked at once (sidecrash.study.preflight.check_config): a problem in a
document the config points to is named by its place in the config."""
from __future__ import annotations

from pathlib import Path

import pytest

from sidecrash import studyconfig
from sidecrash.study import preflight
from sidecrash.errors import InputError

ROOT = Path(__file__).resolve().parents[2]
CI_CONFIG = ROOT / "config" / "ci.yaml"


def _ci_config(**sections):
    return studyconfig.load_study_config([CI_CONFIG], sections)


def test_the_ci_config_passes_whole():
    checked = preflight.check_config(_ci_config(), cwd=ROOT)
    assert len(checked.grid) > 0 and checked.experiment_files == []


def test_a_missing_side_test_scenario_is_named_by_its_entry(tmp_path):
    config = _ci_config(side_tests={"tests": [{"name": "iihs-side", "scenario": str(tmp_path / "gone.yaml")}]})
    with pytest.raises(InputError) as info:
        preflight.check_config(config, cwd=ROOT)
    assert info.value.field.startswith("side_tests.tests[0].scenario.")
    assert "gone.yaml" in str(info.value)


def test_a_bad_side_test_scenario_value_is_named_inside_the_entry(tmp_path):
    scenario = tmp_path / "bad.yaml"
    scenario.write_text("striking:\n  speed_kmh: -5\n", encoding="utf-8")
    config = _ci_config(side_tests={"tests": [{"name": "iihs-side", "scenario": str(scenario)}]})
    with pytest.raises(InputError) as info:
        preflight.check_config(config, cwd=ROOT)
    assert info.value.field == "side_tests.tests[0].scenario.striking.speed_kmh"
    assert info.value.value == -5


def test_an_unknown_uncertainty_input_set_is_named_under_uncertainty():
    config = _ci_config(uncertainty={"inputs": "no-such-inputs"})
    with pytest.raises(InputError) as info:
        preflight.check_config(config, cwd=ROOT)
    assert info.value.field.startswith("uncertainty.")
    assert "sedan-2001" in info.value.allowed  # the bundled names are listed


@pytest.mark.parametrize("name", ["ci.yaml", "paper-struck-mass.yaml", "paper-striking-mass.yaml"])
def test_each_shipped_config_passes_on_top_of_the_default_as_the_workflow_reads_it(name):
    # `snakemake --configfile config/<name>` extends config/config.yaml (the Snakefile's
    # configfile): keys the file leaves out keep the default config's values, so a default
    # that grows (N = 1024 with nested 128, 256 and 512) must still suit every shipped config.
    config = studyconfig.load_study_config([ROOT / "config" / "config.yaml", ROOT / "config" / name])
    checked = preflight.check_config(config, cwd=ROOT)
    assert len(checked.grid) > 0
    assert config["output"]["name"] != "study"  # its own results folder, not the default's
