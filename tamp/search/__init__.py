"""Searching a task for a plan, with the built-in planner or Fast Downward.

    result = plan(task, PlannerConfig(search="lazy-gbfs"))
    if result.solved:
        print(result.ipc())

Both backends return the same `PlanResult`: a `PlanStatus`, the plan, its cost and statistics.
"""

from __future__ import annotations

from tamp.language import Task
from tamp.search._algorithms import SearchOutcome, eager_search, lazy_greedy_search
from tamp.search._config import COST_TYPES, PLANNERS, SEARCHES, PlannerConfig
from tamp.search._fast_downward import driver_path, solve_fast_downward
from tamp.search._heuristics import HEURISTICS, Heuristic, make_heuristic
from tamp.search._python import search_ground_task, solve_python
from tamp.search._result import PlanResult, PlanStatistics, PlanStatus, PlanStep, format_cost


def plan(task: Task, config: PlannerConfig | None = None) -> PlanResult:
    """Find a plan for `task` with the backend `config` names (the Python planner by default)."""
    config = config or PlannerConfig()
    if config.planner == "fd":
        return solve_fast_downward(task, config)
    return solve_python(task, config)


__all__ = [
    "COST_TYPES",
    "HEURISTICS",
    "PLANNERS",
    "SEARCHES",
    "Heuristic",
    "PlanResult",
    "PlanStatistics",
    "PlanStatus",
    "PlanStep",
    "PlannerConfig",
    "SearchOutcome",
    "driver_path",
    "eager_search",
    "format_cost",
    "lazy_greedy_search",
    "make_heuristic",
    "plan",
    "search_ground_task",
]
