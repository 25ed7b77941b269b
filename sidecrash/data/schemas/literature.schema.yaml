# JSON Schema (2020-12) of a literature reference-point file
# (sidecrash/data/literature_reference_points.yaml), read by
# sidecrash.literature.load_reference_points. Kept in Python: a label citing its own reference,
# the paper's E_SI reproduced by the conversion, risk_high >= risk_low, a point mark only for one
# energy and one risk, unique ids. Here: the panels matching the quantity and the AIS level.
$schema: https://json-schema.org/draft/2020-12/schema
title: sidecrash literature reference points
type: object
additionalProperties: false
required: [schema_version, name, description, points]
properties:
  schema_version: {description: "Version of this layout.", const: 1}
  name: {description: "Name of the set.", $ref: "#/$defs/text"}
  description: {description: "What the set is.", $ref: "#/$defs/text"}
  points:
    description: The cited reference points.
    type: array
    items: {$ref: "#/$defs/point"}
    x-allowed: a list of reference points
$defs:
  text:
    type: string
    pattern: "\\S"
    x-allowed: a non-empty text
  point:
    type: object
    additionalProperties: false
    required: [id, reference, label, what, paper_section, quote, mark, conversion, risks]
    properties:
      id: {description: "Unique identifier.", $ref: "#/$defs/text"}
      reference:
        description: Number of the work in the paper's reference list ([28] -> 28).
        type: integer
        minimum: 1
        x-allowed: the number of the work in the paper's reference list (an integer >= 1)
      label: {description: "Legend text; cites [reference] and says 'not a measurement'.", $ref: "#/$defs/text"}
      what: {description: "What the cited work computed.", $ref: "#/$defs/text"}
      paper_section: {description: "Where the paper quotes it.", $ref: "#/$defs/text"}
      quote: {description: "The paper's statement, verbatim.", $ref: "#/$defs/text"}
      mark:
        description: point (one E_SI) or interval (an E_SI range and a risk range, drawn as a box).
        enum: [point, interval]
      conversion: {$ref: "#/$defs/conversion"}
      risks:
        description: The cited risks.
        type: array
        minItems: 1
        items: {$ref: "#/$defs/risk"}
        x-allowed: a non-empty list of cited risks
  conversion:
    description: How the cited predicate becomes a side impact energy E_SI [kJ].
    type: object
    required: [method]
    properties:
      method:
        description: kinetic_energy (E_SI = 0.5 m v^2) or delta_v_wdb (E_KB* from delta-v plus the study's W_DB fit).
        enum: [kinetic_energy, delta_v_wdb]
    allOf:
      - if: {properties: {method: {const: kinetic_energy}}, required: [method]}
        then:
          additionalProperties: false
          required: [method, mass_kg, speed_kmh]
          properties:
            method: true
            mass_kg: {description: "Vehicle mass [kg].", $ref: "#/$defs/positive"}
            speed_kmh: {description: "Impact speed [km/h].", $ref: "#/$defs/positive"}
            paper_E_SI_kJ: {description: "The paper's own E_SI [kJ] (checked).", $ref: "#/$defs/positive"}
            note: {description: "Why the conversion holds.", $ref: "#/$defs/text"}
      - if: {properties: {method: {const: delta_v_wdb}}, required: [method]}
        then:
          additionalProperties: false
          required: [method, mass_kg, delta_v_kmh]
          properties:
            method: true
            mass_kg: {description: "Struck-car mass [kg].", $ref: "#/$defs/positive"}
            delta_v_kmh:
              description: One or two speed changes [km/h].
              type: array
              minItems: 1
              maxItems: 2
              items: {$ref: "#/$defs/positive"}
              x-allowed: a list of one or two speed changes [km/h]
            note: {description: "Why the conversion holds.", $ref: "#/$defs/text"}
  risk:
    type: object
    additionalProperties: false
    required: [quantity, ais_level]
    properties:
      quantity:
        description: torso, head or joint (eq. 28).
        enum: [head, torso, joint]
      ais_level: {description: "AIS level (risk of AIS n+).", type: integer, minimum: 1, maximum: 6, x-allowed: an integer 1..6}
      risk: {description: "Probability as a fraction [-].", $ref: "#/$defs/fraction"}
      risk_low: {description: "Lower end of a range [-].", $ref: "#/$defs/fraction"}
      risk_high: {description: "Upper end of a range [-].", $ref: "#/$defs/fraction"}
      panels:
        description: Body regions of the figures whose AIS-level panel shows the mark (default [quantity]).
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [head, torso]}
        x-allowed: "a non-empty list of distinct regions from: head, torso"
    allOf:
      - oneOf:
          - {required: [risk], not: {anyOf: [{required: [risk_low]}, {required: [risk_high]}]}}
          - {required: [risk_low, risk_high], not: {required: [risk]}}
        x-allowed: risk (a fraction 0..1) or both risk_low and risk_high, not both
      # A head or torso risk belongs on its own figure (panels default to [quantity]); a joint
      # risk names its panels.
      - if: {properties: {quantity: {const: head}}}
        then: {properties: {panels: {const: [head], x-allowed: "[head] (a head risk belongs on the head figure)"}}}
      - if: {properties: {quantity: {const: torso}}}
        then: {properties: {panels: {const: [torso], x-allowed: "[torso] (a torso risk belongs on the torso figure)"}}}
      - if: {properties: {quantity: {const: joint}}}
        then: {required: [panels]}
      # The AIS level must have a panel on every figure that shows the mark.
      - if: {anyOf: [{required: [panels], properties: {panels: {contains: {const: head}}}},
                     {not: {required: [panels]}, properties: {quantity: {const: head}}}]}
        then: {properties: {ais_level: {enum: [2, 3, 4], x-allowed: "a level with a head panel: 2, 3, 4"}}}
      - if: {anyOf: [{required: [panels], properties: {panels: {contains: {const: torso}}}},
                     {not: {required: [panels]}, properties: {quantity: {const: torso}}}]}
        then: {properties: {ais_level: {enum: [3, 4], x-allowed: "a level with a torso panel: 3, 4"}}}
  positive:
    type: number
    exclusiveMinimum: 0
  fraction:
    type: number
    minimum: 0
    maximum: 1
