# JSON Schema (2020-12) of a file of calibration variants
# (sidecrash/data/calibration/variants/<spec>.yaml), read by sidecrash.variants.load_variants.
# Kept in Python: the names of edited parameters and targets exist in the spec (or the entry is
# complete, for a new one: the edited spec is checked against calibration.schema.yaml).
$schema: https://json-schema.org/draft/2020-12/schema
title: sidecrash calibration variants
type: object
additionalProperties: false
required: [spec, variants]
properties:
  spec: {description: "The calibration spec the variants edit (a bundled name or a YAML file).", type: string, minLength: 1}
  grid:
    description: "The collisions (the spec's prior's cars) whose fitted risk curves are compared."
    type: object
    additionalProperties: false
    default: {striking_speed_kmh: [30.0, 40.0, 50.0, 60.0], struck_mass_kg: [1000.0, 2000.0, 3000.0]}
    properties:
      striking_speed_kmh:
        description: "Speeds of the striking car [km/h]."
        type: array
        minItems: 2
        items: {type: number, exclusiveMinimum: 0}
      struck_mass_kg:
        description: "Masses of the struck car [kg]."
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
  energies_kJ:
    description: "Side impact energies at which the fitted risks are compared [kJ] (a risk outside a curve's data is left out)."
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0}
    default: [50.0, 100.0]
  variants:
    description: "The variants, each the spec with its edits; names unique."
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [name, description]
      properties:
        name: {description: "Short name (letters, digits, - and _).", type: string, pattern: "^[A-Za-z0-9_-]+$"}
        description: {description: "What the variant changes and why.", type: string, minLength: 1}
        parameters:
          description: "Keys replaced in a structure or occupant parameter of the spec; a parameter the spec lacks is added to the structure stage (a complete entry)."
          type: object
          additionalProperties: {type: object}
          default: {}
        targets:
          description: "Keys replaced in a target of the spec, by name; a target the spec lacks is added (a complete entry without its name)."
          type: object
          additionalProperties: {type: object}
          default: {}
