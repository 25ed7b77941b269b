# The earlier default study (until the vehicle classes): the paper's "impacted vehicle's mass of
# 1000-3500 kg" (sect. 2.4) read literally: the struck car's mass varies, hit by the paper's
# 1532 kg example car at 30-60 km/h, one car model (sedan-2001) for both cars. This reading
# reproduces the trends of the paper's Fig. 17a, which the other reading (the striking car's mass
# varied, config/paper-striking-mass.yaml) contradicts; docs/calibration.md, "The two readings of
# the grid", compares both statement by statement. The default study (config/config.yaml) now
# crosses vehicle classes.
# Run: .venv/bin/snakemake --cores all --configfile config/paper-struck-mass.yaml
# Keys, units and defaults: sidecrash/data/schemas/config.schema.yaml. A missing key takes the
# schema's default; an unknown key or a bad value stops the run before any job starts.

study:                           # the grid of collisions (paper section 2.4)
  base_scenario: {}              # overrides of sidecrash's DEFAULT_SCENARIO for every point (not the axis keys)
  striking_class: [null]         # striking car A's class (parameter set); null = base_scenario's params (sedan-2001)
  struck_class: [null]           # struck car B's class (its side and the dummy); null = base_scenario's params
  striking_speed_kmh:            # speeds of the striking car A [km/h]
    min: 30.0                    #   first speed [km/h]
    max: 60.0                    #   last speed [km/h]
    step: 2.0                    #   increment [km/h] (16 speeds x 11 struck masses = 176, all within the energy bounds)
  striking_mass_kg:              # masses of the striking car A [kg]: the paper's example car only
    min: 1532.0                  #   first mass [kg]
    max: 1532.0                  #   last mass [kg]
    step: 250.0                  #   increment [kg] (one mass)
  struck_mass_kg: [1000.0, 1250.0, 1500.0, 1750.0, 2000.0, 2250.0, 2500.0, 2750.0, 3000.0, 3250.0, 3500.0]  # masses of the struck car B [kg] (paper: 1000-3500 kg)
  impact_energy_kJ:              # keep points with 0.5 m_A v_A^2 within these bounds [kJ] (paper: 30-350 kJ)
    min: 30.0                    #   lowest impact energy [kJ]
    max: 350.0                   #   highest impact energy [kJ]
  offset_m: [0.0]                # impact offsets along B's side from its middle, + forward [m]
  angle_deg: [90.0]              # angles between the cars' headings, 90 = perpendicular [deg]
  road_friction: [0.9]           # peak tyre-road friction [-] (0.9: dry asphalt-concrete, as the paper)
  chunk_size: 81                 # scenarios per job: 162 in 2 jobs (a job starts in ~1.5 s, simulates 81 in ~2 s)
  timeseries: true               # keep every scenario's time histories in results/timeseries/

fit:                             # logit risk curves of eq. 27
  E_SI_min_kJ: 30.0              # lowest side impact energy fitted [kJ] (paper: 30 kJ)
  E_SI_max_kJ: 350.0             # highest side impact energy fitted [kJ] (paper: 350 kJ)
  cov_type: HC0                  # robust covariance of the coefficients: HC0 or HC1
  confidence_level: 0.95         # level of the coefficient confidence intervals [-]
  head_ais_levels: [2, 3, 4]     # head AIS n+ levels fitted (Fig. 19)
  torso_ais_levels: [3, 4]       # torso AIS n+ levels fitted (Fig. 18)

delta_v:                         # the paper's Table 6
  struck_mass_kg: 1500.0         # struck-car mass [kg]
  delta_v_kmh: [32.0, 40.0]      # changes of the struck car's speed [km/h]
  fit_degree: 2                  # degree of the least-squares W_DB(E_KB*) polynomial through the origin

example:                         # the example collision of Figs. 12b-16 and the top view
  scenario: {}                   # overrides of the default scenario (default: 1532 kg at 48 km/h)

