"""Snakemake script of rule delta_v_table: the paper's Table 6 (sidecrash.analysis.delta_v)."""
import logging

from sidecrash.analysis import delta_v

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)

delta_v.write_delta_v_table(
    simulations_path=snakemake.input.simulations,
    coefficients_path=snakemake.input.coefficients,
    config=snakemake.params.delta_v,
    output=snakemake.output.table,
)
