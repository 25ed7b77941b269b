# IIHS side test (original protocol, used until 2020): the 1500 kg barrier at 50 km/h,
# perpendicular to the standing car's driver (left) side.
# Source: IIHS data tables (docs/references.md, key IIHS-tables). The barrier's
# face is a STAND-IN (parameter set iihs-side-mdb).
# ASSUMPTION: the protocol's alignment of the barrier on the car was not at hand; the face centre
# is put on the middle of the struck side (impact.offset_m = 0).
# Run: sidecrash simulate config/scenarios/iihs-side.yaml --out results/iihs-side
params: iihs-side-mdb         # barrier + sedan-2001 struck car
striking:
  speed_kmh: 50.0             # barrier speed [km/h]
struck:
  speed_kmh: 0.0              # the struck car stands
impact:
  side: left                  # driver side
  offset_m: 0.0               # assumption, see above [m]
  angle_deg: 90.0             # perpendicular [deg]
