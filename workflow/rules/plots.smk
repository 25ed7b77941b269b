# Figures: the study (Figs. 17-19) and the example collision (Figs. 12b-16, top view).



rule plot_study:
    input:
        simulations=rules.gather_simulations.output.simulations,
        coefficients=rules.fit_risk.output.coefficients,
        experiments=rules.experiments.output.experiments,
        experiment_coefficients=rules.fit_risk_experiments.output.coefficients,
        marks=rules.literature_marks.output.marks,
        plateau=rules.fit_risk_plateau.output.table,
    output:
        fig17a_energy_shares=report(
            figure("fig17a_energy_shares"),
            caption=caption("fig17a_energy_shares"),
            category=CATEGORIES["energy"],
        ),
        fig17b_zone_shares=report(
            figure("fig17b_zone_shares"),
            caption=caption("fig17b_zone_shares"),
            category=CATEGORIES["energy"],
        ),
        fig18_torso_risk=report(
            figure("fig18_torso_risk"),
            caption=caption("fig18_torso_risk"),
            category=CATEGORIES["risk"],
        ),
        fig19_head_risk=report(
            figure("fig19_head_risk"),
            caption=caption("fig19_head_risk"),
            category=CATEGORIES["risk"],
        ),
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
        dpi=config["plots"]["dpi"],
    log:
        result("logs/plot_study.log"),
    threads: 1
    resources:
        **table_resources(),
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/plot_study.py"


rule plot_regions:
    input:
        simulations=rules.gather_simulations.output.simulations,
        coefficients=rules.fit_risk.output.coefficients,
    output:
        # one figure per body region beyond head and torso (the body-region registry)
        **{name: report(figure(name), caption=caption("fig_region_risk"), category=CATEGORIES["risk"])
           for name in region_figures()},
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
        dpi=config["plots"]["dpi"],
    log:
        result("logs/plot_regions.log"),
    threads: 1
    resources:
        **table_resources(),
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/plot_regions.py"


rule plot_example:
    input:
        timeseries=rules.simulate_example.output.timeseries,
        summary=rules.simulate_example.output.summary,
    output:
        fig12b_energy_time=report(
            figure("fig12b_energy_time"),
            caption=caption("fig12b_energy_time"),
            category=CATEGORIES["example"],
        ),
        fig13a_summed_deformation=report(
            figure("fig13a_summed_deformation"),
            caption=caption("fig13a_summed_deformation"),
            category=CATEGORIES["example"],
        ),
        fig13b_crush_contour=report(
            figure("fig13b_crush_contour"),
            caption=caption("fig13b_crush_contour"),
            category=CATEGORIES["example"],
        ),
        fig14_occupant=report(
            figure("fig14_occupant"),
            caption=caption("fig14_occupant"),
            category=CATEGORIES["example"],
        ),
        fig15_zone_depth_force=report(
            figure("fig15_zone_depth_force"),
            caption=caption("fig15_zone_depth_force"),
            category=CATEGORIES["example"],
        ),
        fig16_zone_work=report(
            figure("fig16_zone_work"),
            caption=caption("fig16_zone_work"),
            category=CATEGORIES["example"],
        ),
        fig_top_view=report(
            figure("fig_top_view"),
            caption=caption("fig_top_view"),
            category=CATEGORIES["example"],
        ),
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
        dpi=config["plots"]["dpi"],
    log:
        result("logs/plot_example.log"),
    threads: 1
    resources:
        **EXAMPLE_RESOURCES,
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/plot_example.py"


# The report's tables and front page: provenance, paper versus model, the CSV tables as HTML
# (table_pages(), CATEGORIES and the helpers in common.smk).

rule provenance:
    input:
        simulations=rules.gather_simulations.output.simulations,
    output:
        provenance=result("provenance.json"),
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
    log:
        result("logs/provenance.log"),
    threads: 1
    resources:
        **table_resources(),
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/provenance.py"


rule paper_vs_model:
    input:
        simulations=rules.gather_simulations.output.simulations,
        coefficients=rules.fit_risk.output.coefficients,
        delta_v=rules.delta_v_table.output.table,
        validation=[rules.validate.output.table] if config["validation"]["enabled"] else [],
    output:
        table=result("paper_vs_model.csv"),
        html=report(
            table_page("paper_vs_model"),
            caption=caption("paper_vs_model"),
            category=CATEGORIES["paper_vs_model"],
        ),
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
    log:
        result("logs/paper_vs_model.log"),
    threads: 1
    resources:
        **table_resources(),
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/paper_vs_model.py"


rule table_pages:
    input:
        **{name: csv for name, (csv, _) in table_pages().items()},
    output:
        **{
            name: report(table_page(name), caption=caption(name), category=CATEGORIES["tables"])
            for name in table_pages()
        },
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
        titles={name: title for name, (_, title) in table_pages().items()},
        captions={name: caption_text(name) for name in table_pages()},
    log:
        result("logs/table_pages.log"),
    threads: 1
    resources:
        **table_resources(),
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/table_pages.py"


rule front_page:
    input:
        paper_vs_model=rules.paper_vs_model.output.table,
        provenance=rules.provenance.output.provenance,
    output:
        front_page=f"{DIRS.reports}/front_page.rst",
        provenance_page=report(
            table_page("provenance"),
            caption=caption("workflow"),
            category=CATEGORIES["about"],
        ),
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
        categories=CATEGORIES,
    log:
        result("logs/front_page.log"),
    threads: 1
    resources:
        **table_resources(),
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/front_page.py"


rule animate_example:
    input:
        timeseries=rules.simulate_example.output.timeseries,
        summary=rules.simulate_example.output.summary,
    output:
        gif=figure_file("example_animation", "gif"),
        page=report(
            table_page("example_animation"),
            caption=caption("example_animation"),
            category=CATEGORIES["example"],
        ),
    params:
        code=CODE,  # the package's code identity: an edit of sidecrash reruns the job
        caption=caption_text("example_animation"),
        frames=config["plots"]["animation_frames"],
    log:
        result("logs/animate_example.log"),
    threads: 1
    resources:
        **EXAMPLE_RESOURCES,
    conda:
        "../envs/sidecrash.yaml"
    script:
        "../scripts/animate_example.py"
