"""sidecrash.progress: progress lines of long commands off a terminal, a bar on one, call counting."""
from __future__ import annotations

import io
import logging

from sidecrash import progress


def test_progress_lines_when_not_on_a_terminal(monkeypatch):
    clock = iter([0.0, 10.0, 31.0, 31.0, 32.0, 65.0, 65.0, 70.0, 70.0])  # start, each update, each line
    monkeypatch.setattr(progress.time, "monotonic", lambda: next(clock))
    stream = io.StringIO()
    root = logging.getLogger()
    monkeypatch.setattr(root, "handlers", [])
    with progress.Progress("calibrate", unit="collisions simulated", stream=stream, interval_s=30.0) as p:
        for _ in range(5):
            p.update()
    lines = stream.getvalue().splitlines()
    assert lines == ["calibrate: 2 collisions simulated in 31 s", "calibrate: 4 collisions simulated in 65 s",
                     "calibrate: 5 collisions simulated in 70 s (done)"]


def test_work_stopped_by_an_error_writes_no_done_line(monkeypatch):
    monkeypatch.setattr(logging.getLogger(), "handlers", [])
    stream = io.StringIO()
    try:
        with progress.Progress("validate", unit="collisions simulated", stream=stream, interval_s=30.0):
            raise ValueError("bad input")
    except ValueError:
        pass
    assert stream.getvalue() == ""


def test_progress_bar_on_a_terminal_and_call_counting():
    class Tty(io.StringIO):
        def isatty(self):
            return True

    class Module:
        @staticmethod
        def work(x):
            return 2 * x

    stream = Tty()
    with progress.Progress("validate", total=3, stream=stream) as p, progress.count_calls(Module, "work", p):
        assert [Module.work(k) for k in range(3)] == [0, 2, 4]
        assert p.count == 3
    assert Module.work.__qualname__.endswith("work") and Module.work(1) == 2  # restored
    assert "validate" in stream.getvalue() and "3/3" in stream.getvalue()
