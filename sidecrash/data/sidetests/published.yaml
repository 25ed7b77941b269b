# Published side-test and field figures beside which sidecrash.sidetests puts the model.
# Every value as its source gives it; none is measured here. Sources (keys of docs/references.md):
# FMVSS214, crashvlm, IIHS-SMASH, IIHS-tables, NASS-side, Chudnovsky2016; each figure names its own.
tests:
  fmvss214-mdb:
    description: US NCAP / FMVSS 214 side MDB tests (1368 kg barrier, 62 km/h, crabbed 27 degrees)
    quantities:
      t_max_crush_accel_ms:
        low: 59.4
        high: 91.9
        source: "NHTSA NCAP side MDB tests 15006, 14049, 10972, 8980, 9995 (Honda Accord Hybrid, Honda Civic, Mazda3, Cadillac ATS, Audi A4), time of maximum crush derived by a third party from NHTSA's CG accelerometers: GitHub Faheem8585/crashvlm, reports/physics/kinematics.csv, commit 8dc3c29fb4cae30c24f5c34bba8bf57334f8fcd9 (no licence stated; a cited cross-check); derivation in src/crashvlm/data/sensors.py (side_mdb)"
        note: "derived from the barrier's axis and the car's lateral CG accelerations, integrated from the barrier's recorded (travel) speed: the crabbed barrier's axis carries v0 cos 27 deg of it, so the figure is the time at which the CGs open at v0 (1 - cos 27 deg) = 1.87 m/s (tests 15006 8980 10972: zero of the derived closing speed) or open fastest (tests 14049 9995: its minimum), not the time of the largest crush; the model's value is derived the same way"
      dynamic_crush_accel_mm:
        low: 487.8
        high: 554.0
        source: "same five NCAP MDB tests, dynamic crush integrated by the same third party from the barrier's and the car's CG accelerometers (crashvlm kinematics.csv and sensors.py)"
        note: "the derived closing speed integrated to that time: the barrier's face and the car's side together, plus 1.87 m/s times that time (the travel speed taken for the axis speed); the model's value is derived the same way"
      static_crush_mm:
        low: 144.0
        high: 221.0
        source: "same five NCAP MDB tests, static crush from NHTSA's API (as listed in crashvlm kinematics.csv)"
        note: "the car's permanent crush: compared with the model's permanent crush of the compartment zones (B3-B5)"
      residual_crush_B4_mm:
        low: 225.0
        high: 258.0
        source: "NHTSA NCAP side MDB tests 7517 (2012 Toyota Camry) and 8560 (2014.5 Camry), static crush at level 3 (mid-door) 1200-1500 mm behind the impact line: 7517 239 / 241 / 238 mm, 8560 248 / 258 / 225 mm; 7517 keeps at least 200 mm at hip and mid-door levels from 150 to 1950 mm behind the line (reports p. 22-29), as read by a third party: GitHub Glavin001/rubble, engine/docs/crash-reference/camry-side-comparison.md, sections 3 and 4 (key rubble-camry)"
        note: "the stations of the model's B-pillar zone B4, 1.32-1.52 m behind the face's forward edge (the impact line); the tests' crush is nearly uniform across the face, with no dip at the pillar"
      face_crush_mm:
        low: 152.0
        high: 179.0
        source: "NHTSA NCAP side MDB tests 7517 and 8560: 'MDB honeycomb crushed 152-179 mm at the bumper, 55-105 mm above' (reports p. 22-29 / 25-27, as read by a third party: GitHub Glavin001/rubble, engine/docs/crash-reference/camry-side-comparison.md, section 3; key rubble-camry)"
        note: "the barrier face's deepest crush, at its bumper element; the model's face is planar (its layers combined), so its largest zone crush is compared"
      first_peak_cfc60_g:
        low: 31.8
        high: 35.6
        source: "NHTSA NCAP side MDB tests 7517 (2012 Toyota Camry) and 8560 (2014.5 Camry), struck car's CG as derived by a third party from NHTSA's accelerometers, filtered CFC 60: GitHub Glavin001/rubble, engine/docs/crash-reference/camry-side-comparison.md (docs/references.md, key rubble-camry)"
        note: "first CG spike 31.8 / 35.6 g at 6.1 / 7.4 ms, when the barrier's bumper meets the sill and floor (CFC 60, as the source's sensor numbers); the model's rate is filtered the same way; issue 20 asks at least 20 g before 10 ms"
      t_first_peak_cfc60_ms:
        low: 6.1
        high: 7.4
        source: "NHTSA tests 7517 and 8560 (key rubble-camry)"
      t_half_delta_v_ms:
        low: 21.0
        high: 22.0
        source: "NHTSA tests 7517 and 8560: 'half its final change by 21-22 ms' (key rubble-camry)"
        note: "issue 20 accepts 19-25 ms"
      v50_over_peak:
        low: 0.928
        high: 0.970
        source: "NHTSA tests 7517 and 8560: 6.3-6.4 m/s at 50 ms of a peak of 6.60-6.79 m/s (key rubble-camry)"
        note: "computed: 6.3 / 6.79 to 6.4 / 6.60; issue 20 accepts within 10 % of the peak"
      peak_delta_v_m_s:
        low: 6.60
        high: 6.79
        source: "NHTSA tests 7517 (6.60 m/s at 88 ms) and 8560 (6.79 m/s at 110 ms) (key rubble-camry)"
      t_separation_ms:
        low: 150.0
        high: .inf
        source: "NHTSA tests 7517 and 8560: 'the closing speed along the MDB axis is still +0.6 m/s at 150 ms: no separation' (key rubble-camry)"
        note: "no separation within the 150 ms recorded"
      v50_m_s:
        low: 6.3
        high: 6.4
        source: "NHTSA tests 7517 and 8560: '50 | CG +6.3-6.4 m/s: the momentum exchange is essentially over' (key rubble-camry)"
        note: "the struck car's lateral CG velocity at 50 ms itself (v50_over_peak is its ratio to the peak)"
      barrier_delta_v_150ms_m_s:
        low: -8.56
        high: -8.15
        source: "NHTSA tests 7517 and 8560: MDB Delta-V -8.56 / -8.15 m/s at 150 ms, from the MDB's CG accelerometer as read by a third party (key rubble-camry, camry-side-comparison.md sections 3 and 5)"
        note: "the barrier's axis speed lost by 150 ms; a perfectly plastic pair with no tyre forces would lose v0 cos 27 deg m_car / (m_car + m_MDB) = 8.4 m/s (with 62.3 km/h, 1641 kg and 1362 kg), so the tests are close to plastic; a rebound makes the barrier lose more"
      barrier_peak_decel_cfc60_g:
        low: 18.0
        high: 19.0
        source: "NHTSA tests 7517 and 8560: MDB deceleration peak 18-19 g (key rubble-camry, camry-side-comparison.md sections 3 and 5)"
        note: "the filter is not stated beside this figure (the source's sensor numbers are CFC 60); the model's channel is filtered CFC 60. On a rigid car the tests' first CG spike of 31.8-35.6 g at 6-7 ms would be a force of 510-570 kN, 38-43 g on the barrier: the car's spike is the floor's local response at its accelerometer, not the car's rigid-body acceleration"
      t_barrier_peak_decel_cfc60_ms:
        low: 27.0
        high: 35.0
        source: "NHTSA tests 7517 and 8560: MDB deceleration peak at 27-35 ms (key rubble-camry)"
      yaw_100ms_deg:
        low: 5.6
        high: 10.4
        source: "NHTSA tests 7517 and 8560: struck car's yaw 'about 8 deg by 100 ms' (nose toward the barrier), accelerometer-derived by a third party, +-30 % (key rubble-camry, camry-side-comparison.md section 3)"
        note: "the range is 8 deg +- 30 %, the uncertainty the source gives"
      yaw_150ms_deg:
        low: 9.8
        high: 19.5
        source: "NHTSA tests 7517 and 8560: struck car's yaw '14-15 deg by 150 ms' (nose toward the barrier), +-30 % (key rubble-camry)"
        note: "the range is 14 deg - 30 % to 15 deg + 30 %"
  iihs-side:
    description: IIHS side tests (original protocol, 1500 kg barrier at 50 km/h)
    quantities:
      delta_v_B_kmh:
        low: 18.0
        high: 31.0
        mean: 24.0
        source: "IIHS study, SMASH analysis of 49 IIHS side tests (biomechanics abstract database entry wbldb.lievers.net/01377.html)"
        note: "struck car's Delta-V"
      max_crush_cm:
        low: 27.0
        high: 46.0
        source: "IIHS study, SMASH analysis of 49 IIHS side tests (wbldb.lievers.net/01377.html)"
        note: "the car's maximum crush (from measured crush profiles): compared with the model's permanent crush of the compartment zones (B3-B5)"
      b_pillar_to_seat_centreline_cm:
        low: -15.0
        high: 1.0
        source: "IIHS data tables, midsize moderately priced cars, side: Honda Accord 4-door 2004-2013 -15.0 to -3.5 cm, midsize cars of 2004 up to +1.0 cm (Mazda 6 without side airbags)"
        note: "driver-side B-pillar crush relative to the driver-seat centreline (negative: short of it); the 2004 Accord is the generation after the model's 2001 car; issue 20 accepts within 10 cm of this range"
field:
  nass_cds_mais4:
    description: "risk of MAIS 4+ or fatal injury at a side Delta-V of 56 km/h (35 mph) and above"
    delta_v_min_kmh: 56.0
    groups:
      belted near side: {mean: 0.518, sd: 0.148}
      unbelted near side: {mean: 0.754, sd: 0.410}
      belted far side: {mean: 0.309, sd: 0.082}
    source: "NASS-CDS 1993-2007, model year 1994+ (wbldb.lievers.net/10163903.html)"
  iihs_severity:
    description: "Delta-V range of the IIHS side test; in NASS 1998-2003, 30-55 % of real front-to-side crashes with seriously injured near-side occupants were less severe than the IIHS test"
    delta_v_kmh: [18.0, 31.0]
    source: "IIHS study (wbldb.lievers.net/01377.html)"
  side_impacts_below_15mph:
    description: "about 92 % of side impacts in model-year 2008-13 cars had a Delta-V under 15 mph (24.1 km/h)"
    delta_v_kmh: 24.14
    source: "Chudnovsky et al., SAE 2016-01-1530"
