# Calibration of the parameter set "sedan-2001" (rerun: `sidecrash calibrate`): the struck side
# as a structure (issue 20: load paths by height with a softening sill, load sharing, power-law
# unloading) fitted to the paper's targets and the standard side tests together (the trade-off
# between them: docs/calibration.md).
#
# The paper's Tables 1 (zone coefficients) and 2 (dummy parameters) are lost. As in its sect.
# 2.3, the measurable and computable parameters come from published data (the prior file),
# and the estimated ones (side-zone and front-zone characteristics, dummy-to-door stiffness)
# are fitted to the paper's statements about its own results. Sources of the targets:
# the paper's text (docs/references.md, key Prochowski2022), section named per target.
prior: sedan-2001-prior          # parameter set with the initial values (this folder)
output: sedan-2001               # name of the fitted set written to sidecrash/data/params/

# Probe collisions used by the targets: striking mass [kg] and speed [km/h] into the standing
# struck car, centre of the striking front on the middle of the struck side, 90 degrees.
probes:
  example: {striking_mass_kg: 1532.0, striking_speed_kmh: 48.0}     # the paper's Figs. 12-16
  intrusion_50: {striking_mass_kg: 1532.0, striking_speed_kmh: 50.0} # ref. [4]: 0.37 m at 50 km/h
  # The restitution's trend with the closing speed (sidecrash.calibration.RESTITUTION_PROBES):
  # the example's striking car at 30 and 60 km/h (Monson and Germane 1999: it falls with speed).
  restitution_30kmh: {striking_mass_kg: 1532.0, striking_speed_kmh: 30.0}
  restitution_60kmh: {striking_mass_kg: 1532.0, striking_speed_kmh: 60.0}

# Standard side tests used by the side-test targets: the barrier's parameter set with the
# candidate's struck car. NCAP: the MDB at 62 km/h crabbed 27 degrees into a struck car at the
# 1641 kg test mass of NHTSA test 7517 (a 2012 Camry, key rubble-camry), placed by the alignment
# rule (face's forward edge 940 mm ahead of mid-wheelbase: the face centre 0.19 m ahead of the
# struck outline's centre for sedan-2001's wheelbase; key TP214D-face, UNVERIFIED). IIHS: 1500 kg
# at 50 km/h, perpendicular, centred (the protocol's alignment was not at hand).
side_test_probes:
  ncap: {barrier: fmvss214-mdb, striking_speed_kmh: 62.0, crab_angle_deg: 27.0, struck_mass_kg: 1641.0, offset_m: 0.19}
  iihs: {barrier: iihs-side-mdb, striking_speed_kmh: 50.0}

# Zone shapes. Side zones: force per unit width f(c) = kappa c (1 + (c / c_p)^2) with kappa
# from the zone's family; front zones: linear f(c) = kappa_front * factor * c (the paper: the
# front is "approximately linear within the deformation range").
side_zones:
  B1: door          # front wing: sheet metal like a door skin
  B2: pillar        # A-pillar
  B3: door          # front door
  B4: pillar        # B-pillar
  B5: rear_door     # rear door
  B6: pillar        # C-pillar
  B7: door          # rear quarter panel
front_zone_factors:  # relative stiffness of the front strips (estimated: rails stiffest)
  A1: 0.8
  A2: 1.25
  A3: 1.0
  A4: 1.25
  A5: 0.8

