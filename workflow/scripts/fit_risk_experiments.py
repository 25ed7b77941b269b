"""Snakemake script of rule fit_risk_experiments: eq.-27 curves of the crash tests (sidecrash.analysis.riskfit)."""
import logging

from sidecrash.analysis import riskfit

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)

riskfit.write_fit_experiments(
    experiments_path=snakemake.input.experiments,
    config=snakemake.params.fit,
    min_tests=snakemake.params.min_tests,
    output=snakemake.output.coefficients,
)
