"""Physics invariants over whole runs (conservation, symmetry, convergence, closed-form limits)."""
