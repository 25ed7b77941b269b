# Full study (make study). Keys, units and defaults: sidecrash/data/schemas/config.schema.yaml.
# A missing key takes the schema's default; an unknown key or a bad value stops the run
# before any job starts, with one message naming the key.
#
# The grid crosses vehicle classes (sidecrash.classes; `sidecrash params list`): every striking
# class and mass x every struck class (at its own mass) x speed 30-60 km/h, so that the side impact
# energy covers the paper's 30-350 kJ (sect. 2.4: "from ... a medium-class passenger car moving
# with a speed of 30 km/h ... to ... a passenger car or delivery vehicle with a gross vehicle
# mass of 3500 kg moving with a speed of 60 km/h"). The grid's impact-energy bounds keep that top
# case (0.5 x 3500 kg x (60 km/h)^2 = 486 kJ of impact energy); the fits keep E_SI 30-350 kJ
# (section fit). The two earlier readings of the paper's grid, one car model with the struck
# (config/paper-struck-mass.yaml) or the striking car's mass varied
# (config/paper-striking-mass.yaml), stay as configs; docs/calibration.md compares them.

study:                           # the grid of collisions (paper section 2.4, by vehicle class)
  base_scenario: {}              # overrides of sidecrash's DEFAULT_SCENARIO for every point (not the axis keys)
  striking_class: [small-car, midsize-sedan, large-car, suv, pickup, van-3500]  # striking car A's class (parameter sets)
  struck_class: [small-car, midsize-sedan, large-car, suv, pickup, van-3500]    # struck car B's class (its side and the dummy)
  striking_speed_kmh:            # speeds of the striking car A [km/h]
    min: 30.0                    #   first speed [km/h]
    max: 60.0                    #   last speed [km/h]
    step: 15.0                   #   increment [km/h]: 30, 45, 60
  striking_mass_kg:              # masses of the striking car A [kg], kept where they lie in A's class range
    min: 1000.0                  #   first mass [kg]
    max: 3500.0                  #   last mass [kg]
    step: 500.0                  #   increment [kg]: 11 class-and-mass pairs (small 1000; sedan 1500; large 2000; SUV 2000, 2500; pickup 2000-3000; van 2500-3500)
  struck_mass_kg: [null]         # masses of the struck car B [kg]; null = each struck class's own (1100, 1500, 1900, 1905, 2270, 3500 kg)
  impact_energy_kJ:              # keep points with 0.5 m_A v_A^2 within these bounds [kJ]
    min: 30.0                    #   lowest impact energy [kJ] (paper: 30 kJ)
    max: 490.0                   #   highest impact energy [kJ]: keeps the paper's top case, 3500 kg at 60 km/h (486 kJ)
  offset_m: [0.0]                # impact offsets along B's side from its middle, + forward [m]
  angle_deg: [90.0]              # angles between the cars' headings, 90 = perpendicular [deg]
  road_friction: [0.9]           # peak tyre-road friction [-] (0.9: dry asphalt-concrete, as the paper)
  chunk_size: 99                 # scenarios per job: 11 x 6 x 3 = 198 in 2 jobs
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
    n_base: 2048                 #   Saltelli base sample N (replicates x a power of 2): N (D + 2) = 55 296 collisions for 25 inputs
    replicates: 1                #   one Sobol' design (intervals: SALib's bootstrap); >1 splits N into scrambled replicates (README)
    nested_n_base: [128, 256, 512, 1024]  #   the indices also at these N, from the first N (D + 2) collisions (convergence)
    condition: {striking.speed_kmh: 48.0}  # impact conditions (scenario keys): the paper's example
    bootstrap: 200               #   bootstrap resamples of the index intervals
    confidence_level: 0.95       #   level of the intervals [-]
  bands:                         # risk bands from parameter draws
    n_draws: 48                  #   Latin-hypercube draws, each simulated on the grid below and fitted (48 x 102 = 4896 collisions)
    vehicles:                    #   striking class and mass x struck class: the study's extreme pairs; E_SI 4-370 kJ over the speeds and the 48 draws
      - {striking_class: small-car, striking_mass_kg: 1000.0, struck_class: small-car}
      - {striking_class: midsize-sedan, striking_mass_kg: 1500.0, struck_class: midsize-sedan}
      - {striking_class: suv, striking_mass_kg: 2500.0, struck_class: suv}
      - {striking_class: van-3500, striking_mass_kg: 3500.0, struck_class: van-3500}
      - {striking_class: small-car, striking_mass_kg: 1000.0, struck_class: van-3500}
      - {striking_class: van-3500, striking_mass_kg: 3500.0, struck_class: small-car}
    striking_speed_kmh: [25.0, 26.25, 27.5, 28.75, 30.0, 31.25, 32.5, 33.75, 35.0, 36.25, 37.5, 38.75, 40.0, 45.0, 52.5, 60.0, 64.0]
                                 #   speeds [km/h]: 1.25 km/h apart below 40 so that every draw has points within
                                 #   about 1.5 kJ either side of the fit's lower end (30 kJ; a draw's fit takes the
                                 #   nearest point below it), and 64 so that 90 % reach the study's top (305 kJ)
    struck_mass_kg: [null]       #   struck-car masses [kg]; null = each struck class's own
  chunk_size: 1620               # collisions per job: 60 192 in 38 jobs; 60 x (D + 2), whole Saltelli base points,
                                 #   so that a row changing an occupant input reuses its base row's collision (README)

cluster:                         # estimates for cluster runs (profiles/slurm); results never depend on them
  scenario_cpu_s: 1.0            # CPU time of one collision at 300 RK4 steps [s] (measured 0.58 s idle, 0.95 s loaded)

output:                          # where this config writes
  name: study                    # results/study/, reports/study/ (figures committed, report.html git-ignored)
