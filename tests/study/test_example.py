"""The example collision (sidecrash.study.example) and its figures."""
from __future__ import annotations

import json

from sidecrash import plotting


def test_example_figures_are_written(tmp_path, default_result):
    default_result.timeseries.to_parquet(tmp_path / "ts.parquet")
    (tmp_path / "ex.json").write_text(json.dumps({"scenario": default_result.scenario.to_dict(),
                                                  "summary": default_result.summary}))
    outputs = {name: tmp_path / f"{name}.png" for name in plotting.EXAMPLE_FIGURES}
    plotting.plot_example(tmp_path / "ts.parquet", tmp_path / "ex.json", outputs, dpi=40)
    for path in outputs.values():
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
