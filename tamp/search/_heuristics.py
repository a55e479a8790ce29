"""Heuristics: goal distance estimates for a state, and the operators they prefer.

The relaxation heuristics (h_add, h_max, h_FF) ignore deletes and negative conditions. Each ground
action is split into unary operators (one per added fact) and axioms become free unary operators;
a Dijkstra-style exploration from the state then gives each fact its cost, as in Fast Downward's
relaxation heuristics. h_FF extracts a relaxed plan along h_add's best supporters and prefers the
plan's actions applicable in the state.

Every heuristic maps an *extended* state (derived facts set) to ``(h, preferred)`` where `h` is
``math.inf`` for a recognised dead end and `preferred` lists action indices.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Sequence
from typing import Protocol

from tamp.grounding import GroundTask, bits

INFINITY = math.inf

Evaluation = tuple[float, Sequence[int]]


class Heuristic(Protocol):
    name: str

    def __call__(self, extended_state: int) -> Evaluation: ...


class BlindHeuristic:
    """0 on goal states, the cheapest action cost elsewhere: admissible, for optimality checks."""

    name = "blind"

    def __init__(self, task: GroundTask, costs: Sequence[float]) -> None:
        self._task = task
        self._min_cost = min(costs, default=0.0)

    def __call__(self, extended_state: int) -> Evaluation:
        return (0.0 if self._task.is_goal(extended_state) else self._min_cost), ()


class GoalCountHeuristic:
    """The number of goal literals not yet satisfied."""

    name = "goal-count"

    def __init__(self, task: GroundTask, costs: Sequence[float]) -> None:
        self._pos = task.goal_pos
        self._neg = task.goal_neg

    def __call__(self, extended_state: int) -> Evaluation:
        missing = (self._pos & ~extended_state).bit_count() + (
            self._neg & extended_state
        ).bit_count()
        return float(missing), ()


class RelaxationHeuristic:
    """h_add (``kind="add"``), h_max (``"max"``) or h_FF (``"ff"``)."""

    def __init__(self, task: GroundTask, costs: Sequence[float], kind: str) -> None:
        if kind not in ("add", "max", "ff"):
            raise ValueError(f"unknown relaxation heuristic {kind!r}")
        self.name = kind
        self._kind = kind
        self._task = task
        preconditions: list[list[int]] = []
        effects: list[int] = []
        base: list[float] = []
        owner: list[int] = []
        for index, action in enumerate(task.actions):
            pre = list(bits(action.pre_pos))
            for fact in bits(action.add):
                preconditions.append(pre)
                effects.append(fact)
                base.append(costs[index])
                owner.append(index)
            for effect in action.conditional:
                for fact in bits(effect.add):
                    preconditions.append(
                        pre + [f for f in bits(effect.condition_pos) if f not in pre]
                    )
                    effects.append(fact)
                    base.append(costs[index])
                    owner.append(index)
        for axiom in task.axioms:
            preconditions.append(list(bits(axiom.body_pos)))
            effects.append(axiom.head)
            base.append(0.0)
            owner.append(-1)
        num_facts = len(task.facts)
        users: list[list[int]] = [[] for _ in range(num_facts)]
        for operator, pre in enumerate(preconditions):
            for fact in pre:
                users[fact].append(operator)
        self._preconditions = preconditions
        self._effects = effects
        self._base = base
        self._owner = owner
        self._users = users
        self._counts = [len(p) for p in preconditions]
        self._free = [u for u, p in enumerate(preconditions) if not p]
        self._goals = list(bits(task.goal_pos))
        self._infinite = [INFINITY] * num_facts
        self._is_goal = [False] * num_facts
        for fact in self._goals:
            self._is_goal[fact] = True
        self._zeros = [0.0] * len(preconditions)

    def explore(self, extended_state: int) -> tuple[list[float], list[int]]:
        """Each fact's cost from `extended_state` and its best supporter (a unary operator),
        explored until every goal fact is final."""
        cost = self._infinite[:]
        supporter = [-1] * len(cost) if self._kind == "ff" else []
        unsatisfied = self._counts[:]
        accumulated = self._zeros[:]
        users, effects, base = self._users, self._effects, self._base
        additive = self._kind != "max"
        track = self._kind == "ff"
        is_goal = self._is_goal
        heap: list[tuple[float, int]] = []
        push, pop = heapq.heappush, heapq.heappop
        for fact in bits(extended_state):
            cost[fact] = 0.0
            heap.append((0.0, fact))
        for operator in self._free:
            fact = effects[operator]
            value = base[operator]
            if value < cost[fact]:
                cost[fact] = value
                if track:
                    supporter[fact] = operator
                push(heap, (value, fact))
        goals_left = len(self._goals)
        if not goals_left:
            return cost, supporter
        while heap:
            value, fact = pop(heap)
            if value > cost[fact]:
                continue
            if is_goal[fact]:
                goals_left -= 1
                if not goals_left:
                    break
            for operator in users[fact]:
                remaining = unsatisfied[operator] - 1
                unsatisfied[operator] = remaining
                if additive:
                    accumulated[operator] += value
                if remaining == 0:
                    target = effects[operator]
                    new = base[operator] + (accumulated[operator] if additive else value)
                    if new < cost[target]:
                        cost[target] = new
                        if track:
                            supporter[target] = operator
                        push(heap, (new, target))
        return cost, supporter

    def __call__(self, extended_state: int) -> Evaluation:
        cost, supporter = self.explore(extended_state)
        goals = self._goals
        if self._kind == "max":
            value = max((cost[g] for g in goals), default=0.0)
            return value, ()
        total = 0.0
        for goal in goals:
            total += cost[goal]
        if total == INFINITY:
            return INFINITY, ()
        if self._kind == "add":
            return total, ()
        return self._relaxed_plan(extended_state, supporter)

    def _relaxed_plan(self, extended_state: int, supporter: list[int]) -> Evaluation:
        owner, preconditions, base = self._owner, self._preconditions, self._base
        chosen: set[int] = set()
        value = 0.0
        seen: set[int] = set()
        stack = [g for g in self._goals if not extended_state >> g & 1]
        while stack:
            fact = stack.pop()
            if fact in seen:
                continue
            seen.add(fact)
            operator = supporter[fact]
            action = owner[operator]
            if action >= 0 and action not in chosen:
                chosen.add(action)
                value += base[operator]
            for pre in preconditions[operator]:
                if pre not in seen and not extended_state >> pre & 1:
                    stack.append(pre)
        actions = self._task.actions
        preferred = [a for a in chosen if actions[a].applicable(extended_state)]
        return value, preferred


HEURISTICS = ("ff", "add", "max", "goal-count", "blind")


def make_heuristic(name: str, task: GroundTask, costs: Sequence[float]) -> Heuristic:
    if name in ("ff", "add", "max"):
        return RelaxationHeuristic(task, costs, name)
    if name == "goal-count":
        return GoalCountHeuristic(task, costs)
    if name == "blind":
        return BlindHeuristic(task, costs)
    raise ValueError(f"unknown heuristic {name!r}; expected one of {', '.join(HEURISTICS)}")
