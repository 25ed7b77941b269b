"""Snakemake script of rule animate_example: the example collision as an animated GIF (sidecrash.plotting.animation)."""
import logging

from sidecrash.plotting import animation

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)

animation.write_example_animation(
    timeseries_path=snakemake.input.timeseries,
    summary_path=snakemake.input.summary,
    gif_path=snakemake.output.gif,
    html_path=snakemake.output.page,
    caption=snakemake.params.caption,
    frames=snakemake.params.frames,
)
