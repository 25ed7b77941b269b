"""Snakemake script of rule uncertainty_analyse: Sobol indices, draw fits, risk bands (sidecrash.uncertainty)."""
import logging

from sidecrash import uncertainty

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)

uncertainty.write_analysis(snakemake.input.runs, snakemake.params.uncertainty, snakemake.params.fit,
                           snakemake.output.sensitivity, snakemake.output.fits, snakemake.output.bands,
                           processes=snakemake.threads)
