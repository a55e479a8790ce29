"""The options of one planner call, in one place."""

from __future__ import annotations

import math
from dataclasses import dataclass

from tamp.errors import require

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
        require(self.planner in PLANNERS, self, "planner", f"one of {', '.join(PLANNERS)}")
        require(
            self.planner != "python" or self.search in SEARCHES,
            self,
            "search",
            f"one of {', '.join(SEARCHES)}",
        )
        require(self.cost_type in COST_TYPES, self, "cost_type", f"one of {', '.join(COST_TYPES)}")
        require(self.timeout is None or self.timeout > 0, self, "timeout", "positive, or None")
        require(self.weight >= 1, self, "weight", "at least 1 (weighted A*)")

    @property
    def heuristic_name(self) -> str:
        return self.heuristic or _DEFAULT_HEURISTIC.get(self.search, "ff")

    @property
    def label(self) -> str:
        if self.planner == "fd":
            return f"fd:{self.search}"
        detail = self.heuristic_name + (f",w={self.weight:g}" if self.search == "wastar" else "")
        return f"python:{self.search}({detail})"
