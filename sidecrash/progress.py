"""Progress of long commands: a tqdm bar on a terminal, periodic log lines otherwise.

:class:`Progress` counts units of work (simulations, scenarios). On a terminal (its stream is a
TTY) it shows a tqdm bar; otherwise (a log file, CI, a Snakemake job) it writes one line every
``interval_s`` seconds and one at the end, ``<what>: <n>[/<total>] <unit> in <t> s``, to the
``sidecrash.progress`` logger, or to the stream when no logging handler is configured.

:func:`count_calls` counts the calls of a module-level function while a block runs, for
commands whose work is done by library code with no progress hook (``sidecrash calibrate`` and
``validate`` count the collisions simulated).
"""
from __future__ import annotations

import contextlib
import functools
import logging
import sys
import time
from collections.abc import Callable, Iterator
from typing import IO, Any

__all__ = ["Progress", "count_calls", "DEFAULT_INTERVAL_S"]

log = logging.getLogger(__name__)

#: Seconds between two log lines when not on a terminal [s].
DEFAULT_INTERVAL_S = 30.0


class Progress:
    """A counter shown as a bar on a terminal and as periodic log lines elsewhere.

    Parameters
    ----------
    what : str
        What is being done (``"calibrate"``).
    total : int, optional
        Expected number of units (None: unknown, the bar shows a count and a rate).
    unit : str
        Name of a unit (``"simulations"``).
    stream : file, optional
        Where the bar or the lines go (default ``sys.stderr``).
    interval_s : float
        Seconds between log lines when the stream is not a terminal [s].
    bar : bool, optional
        Force the bar on (True) or off (False); default: on when the stream is a TTY.
    """

    def __init__(self, what: str, total: int | None = None, unit: str = "simulations", stream: IO[str] | None = None,
                 interval_s: float = DEFAULT_INTERVAL_S, bar: bool | None = None):
        self.what, self.total, self.unit = what, total, unit
        self.stream = stream if stream is not None else sys.stderr
        self.interval_s = float(interval_s)
        self.count = 0
        self.started = time.monotonic()
        self._last = self.started
        use_bar = bar if bar is not None else bool(getattr(self.stream, "isatty", lambda: False)())
        self._bar = None
        if use_bar:
            from tqdm import tqdm

            self._bar = tqdm(total=total, desc=what, unit=f" {unit}", file=self.stream, dynamic_ncols=True)

    def _line(self) -> str:
        of = f"/{self.total}" if self.total is not None else ""
        return f"{self.what}: {self.count}{of} {self.unit} in {time.monotonic() - self.started:.0f} s"

    def _emit(self, text: str) -> None:
        if logging.getLogger().handlers or log.handlers:
            log.info(text)
        else:
            print(text, file=self.stream, flush=True)

    def update(self, n: int = 1) -> None:
        """Count ``n`` more units."""
        self.count += n
        if self._bar is not None:
            self._bar.update(n)
            return
        now = time.monotonic()
        if now - self._last >= self.interval_s:
            self._last = now
            self._emit(self._line())

    def close(self, done: bool = True) -> None:
        """End: close the bar, or write the final line (only when the work is ``done``: a run
        stopped by an error leaves the error as the last, single line)."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None
        elif done:
            self._emit(self._line() + " (done)")

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, exc_type: Any, *exc: Any) -> None:
        self.close(done=exc_type is None)


@contextlib.contextmanager
def count_calls(module: Any, name: str, progress: Progress,
                size: Callable[[tuple, dict], int] | None = None) -> Iterator[Progress]:
    """Count the calls of ``module.name`` in ``progress`` while the block runs (then restore it);
    ``size(args, kwargs)`` gives the units of one call (default 1)."""
    original = getattr(module, name)

    @functools.wraps(original)
    def counted(*args: Any, **kwargs: Any) -> Any:
        try:
            return original(*args, **kwargs)
        finally:
            progress.update(1 if size is None else int(size(args, kwargs)))

    setattr(module, name, counted)
    try:
        yield progress
    finally:
        setattr(module, name, original)
