# JSON Schema (2020-12) of a crush profile mapping (config experiments.tests[k].options.crush,
# command line --crush-mm/--crush-width-m), read by sidecrash.crashtest.crush.profile_from_spec
# (keys with a null value are left out first). The depths themselves (finite, >= 0, at least
# two) are checked by sidecrash.crashtest.crush.CrushProfile.
$schema: https://json-schema.org/draft/2020-12/schema
title: sidecrash crush profile
type: object
additionalProperties: false
properties:
  crush_mm: {description: "Crush depths C1..Cn [mm], C1 foremost.", type: array, x-allowed: "a list of depths C1..Cn [mm], C1 foremost"}
  crush_m: {description: "Crush depths C1..Cn [m], C1 foremost.", type: array, x-allowed: "a list of depths C1..Cn [m], C1 foremost"}
  width_m: {description: "Width of the profile along the car [m]."}
  centre_u_m: {description: "Centre of the profile along the car, u forward [m] (default 0)."}
  source: {description: "Provenance of the depths."}
allOf:
  - x-allowed: exactly one of crush_mm [mm] or crush_m [m] (a list of depths, C1 foremost), and width_m [m]
    oneOf:
      - {required: [crush_mm, width_m], not: {required: [crush_m]}}
      - {required: [crush_m, width_m], not: {required: [crush_mm]}}
