# Parameter set "fmvss214-mdb": the FMVSS 214 / US NCAP side moving deformable barrier (MDB)
# striking the struck car of sedan-2001. Derived from sedan-2001 (key `base`): only the values
# below replace the base's; everything else, the struck car and the dummy included, is sedan-2001.
#
# STAND-IN: the barrier's published honeycomb face force-deflection corridor (the FMVSS 214
# barrier face specification) was not at hand offline, so the barrier keeps sedan-2001's fitted
# striking-car front zones, outline and CG as a clearly labelled stand-in for its face and body.
# Only its mass (published) and the absence of tyre forces are the barrier's own. The side-test
# comparison (sidecrash.sidetests) reports how much each compared quantity moves when this
# stand-in face is made half or twice as stiff, and flags the quantities it affects.
name: fmvss214-mdb
base: sedan-2001
description: FMVSS 214 / US NCAP side MDB (1368 kg, no tyre forces) with a STAND-IN face (sedan-2001's fitted striking front), into sedan-2001's struck car.
vehicles:
  striking:
    mass_kg: 1368.0
    yaw_inertia_kg_m2: 2366.0
    tyre: null
provenance:
  vehicles.striking.mass_kg: 'published: FMVSS 214 / US NCAP side MDB, 1368 kg (3015 lb) (widely published test procedure figure; docs/references.md, key FMVSS214)'
  vehicles.striking.yaw_inertia_kg_m2: 'estimated, STAND-IN: the barrier''s yaw inertia was not at hand; sedan-2001''s 2650 kg m^2 scaled by the mass ratio 1368/1532'
  vehicles.striking.tyre: 'model choice: no tyre forces; the barrier''s free-rolling wheels, crabbed along its direction of travel, carry no significant force during the 0.1 s impact'
