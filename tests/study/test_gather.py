"""Chunk tables joined into simulations.parquet (sidecrash.study.gather): order, completeness, bytes."""
from __future__ import annotations

import pandas as pd
import pytest

from sidecrash.columns import STATUS_FAILED, STATUS_OK
from sidecrash.errors import InputError
from sidecrash.study.gather import gather, read_timeseries, write_simulations
from sidecrash.study.grid import build_grid, chunk_label, n_chunks, write_grid
from sidecrash.study.runner import run_chunk, write_chunk

from study_helpers import SMALL, fake_simulate, study_config


def test_chunk_of_only_failures_still_writes(tmp_path):
    fake = fake_simulate(fail_speed_kmh=30.0)
    grid = build_grid(study_config(striking_speed_kmh={"min": 30.0, "max": 40.0, "step": 10.0},
                                   striking_mass_kg={"min": 1500.0, "max": 1500.0, "step": 1.0},
                                   chunk_size=1))
    write_grid(grid, tmp_path / "grid.json")
    for k in range(n_chunks(grid)):
        write_chunk(tmp_path / "grid.json", chunk_label(k), tmp_path / f"c{k}.parquet",
                    tmp_path / "ts" / f"chunk={chunk_label(k)}" / "part-0.parquet", simulate=fake)
    frame = write_simulations(tmp_path / "grid.json", [tmp_path / "c1.parquet", tmp_path / "c0.parquet"],
                              tmp_path / "simulations.parquet")
    assert frame["striking_speed_kmh"].tolist() == [30.0, 40.0]  # grid order, whatever the input order
    assert frame["status"].tolist() == [STATUS_FAILED, STATUS_OK]
    stored = pd.read_parquet(tmp_path / "simulations.parquet")
    assert stored["error"].iloc[0].startswith("RuntimeError") and pd.isna(stored["error"].iloc[1])
    series = read_timeseries(tmp_path / "ts")
    assert set(series["scenario_id"]) == {frame["scenario_id"].iloc[1]}


def test_gather_is_byte_stable_and_checks_completeness(tmp_path):
    fake = fake_simulate(fail_speed_kmh=None)
    grid = build_grid(study_config(**SMALL, chunk_size=5))
    write_grid(grid, tmp_path / "grid.json")
    paths = []
    for k in range(n_chunks(grid)):
        paths.append(tmp_path / f"c{k}.parquet")
        write_chunk(tmp_path / "grid.json", k, paths[-1], simulate=fake)
    write_simulations(tmp_path / "grid.json", paths, tmp_path / "a.parquet")
    write_simulations(tmp_path / "grid.json", paths[::-1], tmp_path / "b.parquet")
    assert (tmp_path / "a.parquet").read_bytes() == (tmp_path / "b.parquet").read_bytes()
    with pytest.raises(InputError, match="chunks"):
        gather(grid, [pd.read_parquet(p) for p in paths[1:]])
    with pytest.raises(InputError, match="chunk"):
        run_chunk(grid, n_chunks(grid), simulate=fake)
