# Weighting variants of the calibration spec sedan-2001 (sidecrash.variants; docs/calibration.md,
# "What the trade-offs cost the answer"). Each variant is the bundled spec with the edits below;
# `tools/calibration_variants.py` fits each one (`sidecrash calibrate` of the edited spec) and
# compares what they give: the targets issue 20 asks for and the risk curves of one car model.
# Keys, units and defaults: sidecrash/data/schemas/calibration_variants.schema.yaml.
spec: sedan-2001                 # the calibration spec the variants edit (bundled name or file)
grid:                            # the collisions whose risk curves are compared (sedan-2001's cars)
  striking_speed_kmh: [30.0, 34.0, 38.0, 42.0, 46.0, 50.0, 54.0, 58.0]   # striking car's speeds [km/h]
  struck_mass_kg: [1000.0, 1500.0, 2000.0, 2500.0, 3000.0, 3500.0]      # struck car's masses [kg] (paper: 1000-3500 kg)
energies_kJ: [50.0, 100.0]       # side impact energies at which the fitted risks are compared [kJ] (inside the grid's data)
variants:
  - name: R
    description: "the bundled fit: the spec as it is (sidecrash/data/params/sedan-2001.yaml)"
  - name: BP10
    description: "the IIHS B-pillar target weighted 10 instead of 1 (docs/calibration.md, the B-pillar table)"
    targets:
      iihs_b_pillar_to_seat_centreline_cm: {weight: 10.0}
  - name: BP30
    description: "the IIHS B-pillar target weighted 30"
    targets:
      iihs_b_pillar_to_seat_centreline_cm: {weight: 30.0}
  - name: BP10r8
    description: "BP10 with the rear door's stiffness ratio allowed up to 8 instead of 5"
    targets:
      iihs_b_pillar_to_seat_centreline_cm: {weight: 10.0}
    parameters:
      rear_door_ratio: {bounds: [0.5, 8.0]}
  - name: F1
    description: "the striking front's recovery fitted (ratio and largest recovery), with a separation target of at least 100 ms at weight 1"
    parameters:
      front_recovery_ratio:
        initial: 0.1
        bounds: [0.02, 0.6]
        log: true
        description: "elastic recovery of the striking front per unit of small crush (variant F1)"
      front_elastic_limit_m:
        initial: 0.004
        bounds: [0.002, 0.16]
        log: true
        description: "largest elastic recovery of a front zone [m] (variant F1)"
    targets:
      ncap_t_separation_ms:
        description: "separation, NCAP MDB (variant F1)"
        source: "NHTSA tests 7517 / 8560: no separation by 150 ms (key rubble-camry); issue 20: none before 100 ms"
        range: [100.0, .inf]
        weight: 1.0
        required: false
        stage: structure
  - name: G3
    description: "F1's free front recovery, the load paths' yield crush at 0.05 m, the filtered (CFC 60) first peak fitted instead of the unfiltered one and the derived time of maximum crush at weight 3"
    parameters:
      path_yield_crush_m: {initial: 0.05}
      front_recovery_ratio:
        initial: 0.1
        bounds: [0.02, 0.6]
        log: true
        description: "elastic recovery of the striking front per unit of small crush (variant G3)"
      front_elastic_limit_m:
        initial: 0.004
        bounds: [0.002, 0.16]
        log: true
        description: "largest elastic recovery of a front zone [m] (variant G3)"
    targets:
      ncap_first_peak_g: {weight: 0.0}
      ncap_first_peak_cfc60_g: {weight: 3.0}
      ncap_t_max_crush_accel_ms: {weight: 3.0}
  - name: G3b
    description: "G3 with the front's largest recovery bounded at 0.08 m instead of 0.16 m: the fit lands in another basin (front recovery at most 5.4 mm, side unloading exponent 7.2), with the filtered first peak and the restitution range both met"
    parameters:
      path_yield_crush_m: {initial: 0.05}
      front_recovery_ratio:
        initial: 0.1
        bounds: [0.02, 0.6]
        log: true
        description: "elastic recovery of the striking front per unit of small crush (variant G3b)"
      front_elastic_limit_m:
        initial: 0.004
        bounds: [0.002, 0.08]
        log: true
        description: "largest elastic recovery of a front zone [m] (variant G3b)"
    targets:
      ncap_first_peak_g: {weight: 0.0}
      ncap_first_peak_cfc60_g: {weight: 3.0}
      ncap_t_max_crush_accel_ms: {weight: 3.0}
  - name: M
    description: "the barrier's accelerometer and the car's velocity at 50 ms fitted (weight 3 and 1) instead of the car's unfiltered first spike, with the load paths' yield crush at 0.05 m"
    parameters:
      path_yield_crush_m: {initial: 0.05}
    targets:
      ncap_first_peak_g: {weight: 0.0}
      ncap_barrier_peak_decel_cfc60_g: {weight: 3.0}
      ncap_t_barrier_peak_decel_cfc60_ms: {weight: 3.0}
      ncap_barrier_delta_v_150ms_m_s: {weight: 1.0}
      ncap_v50_m_s: {weight: 1.0}
