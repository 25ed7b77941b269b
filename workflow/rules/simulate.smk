# The study grid, one job per chunk of scenarios, the gathered table, and the example collision.


rule grid:
    output:
        grid=result("grid.json"),
    params:
        grid=GRID,  # built once, when the workflow is parsed (common.smk); a changed grid reruns the rule
    log:
        result("logs/grid.log"),
    threads: 1
    resources:
        **table_resources(),
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/grid.py"


rule simulate_chunk:
    input:
        grid=rules.grid.output.grid,
    output:
        **chunk_outputs(),
    log:
        result("logs/chunks/chunk_{chunk}.log"),
    wildcard_constraints:
        chunk=r"\d+",
    group:
        "simulate"
    threads: 1
    resources:
        **chunk_resources(),
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/simulate_chunk.py"


rule gather_simulations:
    input:
        grid=rules.grid.output.grid,
        chunks=chunk_summaries(),
    output:
        simulations=update(result("simulations.parquet")),
    log:
        result("logs/gather_simulations.log"),
    threads: 1
    resources:
        **table_resources(),
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/gather_simulations.py"


rule simulate_example:
    output:
        timeseries=result("example/timeseries.parquet"),
        summary=result("example/summary.json"),
    params:
        scenario=config["example"]["scenario"],
    log:
        result("logs/simulate_example.log"),
    threads: 1
    resources:
        **EXAMPLE_RESOURCES,
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/simulate_example.py"
