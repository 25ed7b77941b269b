"""Snakemake script of rule simulate_chunk: simulate one chunk of the grid (sidecrash.study.runner).

A scenario that fails is recorded (status, error) in the chunk table; see the log for the
traceback.
"""
import logging

from sidecrash import provenance
from sidecrash.study import runner

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)

runner.write_chunk(
    grid_path=snakemake.input.grid,
    chunk=snakemake.wildcards.chunk,
    summary_path=snakemake.output.summary,
    timeseries_path=snakemake.output.get("timeseries"),
    metadata=provenance.parquet_metadata(provenance.collect(snakemake.config)),
)