experiments:                     # measured crash tests beside the model (Figs. 18-19, Table 5)
  tests: []                      # [] = none; entries (relative paths: to the working directory), e.g.
  #  - nhtsa: data/v09999          #   an NHTSA front-to-side download: folder, .EV5 or UDS-1992 file
  #    options:                    #   optional, sidecrash.crashtest.MetricOptions fields:
  #      params: sedan-2001        #     parameter set whose struck-car zones integrate the crush
  #      seat: "01"                #     dummy seat ("01" = driver)
  #      side: left                #     struck side (default: from the test's channels)
  #      crush: test               #     null | test (DPD1..DPD6 over LENCNT) | {crush_mm: [...], width_m: 1.5}
  #      crash3: null              #     or CRASH3 {A_N_per_m, B_N_per_m2, source} instead of the zones
  #      elastic_fraction: null    #     rebound correction 0..1 of the crush (null: the parameter set's)
  #      crush_centre_u_m: 0.0     #     centre of a 'test' crush profile along the car, + forward [m]
  #      t_end_s: null             #     end of compression [s] (null: time of max. lateral velocity)
  #      kinematics_channels: null #     curve numbers of the struck-car lateral acceleration (null: automatic)
  #      assume_es2re: false       #     apply the ES-2re risk curves to another dummy
  #  - table: data/published.csv   #   a CSV/YAML table of already-derived metrics with a source column
  #  - {nhtsa_test: 5146, format: ev5, options: {crush: test}}  # an NHTSA test by number, read from the cache of
  #  - {nhtsa_test: 5151, options: {crush: test}}  #   `sidecrash fetch nhtsa N` (format ev5 | uds | iso, default ev5);
  #  - {nhtsa_test: 5156, options: {crush: test}}  #   these four are the paper's tests: `sidecrash fetch nhtsa
  #  - {nhtsa_test: 5161, options: {crush: test}}  #   5146 5151 5156 5161`, or fetch: true below
  allow_failed_tests: false      # a test that cannot be read or derived stops the run; true: record it as failed
  min_tests_fit: 5               # fewest tests (finite E_SI in the fit interval and risk) for their own eq.-27 fit
  mass_class_tolerance_kg: 250.0 # Table 5: |test struck mass - study struck mass| allowed for a mass class [kg]
  fetch: false                   # true: download nhtsa_test entries missing from the cache (needs the network)
  fetch_limits: {}               # limits of each download: {} = the defaults (sidecrash fetch --help)

validation:                      # validation table of the parameter set (docs/calibration.md)
  enabled: true                 # compute the validation table (about a minute) and put it in the report
  params: sedan-2001             # parameter set to validate (name or YAML file)
  spec: sedan-2001               # calibration spec with the targets; also used by `snakemake calibrate`

plots:                           # figure output
  dpi: 150                       # PNG resolution [dots per inch]
  animation_frames: 48           # frames of the example's animated GIF
  reference_points: literature_reference_points  # cited marks (refs. [22], [28]; not measurements); null = none

side_tests:                      # standard side tests beside published figures (sidecrash.sidetests)
  enabled: true                  # run them (6 collisions) and draw the side-test and field-risk figures
  tests:                         # name (key of sidecrash/data/sidetests/published.yaml) and scenario file
    - {name: fmvss214-mdb, scenario: config/scenarios/fmvss214-mdb.yaml}  # US NCAP / FMVSS 214 MDB, 1368 kg, 62 km/h, crab 27 deg
    - {name: iihs-side, scenario: config/scenarios/iihs-side.yaml}        # IIHS side test, 1500 kg, 50 km/h
  face_factors: [0.5, 2.0]       # stand-in barrier face stiffness factors of the sensitivity runs [-]

uncertainty:                     # input uncertainty and sensitivity: `snakemake --cores all uncertainty` (not in the default target)
  inputs: sedan-2001             # distributions with sources: bundled name (sidecrash/data/uncertainty/) or YAML file
  seed: 20261216                 # seed of the Sobol and Latin-hypercube designs
  sensitivity:                   # Sobol indices at fixed impact conditions
    n_base: 64                   #   Saltelli base sample N (power of 2): N (D + 2) = 1728 collisions for 25 inputs
    nested_n_base: [16, 32]      #   the indices also at these N (the default config's 128, 256 and 512 exceed n_base)
    condition: {striking.speed_kmh: 48.0}  # impact conditions (scenario keys): the paper's example
    bootstrap: 200               #   bootstrap resamples of the index intervals
    confidence_level: 0.95       #   level of the intervals [-]
  bands:                         # risk bands from parameter draws
    vehicles:                    #   the 1532 kg example striker into the base scenario's struck car (not the default's class pairs)
      - {striking_class: null, striking_mass_kg: 1532.0, struck_class: null}
    n_draws: 48                  #   Latin-hypercube draws, each simulated on the grid below and fitted (48 x 24 = 1152 collisions)
    striking_speed_kmh: [30.0, 36.0, 42.0, 48.0, 54.0, 60.0]  # speeds of the 1532 kg striking car [km/h]
    struck_mass_kg: [1000.0, 1500.0, 2250.0, 3500.0]          # struck-car masses [kg]
  chunk_size: 64                 # collisions per job

cluster:                         # estimates for cluster runs (profiles/slurm); results never depend on them
  scenario_cpu_s: 1.0            # CPU time of one collision at 300 RK4 steps [s] (measured 0.58 s idle, 0.95 s loaded)

output:                          # where this config writes
  name: paper-struck-mass        # results/paper-struck-mass/, reports/paper-struck-mass/ (git-ignored)