# Structure parameters (fitted in stage 1), with physically motivated initial values and bounds.
structure_parameters:
  kappa_door_N_per_m2:
    initial: 107900
    bounds: [2.0e4, 2.0e6]
    log: true
    description: "door-panel force per unit width and unit crush depth at small crush"
  rear_door_ratio:
    initial: 3.41
    bounds: [0.5, 5.0]
    log: true
    description: "rear-door to front-door stiffness ratio"
  pillar_ratio:
    initial: 22.2
    bounds: [1.0, 40.0]
    log: true
    description: "pillar to front-door stiffness ratio (pillars are closed steel sections)"
  # Fixed, not fitted: the targets do not determine the progression of the side curves (two
  # trial fits ended at 1.98 m and at 0.89 m with nearly the same cost); 2 m makes the side
  # nearly linear over its crushable depth ((0.65/2)^2 = 11 % progression at the crush limit),
  # where the first fit ended.
  progression_depth_m:
    initial: 2.0
    bounds: [0.1, 2.0]
    log: true
    fixed: true
    description: "crush depth c_p at which the side characteristic has doubled its linear force"
  kappa_front_N_per_m2:
    initial: 1.708e+06
    bounds: [1.0e5, 2.0e7]
    log: true
    description: "front-strip force per unit width and unit crush depth (factor 1)"

  # The struck side's load paths (sidecrash.loadpaths) and its unloading (sidecrash.contact).
  # Fixed (not fitted): the sill's peak and its fall are the NCAP test's first spike and the
  # timing of the exchange after it (keys rubble-camry), which the fit's range residuals weigh
  # too weakly against the peak Delta-V and the paper's door works (free fits W1-W3 in
  # docs/calibration.md drift to a weak sill and lose the timing). Collapse: the first spike of
  # at least 20 g on the 1641 kg car, 322 kN over the 1.676 m face at the sill's engagement 0.8,
  # needs q >= 240 kN/m; 2.8e5 N/m. The sill misses a 49 CFR 581 car bumper (engagement 0), so
  # neither value touches the paper's car-to-car targets.
  sill_collapse_N_per_m:
    initial: 2.8e5
    bounds: [1.0e4, 6.0e5]
    log: true
    fixed: true
    description: "collapse load per unit width of the sill and floor load path"
  door_beam_collapse_N_per_m:
    initial: 25400
    bounds: [1.0e4, 6.0e5]
    log: true
    description: "collapse load per unit width of the door-beam load path"
  # Fixed: the crush at which a path collapses (its stiffness is collapse / yield crush); the
  # targets see the collapse load (the force level) far more than the short elastic rise. 20 mm:
  # the NCAP barrier's first spike comes at 6-7 ms (key rubble-camry), when the barrier, closing
  # at about 15 m/s and crushing its own bumper element, has pressed the sill by a few cm.
  path_yield_crush_m:
    initial: 0.02
    bounds: [0.005, 0.2]
    log: true
    fixed: true
    description: "crush at which a load path has collapsed (stiffness = collapse load / this)"
  # The paths' softening past their collapse (sidecrash.loadpaths; Kecman 1983): the door
  # beam's residual share is fitted, the sill's fixed at 0.5 (the NCAP half Delta-V at 19-25 ms:
  # 0.3 gives 27 ms, 0.5 gives 23 ms with the other values of this fit); the crush over which the load falls is fixed at the deflection of a hinge
  # rotating by about 10 degrees in the middle of the span, (span / 2) tan 10 deg: 0.05 m for the
  # sill under a door opening of about 0.6 m between floor cross members, 0.15 m for a door beam
  # spanning a door of about 0.9 m at about 20 degrees (estimates).
  sill_residual_fraction:
    initial: 0.5
    bounds: [0.02, 1.0]
    log: true
    fixed: true
    description: "share of the sill's collapse load kept once it has softened"
  sill_softening_crush_m:
    initial: 0.05
    bounds: [0.01, 0.3]
    log: true
    fixed: true
    description: "crush beyond its collapse over which the sill's load falls to its residual share"
  door_beam_residual_fraction:
    initial: 0.137
    bounds: [0.02, 1.0]
    log: true
    description: "share of the door beam's collapse load kept once it has softened"
  door_beam_softening_crush_m:
    initial: 0.15
    bounds: [0.01, 0.3]
    log: true
    fixed: true
    description: "crush beyond its collapse over which the door beam's load falls to its residual share"
  # Free within the range the beam-on-elastic-foundation estimate gives (0.4-0.7 m for a sill
  # of EI ~ 3e5 N m^2 on a foundation of 1e6-5e6 N/m^2, docs/model.md), widened to 0.2-1.5 m
  # (a door beam of EI ~ 1e5-1e6 N m^2 on a foundation of 2e5-1e6 N/m^2 gives 0.8-2.1 m).
  sharing_length_m:
    initial: 0.266
    bounds: [0.2, 1.5]
    log: true
    description: "1 / beta of the side as a beam on an elastic foundation (Hetenyi 1946)"
  side_recovery_ratio:
    initial: 0.571
    bounds: [0.05, 0.7]
    log: false
    description: "elastic recovery of the side per unit of small crush (eps0; saturates at side_elastic_limit_m)"
  # The largest elastic recovery e_max of a side zone (e = eps0 c / (1 + eps0 c / e_max)): a
  # structure's spring-back is bounded, so the energy it returns grows slower than the energy it
  # absorbs and the restitution falls with the closing speed (Monson and Germane 1999, key
  # MonsonGermane1999). Bounds: no side figures were found (field data, sect. 5); for sedan
  # fronts the elastic crush of Campbell's linear model, A / B = 79.4 kN/m / 1126 kN/m^2 = 70 mm
  # (the crush below the no-damage speed b0 = 8 km/h; keys Campbell1974, Rubble-crashref), and
  # the difference of the medians of dynamic (0.647 m) and residual (0.491 m) crush in the
  # frontal barrier test, about 0.16 m (two test sets, an order only), give the upper bound
  # 0.15 m; the lower 0.01 m is a few times the striking front's 4 mm.
  side_elastic_limit_m:
    initial: 0.03
    bounds: [0.01, 0.15]
    log: true
    description: "largest elastic recovery e_max of a side zone (saturating recovery law)"
  side_unloading_exponent:
    initial: 4.0
    bounds: [1.0, 1000.0]
    log: true
    description: "exponent n of the side's power-law unloading line"

