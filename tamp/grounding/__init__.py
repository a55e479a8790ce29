"""Grounding: from a parsed `Task` to the `GroundTask` the searches run on.

    ground_task = ground(task)

Relaxed reachability decides what is instantiated; static facts and unreachable actions are
compiled away; derived predicates become ground axioms evaluated per state, stratum by stratum.
"""

from tamp.grounding._ground import ground
from tamp.grounding._join import Database, Join
from tamp.grounding._normalize import GOAL_PREDICATE, Literal
from tamp.grounding._task import (
    AxiomEvaluator,
    GroundAction,
    GroundAxiom,
    GroundConditionalEffect,
    GroundingStatistics,
    GroundTask,
    bits,
)

__all__ = [
    "GOAL_PREDICATE",
    "AxiomEvaluator",
    "Database",
    "GroundAction",
    "GroundAxiom",
    "GroundConditionalEffect",
    "GroundTask",
    "GroundingStatistics",
    "Join",
    "Literal",
    "bits",
    "ground",
]
