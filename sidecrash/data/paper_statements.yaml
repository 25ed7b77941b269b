# Numeric statements of the paper (Prochowski2022 in docs/references.md, sects. 2.3-4), and two of
# the side-impact field literature (group "Field data"), checked against the study by
# sidecrash.reporting.paper_vs_model. The model's values are computed from the results; this
# file holds only what the paper says, the tolerance used, and the one-line reason for a miss
# (with the section of docs/calibration.md that explains it). No model number is typed here.
docs: docs/calibration.md
statements:
  - id: kinetic_dominates_below_90kJ
    group: Fig. 17a
    statement: "For E_SI < 90 kJ, E_KB* > W_DB"
    source: paper sect. 3 (Fig. 17a) and sect. 5
    paper: "E_KB* > W_DB in every scenario with E_SI < 90 kJ"
    reason: >-
      Momentum fixes E_KB* at t_END (about half the impact energy for a standing struck car) and
      the paper's own zone works for its 72 kJ example already exceed the W_DB this leaves, so
      W_DB > E_KB* at 72 kJ: the two statements cannot hold together.
    anchor: why-the-misses-and-why-they-are-not-required
  - id: deformation_dominates_above_90kJ
    group: Fig. 17a
    statement: "Above 90 kJ the deformation work of car B dominates"
    source: paper sect. 3 and 5
    paper: "W_DB > E_KB* in every scenario with E_SI > 90 kJ"
    reason: >-
      The crossover lies below 90 kJ in this model (see the row above); above it W_DB dominates
      only where the struck side is crushed deeper than in the paper's example.
    anchor: why-the-misses-and-why-they-are-not-required
  - id: kinetic_share_falls
    group: Fig. 17a
    statement: "The bigger E_SI, the lower the share of E_KB*"
    source: paper sect. 3 (Fig. 17a)
    paper: "E_KB*/E_SI falls with E_SI (least-squares slope below -1 % per 100 kJ)"
    reason: >-
      The share of E_KB* is set by the mass ratio of the cars (momentum) more than by the
      energy: heavy striking cars give a large E_SI and a large E_KB* share at once, heavy struck
      cars a large E_SI and a small share. With one car held (the slopes after the pooled one)
      the share rises with E_SI; the pooled fall of the struck-mass reading comes from its struck
      masses (docs/classes.md).
    anchor: why-the-misses-and-why-they-are-not-required
  - id: deformation_share_grows
    group: Fig. 17a
    statement: "The share of W_DB grows with E_SI"
    source: paper sect. 3 (Fig. 17a)
    paper: "W_DB/E_SI grows with E_SI (least-squares slope above +1 % per 100 kJ)"
    reason: >-
      W_DB/E_SI = 1 - E_KB*/E_SI: it follows the mass ratio of the cars, as the row above.
    anchor: why-the-misses-and-why-they-are-not-required
  - id: kinetic_share_30_40_high_energy
    group: Fig. 17a
    statement: "For high E_SI, E_KB* makes only 30-40 % of the impact energy"
    source: paper sect. 3
    paper: "E_KB*/E_SI within 30-40 % in the highest-energy quarter of the scenarios"
    range: [30.0, 40.0]
    reason: >-
      With a standing struck car momentum bounds the energy left as motion at t_END by
      m_A/(m_A + m_B) of the impact energy: the share falls toward 30-40 % only where the struck
      car is heavy (light struck cars keep E_KB* near half of E_SI at every energy).
    anchor: why-the-misses-and-why-they-are-not-required
  - id: wda_share_constant
    group: Fig. 17a
    statement: "Almost constant share of the car A deformation work W_DA"
    source: paper sect. 3 (Fig. 17a)
    paper: "spread (max - min) of W_DA/E_SI at most 5 percentage points"
    max_spread_percent: 5.0
    reason: >-
      At one striking mass the share is almost constant (validation target W_DA_share_spread);
      across the grid it changes with the mass ratio of the cars (the colours of Fig. 17a).
    anchor: validation
  - id: front_smaller_than_side
    group: Fig. 17a
    statement: "The front of car A deforms less than the side of car B"
    source: paper sect. 3
    paper: "W_DA < W_DB in every scenario"
    reason: >-
      The fitted front stiffness (linear, as the paper says) is below the side's at large crush
      in some scenarios.
    anchor: method
  - id: fit_interval
    group: Table 4
    statement: "Eq. 27 approximated for E_SI from 30 to 350 kJ"
    source: paper sect. 3
    paper: "scenarios with E_SI over 30-350 kJ"
    range: [30.0, 350.0]
    reason: >-
      E_SI = E_KB* + W_DB at t_END is at most E_imp (m_B / M) (1 + m_A / M) of the impact energy
      E_imp = 0.5 m_A v_A^2 for a standing struck car (M = m_A + m_B; all of the loss in the
      struck side), about half of it for equal cars with the front's share: a grid of 30-350 kJ
      of impact energy spans less, and even the paper's top case, a 3500 kg delivery van at
      60 km/h (486 kJ) into a 3500 kg van, gives at most the rigid-front bound in the model
      column; the van's deformable front takes its share of the loss (W_DA), so the top collision
      stays below it. Only a stiffer van front than the equal-crush rule would raise it (a
      sensitivity in docs/classes.md, not adopted: no per-class stiffness factor was found). The
      curves are drawn and used only over the span of the data.
    anchor: why-the-misses-and-why-they-are-not-required
  - id: risk_grows_with_energy
    group: Table 4
    statement: "Injury risk grows with the side impact energy"
    source: paper sect. 3 (Figs. 18-19, Table 4)
    paper: "b > 0 for every fitted curve"
    reason: >-
      A curve with b <= 0 means the dummy loads of that region do not grow with E_SI in the
      grid, e.g. the head never reaching the window frame.
    anchor: sensitivity
  - id: higher_ais_lower_risk
    group: Table 4
    statement: "A higher AIS level has a lower risk at the same energy"
    source: paper Figs. 18-19 (curves per AIS level)
    paper: "AIS n+1 curve below the AIS n curve over the data span, per region"
    reason: >-
      The per-scenario risks of the ES-2re curves are ordered by AIS level; fitted curves can
      cross where a level has almost no risk.
    anchor: method
  - id: torso_above_head
    group: Table 4
    statement: "Torso risk much higher than head risk at the same energy"
    source: paper sect. 3 and 5
    paper: "fitted torso AIS3+ above head AIS3+ over the whole data span"
    reason: >-
      The head clearance dominates HIC36: with less clearance the window frame reaches the head.
    anchor: sensitivity
  - id: torso_ais3_75kJ
    group: Sect. 4
    statement: "Torso AIS3+ risk 33 % at E_SI = 75 kJ"
    source: paper sect. 4
    paper: "33 % (tolerance +-6 percentage points, as the calibration target)"
    curve: [torso, 3]
    energy_kJ: 75.0
    expected_percent: 33.0
    tolerance_percent: 6.0
    reason: >-
      The study's fitted curve is not the calibration's direct simulation at 75 kJ: the grid
      mixes striking masses, so the curve averages over mass ratios.
    anchor: validation
  - id: torso_ais4_75kJ
    group: Sect. 4
    statement: "Torso AIS4+ risk 13 % at E_SI = 75 kJ"
    source: paper sect. 4
    paper: "13 % (tolerance +-5 percentage points, as the calibration target)"
    curve: [torso, 4]
    energy_kJ: 75.0
    expected_percent: 13.0
    tolerance_percent: 5.0
    reason: >-
      As the row above: the fitted curve averages over the striking masses of the grid.
    anchor: validation
  - id: table6_joint_ais4
    group: Table 6
    statement: "Joint AIS4+ risk 1-10 % for Delta-V 32-40 km/h (ref. [22]: 5-13 %)"
    source: paper sect. 4, Table 6
    paper: "P_joint_AIS4 within 1-10 % (ref. [22]: 5-13 %) at every Delta-V of the table"
    range: [1.0, 10.0]
    reason: >-
      A 1500 kg struck car gaining 40 km/h already has E_KB* = 92.6 kJ, above the 75 kJ at which
      the paper itself gives 13 % torso AIS4+, so 1-10 % cannot hold; and a Delta-V beyond the
      model data gives no value at all.
    anchor: why-the-misses-and-why-they-are-not-required
  - id: risk_grows_with_struck_delta_v
    group: Field data
    statement: "Struck-car occupant injury risk rises with the struck car's Delta-V"
    source: >-
      Evans 1994 (Accid. Anal. Prev. 26(5), 609-616: the mass effect acts through Delta-V, NASS
      risk-versus-Delta-V curves; key Evans1994)
    paper: "Spearman rank correlation of the struck car's Delta-V with torso AIS3+ positive over the study and within every struck class"
    column: P_torso_AIS3
    reason: >-
      A struck class whose door does not reach the thorax at low Delta-V carries its torso risk on
      the seat's inertial load alone.
    anchor: the-occupant-load-path-what-moves-the-torso-risk-measured-on-the-structure-default
  - id: risk_falls_with_struck_mass
    group: Field data
    statement: "Occupants of lighter struck vehicles are more likely to be seriously injured"
    source: >-
      Farmer, Braver and Mitter 1996 (IIHS, NASS-CDS; key Farmer1996); SAE 791010 (1979: risk rises
      with the mass ratio in favour of the striker); field studies compare vehicle types, not one
      car at several masses
    paper: "Spearman rank correlation of the struck class's mass with torso AIS3+ negative for every striker and speed of the class grid"
    column: P_torso_AIS3
    reason: >-
      Within one structure a heavier struck car is crushed deeper at the same striking speed
      (docs/calibration.md, mass dependence at 48 km/h); the field's direction comes from the
      taller, stiffer light-truck classes.
    anchor: the-occupant-load-path-what-moves-the-torso-risk-measured-on-the-structure-default
