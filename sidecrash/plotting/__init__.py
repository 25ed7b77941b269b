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

Every figure function returns a :class:`matplotlib.figure.Figure`. The names below are the
package's public face (what the workflow scripts and the side-test and uncertainty figures use).
"""
from __future__ import annotations

from .example import (EXAMPLE_FIGURES, defined_crush_m, fig12b_energy_time, fig13a_summed_deformation,
                      fig13b_crush_contour, fig14_occupant, fig15_zone_depth_force, fig16_zone_work, fig_top_view,
                      plot_example, summed_deformation_m, zone_coverage)
from .study import STUDY_FIGURES, energy_shares, fig17a_energy_shares, fig17b_zone_shares, fig_risk, plot_study
from .style import DEFAULT_DPI, DEFAULT_PLOTS, plt, save_figure

__all__ = [
    "STUDY_FIGURES",
    "EXAMPLE_FIGURES",
    "DEFAULT_DPI",
    "DEFAULT_PLOTS",
    "plt",
    "save_figure",
    "energy_shares",
    "fig17a_energy_shares",
    "fig17b_zone_shares",
    "fig_risk",
    "fig12b_energy_time",
    "fig13a_summed_deformation",
    "fig13b_crush_contour",
    "zone_coverage",
    "defined_crush_m",
    "summed_deformation_m",
    "fig14_occupant",
    "fig15_zone_depth_force",
    "fig16_zone_work",
    "fig_top_view",
    "plot_study",
    "plot_example",
]
