"""The options of one planner call, in one place."""

from __future__ import annotations

import math
from dataclasses import dataclass

SEARCHES = ("lazy-gbfs", "gbfs", "astar", "wastar")
PLANNERS = ("python", "fd")
COST_TYPES = ("auto", "unit", "action")

_DEFAULT_HEURISTIC = {"lazy-gbfs": "ff", "gbfs": "ff", "astar": "max", "wastar": "ff"}


@dataclass(frozen=True)
class PlannerConfig:
    planner: str = "python"
    """``"python"`` (the built-in planner) or ``"fd"`` (Fast Downward as a subprocess)."""
    search: str = "lazy-gbfs"
    """For the Python planner: ``lazy-gbfs``, ``gbfs``, ``astar`` or ``wastar``. For Fast
    Downward: an alias (``lama-first``, ``seq-opt-lmcut``, ...) or a search string
    (``lazy_greedy([ff()], preferred=[ff()])``); ``lazy-gbfs`` maps to ``lama-first``."""
    heuristic: str | None = None
    """``ff``, ``add``, ``max``, ``goal-count`` or ``blind``; None picks the search's default
    (``max`` for A*, which keeps it optimal, ``ff`` otherwise)."""
    weight: float = 5.0
    """The heuristic's weight in weighted A*."""
    preferred_operators: bool = True
    """Whether the greedy searches favour the heuristic's preferred operators."""
    cost_type: str = "auto"
    """``action`` searches on action costs, ``unit`` on plan length; ``auto`` uses action costs
    when the problem has a ``:metric``. The reported cost always follows the task's metric."""
    timeout: float | None = None
    """Seconds for grounding plus search; None for no limit."""
    cost_bound: float = math.inf
    """Paths whose cost (under the searched cost type) reaches this are pruned: a plan found is
    strictly cheaper. For anytime improvement by a caller."""

    def __post_init__(self) -> None:
        if self.planner not in PLANNERS:
            raise ValueError(
                f"unknown planner {self.planner!r}; expected one of {', '.join(PLANNERS)}"
            )
        if self.planner == "python" and self.search not in SEARCHES:
            raise ValueError(
                f"unknown search {self.search!r}; expected one of {', '.join(SEARCHES)}"
            )
        if self.cost_type not in COST_TYPES:
            raise ValueError(
                f"unknown cost type {self.cost_type!r}; expected one of {', '.join(COST_TYPES)}"
            )
        if self.timeout is not None and self.timeout <= 0:
            raise ValueError("the timeout must be positive")
        if self.weight < 1:
            raise ValueError("the weighted A* weight must be at least 1")

    @property
    def heuristic_name(self) -> str:
        return self.heuristic or _DEFAULT_HEURISTIC.get(self.search, "ff")

    @property
    def label(self) -> str:
        if self.planner == "fd":
            return f"fd:{self.search}"
        detail = self.heuristic_name + (f",w={self.weight:g}" if self.search == "wastar" else "")
        return f"python:{self.search}({detail})"