# One-line reasons for the validation targets of the calibration spec that can miss (the
# table docs/calibration.md explains them at length).
validation_reasons:
  W_DB_B3_example_kJ: >-
    The paper's zone works (B3 18 kJ, B4 = B3/1.15, B5 9.5 kJ) add up to more than its own W_DB
    at 72 kJ; the fit keeps E_SI, B3/B4 and B5 and lets B3's absolute value give.
  t_END_example_s: >-
    Compression time and intrusion are coupled; a later t_END pushed the 50 km/h intrusion out of
    its tolerance.
  W_DAB_share_example: >-
    Momentum bounds the energy left as motion at t_END; the 30-36 % of ref. [34] is for the whole
    collision of crash tests, with rebound.
  crossover_below_90kJ: >-
    E_KB* < W_DB already at 72 kJ (momentum and the paper's own zone works), so this statement
    cannot hold together with the others.
  crossover_above_90kJ: >-
    Follows the crossover below 90 kJ.
  W_DA_share_spread: >-
    The front and side are in series; the front's share moves with the side's stiffness.
  P_joint_AIS4_dv32_40: >-
    The torso AIS4+ risk rises with rib deflection faster than the paper's curves suggest.
  ncap_first_peak_cfc60_g: >-
    Filtered CFC 60 as the tests' figures, the sill's spike stays under 20 g (the fitted target
    is the unfiltered rate, which passes); fits that pass it give up the peak Delta-V or the
    restitution range (docs/calibration.md, section "The struck side as a structure").
  ncap_t_max_crush_accel_ms: >-
    Derived as the tests' figure was (CG accelerations from the crabbed barrier's travel speed),
    the model's pulse ends too early: its spring-back is over within about 10 ms of its peak,
    while the tests' barriers push on (docs/calibration.md, section "The struck side as a
    structure").
  iihs_b_pillar_to_seat_centreline_cm: >-
    A pillar about 20 times as stiff as the door keeps the paper's B3/B4 = 1.15; fits weighted for
    the B-pillar reach the window's edge at best and lose the required B5 work or the NCAP peak
    Delta-V (docs/calibration.md, section "The struck side as a structure").
  restitution_drop_30_60kmh: >-
    The restitution falls with speed, but by less than the spec's margin; a recovering striking
    front doubles the fall but takes the restitution at 30 km/h over 0.25 (docs/calibration.md,
    section "The struck side as a structure").
  ncap_barrier_peak_decel_cfc60_g: >-
    The rigid car meets its first CG spike (the floor's local response in the tests) with a
    front-loaded force, so its barrier peaks early and high (docs/calibration.md, section "What
    the barrier's accelerometer says").
  ncap_t_barrier_peak_decel_cfc60_ms: >-
    The barrier's peak comes with the car's first spike, at first contact (docs/calibration.md,
    section "What the barrier's accelerometer says").
  ncap_barrier_delta_v_150ms_m_s: >-
    The model's pair rebounds where the tests' is nearly plastic, so the barrier loses more than
    a plastic pair would (docs/calibration.md, section "What the barrier's accelerometer says").
  ncap_v50_m_s: >-
    The rebound carries the car past the common velocity by 50 ms (docs/calibration.md, section
    "What the barrier's accelerometer says").
  default: >-
    See docs/calibration.md.
# How a validation target is computed, where it could be read as one of the paper's tables: the
# report adds the note to the target's statement, so that the front page and the tables agree.
validation_notes:
  P_joint_AIS4_dv32_40: >-
    simulated directly by the calibration: a 1500 kg struck car brought to Delta-V 32 and 40 km/h;
    not the Table 6 row, which reaches E_SI through the study's W_DB(E_KB*) fit and has no value
    where that fit has no data
