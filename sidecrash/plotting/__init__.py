"""Figures of the study and of the example collision (matplotlib, Agg backend, PNG).

One module per responsibility:

* :mod:`sidecrash.plotting.style` - the house style (sizes, colours, line widths, unit factors)
  and the helpers every figure shares: :func:`~sidecrash.plotting.style.save_figure` (atomic,
  byte-stable PNG), :func:`~sidecrash.plotting.style.style_axes`,
  :func:`~sidecrash.plotting.style.mark_t_end`, :func:`~sidecrash.plotting.style.pose`,
  :func:`~sidecrash.plotting.style.draw_polygon`;
* :mod:`sidecrash.plotting.study` - the study figures (Figs. 17a, 17b, 18, 19) and
  :func:`~sidecrash.plotting.study.plot_study`;
* :mod:`sidecrash.plotting.example` - the example-collision figures (Figs. 12b-16 and the top
  view) and :func:`~sidecrash.plotting.example.plot_example`.

Every figure function returns a :class:`matplotlib.figure.Figure`. The package re-exports the
public names of its figure modules and the style's output helpers (what the workflow and the
side-test and uncertainty figures use).
"""
from __future__ import annotations

from . import example, study, style
from .example import *  # noqa: F401,F403 - the package's face: its modules' public names
from .study import *  # noqa: F401,F403
from .style import DEFAULT_DPI, DEFAULT_PLOTS, plt, save_figure

__all__ = [*study.__all__, *example.__all__, "DEFAULT_DPI", "DEFAULT_PLOTS", "plt", "save_figure", "example", "study",
           "style"]
