# JSON Schema (2020-12) of a TMeasy tyre data set (sidecrash/data/tyres/<name>.yaml), read by
# sidecrash.tyre.load_tyre. Forces are ratios to the wheel load they apply at (_per_Fz). Kept in
# Python (sidecrash.tyre): sM < sS and FS <= FM at both loads and the load interpolation valid
# down to Fz = 0. A missing section is filled with an empty mapping (default) so that the
# message names its first missing value.
$schema: https://json-schema.org/draft/2020-12/schema
title: sidecrash TMeasy tyre
type: object
additionalProperties: false
properties:
  name: {description: "Name of the set (default the file stem).", type: string, minLength: 1}
  description: {description: "What tyre it is.", type: string}
  source: {description: "Provenance of the numbers.", type: string}
  mu_ref:
    description: Road friction the data are given for (Chrono's mu_0) [-]; provenance only.
    type: number
    exclusiveMinimum: 0
    default: 0.8
    x-allowed: a friction coefficient > 0
  longitudinal: {description: "Longitudinal (x) curve points.", $ref: "#/$defs/direction", default: {}}
  lateral: {description: "Lateral (y) curve points.", $ref: "#/$defs/direction", default: {}}
required: [longitudinal, lateral]
$defs:
  direction:
    type: object
    additionalProperties: false
    required: [Fz_nom, 2Fz_nom]
    properties:
      Fz_nom: {description: "Curve points at the nominal load.", $ref: "#/$defs/points", default: {}}
      2Fz_nom: {description: "Curve points at twice the nominal load.", $ref: "#/$defs/points", default: {}}
  points:
    type: object
    additionalProperties: false
    required: [dF0_per_Fz, FM_per_Fz, sM, FS_per_Fz, sS]
    properties:
      dF0_per_Fz: {description: "Initial slope dF0/Fz [1/unit slip].", $ref: "#/$defs/positive"}
      FM_per_Fz: {description: "Maximum force FM/Fz [-].", $ref: "#/$defs/positive"}
      sM: {description: "Slip at the maximum force [-].", $ref: "#/$defs/positive"}
      FS_per_Fz: {description: "Sliding force FS/Fz [-].", $ref: "#/$defs/positive"}
      sS: {description: "Slip from which the sliding force holds [-].", $ref: "#/$defs/positive"}
  positive:
    type: number
    exclusiveMinimum: 0
    x-allowed: a finite number > 0
