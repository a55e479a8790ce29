"""The built-in planner: ground the task, then search it."""

from __future__ import annotations

import time

from tamp.deadline import Deadline
from tamp.errors import DeadlineExceeded
from tamp.grounding import GroundTask, ground
from tamp.language import Task
from tamp.search._algorithms import SearchOutcome, eager_search, lazy_greedy_search
from tamp.search._config import PlannerConfig
from tamp.search._heuristics import make_heuristic
from tamp.search._result import PlanResult, PlanStatistics, PlanStatus, PlanStep


def search_ground_task(
    ground_task: GroundTask, config: PlannerConfig, deadline: Deadline
) -> SearchOutcome:
    """Run the configured search on an already grounded task."""
    unit = config.cost_type == "unit" or (
        config.cost_type == "auto" and not ground_task.action_costs
    )
    costs = [1.0 if unit else a.cost for a in ground_task.actions]
    heuristic = make_heuristic(config.heuristic_name, ground_task, costs)
    if config.search == "lazy-gbfs":
        return lazy_greedy_search(
            ground_task,
            heuristic,
            costs,
            deadline,
            preferred_operators=config.preferred_operators,
            cost_bound=config.cost_bound,
        )
    weights = {"gbfs": (0.0, 1.0), "astar": (1.0, 1.0), "wastar": (1.0, config.weight)}
    g_weight, h_weight = weights[config.search]
    return eager_search(
        ground_task,
        heuristic,
        costs,
        deadline,
        g_weight=g_weight,
        h_weight=h_weight,
        preferred_operators=config.preferred_operators and config.search == "gbfs",
        cost_bound=config.cost_bound,
    )


def solve_python(task: Task, config: PlannerConfig) -> PlanResult:
    start = time.perf_counter()
    deadline = Deadline.after(config.timeout)
    seconds: dict[str, float] = {}
    try:
        ground_task = ground(task, deadline)
    except DeadlineExceeded:
        seconds["ground"] = seconds["total"] = time.perf_counter() - start
        return PlanResult(
            PlanStatus.TIMEOUT,
            (),
            None,
            PlanStatistics(seconds=seconds),
            config.label,
            f"the time limit of {config.timeout:g} s was reached while grounding",
        )
    seconds["ground"] = time.perf_counter() - start
    grounded = {
        "grounded_actions": len(ground_task.actions),
        "grounded_facts": len(ground_task.facts),
        "grounded_axioms": len(ground_task.axioms),
    }
    if ground_task.relaxed_unsolvable:
        seconds["search"] = 0.0
        seconds["total"] = time.perf_counter() - start
        return PlanResult(
            PlanStatus.UNSOLVABLE,
            (),
            None,
            PlanStatistics(**grounded, seconds=seconds),
            config.label,
            "the goal is unreachable even when delete effects are ignored",
        )
    search_start = time.perf_counter()
    outcome = search_ground_task(ground_task, config, deadline)
    seconds["search"] = time.perf_counter() - search_start
    seconds["total"] = time.perf_counter() - start
    statistics = PlanStatistics(
        **grounded,
        expansions=outcome.expansions,
        evaluations=outcome.evaluations,
        generated=outcome.generated,
        seconds=seconds,
    )
    if outcome.status is PlanStatus.TIMEOUT:
        return PlanResult(
            PlanStatus.TIMEOUT,
            (),
            None,
            statistics,
            config.label,
            f"the time limit of {config.timeout:g} s was reached while searching",
        )
    if outcome.status is PlanStatus.UNSOLVABLE:
        reason = "the search explored every reachable state without finding the goal"
        return PlanResult(PlanStatus.UNSOLVABLE, (), None, statistics, config.label, reason)
    actions = [ground_task.actions[i] for i in outcome.actions]
    cost = sum(a.cost for a in actions) if ground_task.action_costs else float(len(actions))
    plan = tuple(PlanStep(a.name, a.args) for a in actions)
    return PlanResult(PlanStatus.SOLVED, plan, cost, statistics, config.label)