# Occupant parameters (fitted in stage 2 on the fitted structure).
occupant_parameters:
  torso_door_stiffness_N_per_m:
    initial: 2.5e4
    bounds: [5.0e3, 5.0e5]
    log: true
    description: "stiffness of the door padding on the thorax (link thorax_padding; its Hunt-Crossley factor alpha is kept)"

# Targets. kind: value (expected +- tolerance) or range ([low, high]); weight: relative weight
# in the least-squares fit (0: reported but not fitted); required: must pass for `validate`.
targets:
  - name: E_SI_example_kJ
    description: "side impact energy of the example collision"
    source: "paper sect. 3, Fig. 15 text (E_SI = 72 kJ for 1532 kg at 48 km/h)"
    expected: 72.0
    tolerance: 3.6
    weight: 2.0
    required: true
    stage: structure
  # Not required: with E_SI = 72 kJ the struck car's kinetic-energy gain is fixed near 34 kJ by
  # momentum (common velocity 6.7 m/s at t_END), so W_DB is about 38-40 kJ; B3 = 18 kJ with
  # B3 = 1.15 B4 and B5 = 9.5 kJ would need W_DB >= 43 kJ (the paper's sect. 3
  # numbers disagree; docs/calibration.md). The fit keeps the ratios and E_SI and lets this absolute value give.
  - name: W_DB_B3_example_kJ
    description: "front-door (B3) deformation work in the example"
    source: "paper sect. 3, Fig. 16 text ('18 kJ ... front door')"
    expected: 18.0
    tolerance: 2.7
    weight: 0.5
    required: false
    stage: structure
  - name: W_DB_B5_example_kJ
    description: "rear-door (B5) deformation work in the example"
    source: "paper sect. 3, Fig. 16 text ('9.5 kJ ... rear door')"
    expected: 9.5
    tolerance: 1.9
    weight: 1.0
    required: true
    stage: structure
  - name: B3_over_B4_example
    description: "front-door work over B-pillar work in the example"
    source: "paper sect. 3 ('exceeds the work of deformation of pillar B (zone B4) by 15 %')"
    expected: 1.15
    tolerance: 0.12
    weight: 1.0
    required: true
    stage: structure
  # Not required: in this model the duration of compression and the intrusion are coupled
  # through the total crush (about 2/pi v0 t_END for near-linear zones); with E_SI and the
  # intrusion held, the fit reaches t_END = 0.047 s. A trial calibration with twice this weight
  # reached only 0.052 s while the intrusion at 50 km/h rose to 0.44 m, out of its tolerance
  # (docs/calibration.md). The minimum CG distance comes at the same time as t_END here, so the
  # paper's definition from Fig. 13a would not change the value.
  - name: t_END_example_s
    description: "end of the compression phase in the example"
    source: "paper sect. 2.3, Fig. 13b (t = 0.06 s is t_END)"
    expected: 0.06
    tolerance: 0.008
    weight: 1.0
    required: false
    stage: structure
  # Ref. [4] measured the depth of the side's penetration into the compartment, most likely
  # after the crash (a permanent deformation): compared with the residual crush of the zones
  # that line the compartment (B3-B5), not with the dynamic maximum over all zones.
  # Since the structure v3 (issue 20) the same struck car must also keep the NCAP barrier test's
  # residual crush within 127-275 mm (tests of this class, keys rubble-camry, crashvlm): the two
  # pull the side's recovery and stiffness in opposite directions (trade-off table in
  # docs/calibration.md); the fit holds this one (required) and lets the NCAP crush give.
  - name: intrusion_permanent_50kmh_m
    description: "permanent intrusion (crush left in the front door, B-pillar or rear door) at 50 km/h"
    source: "paper sect. 1, ref. [4] (average 0.37 m at 50 km/h)"
    expected: 0.37
    tolerance: 0.05
    weight: 1.5
    required: true
    stage: structure
  # Weights: a range target's residual is its miss relative to the range's end (a 10 % miss of
  # the half Delta-V is 0.1 x weight), a value target's its miss over the tolerance; the NCAP
  # ranges get 3 and the IIHS ranges 1 so that a 10 % relative miss weighs about as much as one
  # tolerance of a weight-0.3 value target (with 0.3 they were traded away for the B3 work, fit G
  # in docs/calibration.md).
  # NCAP side MDB kinematics of two 2012-2014 Camry tests (NHTSA 7517, 8560) as derived by a
  # third party from NHTSA's accelerometers (key rubble-camry).
  - name: ncap_first_peak_g
    description: "first peak of the struck car's lateral CG acceleration before 10 ms, NCAP MDB"
    source: "NHTSA tests 7517 / 8560: first CG spike 31.8 / 35.6 g at 6.1 / 7.4 ms (key rubble-camry); target: at least 20 g before 10 ms (issue 20)"
    range: [20.0, .inf]
    weight: 3.0
    required: false
    stage: structure
  - name: ncap_first_peak_cfc60_g
    description: "first peak of the struck car's lateral CG acceleration before 10 ms, filtered CFC 60 as the tests' figures are, NCAP MDB"
    source: "NHTSA tests 7517 / 8560: 31.8 / 35.6 g at 6.1 / 7.4 ms, CFC 60 (key rubble-camry); target: at least 20 g before 10 ms (issue 20). Reported, not fitted: the fitted target above is the unfiltered rate (docs/calibration.md)"
    range: [20.0, .inf]
    weight: 0.0
    required: false
    stage: structure
  - name: ncap_t_half_delta_v_ms
    description: "time at which the struck car reaches half its peak lateral Delta-V, NCAP MDB"
    source: "NHTSA tests 7517 / 8560: half of the final change by 21-22 ms (key rubble-camry); target 19-25 ms"
    range: [19.0, 25.0]
    weight: 3.0
    required: false
    stage: structure
  - name: ncap_v50_over_peak
    description: "struck car's lateral CG velocity at 50 ms over its peak, NCAP MDB"
    source: "NHTSA tests 7517 / 8560: 6.3-6.4 m/s at 50 ms of 6.60-6.79 m/s, 'the momentum exchange is essentially over' (key rubble-camry); target within 10 %"
    range: [0.9, 1.1]
    weight: 3.0
    required: false
    stage: structure
  - name: ncap_peak_delta_v_m_s
    description: "peak lateral Delta-V of the struck car's CG, NCAP MDB"
    source: "NHTSA test 7517: 6.60 m/s at 88 ms (key rubble-camry); target within 10 %"
    expected: 6.6
    tolerance: 0.66
    weight: 0.3
    required: false
    stage: structure
  - name: ncap_t_max_crush_accel_ms
    description: "time of maximum crush as the tests' figure was derived (sidecrash.sidetests.accelerometer_crush: CG accelerations integrated from the barrier's travel speed), NCAP MDB"
    source: "five NCAP MDB tests, 59.4-91.9 ms, derived by a third party from NHTSA's CG accelerometers (key crashvlm); the model's value by the same derivation; target 55-95 ms (issue 20)"
    range: [55.0, 95.0]
    weight: 0.0
    required: false
    stage: structure
  # The barrier's own accelerometer and the car's velocity at 50 ms (same two Camry tests,
  # key rubble-camry), reported beside the fitted targets (weight 0; variant M of
  # variants/sedan-2001.yaml fits them). On a rigid car the first CG spike above (31.8-35.6 g at
  # 6-7 ms) would be a contact force of 510-570 kN, 38-43 g on the barrier, whose accelerometer
  # peaks at 18-19 g at 27-35 ms: the spike is the floor's local response, and the two targets
  # pull a rigid-body model apart (docs/calibration.md, "What the barrier's accelerometer says").
  - name: ncap_barrier_peak_decel_cfc60_g
    description: "the barrier's largest longitudinal CG deceleration, filtered CFC 60, NCAP MDB"
    source: "NHTSA tests 7517 / 8560: MDB deceleration peak 18-19 g (key rubble-camry; the filter is not stated, CFC 60 taken)"
    range: [18.0, 19.0]
    weight: 0.0
    required: false
    stage: structure
  - name: ncap_t_barrier_peak_decel_cfc60_ms
    description: "time of the barrier's largest deceleration, NCAP MDB"
    source: "NHTSA tests 7517 / 8560: MDB deceleration peak at 27-35 ms (key rubble-camry)"
    range: [27.0, 35.0]
    weight: 0.0
    required: false
    stage: structure
  - name: ncap_barrier_delta_v_150ms_m_s
    description: "the barrier's axis Delta-V at 150 ms (its CG accelerometer integrated), NCAP MDB"
    source: "NHTSA tests 7517 / 8560: -8.56 / -8.15 m/s at 150 ms (key rubble-camry); a plastic pair without tyres loses 8.4 m/s"
    range: [-8.56, -8.15]
    weight: 0.0
    required: false
    stage: structure
  - name: ncap_v50_m_s
    description: "the struck car's lateral CG velocity at 50 ms, NCAP MDB"
    source: "NHTSA tests 7517 / 8560: 'CG +6.3-6.4 m/s: the momentum exchange is essentially over' (key rubble-camry)"
    range: [6.3, 6.4]
    weight: 0.0
    required: false
    stage: structure
  - name: ncap_static_crush_mm
    description: "largest residual crush of the compartment zones, NCAP MDB"
    source: "NHTSA test 7517: 247 mm at H-point and 275 mm at mid-door (key rubble-camry); FMVSS 214 sedans p10 127 mm (key rubble-camry); target 127-275 mm"
    range: [127.0, 275.0]
    weight: 3.0
    required: false
    stage: structure
  - name: iihs_b_pillar_to_seat_centreline_cm
    description: "residual B-pillar crush relative to the driver-seat centreline, IIHS test"
    source: "IIHS data tables, Honda Accord 2004-2013: -15.0 to -3.5 cm (key IIHS-tables); midsize cars 2004 to +1.0 cm; target within 10 cm of -15 to +1 cm"
    range: [-25.0, 11.0]
    weight: 1.0
    required: false
    stage: structure
  - name: iihs_delta_v_B_kmh
    description: "struck car's Delta-V, IIHS test"
    source: "SMASH analysis of 49 IIHS side tests, 18-31 km/h (key IIHS-SMASH)"
    range: [18.0, 31.0]
    weight: 1.0
    required: false
    stage: structure
  - name: iihs_max_crush_cm
    description: "largest residual crush of the compartment zones, IIHS test"
    source: "SMASH analysis of 49 IIHS side tests, maximum crush 27-46 cm (key IIHS-SMASH)"
    range: [27.0, 46.0]
    weight: 1.0
    required: false
    stage: structure
  - name: restitution_example
    description: "effective restitution of the example collision (normal relative velocity at the contact point, separation over approach)"
    source: "Howard et al. 1993, SAE 931842 (about 0.1 at medium and high speeds); Monson and Germane 1999, SAE 1999-01-0097 (falls with impact speed); vehicle collisions 0-0.3"
    range: [0.05, 0.25]
    weight: 1.0
    required: false
    stage: structure
  # The trend of the restitution with the closing speed (probes restitution_30kmh / _60kmh, the
  # example's striking car, dummy off, tyres on): each inside the car-to-car range, and falling.
  - name: restitution_30kmh
    description: "effective restitution at 30 km/h (the example's cars, normal relative velocity at the contact point)"
    source: "Howard et al. 1993, SAE 931842 (0.2-0.4 at low speed, about 0.1 at medium and high speeds); car-to-car range 0.05-0.25 (issue 20)"
    range: [0.05, 0.25]
    weight: 1.0
    required: false
    stage: structure
  - name: restitution_60kmh
    description: "effective restitution at 60 km/h (the example's cars, normal relative velocity at the contact point)"
    source: "Howard et al. 1993, SAE 931842 (about 0.1 at medium and high speeds); car-to-car range 0.05-0.25 (issue 20)"
    range: [0.05, 0.25]
    weight: 1.0
    required: false
    stage: structure
  - name: restitution_drop_30_60kmh
    description: "restitution at 30 km/h less restitution at 60 km/h (positive: falls with the closing speed)"
    source: "Monson and Germane 1999, SAE 1999-01-0097 ('restitution generally decreases as impact velocity increases'); Howard et al. 1993 (0.2-0.4 at low speed, 0.1 at medium and high); the size of the fall is not given, 0.01 asks for a visible fall"
    range: [0.01, .inf]
    weight: 3.0
    required: false
    stage: structure
  - name: W_DAB_share_example
    description: "deformation work of both bodies over the collision energy, example"
    source: "paper sect. 4, ref. [34] (30-36 % in sedan-to-sedan tests)"
    range: [0.30, 0.36]
    weight: 0.0
    required: false
    stage: structure
  - name: crossover_below_90kJ
    description: "E_KB* - W_DB at E_SI of about 60 kJ (positive means kinetic energy dominates)"
    source: "paper sect. 3 and 5 ('for E_SI < 90 kJ, E_KB* > W_DB')"
    range: [0.0, .inf]
    weight: 0.0
    required: false
    stage: check
  - name: crossover_above_90kJ
    description: "W_DB - E_KB* at E_SI of about 150 kJ (positive means deformation dominates)"
    source: "paper sect. 3 and 5 ('above 90 kJ ... deformation work dominates')"
    range: [0.0, .inf]
    weight: 0.0
    required: false
    stage: check
  - name: W_DA_share_spread
    description: "spread (max - min) of W_DA / E_SI over E_SI of about 60, 100 and 150 kJ"
    source: "paper sect. 3 ('almost constant share of the vehicle A body deformation work')"
    range: [0.0, 0.05]
    weight: 0.0
    required: false
    stage: check
  - name: P_torso_AIS3_75kJ
    description: "torso AIS3+ risk at E_SI = 75 kJ"
    source: "paper sect. 4 (33 % at 75 kJ)"
    expected: 0.33
    tolerance: 0.06
    weight: 1.0
    required: true
    stage: occupant
  - name: P_torso_AIS4_75kJ
    description: "torso AIS4+ risk at E_SI = 75 kJ"
    source: "paper sect. 4 (13 % at 75 kJ)"
    expected: 0.13
    tolerance: 0.05
    weight: 1.0
    required: true
    stage: occupant
  - name: torso_over_head_AIS3
    description: "smallest P_torso_AIS3 - P_head_AIS3 over E_SI of about 60, 100 and 150 kJ"
    source: "paper sect. 3 and 5 (torso risk much higher than head risk at every energy)"
    range: [0.0, .inf]
    weight: 0.0
    required: true
    stage: check
  - name: P_joint_AIS4_dv32_40
    description: "joint AIS4+ risk for a 1500 kg struck car with Delta-V 32 and 40 km/h (both)"
    source: "paper sect. 4, Table 6 (1-10 %; ref. [22]: 5-13 %)"
    range: [0.01, 0.13]
    weight: 0.0
    required: false
    stage: check
  # Plausibility targets of the occupant load path (reported, not fitted; required: they must
  # hold for `validate`). The NCAP scenario: the 1368 kg MDB at 62 km/h crabbed 27 degrees
  # (config/scenarios/fmvss214-mdb.yaml) into this struck car; a 2001-2012 mid-size sedan of
  # the FMVSS 214 ES-2re era stays within its limits.
  - name: HIC36_ncap
    description: "HIC36 of the ES-2re in the NCAP scenario"
    source: "FMVSS 214 ES-2re limit HIC36 <= 1000 (NOT confirmed from a 214 source: only the FMVSS 208 wording was read, 49 CFR 571.208)"
    range: [0.0, 1000.0]
    weight: 0.0
    required: true
    stage: check
  - name: rib_deflection_ncap_mm
    description: "rib deflection of the ES-2re in the NCAP scenario"
    source: "FMVSS 214 ES-2re limit 44 mm (secondary source quoting 49 CFR 571.214; docs/references.md, key FMVSS214)"
    range: [0.0, 44.0]
    weight: 0.0
    required: true
    stage: check
  - name: abdominal_force_ncap_N
    description: "abdominal force of the ES-2re in the NCAP scenario"
    source: "FMVSS 214 ES-2re limit 2.5 kN (secondary source quoting 49 CFR 571.214)"
    range: [0.0, 2500.0]
    weight: 0.0
    required: true
    stage: check
  - name: pubic_force_ncap_N
    description: "pubic symphysis force of the ES-2re in the NCAP scenario"
    source: "FMVSS 214 ES-2re limit 6 kN (secondary source quoting 49 CFR 571.214)"
    range: [0.0, 6000.0]
    weight: 0.0
    required: true
    stage: check
  - name: peak_a_T12_ncap_g
    description: "peak T12 (spine) acceleration in the NCAP scenario"
    source: "TTI(d) fleet averages 44-114 g of the SID dummy (Kahane 2007, DOT HS 810 748), widened to 30-150 g"
    range: [30.0, 150.0]
    weight: 0.0
    required: true
    stage: check
  - name: peak_door_force_thorax_ncap_N
    description: "peak force of the door padding on the ES-2re thorax in the NCAP scenario"
    source: "pendulum impacts of the thorax, the only force ranges read (docs/references.md): PMHS lower thorax 1.9-2.7 kN at 4.3 m/s (Haffner1996, abstract), ES-2re abdomen 2.2-2.7 kN at 4.0 m/s (CFR572-186), Hybrid III thorax 3.9-4.4 kN at 6.71 m/s (CFR572-134); no ES-2re rib-module force corridor was readable. The door meets the thorax faster than these pendulums, so this is a plausibility band, reported and not required"
    range: [1900.0, 4400.0]
    weight: 0.0
    required: false
    stage: check
  - name: peak_a_T12_example_g
    description: "peak T12 (spine) acceleration at E_SI = 75 kJ (example striking car)"
    source: "TTI(d) fleet averages 44-114 g of the SID dummy (Kahane 2007, DOT HS 810 748), widened to 30-150 g"
    range: [30.0, 150.0]
    weight: 0.0
    required: false
    stage: check
