"""Fixtures of the crash-test tests: SYNTHETIC tests written into ``tmp_path``."""
from __future__ import annotations

from pathlib import Path

import pytest

from ev5_synthetic import write_synthetic_ev5
from side_test_synthetic import write_side_test


@pytest.fixture()
def synth(tmp_path):
    ev5 = write_synthetic_ev5(tmp_path / "SYNTHETIC_v99001")
    return ev5



@pytest.fixture()
def side_test(tmp_path) -> Path:
    return write_side_test(tmp_path / "SYNTHETIC_side")

