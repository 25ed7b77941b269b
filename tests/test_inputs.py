"""Bad input: one clear InputError naming the field, the value and what is allowed; the CLI
exits with status 2, prints one line and writes nothing."""
from __future__ import annotations

import json

import pandas as pd
import pytest

import sidecrash
from sidecrash.cli import main
from sidecrash.params import load_parameter_set
from sidecrash.simulation import build_model


def test_cli_simulate_writes_outputs(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["simulate", "--default", "--out", str(out), "--set", "occupant.enabled=false"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["E_KA0_kJ"] > 0 and "E_SI_kJ" in summary
    ts = pd.read_parquet(out / "timeseries.parquet")
    assert ts.t_s.iloc[-1] == pytest.approx(0.15)
    assert not list(out.glob("*.tmp"))


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["simulate", "--default", "--set", "struck.mass_kg=-3"], "struck.mass_kg"),
        (["simulate", "--default", "--set", "solver.time_step_s=0"], "solver.time_step_s"),
        (["simulate", "--default", "--set", "nonsense"], "--set"),
        (["simulate", "--default", "--params", "no-such-car"], "sedan-2001"),
        (["simulate", "missing-file.yaml"], "missing-file.yaml"),
        (["simulate"], "scenario"),
    ],
)
def test_cli_bad_input_exit_2_no_output(tmp_path, capsys, argv, needle):
    out = tmp_path / "never"
    assert main(argv + ["--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert needle in err
    assert "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    assert not out.exists()


def test_cli_subprocess_no_traceback(tmp_path):
    import subprocess
    import sys

    proc = subprocess.run([sys.executable, "-m", "sidecrash.cli", "simulate", "--default", "--out",
                           str(tmp_path / "x"), "--set", "striking.mass_kg=0"],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and "striking.mass_kg" in proc.stderr
    assert not (tmp_path / "x").exists()


def test_mass_override_scales_yaw_inertia():
    params = load_parameter_set("sedan-2001")
    spec = params["vehicles"]["striking"]
    setup = build_model(sidecrash.Scenario.default(striking__mass_kg=3500.0))
    # Same radius of gyration: J scales with the mass ratio.
    assert setup.striking.yaw_inertia_kg_m2 == pytest.approx(spec["yaw_inertia_kg_m2"] * 3500.0 / spec["mass_kg"])
    setup = build_model(sidecrash.Scenario.default(striking__mass_kg=3500.0, striking__yaw_inertia_kg_m2=5000.0))
    assert setup.striking.yaw_inertia_kg_m2 == 5000.0
