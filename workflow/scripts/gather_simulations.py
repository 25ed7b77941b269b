"""Snakemake script of rule gather_simulations: join the chunk tables (sidecrash.study.gather)."""
import logging

from sidecrash import provenance
from sidecrash.study import gather
from sidecrash.errors import one_line_errors

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)

with one_line_errors("gather_simulations"):  # a damaged chunk: named, moved aside, rebuilt next run
    gather.write_simulations(
        grid_path=snakemake.input.grid,
        chunk_paths=list(snakemake.input.chunks),
        output=snakemake.output.simulations,
        metadata=provenance.parquet_metadata(provenance.collect(snakemake.config)),
    )
