"""sidecrash.paths: each config's results and reports folders, refused output names."""
from __future__ import annotations

import pytest

from sidecrash import paths
from sidecrash.errors import InputError


@pytest.mark.parametrize("name, results, reports", [("study", "results/study", "reports/study"),
                                                     ("ci", "results/ci", "reports/ci")])
def test_each_config_has_its_own_folders(name, results, reports):
    dirs = paths.study_dirs({"name": name})
    assert (dirs.results, dirs.reports, dirs.figures) == (results, reports, f"{reports}/figures")
    assert dirs.figure("fig18_torso_risk") == f"{reports}/figures/fig18_torso_risk.png"
    assert dirs.result("simulations.parquet") == f"{results}/simulations.parquet"


@pytest.mark.parametrize("bad", ["", "..", "a/b", "../x", " x", 3])
def test_bad_output_name_raises(bad):
    with pytest.raises(InputError, match="output.name"):
        paths.study_dirs({"name": bad})


def test_config_files_name_their_folders():
    import yaml

    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    names = {f: yaml.safe_load((root / "config" / f).read_text())["output"]["name"] for f in ("config.yaml", "ci.yaml")}
    assert names == {"config.yaml": paths.DEFAULT_STUDY_NAME, "ci.yaml": "ci"}
