# Uncertainty and sensitivity (sidecrash.uncertainty): `snakemake --cores all uncertainty`.
# Not part of the default target: 31 520 collisions with the default config (README, Uncertainty and sensitivity).


rule uncertainty_design:
    input:
        data=UNCERTAINTY_DATA,  # the data files it reads (common.smk)
    output:
        design=result("uncertainty/design.parquet"),
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
        uncertainty=config["uncertainty"],
    log:
        result("logs/uncertainty/design.log"),
    threads: 1
    resources:
        **UNCERTAINTY_TABLE_RESOURCES,
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/uncertainty_design.py"


rule uncertainty_chunk:
    group:
        "uncertainty"
    input:
        design=rules.uncertainty_design.output.design,
        data=UNCERTAINTY_DATA,  # the data files it reads (common.smk)
    output:
        chunk=result("uncertainty/chunks/chunk_{chunk}.parquet"),
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
        chunk_size=config["uncertainty"]["chunk_size"],
    log:
        result("logs/uncertainty/chunk_{chunk}.log"),
    wildcard_constraints:
        chunk=r"\d+",
    threads: 1
    resources:
        **uncertainty_chunk_resources(),
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/uncertainty_chunk.py"


rule uncertainty_gather:
    input:
        design=rules.uncertainty_design.output.design,
        chunks=expand(rules.uncertainty_chunk.output.chunk, chunk=uncertainty_chunk_labels()),
    output:
        runs=result("uncertainty/runs.parquet"),
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
    log:
        result("logs/uncertainty/gather.log"),
    threads: 1
    resources:
        **UNCERTAINTY_TABLE_RESOURCES,
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/uncertainty_gather.py"


rule uncertainty_analyse:
    input:
        runs=rules.uncertainty_gather.output.runs,
    output:
        sensitivity=report(result("uncertainty/sensitivity.csv"), caption=caption("uncertainty_sensitivity"),
                           category=CATEGORIES["uncertainty"]),
        fits=result("uncertainty/draw_fits.csv"),
        bands=report(result("uncertainty/risk_bands.csv"), caption=caption("uncertainty_bands"),
                     category=CATEGORIES["uncertainty"]),
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
        uncertainty=config["uncertainty"],
        fit=config["fit"],
    log:
        result("logs/uncertainty/analyse.log"),
    threads: 2  # SALib's analyses over two processes (the table does not depend on their number)
    resources:
        **UNCERTAINTY_TABLE_RESOURCES,
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/uncertainty_analyse.py"


rule sufficiency:
    input:
        simulations=rules.gather_simulations.output.simulations,
    output:
        table=report(result("uncertainty/sufficiency.csv"), caption=caption("uncertainty_sufficiency"),
                     category=CATEGORIES["uncertainty"]),
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
        fit=config["fit"],
    log:
        result("logs/uncertainty/sufficiency.log"),
    threads: 1
    resources:
        **table_resources(),
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/uncertainty_sufficiency.py"


rule plot_uncertainty:
    input:
        bands=rules.uncertainty_analyse.output.bands,
        sensitivity=rules.uncertainty_analyse.output.sensitivity,
        sufficiency=rules.sufficiency.output.table,
        coefficients=rules.fit_risk.output.coefficients,
        simulations=rules.gather_simulations.output.simulations,
    output:
        bands=report(figure("fig_risk_bands"), caption=caption("fig_risk_bands"), category=CATEGORIES["uncertainty"]),
        sensitivity=report(figure("fig_sensitivity"), caption=caption("fig_sensitivity"), category=CATEGORIES["uncertainty"]),
        sufficiency=report(figure("fig_sufficiency"), caption=caption("fig_sufficiency"), category=CATEGORIES["uncertainty"]),
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
        dpi=config["plots"]["dpi"],
    log:
        result("logs/uncertainty/plot.log"),
    threads: 1
    resources:
        **UNCERTAINTY_TABLE_RESOURCES,
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/plot_uncertainty.py"


rule uncertainty:
    input:
        rules.plot_uncertainty.output,
        rules.uncertainty_analyse.output,
        rules.sufficiency.output,
