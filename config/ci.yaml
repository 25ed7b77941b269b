# Reduced study for CI and tests/test_workflow.py: 12 scenarios in 4 chunks, no time histories.
# Same keys as config/config.yaml (documented in sidecrash/data/schemas/config.schema.yaml).

study:                           # the grid of collisions
  base_scenario: {}              # overrides of the default scenario for every point
  striking_class: [null]         # striking car A's class (parameter set); null = base_scenario's params (sedan-2001)
  struck_class: [null]           # struck car B's class (its side and the dummy); null = base_scenario's params
  striking_speed_kmh:            # speeds of the striking car A [km/h]
    min: 30.0                    #   first speed [km/h]
    max: 60.0                    #   last speed [km/h]
    step: 10.0                   #   increment [km/h]: 30, 40, 50, 60
  striking_mass_kg:              # masses of the striking car A [kg]: the paper's example car only
    min: 1532.0                  #   first mass [kg]
    max: 1532.0                  #   last mass [kg]
    step: 250.0                  #   increment [kg] (one mass)
  struck_mass_kg: [1000.0, 1500.0, 3500.0]  # masses of the struck car B [kg] (the default reading; 1500 for Table 6)
  impact_energy_kJ:              # bounds of 0.5 m_A v_A^2 [kJ]
    min: 30.0                    #   lowest impact energy [kJ]
    max: 350.0                   #   highest impact energy [kJ]
  offset_m: [0.0]                # impact offsets [m]
  angle_deg: [90.0]              # impact angles [deg]
  road_friction: [0.9]           # tyre-road friction [-]
  chunk_size: 3                  # scenarios per job
  timeseries: false              # no time histories in CI

fit:                             # logit risk curves of eq. 27
  E_SI_min_kJ: 30.0              # lowest side impact energy fitted [kJ]
  E_SI_max_kJ: 350.0             # highest side impact energy fitted [kJ]
  cov_type: HC0                  # robust covariance: HC0 or HC1
  confidence_level: 0.95         # level of the confidence intervals [-]
  head_ais_levels: [2, 3, 4]     # head AIS n+ levels fitted
  torso_ais_levels: [3, 4]       # torso AIS n+ levels fitted

delta_v:                         # the paper's Table 6
  struck_mass_kg: 1500.0         # struck-car mass [kg]
  delta_v_kmh: [24.0, 32.0]      # changes of the struck car's speed [km/h]: 24 inside the CI grid's data, 32 beyond it
  fit_degree: 2                  # degree of the W_DB(E_KB*) polynomial

example:                         # the example collision
  scenario: {}                   # overrides of the default scenario

experiments:                     # measured crash tests beside the model (none in CI)
  tests: []                      # NHTSA downloads {nhtsa: path, options: {...}} or metrics tables {table: path}
  allow_failed_tests: false      # a test that cannot be read or derived stops the run
  min_tests_fit: 5               # fewest tests for their own eq.-27 fit
  mass_class_tolerance_kg: 250.0 # Table 5: struck-mass tolerance of a mass class [kg]
  fetch: false                   # never download in CI
  fetch_limits: {}               # limits of each download: {} = the defaults (sidecrash fetch --help)

validation:                      # validation table of the parameter set (docs/calibration.md)
  enabled: false                # skipped in CI (tests/test_calibration.py checks it)
  params: sedan-2001             # parameter set to validate (name or YAML file)
  spec: sedan-2001               # calibration spec with the targets; also used by `snakemake calibrate`

plots:                           # figure output
  dpi: 100                       # PNG resolution [dots per inch]
  animation_frames: 12           # frames of the example's animated GIF (the default 48 costs CI about 5 s)
  reference_points: literature_reference_points  # cited literature marks in Figs. 18-19; null = none

side_tests:                      # standard side tests beside published figures (sidecrash.sidetests)
  enabled: true                  # run them (6 collisions) and draw the side-test and field-risk figures
  tests:                         # name (key of sidecrash/data/sidetests/published.yaml) and scenario file
    - {name: fmvss214-mdb, scenario: config/scenarios/fmvss214-mdb.yaml}  # US NCAP / FMVSS 214 MDB, 1368 kg, 62 km/h, crab 27 deg
    - {name: iihs-side, scenario: config/scenarios/iihs-side.yaml}        # IIHS side test, 1500 kg, 50 km/h
  face_factors: [0.5, 2.0]       # stand-in barrier face stiffness factors of the sensitivity runs [-]

uncertainty:                     # a small uncertainty study for CI (tests/test_workflow.py)
  inputs: sedan-2001             # bundled distributions
  seed: 20261216                 # seed of the designs
  sensitivity:
    n_base: 8                    #   8 x (25 + 2) = 216 collisions
    replicates: 2                #   two scrambled Sobol' designs of 4 base points: intervals from their spread
    nested_n_base: [4]           #   the indices also at N = 4 (the first 2 base points of each, 108 collisions)
    condition: {striking.speed_kmh: 48.0}
    bootstrap: 50                #   bootstrap resamples
    confidence_level: 0.95       #   level [-]
  bands:
    n_draws: 4                   #   4 draws x 4 conditions = 16 collisions
    vehicles: [{}]               #   the input file's cars
    striking_speed_kmh: [40.0, 60.0]
    struck_mass_kg: [1500.0, 3500.0]
  chunk_size: 116                # collisions per job (216 + 16 = 232 in 2 jobs)

cluster:                         # estimates for cluster runs (profiles/slurm); results never depend on them
  scenario_cpu_s: 1.0            # CPU time of one collision at 300 RK4 steps [s] (measured 0.58 s idle, 0.95 s loaded)

output:                          # where this config writes
  name: ci                       # results/ci/, reports/ci/ (git-ignored): never the default study's folders
