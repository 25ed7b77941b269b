$schema: "https://json-schema.org/draft/2020-12/schema"
title: sidecrash study configuration
description: >
  Configuration of the sidecrash study workflow (config/config.yaml, config/ci.yaml). Every
  object rejects unknown keys; missing keys take the defaults given here, the only place they
  are stated (sidecrash.study.grid.DEFAULT_STUDY, sidecrash.analysis.riskfit.DEFAULT_FIT and
  sidecrash.analysis.delta_v.DEFAULT_DELTA_V are read from here; sidecrash.studyconfig.check_section
  validates a section given from Python with its node here). sidecrash.crashtest.DEFAULT_EXPERIMENTS
  is read from here too; sidecrash.plotting.DEFAULT_PLOTS repeats its own. Scenario overrides (study.base_scenario,
  example.scenario) are checked key by key by sidecrash.Scenario when the workflow is parsed.
type: object
additionalProperties: false
default: {}

$defs:
  range:
    type: object
    additionalProperties: false
    required: [min, max, step]
    properties:
      min: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4, description: "First value."}
      max: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4, description: "Last value (included when reached by whole steps)."}
      step: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4, description: "Increment (at most 10 000 of the unit)."}
  number_list:
    type: array
    minItems: 1
    maxItems: 1000
    items: {type: number}
  scenario_overrides:
    description: >
      Nested overrides of sidecrash.scenario.DEFAULT_SCENARIO (sections and keys as there;
      the values inside a section are checked by sidecrash.Scenario).
    type: object
    additionalProperties: false
    properties:
      params: {type: string, minLength: 1, maxLength: 4096, pattern: "^[^\n\r\u0000]*(?!\n)$", x-allowed: "a file name or path (1-4096 characters, no line break)", description: "Parameter set: a bundled name (sedan-2001) or a YAML file."}
      striking: {type: object, description: "Striking car A: speed_kmh [km/h], mass_kg [kg], yaw_inertia_kg_m2 [kg m^2], wheels."}
      struck: {type: object, description: "Struck car B: speed_kmh [km/h], mass_kg [kg], yaw_inertia_kg_m2 [kg m^2], wheels."}
      impact: {type: object, description: "side, offset_m [m], angle_deg [deg], initial_gap_m [m]."}
      road: {type: object, description: "tyres, friction [-], fictitious_speed_m_s [m/s]."}
      contact: {type: object, description: "friction [-], friction_speed_m_s [m/s], damping_N_s_per_m2 [N s/m^2]."}
      solver: {type: object, description: "time_step_s [s], t_max_s [s]."}
      occupant: {type: object, description: "enabled, position (near/far), risk_curves (null or YAML file)."}

