# JSON Schema (2020-12) of an input-uncertainty file (sidecrash/data/uncertainty/<name>.yaml),
# read by sidecrash.uncertainty.load_inputs. Kept in Python: low < mean < high of a truncated
# normal and low < high of a uniform distribution, unique input names.
$schema: https://json-schema.org/draft/2020-12/schema
title: sidecrash input uncertainty
type: object
additionalProperties: false
required: [name, params, inputs]
properties:
  name:
    description: Name of the input set.
    type: string
    minLength: 1
  params:
    description: Parameter set the inputs apply to (bundled name or YAML file).
    type: string
    minLength: 1
  inputs:
    description: The uncertain inputs.
    type: array
    minItems: 2
    items:
      type: object
      additionalProperties: false
      required: [name, distribution, parameters, mode, targets, source]
      properties:
        name:
          description: Name of the input (a column of the design and of the Sobol table).
          type: string
          pattern: "^[A-Za-z_][A-Za-z0-9_]*$"
        distribution:
          description: >
            uniform (low, high), normal (mean, sd), truncnormal (mean, sd, low, high) or
            lognormal (median, sigma of ln).
          enum: [uniform, normal, truncnormal, lognormal]
        parameters:
          description: The distribution's parameters, in the units of the values it acts on.
          type: object
          minProperties: 2
          additionalProperties: {type: number}
          properties:
            sd: {type: number, exclusiveMinimum: 0}
            sigma: {type: number, exclusiveMinimum: 0}
            median: {type: number, exclusiveMinimum: 0}
        mode:
          description: set (the sample is the value) or scale (the sample multiplies the base value).
          enum: [set, scale]
        targets:
          description: >
            Values it acts on: params.<dotted path in the parameter set> (list entries by name,
            * for every key or entry) or scenario.<section>.<key>.
          type: array
          minItems: 1
          items:
            type: string
            pattern: "^(params|scenario)\\.[A-Za-z0-9_*.]+$"
        source:
          description: Source of the distribution, or the stated reason for it.
          type: string
          minLength: 10
      allOf:
        - if: {properties: {distribution: {const: uniform}}, required: [distribution]}
          then: {properties: {parameters: {$ref: "#/$defs/uniform"}}}
        - if: {properties: {distribution: {const: normal}}, required: [distribution]}
          then: {properties: {parameters: {$ref: "#/$defs/normal"}}}
        - if: {properties: {distribution: {const: truncnormal}}, required: [distribution]}
          then: {properties: {parameters: {$ref: "#/$defs/truncnormal"}}}
        - if: {properties: {distribution: {const: lognormal}}, required: [distribution]}
          then: {properties: {parameters: {$ref: "#/$defs/lognormal"}}}
$defs:
  uniform:
    required: [low, high]
    propertyNames: {enum: [low, high]}
    x-allowed: the keys low, high for uniform
  normal:
    required: [mean, sd]
    propertyNames: {enum: [mean, sd]}
    x-allowed: the keys mean, sd for normal
  truncnormal:
    required: [low, high, mean, sd]
    propertyNames: {enum: [low, high, mean, sd]}
    x-allowed: the keys low, high, mean, sd for truncnormal
  lognormal:
    required: [median, sigma]
    propertyNames: {enum: [median, sigma]}
    x-allowed: the keys median, sigma for lognormal
