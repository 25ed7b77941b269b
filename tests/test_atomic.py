"""sidecrash.atomic: a file is the old one or the complete new one, never partial; equal data
give equal bytes; the usual permissions."""
from __future__ import annotations

import json
import os

import pandas as pd
import pytest

from sidecrash import atomic


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    path = atomic.atomic_write_text(tmp_path / "sub" / "a.txt", "old\n")
    assert path.read_text() == "old\n"

    def broken(p):
        p.write_text("partial")
        raise RuntimeError("disk full")

    with pytest.raises(RuntimeError, match="disk full"):
        atomic.atomic_write(path, broken)
    assert path.read_text() == "old\n"
    assert sorted(os.listdir(path.parent)) == ["a.txt"]


def test_permissions_follow_the_umask(tmp_path):
    mask = os.umask(0)
    os.umask(mask)
    path = atomic.atomic_write_text(tmp_path / "a.txt", "x")
    assert path.stat().st_mode & 0o777 == 0o666 & ~mask


def test_json_csv_and_parquet_are_byte_stable(tmp_path):
    data = {"b": 1.5, "a": [1, 2], "nan": float("nan")}
    one = atomic.atomic_write_json(tmp_path / "1.json", data)
    two = atomic.atomic_write_json(tmp_path / "2.json", dict(data))
    assert one.read_bytes() == two.read_bytes() and list(json.loads(one.read_text())) == ["a", "b", "nan"]
    frame = pd.DataFrame({"x": [0.1, 0.2], "s": ["p", "q"]})
    for write, suffix in ((atomic.atomic_write_csv, "csv"), (atomic.atomic_write_parquet, "parquet")):
        first, second = write(tmp_path / f"1.{suffix}", frame), write(tmp_path / f"2.{suffix}", frame.copy())
        assert first.read_bytes() == second.read_bytes()
    pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "1.parquet"), frame)
    assert (tmp_path / "1.csv").read_text() == "x,s\n0.1,p\n0.2,q\n"
