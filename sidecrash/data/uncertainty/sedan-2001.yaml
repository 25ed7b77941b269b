# Input uncertainty of the sedan-2001 study: what is not known, as distributions.
# Read by sidecrash.uncertainty (schema: sidecrash/data/schemas/uncertainty.schema.yaml).
# Each input: its distribution (uniform: low, high; normal: mean, sd; truncnormal: mean, sd, low,
# high; lognormal: median, sigma of ln), the values it acts on (targets: dotted paths in the
# parameter set, `params.` prefix, list entries by name or * for all, or scenario keys,
# `scenario.` prefix), whether the sample sets the value or scales the base value (mode), and
# a source or a stated reason.
name: sedan-2001
params: sedan-2001
inputs:
  - name: side_stiffness_factor
    distribution: lognormal
    parameters: {median: 1.0, sigma: 0.2}
    mode: scale
    targets: [params.vehicles.struck.zones.*.k1_N_per_m6, params.vehicles.struck.zones.*.k2_N_per_m4, params.vehicles.struck.zones.*.k3_N_per_m2]
    source: "stated reason: the side-zone characteristics are fitted to the paper's statements, not measured (docs/calibration.md); +-20 % (one sigma) is the step of the calibration's own sensitivity study, over which E_SI moves 2-3 % and the crush 7-9 %"
  - name: front_stiffness_factor
    distribution: lognormal
    parameters: {median: 1.0, sigma: 0.2}
    mode: scale
    targets: [params.vehicles.striking.zones.*.k1_N_per_m6, params.vehicles.striking.zones.*.k2_N_per_m4, params.vehicles.striking.zones.*.k3_N_per_m2]
    source: "stated reason: fitted, not measured (docs/calibration.md); +-20 % as the calibration's sensitivity study"
  - name: elastic_fraction
    distribution: uniform
    parameters: {low: 0.04, high: 0.16}
    mode: set
    targets: [params.vehicles.striking.elastic_fraction]
    source: "Howard et al. 1993, SAE 931842: low-speed restitution 0.2-0.4, i.e. eps0 = e^2 = 0.04-0.16 for a linear characteristic"
  - name: side_recovery_ratio
    distribution: uniform
    parameters: {low: 0.4, high: 0.7}
    mode: set
    targets: [params.vehicles.struck.elastic_fraction]
    source: "stated reason: the struck side's recovery ratio eps0, fitted 0.593 with its recovery bounded (docs/calibration.md); it sets the spring-back of a crush below e_max / eps0 (about 0.11 m); from about a third below the fitted value (0.4) up to the calibration's upper bound 0.7 (the range is not centred: the bound caps it)"
  - name: side_elastic_limit_m
    distribution: uniform
    parameters: {low: 0.04, high: 0.094}
    mode: set
    targets: [params.vehicles.struck.elastic_limit_m]
    source: "stated reason: the struck side's largest elastic recovery e_max, fitted 0.067 m (docs/calibration.md; the calibration's bounds 0.01-0.15 m come from Campbell's 70 mm elastic crush of sedan fronts and the frontal barrier test's rebound, keys Campbell1974, Rubble-crashref); +-40 %, twice the +-20 % of the stiffness factors, because the targets determine it weakly (the restitution fall it sets is 0.01 from 30 to 60 km/h; the variant R1 in docs/calibration.md, with 0.02 m, differs from the fit mainly in that fall and in the NCAP separation time)"
  - name: sill_residual_fraction
    distribution: uniform
    parameters: {low: 0.3, high: 0.7}
    mode: set
    targets: [params.vehicles.struck.load_paths.sill.residual_fraction]
    source: "stated reason: fixed at 0.5 in the calibration for the NCAP half Delta-V (0.3 gives 27 ms; docs/calibration.md); it does not touch the car-to-car grid (a car bumper misses the sill)"
  - name: elastic_limit_m
    distribution: uniform
    parameters: {low: 0.002, high: 0.008}
    mode: set
    targets: [params.vehicles.striking.elastic_limit_m]
    source: "stated reason: estimated (4 mm) to give the about 0.1-0.2 restitution of medium- and high-speed collisions (Howard et al. 1993; Monson and Germane 1999, SAE 1999-01-0097); half to twice that"
  - name: torso_door_stiffness_factor
    distribution: lognormal
    parameters: {median: 1.0, sigma: 0.2}
    mode: scale
    targets: [params.dummy.links.thorax_padding.k_N_per_m]
    source: "stated reason: the door padding on the thorax, fitted to the paper's torso risks at 75 kJ within their tolerances (0.33 +- 0.06, 0.13 +- 0.05); +-20 % as the calibration's sensitivity study"
  - name: door_damping_s_per_m
    distribution: uniform
    parameters: {low: 0.02, high: 0.12}
    mode: set
    targets: [params.dummy.links.thorax_padding.damping, params.dummy.links.head_window.damping, params.dummy.links.abdomen_padding.damping, params.dummy.links.pelvis_padding.damping]
    source: "stated reason: Hunt-Crossley alpha = 3 (1 - e^2) / (4 v) (Lankarani and Nikravesh 1990) for a contact restitution e of 0.2-0.8 at 7-12 m/s"
  - name: torso_clearance_factor
    distribution: uniform
    parameters: {low: 0.8, high: 1.2}
    mode: scale
    targets: [params.dummy.links.thorax_padding.clearance_m]
    source: "stated reason: estimated gap to the door trim (0.12 m); +-20 % as the calibration's sensitivity study"
  - name: head_clearance_factor
    distribution: uniform
    parameters: {low: 0.8, high: 1.2}
    mode: scale
    targets: [params.dummy.links.head_window.clearance_m]
    source: "stated reason: estimated gap to the window (0.20 m); +-20 % as the calibration's sensitivity study (HIC36 +140 % / -29 % over it)"
  - name: inter_body_friction
    distribution: uniform
    parameters: {low: 0.1, high: 0.4}
    mode: set
    targets: [scenario.contact.friction]
    source: "stated reason: the paper adopts mu_rs = 0.2 from crash tests without an interval; half to twice it"
  - name: road_friction
    distribution: uniform
    parameters: {low: 0.8, high: 1.0}
    mode: set
    targets: [scenario.road.friction]
    source: "dry asphalt-concrete peak friction about 0.8-1.0 (a commonly quoted range; no single source at hand)"
  - name: impact_offset_m
    distribution: truncnormal
    parameters: {mean: 0.0, sd: 0.2, low: -0.6, high: 0.6}
    mode: set
    targets: [scenario.impact.offset_m]
    source: "stated reason: the paper studies central impacts; a reconstructed impact point is rarely known better than +-0.2 m (one sigma, estimated), truncated within the door-pillar region (+-0.6 m)"
  - name: impact_angle_deg
    distribution: truncnormal
    parameters: {mean: 90.0, sd: 5.0, low: 75.0, high: 105.0}
    mode: set
    targets: [scenario.impact.angle_deg]
    source: "stated reason: the paper studies perpendicular impacts; +-5 degrees (one sigma, estimated) for a 'perpendicular' real crash, truncated at +-15 degrees"
  # The occupant's load path (docs/model.md, sect. 5): the door inner panels, their padding, the
  # ES-2re-like thorax, abdomen and pelvis, and the seat. Every value below is an estimate of the
  # parameter set (its provenance says so); the ranges are stated reasons, anchored where a
  # published corridor was at hand.
  - name: rib_module_stiffness_factor
    distribution: lognormal
    parameters: {median: 1.0, sigma: 0.25}
    mode: scale
    targets: [params.dummy.links.rib_module.k_N_per_m]
    source: "stated reason: the lumped rib-module stiffness (100 kN/m: 44 mm at 4.4 kN) is an estimate, the ES-2re's own qualification corridor (49 CFR 572 subpart U) was not read; the frontal Hybrid III corridor (49 CFR 572.134: 3.9-4.4 kN at 50-58 mm, 67-88 kN/m secant; docs/references.md, key CFR572-134) and the PMHS lower thorax (1.9-2.7 kN at 34-85 mm; key Haffner1996) span about -35 % to +0 % of it, so one sigma of 25 % (ln) around the estimate"
  - name: abdomen_stiffness_factor
    distribution: lognormal
    parameters: {median: 1.0, sigma: 0.3}
    mode: scale
    targets: [params.dummy.links.abdomen_load_cells.k_N_per_m]
    source: "stated reason: the abdomen foam and load cells to the spine (50 kN/m) are an estimate with no published lateral corridor at hand; one sigma of 30 % (ln), wider than the fitted inputs' 20 %"
  - name: pelvis_stiffness_factor
    distribution: lognormal
    parameters: {median: 1.0, sigma: 0.3}
    mode: scale
    targets: [params.dummy.links.pubic_symphysis.k_N_per_m, params.dummy.links.sacroiliac.k_N_per_m]
    source: "stated reason: the pubic symphysis (50 kN/m) and the sacroiliac path (200 kN/m) of the near-side pelvis are estimates (their ratio sets the pubic share of the pelvis load and is kept); one sigma of 30 % (ln) on both together"
  - name: door_panel_padding_factor
    distribution: lognormal
    parameters: {median: 1.0, sigma: 0.3}
    mode: scale
    targets: [params.dummy.links.abdomen_padding.k_N_per_m, params.dummy.links.pelvis_padding.k_N_per_m]
    source: "stated reason: the armrest and hip trim padding (10 and 200 kN/m) are estimates, the armrest set to keep the NCAP abdomen under the FMVSS 214 2.5 kN limit (docs/calibration.md); one sigma of 30 % (ln). The thorax padding is fitted and varies on its own (torso_door_stiffness_factor)"
  - name: door_structure_stiffness_factor
    distribution: lognormal
    parameters: {median: 1.0, sigma: 0.3}
    mode: scale
    targets: [params.dummy.links.door_thorax.k_N_per_m, params.dummy.links.door_abdomen.k_N_per_m, params.dummy.links.door_pelvis.k_N_per_m]
    source: "stated reason: the door structure between the outer crush and the inner panels (200 kN/m at each height) is an estimate, set so that the panel's speed builds up over about 4 ms; one sigma of 30 % (ln) moves that time by about 15 %"
  - name: b_pillar_stiffness_factor
    distribution: uniform
    parameters: {low: 0.28, high: 1.0}
    mode: scale
    targets: [params.vehicles.struck.zones.B4.k1_N_per_m6, params.vehicles.struck.zones.B4.k2_N_per_m4, params.vehicles.struck.zones.B4.k3_N_per_m2]
    source: "stated reason: the B-pillar's stiffness is the calibration's least settled value (docs/calibration.md, \"What the trade-offs cost the answer\"): the fit puts it at 21 times the door's, to keep the paper's B3/B4 work ratio and the rear-door work; the fits weighted for the IIHS B-pillar and the Camry tests' pillar crush (BP10, BP30) put it at 5.6-6.0 times. 0.28-1.0 spans 6/21 to 1, uniform: neither end is preferred by the data"
  - name: intrusion_factor_scale
    distribution: uniform
    parameters: {low: 0.85, high: 1.15}
    mode: scale
    targets: [params.dummy.links.door_thorax.intrusion_factor, params.dummy.links.door_abdomen.intrusion_factor, params.dummy.links.door_pelvis.intrusion_factor]
    source: "stated reason: the intrusion per unit crush at thorax, abdomen and pelvis height comes from the residual crush of one NCAP test (NHTSA test 7517, docs/references.md, key NHTSA7517), residual and not dynamic; +-15 % is about the spread of the residual crush of 14 FMVSS 214 sedans about their median (p10-p90 127-199 mm against 160 mm, key rubble-camry)"
  - name: door_panel_mass_factor
    distribution: uniform
    parameters: {low: 0.67, high: 1.33}
    mode: scale
    targets: [params.dummy.parts.panel_thorax.mass_kg, params.dummy.parts.panel_abdomen.mass_kg, params.dummy.parts.panel_pelvis.mass_kg]
    source: "stated reason: the inner door panel and trim at each height (3 kg) is an estimate; 2-4 kg"
  - name: seat_coupling_factor
    distribution: lognormal
    parameters: {median: 1.0, sigma: 0.3}
    mode: scale
    targets: [params.dummy.parts.pelvis.k_v_N_per_m, params.dummy.parts.pelvis.d_v_N_s_per_m, params.dummy.parts.spine.k_v_N_per_m, params.dummy.parts.spine.d_v_N_s_per_m]
    source: "stated reason: the seat cushion, bolster and back across the car (pelvis 50 kN/m, 1000 N s/m; spine 30 kN/m, 600 N s/m; the paper's Table 2 is lost) are estimates; stiffness and damping together, one sigma of 30 % (ln)"
  - name: head_window_stiffness_factor
    distribution: lognormal
    parameters: {median: 1.0, sigma: 0.3}
    mode: scale
    targets: [params.dummy.links.head_window.k_N_per_m]
    source: "stated reason: the head-to-window-frame contact (150 kN/m) is an estimate; one sigma of 30 % (ln)"
