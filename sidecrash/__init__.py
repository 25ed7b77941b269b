"""sidecrash: front-to-side (T-bone) collision, occupant and injury-risk study pipeline.

The model follows the paper (Prochowski2022 in docs/references.md): a planar two-vehicle collision with zone-wise crush forces,
TMeasy tyres and a spring-damper dummy (see ``docs/model.md`` and ``docs/glossary.md``).
"""
from __future__ import annotations

__version__ = "0.1.0"

from .batch import simulate_many
from .scenario import Scenario
from .simulation import SimulationResult, simulate

__all__ = ["__version__", "Scenario", "SimulationResult", "simulate", "simulate_many"]
