"""Forward state-space searches over a `GroundTask`.

- `eager_search`: best-first search on ``w_g * g + w_h * h``: greedy best-first (``w_g = 0``),
  A* (``1, 1``), weighted A* (``1, w``). Greedy search may use preferred operators through a
  second open list, alternating between the two with Fast Downward's boost on progress.
- `lazy_greedy_search`: greedy best-first with deferred evaluation: successors enter the open list
  with their parent's value and are evaluated only when taken out, preferred ones first.
"""

from __future__ import annotations

import heapq
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from tamp.deadline import Deadline
from tamp.grounding import AxiomEvaluator, GroundTask
from tamp.search._heuristics import Heuristic
from tamp.search._result import PlanStatus
from tamp.search._successors import SuccessorGenerator

_BOOST = 1000
"""Extra turns the preferred open list gets whenever the best heuristic value improves."""

_CHECK_EVERY = 64
"""Expansions between deadline checks."""


@dataclass
class SearchOutcome:
    status: PlanStatus
    actions: list[int]
    """Indices into `GroundTask.actions`, in plan order (empty without a plan)."""
    expansions: int = 0
    evaluations: int = 0
    generated: int = 0


Entry = TypeVar("Entry", bound=tuple[Any, ...])


class _Alternation(Generic[Entry]):
    """A regular and a preferred open list (heaps of `Entry` tuples), taken from in turn, the
    preferred one more often after progress."""

    def __init__(self) -> None:
        self.lists: tuple[list[Entry], list[Entry]] = ([], [])
        self.turns = [0, 0]

    def push(self, entry: Entry, preferred: bool) -> None:
        heapq.heappush(self.lists[0], entry)
        if preferred:
            heapq.heappush(self.lists[1], entry)

    def pop(self) -> Entry | None:
        regular, preferred = self.lists
        if not preferred:
            choice = 0
        elif not regular:
            choice = 1
        else:
            choice = 0 if self.turns[0] < self.turns[1] else 1
        chosen = self.lists[choice]
        if not chosen:
            return None
        self.turns[choice] += 1
        return heapq.heappop(chosen)

    def boost(self) -> None:
        self.turns[1] -= _BOOST


def _trace(parents: dict[int, tuple[int, int]], state: int) -> list[int]:
    actions = []
    while True:
        parent, action = parents[state]
        if action < 0:
            break
        actions.append(action)
        state = parent
    actions.reverse()
    return actions


def eager_search(
    task: GroundTask,
    heuristic: Heuristic,
    costs: Sequence[float],
    deadline: Deadline,
    *,
    g_weight: float,
    h_weight: float,
    preferred_operators: bool = False,
    cost_bound: float = math.inf,
) -> SearchOutcome:
    extend = AxiomEvaluator(task)
    successors = SuccessorGenerator(task)
    actions = task.actions
    greedy = g_weight == 0
    outcome = SearchOutcome(PlanStatus.UNSOLVABLE, [])

    initial = task.initial_state
    initial_extended = extend(initial)
    h, preferred = heuristic(initial_extended)
    outcome.evaluations = 1
    if h == math.inf:
        return outcome
    parents: dict[int, tuple[int, int]] = {initial: (-1, -1)}
    best_g: dict[int, float] = {initial: 0.0}
    closed: set[int] = set()
    counter = itertools.count()
    # (priority, h, tie-break, g, state, extended state, preferred operators of the state)
    open_lists: _Alternation[tuple[float, float, int, float, int, int, Sequence[int]]]
    open_lists = _Alternation()
    open_lists.push(
        (h_weight * h, h, next(counter), 0.0, initial, initial_extended, preferred), False
    )
    best_h = h
    while True:
        entry = open_lists.pop()
        if entry is None:
            return outcome
        _, _, _, g, state, extended, preferred = entry
        if g > best_g[state] or (greedy and state in closed):
            continue
        if not greedy and task.is_goal(extended):
            outcome.status = PlanStatus.SOLVED
            outcome.actions = _trace(parents, state)
            return outcome
        closed.add(state)
        outcome.expansions += 1
        if outcome.expansions % _CHECK_EVERY == 0 and deadline.expired():
            outcome.status = PlanStatus.TIMEOUT
            return outcome
        preferred_set = set(preferred) if preferred_operators else set()
        for index in successors(extended):
            successor = actions[index].apply(state, extended)
            new_g = g + costs[index]
            outcome.generated += 1
            if new_g >= cost_bound:
                continue
            known = best_g.get(successor)
            if known is not None and (greedy or known <= new_g):
                continue
            best_g[successor] = new_g
            parents[successor] = (state, index)
            successor_extended = extend(successor)
            if greedy and task.is_goal(successor_extended):
                outcome.status = PlanStatus.SOLVED
                outcome.actions = _trace(parents, successor)
                return outcome
            h, successor_preferred = heuristic(successor_extended)
            outcome.evaluations += 1
            if h == math.inf:
                continue
            if greedy and h < best_h:
                best_h = h
                if preferred_operators:
                    open_lists.boost()
            open_lists.push(
                (
                    g_weight * new_g + h_weight * h,
                    h,
                    next(counter),
                    new_g,
                    successor,
                    successor_extended,
                    successor_preferred,
                ),
                index in preferred_set,
            )


def lazy_greedy_search(
    task: GroundTask,
    heuristic: Heuristic,
    costs: Sequence[float],
    deadline: Deadline,
    *,
    preferred_operators: bool = True,
    cost_bound: float = math.inf,
) -> SearchOutcome:
    extend = AxiomEvaluator(task)
    successors = SuccessorGenerator(task)
    actions = task.actions
    outcome = SearchOutcome(PlanStatus.UNSOLVABLE, [])
    parents: dict[int, tuple[int, int]] = {}
    counter = itertools.count()
    # An entry is (parent's h, tie-break, parent state, parent's extended state, action, the cost
    # of the path through it); the initial state enters as the successor of no parent.
    open_lists: _Alternation[tuple[float, int, int, int, int, float]] = _Alternation()
    open_lists.push((0.0, next(counter), -1, -1, -1, 0.0), False)
    best_h = math.inf
    while True:
        entry = open_lists.pop()
        if entry is None:
            return outcome
        _, _, parent, parent_extended, index, g = entry
        state = task.initial_state if index < 0 else actions[index].apply(parent, parent_extended)
        if state in parents:
            continue
        parents[state] = (parent, index)
        extended = extend(state)
        if task.is_goal(extended):
            outcome.status = PlanStatus.SOLVED
            outcome.actions = _trace(parents, state)
            return outcome
        h, preferred = heuristic(extended)
        outcome.evaluations += 1
        if h == math.inf:
            continue
        outcome.expansions += 1
        if outcome.expansions % _CHECK_EVERY == 0 and deadline.expired():
            outcome.status = PlanStatus.TIMEOUT
            return outcome
        if h < best_h:
            best_h = h
            if preferred_operators and outcome.expansions > 1:
                open_lists.boost()
        applicable = [i for i in successors(extended) if g + costs[i] < cost_bound]
        outcome.generated += len(applicable)
        preferred_set = set(preferred) if preferred_operators else set()
        # Preferred successors go first, into both open lists.
        for successor_index in sorted(applicable, key=lambda i: i not in preferred_set):
            entry = (h, next(counter), state, extended, successor_index, g + costs[successor_index])
            open_lists.push(entry, successor_index in preferred_set)
