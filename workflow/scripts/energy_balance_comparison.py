"""Snakemake script of rule energy_balance_comparison: the paper's Table 5 (sidecrash.analysis.energy_balance)."""
import logging

from sidecrash.analysis import energy_balance

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
logging.captureWarnings(True)

energy_balance.write_energy_balance_comparison(
    simulations_path=snakemake.input.simulations,
    experiments_path=snakemake.input.experiments,
    mass_class_tolerance_kg=snakemake.params.tolerance_kg,
    output=snakemake.output.table,
)