properties:
  study:
    description: The grid of collisions (the paper's section 2.4) and how it is run.
    type: object
    additionalProperties: false
    default: {}
    properties:
      base_scenario:
        $ref: "#/$defs/scenario_overrides"
        description: >
          Overrides of the default scenario applied to every grid point; the keys set by the
          grid axes (striking.speed_kmh, striking.mass_kg, struck.mass_kg, striking.params,
          struck.params, impact.offset_m, impact.angle_deg, road.friction) are not allowed here, and the occupant stays enabled.
        properties:
          striking:
            properties:
              speed_kmh: {not: {}, x-allowed: "no value here: it is set by the grid axis study.striking_speed_kmh"}
              mass_kg: {not: {}, x-allowed: "no value here: it is set by the grid axis study.striking_mass_kg"}
              params: {not: {}, x-allowed: "no value here: it is set by the grid axis study.striking_class"}
          struck:
            properties:
              mass_kg: {not: {}, x-allowed: "no value here: it is set by the grid axis study.struck_mass_kg"}
              params: {not: {}, x-allowed: "no value here: it is set by the grid axis study.struck_class"}
          impact:
            properties:
              offset_m: {not: {}, x-allowed: "no value here: it is set by the grid axis study.offset_m"}
              angle_deg: {not: {}, x-allowed: "no value here: it is set by the grid axis study.angle_deg"}
          road:
            properties:
              friction: {not: {}, x-allowed: "no value here: it is set by the grid axis study.road_friction"}
          occupant:
            properties:
              enabled: {const: true, x-allowed: "true (the risk fit needs the dummy's injury risks)"}
        default: {}
      striking_speed_kmh:
        $ref: "#/$defs/range"
        description: Speeds of the striking car A [km/h], 1-100 (sidecrash.limits.SCENARIO_RANGES, with the reasons).
        properties:
          min: {minimum: 1, maximum: 100}
          max: {minimum: 1, maximum: 100}
        default: {min: 30.0, max: 60.0, step: 5.0}
      striking_mass_kg:
        $ref: "#/$defs/range"
        description: Masses of the striking car A [kg], 500-5000 (sidecrash.limits.SCENARIO_RANGES).
        properties:
          min: {minimum: 500, maximum: 5000}
          max: {minimum: 500, maximum: 5000}
        default: {min: 1000.0, max: 3500.0, step: 250.0}
      struck_mass_kg:
        description: >
          Masses of the struck car B [kg], 500-5000 (sidecrash.limits.SCENARIO_RANGES); null stands
          for the parameter set's value.
        type: array
        minItems: 1
        maxItems: 1000
        items:
          oneOf:
            - {type: number, minimum: 500, maximum: 5000}
            - {type: "null"}
        default: [null]
      striking_class:
        description: >
          Vehicle classes of the striking car A: parameter-set names or files (sidecrash.classes;
          `sidecrash params list` shows the bundled classes) whose striking car strikes; null
          stands for base_scenario's params. Points whose striking mass lies outside the class's
          class.mass_range_kg are dropped.
        type: array
        minItems: 1
        maxItems: 100
        uniqueItems: true
        items:
          oneOf:
            - {type: string, minLength: 1, maxLength: 4096}
            - {type: "null"}
        x-allowed: a list of parameter-set names or null
        default: [null]
      struck_class:
        description: >
          Vehicle classes of the struck car B (its side and the dummy): parameter-set names or
          files (sidecrash.classes); null stands for base_scenario's params. Points whose struck
          mass lies outside the class's class.mass_range_kg are dropped; a null struck mass is
          the class set's own.
        type: array
        minItems: 1
        maxItems: 100
        uniqueItems: true
        items:
          oneOf:
            - {type: string, minLength: 1, maxLength: 4096}
            - {type: "null"}
        x-allowed: a list of parameter-set names or null
        default: [null]
      impact_energy_kJ:
        description: >
          Bounds (inclusive) of the striking car's kinetic energy 0.5 m_A v_A^2 [kJ]; grid
          points outside are dropped (the paper: 30-350 kJ).
        type: object
        additionalProperties: false
        required: [min, max]
        properties:
          min: {type: number, minimum: 0, maximum: 1.0e+4, description: "Lowest impact energy kept [kJ]."}
          max: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4, description: "Highest impact energy kept [kJ] (5000 kg at 100 km/h: 1929 kJ)."}
        default: {min: 30.0, max: 350.0}
      offset_m:
        $ref: "#/$defs/number_list"
        description: >
          Impact offsets along the struck side from its middle, + forward [m], within +-10 m
          (checked against the struck car's length when the model is built).
        items: {minimum: -10, maximum: 10}
        default: [0.0]
      angle_deg:
        $ref: "#/$defs/number_list"
        description: >
          Angles between the cars' headings, 90 = perpendicular [deg], 30-150 (a front-to-side
          impact, not a sideswipe; sidecrash.limits.SCENARIO_RANGES).
        items: {minimum: 30, maximum: 150}
        default: [90.0]
      road_friction:
        $ref: "#/$defs/number_list"
        description: >
          Peak tyre-road friction coefficients [-] (0.9 = dry asphalt-concrete), above 0 and at
          most 1.5 (sidecrash.limits.SCENARIO_RANGES).
        items: {exclusiveMinimum: 0, maximum: 1.5}
        default: [0.9]
      chunk_size:
        description: Scenarios per chunk; each chunk is one job (at most the grid's 100 000 points).
        type: integer
        minimum: 1
        maximum: 100000
        default: 8
      timeseries:
        description: >
          Keep the time histories of every scenario as the partitioned Parquet dataset
          results/timeseries/chunk=NNNN/part-0.parquet.
        type: boolean
        default: false

  fit:
    description: The logit risk curves of eq. 27, fitted per body region and AIS level.
    type: object
    additionalProperties: false
    default: {}
    properties:
      E_SI_min_kJ:
        description: Lowest side impact energy of the scenarios fitted [kJ].
        type: number
        minimum: 0
        maximum: 1.0e+4
        default: 30.0
      E_SI_max_kJ:
        description: Highest side impact energy of the scenarios fitted [kJ].
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+4
        default: 350.0
      cov_type:
        description: Robust (sandwich) covariance of the GLM coefficients.
        enum: [HC0, HC1]
        default: HC0
      confidence_level:
        description: Level of the coefficients' confidence intervals [-].
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.95
      head_ais_levels:
        description: Head AIS levels fitted (AIS n+ risk from HIC36).
        type: array
        uniqueItems: true
        maxItems: 3
        items: {enum: [2, 3, 4]}
        default: [2, 3, 4]
      torso_ais_levels:
        description: Torso AIS levels fitted (AIS n+ risk from the rib deflection).
        type: array
        uniqueItems: true
        maxItems: 2
        items: {enum: [3, 4]}
        default: [3, 4]

  delta_v:
    description: The paper's Table 6, injury risks for a struck car's change of speed.
    type: object
    additionalProperties: false
    default: {}
    properties:
      struck_mass_kg:
        description: Mass of the struck car [kg], 500-5000 (sidecrash.limits.SCENARIO_RANGES).
        type: number
        minimum: 500
        maximum: 5000
        default: 1500.0
      delta_v_kmh:
        description: Changes of the struck car's speed [km/h], at most 200 (twice the fastest striking car).
        type: array
        minItems: 1
        maxItems: 1000
        items: {type: number, exclusiveMinimum: 0, maximum: 200}
        default: [32.0, 40.0]
      fit_degree:
        description: Degree of the least-squares polynomial W_DB(E_KB*) through the origin.
        type: integer
        minimum: 1
        maximum: 3
        default: 2

  example:
    description: The example collision of Figs. 12b-16 (default - the paper's 1532 kg at 48 km/h).
    type: object
    additionalProperties: false
    default: {}
    properties:
      scenario:
        $ref: "#/$defs/scenario_overrides"
        description: Overrides of the default scenario for the example collision.
        default: {}

  experiments:
    description: >
      Measured crash tests shown beside the model: their metrics (results/experiments.parquet,
      the simulation summary's column names plus source), their own eq.-27 fit
      (results/risk_coefficients_experiments.csv), their points in Figs. 18-19 and the
      energy-balance comparison of the paper's Table 5 (results/energy_balance_comparison.csv).
      Checked by sidecrash.crashtest.check_experiments when the workflow is parsed.
    type: object
    additionalProperties: false
    default: {}
    properties:
      tests:
        description: >
          The tests, each {nhtsa: path, options: {...}} (one NHTSA front-to-side test: a download
          folder, its .EV5 file, a UDS-1992 file or an ISO-MME folder, read by
          sidecrash.crashtest.metrics_from_test), {nhtsa_test: N, format: ev5|uds|iso,
          options: {...}} (an NHTSA test by number, read from the cache of sidecrash fetch:
          $SIDECRASH_NHTSA_CACHE or ~/.cache/sidecrash/nhtsa, <format>/v<5-digit N>/; fetched
          when experiments.fetch is true) or {table: path} (a .csv/.yaml/.yml table of
          already-derived metrics with a required source column, read by
          sidecrash.crashtest.metrics_table; one test per row). Relative paths are resolved
          against the working directory. Empty: no tests.
        type: array
        maxItems: 10000
        default: []
        items:
          type: object
          additionalProperties: false
          minProperties: 1
          properties:
            nhtsa:
              type: string
              minLength: 1
              maxLength: 4096
              pattern: "^[^\n\r\u0000]*(?!\n)$"
              x-allowed: "a file name or path (1-4096 characters, no line break)"
              description: NHTSA download of a front-to-side test (ITV or VTV, vehicle 2 struck).
            nhtsa_test:
              type: [integer, string]
              minimum: 1
              maximum: 99999
              maxLength: 16
              description: >
                NHTSA test number (5146, "05146" or "v05146") of a front-to-side test, read from
                the cache (sidecrash fetch nhtsa N --format F fills it).
            format:
              enum: [ev5, uds, iso]
              description: >
                Bundle format of an nhtsa_test entry (EV5 ASCII X-Y, UDS-1992 or ISO-MME);
                ev5 when not given (no schema default: the key is refused on other entries).
            table:
              type: string
              minLength: 1
              maxLength: 4096
              pattern: "^[^\n\r\u0000]*(?!\n)$"
              x-allowed: "a file name or path (1-4096 characters, no line break)"
              description: Table of already-derived metrics (CSV or YAML) with a source column.
            options:
              description: >
                Fields of sidecrash.crashtest.MetricOptions (keyword arguments of sidecrash.crashtest.metrics_from_test) for an nhtsa entry
                (not allowed for a table).
              type: object
              additionalProperties: false
              properties:
                params:
                  type: string
                  minLength: 1
                  maxLength: 4096
                  x-allowed: a bundled parameter-set name or a YAML file
                  description: Parameter set whose struck-car zones integrate the crush profile (name or YAML file; default sedan-2001).
                seat:
                  type: [string, integer]
                  minimum: 0
                  maximum: 99
                  maxLength: 16
                  x-allowed: a seat code such as '01' (driver)
                  description: Seat code of the dummy (default "01", the driver).
                side:
                  enum: [left, right, null]
                  description: Struck side (default from the test's channels).
                crush:
                  type: [string, object, "null"]
                  maxLength: 16
                  maxProperties: 16
                  description: >
                    Permanent crush of the struck side: null (W_DB and E_SI not computed; the
                    default), "test" (the VEHICLE record's DPD1..DPD6 over LENCNT) or a profile
                    {crush_mm: [C1..Cn] or crush_m: [...], width_m, centre_u_m, source}, C1 foremost.
                crash3:
                  type: [object, "null"]
                  maxProperties: 16
                  description: CRASH3 coefficients {A_N_per_m, B_N_per_m2, G_N, source} instead of the zone characteristics.
                elastic_fraction:
                  type: [number, "null"]
                  minimum: 0
                  exclusiveMaximum: 1
                  x-allowed: a number 0 <= e < 1, or null for the parameter set's
                  description: Rebound correction of the profile method, 0 <= e < 1 (default the parameter set's).
                crush_centre_u_m:
                  type: number
                  minimum: -10
                  maximum: 10
                  description: Centre of a crush "test" profile along the car, u forward [m] (default 0).
                t_end_s:
                  type: [number, "null"]
                  exclusiveMinimum: 0
                  maximum: 10
                  description: End of compression [s] instead of the maximum-lateral-velocity proxy.
                kinematics_channels:
                  type: [array, "null"]
                  minItems: 1
                  maxItems: 1000
                  not: {type: array, contains: {not: {type: integer, minimum: 1, maximum: 100000}}}
                  x-allowed: a non-empty list of at most 1000 curve numbers (integers 1-100000), or null
                  description: Curve numbers for the struck-car lateral acceleration instead of the automatic choice.
                assume_es2re:
                  type: boolean
                  description: Apply the ES-2re risk curves even if the dummy is not recognised as an ES-2re.
      allow_failed_tests:
        description: >
          Whether a test that cannot be read (checked when the workflow is parsed) or derived
          (rule experiments) is recorded as a failed row and the run goes on (true), or stops
          the run with a message naming it (false).
        type: boolean
        default: false
      min_tests_fit:
        description: >
          Fewest tests (successful, finite E_SI within the fit section's interval and a finite
          risk) for an eq.-27 fit of a curve to the tests; below it the coefficient table
          records why the curve was not fitted.
        type: integer
        minimum: 3
        maximum: 100000
        x-allowed: an integer 3-100000 (two coefficients and one degree of freedom; at most the grid's points)
        default: 5
      mass_class_tolerance_kg:
        description: >
          Table 5: largest difference between a test's struck-car mass and the study's struck
          mass of its class [kg]; the model's values are interpolated over that class.
        type: number
        exclusiveMinimum: 0
        maximum: 5000
        default: 250.0
      fetch:
        description: >
          Allow downloading nhtsa_test entries that are not in the cache (sidecrash.crashtest.fetch, from
          $SIDECRASH_NHTSA_BASE_URL or https://nrd-static.nhtsa.dot.gov) when the experiments
          table is derived; false: every nhtsa_test must already be in the cache, and a missing
          one stops the run with one error naming the entry.
        type: boolean
        default: false
      fetch_limits:
        description: >
          Limits of each download when experiments.fetch is true (sidecrash.crashtest.fetch.LIMITS_SCHEMA;
          keys not given take its defaults, the same as the flags of sidecrash fetch):
          max_download_bytes (500 MB), max_members (10000), max_unpacked_bytes (1 GB),
          max_expansion_ratio (100), deadline_s (1800 s for one test, retries included),
          min_rate_bytes_per_s (1000; slower over the timeout counts as stalled).
        type: object
        additionalProperties: false
        x-allowed: a mapping of max_download_bytes, max_members, max_unpacked_bytes, max_expansion_ratio, deadline_s, min_rate_bytes_per_s
        properties:
          max_download_bytes: {type: integer, minimum: 1, maximum: 1.0e+12, x-allowed: "an integer 1..1e12 [bytes]"}
          max_members: {type: integer, minimum: 1, maximum: 1000000, x-allowed: "an integer 1..1e6 [-]"}
          max_unpacked_bytes: {type: integer, minimum: 1, maximum: 1.0e+12, x-allowed: "an integer 1..1e12 [bytes]"}
          max_expansion_ratio: {type: number, minimum: 1, maximum: 1.0e+6, x-allowed: "a number 1..1e6 [-]"}
          deadline_s: {type: number, exclusiveMinimum: 0, maximum: 86400, x-allowed: "a time > 0 and <= 86400 [s]"}
          min_rate_bytes_per_s: {type: number, minimum: 0, maximum: 1.0e+9, x-allowed: "a rate 0..1e9 [bytes/s]"}
        default: {}

  validation:
    description: >
      Validation table of the parameter set in the report (rule validate; about a minute), and
      the spec rule calibrate reruns (docs/calibration.md).
    type: object
    additionalProperties: false
    default: {}
    properties:
      enabled:
        description: Compute results/validation.csv and put it in the report.
        type: boolean
        default: true
      params:
        description: Parameter set to validate (bundled name or YAML file).
        type: string
        minLength: 1
        maxLength: 4096
        pattern: "^[^\n\r\u0000]*(?!\n)$"
        x-allowed: "a file name or path (1-4096 characters, no line break)"
        default: sedan-2001
      spec:
        description: Calibration spec with the targets (bundled name or YAML file).
        type: string
        minLength: 1
        maxLength: 4096
        pattern: "^[^\n\r\u0000]*(?!\n)$"
        x-allowed: "a file name or path (1-4096 characters, no line break)"
        default: sedan-2001
  plots:
    description: Figure output.
    type: object
    additionalProperties: false
    default: {}
    properties:
      dpi:
        description: Resolution of the PNG figures [dots per inch].
        type: integer
        minimum: 30
        maximum: 600
        default: 150
      animation_frames:
        description: >
          Frames of the example collision's animated GIF (evenly spaced from the start to a
          little after the contact; sidecrash.plotting.animation.DEFAULT_FRAMES, tested). Each
          frame costs about 0.2 s of CPU to draw and write (48 frames 9.2 s, 12 frames 2.3 s,
          2026-12-24).
        type: integer
        minimum: 2
        maximum: 600
        default: 48
      reference_points:
        description: >
          Cited literature reference marks in Figs. 18-19 (values the paper quotes from other
          works, drawn as marks of their own, never as measurements): a bundled set
          (literature_reference_points: refs. [22] and [28] of the paper's sect. 4), a YAML file
          of the same schema, or null for none. Placed on E_SI in
          results/literature_reference_marks.csv.
        type: [string, "null"]
        minLength: 1
        maxLength: 4096
        default: literature_reference_points
  side_tests:
    description: >
      The standard side-impact test configurations (US NCAP / FMVSS 214 MDB, IIHS side test)
      simulated and put beside published test figures (results/side_test_comparison.csv and a
      figure), and the study's joint AIS4+ risk versus Delta-V beside field data (a figure).
    type: object
    additionalProperties: false
    default: {}
    properties:
      enabled:
        description: Run the side-test comparison and draw its figures.
        type: boolean
        default: true
      tests:
        description: >
          The tests: name (a key of the published figures: fmvss214-mdb, iihs-side) and the
          scenario file that sets it up (relative to the working directory).
        type: array
        maxItems: 100
        items:
          type: object
          additionalProperties: false
          required: [name, scenario]
          properties:
            name: {type: string, enum: [fmvss214-mdb, iihs-side]}
            scenario: {type: string, minLength: 1, maxLength: 4096, pattern: "^[^\n\r\u0000]*(?!\n)$", x-allowed: "a file name or path (1-4096 characters, no line break)"}
        default:
          - {name: fmvss214-mdb, scenario: config/scenarios/fmvss214-mdb.yaml}
          - {name: iihs-side, scenario: config/scenarios/iihs-side.yaml}
      face_factors:
        description: >
          Stiffness factors of the stand-in barrier face for the sensitivity runs [-]: a
          quantity that moves by more than 10 % between them is flagged as depending on the
          stand-in.
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number, exclusiveMinimum: 0, maximum: 100}
        default: [0.5, 2.0]
  uncertainty:
    description: >
      Input uncertainty and sensitivity (`snakemake uncertainty`, not part of the default
      target): a seeded Saltelli design for Sobol indices at fixed impact conditions, a seeded
      Latin hypercube of parameter draws each fitted with eq. 27 for risk bands, and the test
      whether E_SI alone is a sufficient predictor (sidecrash.uncertainty).
    type: object
    additionalProperties: false
    default: {}
    properties:
      inputs:
        description: "Input-uncertainty file (distributions with sources): a bundled name or a YAML file."
        type: string
        minLength: 1
        maxLength: 4096
        pattern: "^[^\n\r\u0000]*(?!\n)$"
        x-allowed: "a file name or path (1-4096 characters, no line break)"
        default: sedan-2001
      seed:
        description: Seed of both designs (the same seed and config give byte-identical tables).
        type: integer
        minimum: 0
        maximum: 4294967295
        default: 20261216
      sensitivity:
        description: Sobol sensitivity at fixed impact conditions.
        type: object
        additionalProperties: false
        default: {}
        properties:
          n_base:
            description: >
              Saltelli base sample N, replicates x a power of 2 of at least 2 (at most 65536);
              the design has N (D + 2) collisions for D inputs. The README (Uncertainty and
              sensitivity) gives the interval widths the default study reaches.
            type: integer
            minimum: 2
            maximum: 65536
            default: 2048
          replicates:
            description: >
              Independently scrambled Sobol' designs the base sample is split into (N /
              replicates base points each, seeds seed + 1000 k). With 2 or more the indices are
              the replicates' mean with its Student-t interval (randomised quasi-Monte Carlo);
              with 1 they are SALib's on the one design with its bootstrap interval, which
              treats the rows as independent random draws. sensitivity.csv gives the bootstrap
              half-widths in both cases. For 25 inputs a replicate needs 256 base points or
              more (every nested size too): smaller Sobol' designs pair some input's A and B
              columns at correlations of 0.7-0.9 and bias its indices (README;
              tools/sobol_design_study.py).
            type: integer
            minimum: 1
            maximum: 64
            default: 1
          nested_n_base:
            description: >
              Smaller base sample sizes at which the indices are also given (column N of
              sensitivity.csv), from the first N (D + 2) collisions of the same design: the
              first N / replicates base points of every replicate, its design at that size with
              the same seed (no extra collision). Each replicates x a power of 2 of at least 2,
              below n_base; [] = n_base only.
            type: array
            maxItems: 16
            items: {type: integer, minimum: 2, maximum: 32768}
            default: [128, 256, 512, 1024]
          condition:
            description: Impact conditions (dotted scenario keys) of the sensitivity collisions.
            type: object
            maxProperties: 100
            default: {striking.speed_kmh: 48.0}
          bootstrap:
            description: Bootstrap resamples of the index intervals.
            type: integer
            minimum: 10
            maximum: 100000
            default: 200
          confidence_level:
            description: Level of the intervals (replicate and bootstrap) [-].
            type: number
            exclusiveMinimum: 0
            exclusiveMaximum: 1
            default: 0.95
      bands:
        description: Risk bands from parameter draws.
        type: object
        additionalProperties: false
        default: {}
        properties:
          n_draws:
            description: Latin-hypercube draws of the inputs, each fitted with eq. 27 on its own.
            type: integer
            minimum: 2
            maximum: 100000
            default: 48
          vehicles:
            description: >
              Vehicle pairs of each draw's grid of impact conditions: the striking car's class
              and mass and the struck car's class (parameter sets, `sidecrash params list`;
              null = the input file's parameter set, its mass). The default pairs reach from the
              bottom of the default study's fit interval (small car into small car at 30 km/h) to its
              highest (van into van at 60 km/h, about 300 kJ) and cross light and heavy cars both
              ways (mass ratios 0.29-3.18); the speeds go on to 64 km/h so that 90 % of the
              draws reach it (a band is drawn only where 90 % of the draws have data, and only
              inside the fit interval; a draw's fit takes the nearest collision below the
              interval as well).
            type: array
            minItems: 1
            maxItems: 100
            items:
              type: object
              additionalProperties: false
              properties:
                striking_class: {type: [string, "null"], minLength: 1, maxLength: 4096, pattern: "^[^\n\r\u0000]*(?!\n)$"}
                striking_mass_kg: {type: [number, "null"], minimum: 500, maximum: 5000}
                struck_class: {type: [string, "null"], minLength: 1, maxLength: 4096, pattern: "^[^\n\r\u0000]*(?!\n)$"}
            default:
              - {striking_class: small-car, striking_mass_kg: 1000.0, struck_class: small-car}
              - {striking_class: midsize-sedan, striking_mass_kg: 1500.0, struck_class: midsize-sedan}
              - {striking_class: suv, striking_mass_kg: 2500.0, struck_class: suv}
              - {striking_class: van-3500, striking_mass_kg: 3500.0, struck_class: van-3500}
              - {striking_class: small-car, striking_mass_kg: 1000.0, struck_class: van-3500}
              - {striking_class: van-3500, striking_mass_kg: 3500.0, struck_class: small-car}
          striking_speed_kmh:
            description: Striking speeds of each draw's grid of impact conditions [km/h].
            type: array
            minItems: 2
            maxItems: 1000
            items: {type: number, exclusiveMinimum: 0, maximum: 100}
            default: [30.0, 35.0, 40.0, 45.0, 52.5, 60.0, 64.0]
          struck_mass_kg:
            description: >
              Struck-car masses of each draw's grid of impact conditions [kg] (null = the
              struck set's own), crossed with the vehicle pairs and the speeds.
            type: array
            minItems: 1
            maxItems: 1000
            items: {type: [number, "null"], minimum: 500, maximum: 5000}
            default: [null]
      chunk_size:
        description: >
          Collisions per job of the uncertainty design (large: every job pays the start-up of
          Python and the compiled kernel, and the series tables are cached within a job). A
          multiple of D + 2 (27 for the default inputs) keeps each Saltelli base point in one
          job, where a row that changes only an occupant input reuses its base row's
          collision run.
        type: integer
        minimum: 1
        maximum: 100000
        default: 1620
  cluster:
    description: >
      Cost estimates behind the rules' requested wall time (runtime resource,
      workflow/rules/resources.smk), which a cluster executor passes on (profiles/slurm; Slurm
      kills a job past it). The results never depend on them.
    type: object
    additionalProperties: false
    default: {}
    properties:
      scenario_cpu_s:
        description: >
          CPU time of one collision at the default solver settings (300 RK4 steps) [s], from
          which every simulate_chunk job's wall time is requested (scaled by the base
          scenario's steps, times 2, plus 60 s for the start). Measured: 0.58 s on an idle
          core, 0.95 s with the machine's other core busy (README, Performance). At most 3600 s.
        type: number
        exclusiveMinimum: 0
        maximum: 3600
        default: 1.0
  output:
    description: >
      Where this config writes (sidecrash.paths.study_dirs): results/<name>/ for the results and
      reports/<name>/ for the figures and the report, so that configs never overwrite each
      other's files (the default study's figures in reports/study/figures/ are committed).
    type: object
    additionalProperties: false
    default: {}
    properties:
      name:
        description: >
          Folder name of this config's outputs (letters, digits, '.', '_', '-'; at most 64
          characters, no line break: a name that ends in one would match the pattern otherwise).
        type: string
        maxLength: 64
        pattern: "^[A-Za-z0-9][A-Za-z0-9._-]*(?!\\n)$"
        default: study
