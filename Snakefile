# sidecrash study workflow (snakemake-workflows template layout).
#
#   snakemake --cores all                               # full study, config/config.yaml
#   snakemake --cores 2 --configfile config/ci.yaml     # reduced grid (CI)
#   snakemake --report reports/study/report.html        # HTML report of the last run
#
# This file only wires: the rules live in workflow/rules/*.smk, the helpers and the config
# validation in workflow/rules/common.smk, the rules' resources, localrules and cluster job
# grouping in workflow/rules/resources.smk, the library code in the sidecrash package.

configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/resources.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/fit.smk"
include: "workflow/rules/experiments.smk"
include: "workflow/rules/calibrate.smk"
include: "workflow/rules/sidetests.smk"
include: "workflow/rules/uncertainty.smk"
include: "workflow/rules/plots.smk"  # last: its report pages take the other rules' outputs


# Front page: paper versus model, provenance, then workflow/report/workflow.rst (rule front_page).
report: f"{DIRS.reports}/front_page.rst"


rule all:
    input:
        all_outputs(),
    default_target: True
