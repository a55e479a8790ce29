"""What every planner backend returns: a status, the plan, its cost and statistics."""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any


class PlanStatus(enum.Enum):
    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"
    """Proved to have no plan (the whole reachable space, or its relaxation, was searched)."""
    TIMEOUT = "timeout"
    """The time limit ran out first."""


@dataclass(frozen=True)
class PlanStep:
    """One action of a plan, by name and object arguments."""

    name: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return f"({' '.join((self.name, *self.args))})"


@dataclass(frozen=True)
class PlanStatistics:
    grounded_actions: int = 0
    grounded_facts: int = 0
    grounded_axioms: int = 0
    expansions: int = 0
    evaluations: int = 0
    generated: int = 0
    seconds: Mapping[str, float] = field(default_factory=dict)
    """Wall time per phase ("parse", "ground", "search", "total", ...)."""

    @property
    def expansions_per_second(self) -> float:
        search = self.seconds.get("search", 0.0)
        return self.expansions / search if search > 0 else 0.0


@dataclass(frozen=True)
class PlanResult:
    status: PlanStatus
    plan: tuple[PlanStep, ...]
    cost: float | None
    """The plan's cost under the task's metric (its length without one); None without a plan."""
    statistics: PlanStatistics
    planner: str
    """Which backend and search produced it, e.g. ``python:lazy-gbfs(ff)``."""
    reason: str = ""
    """Why there is no plan, in words; empty when solved."""

    @property
    def solved(self) -> bool:
        return self.status is PlanStatus.SOLVED

    def ipc(self) -> str:
        """The plan in the IPC format: one action per line, then the cost."""
        lines = [str(step) for step in self.plan]
        if self.cost is not None:
            lines.append(f"; cost = {format_cost(self.cost)}")
        return "\n".join(lines) + "\n"

    def to_json(self) -> dict[str, Any]:
        stats = self.statistics
        return {
            "status": self.status.value,
            "planner": self.planner,
            "reason": self.reason,
            "plan": [str(step) for step in self.plan],
            "cost": self.cost,
            "statistics": {
                "grounded_actions": stats.grounded_actions,
                "grounded_facts": stats.grounded_facts,
                "grounded_axioms": stats.grounded_axioms,
                "expansions": stats.expansions,
                "evaluations": stats.evaluations,
                "generated": stats.generated,
                "expansions_per_second": round(stats.expansions_per_second, 1),
                "seconds": {k: round(v, 6) for k, v in stats.seconds.items()},
            },
        }


def format_cost(cost: float) -> str:
    return str(int(cost)) if float(cost).is_integer() else f"{cost:g}"
