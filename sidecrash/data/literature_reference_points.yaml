# Literature reference points for the risk figures (the paper's Figs. 18-19).
#
# These are values that the paper CITES in its sect. 4 "Discussion" from two other works; they
# are NOT measurements and NOT crash tests. They are drawn as cited reference marks (their own
# marker and legend text) beside the study's scenarios and any configured crash tests.
# Read and validated by sidecrash.literature (load_reference_points, place_reference_points);
# schema: sidecrash/data/schemas/literature.schema.yaml.
#
# Schema of one entry of `points`:
#   id             unique identifier
#   reference      number of the work in the paper's reference list ([28] -> 28)
#   label          legend text; must say that the mark is not a measurement
#   what           what the cited work computed (free text)
#   paper_section  where the paper quotes it
#   quote          the paper's statement, verbatim (Prochowski2022, sect. 4)
#   mark           point (one E_SI) | interval (an E_SI range and a risk range, drawn as a box)
#   conversion     how the cited predicate becomes a side impact energy E_SI [kJ]:
#                    kinetic_energy  E_SI = 0.5 m v^2 with mass_kg [kg], speed_kmh [km/h]; the
#                                    paper's own value may be given as paper_E_SI_kJ (checked)
#                    delta_v_wdb     E_KB* = 0.5 m dv^2 for each delta_v_kmh [km/h], W_DB from
#                                    the study's own W_DB(E_KB*) least-squares fit
#                                    (sidecrash.analysis.delta_v.fit_wdb, as the paper's Table 6 does),
#                                    E_SI = E_KB* + W_DB (eq. 2); needs the study's simulations
#                  with `note`: why the conversion holds (free text)
#   risks          list of {quantity, ais_level, risk | risk_low + risk_high, panels}:
#                    quantity  torso | head | joint (joint = eq. 28, 1 - (1 - P_head)(1 - P_torso))
#                    risk      probability as a fraction 0..1 (or risk_low, risk_high: a range)
#                    panels    body regions of the figures whose AIS-level panel shows the mark
#                              (torso: Fig. 18, head: Fig. 19); default [quantity]

schema_version: 1
name: literature_reference_points
description: >-
  Injury risks that the paper cites from refs. [22] and [28] in its sect. 4 Discussion, for
  comparison with its energy-based risk curves; computations by other authors, not measurements.

points:
  - id: ref28_barrier_torso
    reference: 28
    label: "ref. [28], barrier impact (not a measurement)"
    what: >-
      Flail-space-model computation (occupant as a material point) of the torso AIS3+ and AIS4+
      risk versus the speed of a vehicle's side impact against a rigid concrete barrier.
    paper_section: "4 Discussion (also 1 Introduction)"
    quote: >-
      For a side impact speed of 36 km/h, the risk of AIS 3+ and AIS 4+ torso injury was
      determined as about 91% and 80%, respectively [28]. Assuming the vehicle mass as 1 500 kg,
      the side impact energy for such a speed is 75 kJ.
    mark: point
    conversion:
      method: kinetic_energy
      mass_kg: 1500.0
      speed_kmh: 36.0
      paper_E_SI_kJ: 75.0
      note: >-
        The paper: against a rigid undeformable barrier the side impact energy is approximately
        the vehicle's kinetic energy at impact; 0.5 x 1500 kg x (36 km/h)^2 = 75 kJ.
    risks:
      - {quantity: torso, ais_level: 3, risk: 0.91}
      - {quantity: torso, ais_level: 4, risk: 0.80}

  - id: ref22_delta_v_joint
    reference: 22
    label: "ref. [22], front-to-side, Delta-V 32-40 km/h, total AIS4+ (not a measurement)"
    what: >-
      Computed risk of an AIS4+ injury to the occupant of a car struck on its side, as a function
      of Delta-V; the total (joint) risk of head and torso.
    paper_section: "4 Discussion (also 1 Introduction, Fig. 2)"
    quote: >-
      For a front-to-side collision where Delta-V is 32–40 km/h, the total risk of an AIS 4+
      injury was estimated at 5–13%.
    mark: interval
    conversion:
      method: delta_v_wdb
      mass_kg: 1500.0
      delta_v_kmh: [32.0, 40.0]
      note: >-
        As the paper's Table 6: the vehicle B mass of 1500 kg, E_KB* for a change of speed of
        32 and 40 km/h, W_DB(t_END) for that E_KB* from the study's results (the paper: its
        Fig. 17), E_SI from eq. 2. The pairing of 5 % with 32 km/h and 13 % with 40 km/h is not
        stated, so the mark is a box over both ranges.
    risks:
      - {quantity: joint, ais_level: 4, risk_low: 0.05, risk_high: 0.13, panels: [torso, head]}
