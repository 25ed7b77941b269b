"""Snakemake script of rule fit_risk: eq.-27 logit curves per region and AIS level (sidecrash.analysis.riskfit)."""
import logging

from sidecrash.analysis import riskfit

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)

riskfit.write_fit(
    simulations_path=snakemake.input.simulations,
    config=snakemake.params.fit,
    output=snakemake.output.coefficients,
)
