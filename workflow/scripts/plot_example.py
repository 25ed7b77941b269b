"""Snakemake script of rule plot_example: Figs. 12b, 13a, 14, 15, 16 and the top view (sidecrash.plotting.example)."""
import logging

from sidecrash.plotting.example import plot_example

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)

plot_example(
    timeseries_path=snakemake.input.timeseries,
    summary_path=snakemake.input.summary,
    outputs=dict(snakemake.output.items()),
    dpi=snakemake.params.dpi,
)
