"""Snakemake script of rule simulate_example: the example collision (sidecrash.study.example)."""
import logging

from sidecrash import provenance
from sidecrash.study import example

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)

example.write_example(
    overrides=snakemake.params.scenario,
    timeseries_path=snakemake.output.timeseries,
    summary_path=snakemake.output.summary,
    metadata=provenance.parquet_metadata(provenance.collect(snakemake.config)),
)
