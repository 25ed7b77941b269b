# US NCAP / FMVSS 214 side MDB test: the 1368 kg moving deformable barrier at 62 km/h (38.5 mph),
# wheels crabbed 27 degrees, into the standing car's driver (left) side; ES-2re in the driver seat.
# Source: the widely published test procedure figures (docs/references.md, key FMVSS214). The barrier's face is a STAND-IN (parameter set fmvss214-mdb).
# ASSUMPTION: the regulation's alignment of the barrier face on the car was not at hand; the face
# centre is put on the middle of the struck side (impact.offset_m = 0).
# Run: sidecrash simulate config/scenarios/fmvss214-mdb.yaml --out results/fmvss214-mdb
params: fmvss214-mdb          # barrier + sedan-2001 struck car
striking:
  speed_kmh: 62.0             # barrier speed along its direction of travel [km/h]
  crab_angle_deg: 27.0        # direction of travel 27 degrees from the barrier's axis, toward the car's rear [deg]
struck:
  speed_kmh: 0.0              # the struck car stands
impact:
  side: left                  # driver side
  offset_m: 0.0               # assumption, see above [m]
  angle_deg: 90.0             # barrier axis perpendicular to the car [deg]
