# JSON Schema (2020-12) of a study grid file (results/<name>/grid.json), written by
# sidecrash.study.grid.write_grid and read back by sidecrash.study.grid.read_grid. The rows
# (scenarios) are not checked one by one here: they are the grid's own output, checked again
# where a chunk is run.
$schema: https://json-schema.org/draft/2020-12/schema
title: sidecrash study grid file
type: object
required: [version, columns, scenarios]
properties:
  version:
    description: Layout version of the file (sidecrash.study.grid.GRID_FILE_VERSION).
    const: 1
    x-allowed: a grid file of version 1 (rerun the workflow to rebuild it)
  n_chunks: {description: "Number of chunks [-].", type: integer, minimum: 1}
  columns:
    description: Column names of the grid table, in order.
    type: array
    items: {type: string}
  scenarios:
    description: One record (column -> value) per grid point.
    type: array
