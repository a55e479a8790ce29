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
from collections.abc import Iterator, Sequence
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
    """h_add (``kind="add"``), h_max (``"max"``) or h_FF (``"ff"``).

    Relaxed operators keep all the adds of an action (or of one conditional effect, or an axiom's
    head) behind one precondition counter, so that an action with three adds costs one counter,
    not three. Integer costs (unit costs, most action costs) use a bucket queue, others a heap.

    Negative conditions are not simply ignored: every fact needed false gets a *negated fact*,
    true where the fact is false and added by the actions that delete it; a derived fact needed
    false gets negated axioms when each of its rules has a single literal (``not d`` then needs
    every such literal false), as Fast Downward does. So ``(not (UnsafePose b p))`` tells the
    heuristic to move the block in the way first, instead of looking free.
    """

    def __init__(self, task: GroundTask, costs: Sequence[float], kind: str) -> None:
        if kind not in ("add", "max", "ff"):
            raise ValueError(f"unknown relaxation heuristic {kind!r}")
        self.name = kind
        self._kind = kind
        self._task = task
        negated = _negated_facts(task)
        self._negated = sorted(negated.items())
        preconditions: list[list[int]] = []
        effects: list[list[int]] = []
        base: list[float] = []
        owner: list[int] = []

        def needs(pos: int, neg: int) -> list[int]:
            return list(bits(pos)) + [negated[f] for f in bits(neg) if f in negated]

        def add(pre: list[int], adds: list[int], cost: float, action: int) -> None:
            if adds:
                preconditions.append(pre)
                effects.append(adds)
                base.append(cost)
                owner.append(action)

        def produces(add_mask: int, delete_mask: int) -> list[int]:
            return list(bits(add_mask)) + [negated[f] for f in bits(delete_mask) if f in negated]

        for index, action in enumerate(task.actions):
            pre = needs(action.pre_pos, action.pre_neg)
            add(pre, produces(action.add, action.delete), costs[index], index)
            for effect in action.conditional:
                condition = needs(
                    action.pre_pos | effect.condition_pos, action.pre_neg | effect.condition_neg
                )
                add(condition, produces(effect.add, effect.delete), costs[index], index)
        # Axioms are free and count for no action, so those with the same body can share one
        # operator: `@forall.3(b p) :- (atpose b2 p2)` for hundreds of (b, p) becomes one.
        shared: dict[tuple[int, ...], int] = {}

        def add_axiom(body: list[int], head: int) -> None:
            key = tuple(sorted(body))
            operator = shared.get(key)
            if operator is None:
                shared[key] = len(preconditions)
                add(list(key), [head], 0.0, -1)
            else:
                effects[operator].append(head)

        for axiom in task.axioms:
            add_axiom(needs(axiom.body_pos, axiom.body_neg), axiom.head)
        for fact, body in _negated_axioms(task, negated).items():
            add_axiom(body, negated[fact])
        num_facts = len(task.facts) + len(negated)
        users: list[list[int]] = [[] for _ in range(num_facts)]
        for operator, pre in enumerate(preconditions):
            for fact in pre:
                users[fact].append(operator)
        self._preconditions = preconditions
        self._effects = effects
        self._owner = owner
        self._users = users
        self._counts = [len(p) for p in preconditions]
        self._free = [u for u, p in enumerate(preconditions) if not p]
        self._goals = needs(task.goal_pos, task.goal_neg)
        self._is_goal = [False] * num_facts
        for fact in self._goals:
            self._is_goal[fact] = True
        self._integral = all(float(c).is_integer() for c in base)
        # Integer costs stay ints: exact sums, and bucket indices without conversion.
        self._base: list[float] = [int(c) for c in base] if self._integral else base
        infinity = INFINITY
        self._infinite = [infinity] * num_facts
        self._zeros: list[float] = [0] * len(preconditions)

    def _initial(self, extended_state: int) -> int:
        """The state's facts and the negated facts of those it lacks, as one bit mask."""
        mask = extended_state
        for fact, negation in self._negated:
            if not extended_state >> fact & 1:
                mask |= 1 << negation
        return mask

    def explore(self, extended_state: int) -> tuple[list[float], list[int]]:
        """Each fact's cost from `extended_state` and its best supporter (an operator index),
        explored in order of cost until every goal fact is final."""
        cost = self._infinite[:]
        supporter = [-1] * len(cost) if self._kind == "ff" else []
        unsatisfied = self._counts[:]
        accumulated = self._zeros[:]
        users, effects, base = self._users, self._effects, self._base
        additive = self._kind != "max"
        track = self._kind == "ff"
        is_goal = self._is_goal
        goals_left = len(self._goals)
        queue = _BucketQueue() if self._integral else _HeapQueue()
        for fact in bits(self._initial(extended_state)):
            cost[fact] = 0
            queue.push(0, fact)
        for operator in self._free:
            value = base[operator]
            for fact in effects[operator]:
                if value < cost[fact]:
                    cost[fact] = value
                    if track:
                        supporter[fact] = operator
                    queue.push(value, fact)
        if not goals_left:
            return cost, supporter
        push = queue.push
        for value, fact in queue:
            if value != cost[fact]:
                continue  # superseded by a cheaper entry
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
                    new = base[operator] + (accumulated[operator] if additive else value)
                    for target in effects[operator]:
                        if new < cost[target]:
                            cost[target] = new
                            if track:
                                supporter[target] = operator
                            push(new, target)
        return cost, supporter

    def __call__(self, extended_state: int) -> Evaluation:
        cost, supporter = self.explore(extended_state)
        goals = self._goals
        if self._kind == "max":
            value = max((cost[g] for g in goals), default=0)
            return float(value), ()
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
        initial = self._initial(extended_state)
        stack = [g for g in self._goals if not initial >> g & 1]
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
                if pre not in seen and not initial >> pre & 1:
                    stack.append(pre)
        actions = self._task.actions
        preferred = [a for a in chosen if actions[a].applicable(extended_state)]
        return value, preferred


class _BucketQueue:
    """A monotone priority queue for integer priorities: one list per cost value. Iterating
    yields ``(priority, item)`` in order, including items pushed while iterating."""

    def __init__(self) -> None:
        self._buckets: list[list[int]] = [[]]

    def push(self, priority: float, item: int) -> None:
        buckets = self._buckets
        index = int(priority)
        while len(buckets) <= index:
            buckets.append([])
        buckets[index].append(item)

    def __iter__(self) -> Iterator[tuple[float, int]]:
        buckets = self._buckets
        current = 0
        while current < len(buckets):
            bucket = buckets[current]
            position = 0
            while position < len(bucket):  # zero-cost operators append to the current bucket
                yield current, bucket[position]
                position += 1
            current += 1


class _HeapQueue:
    def __init__(self) -> None:
        self._heap: list[tuple[float, int]] = []

    def push(self, priority: float, item: int) -> None:
        heapq.heappush(self._heap, (priority, item))

    def __iter__(self) -> Iterator[tuple[float, int]]:
        heap = self._heap
        while heap:
            yield heapq.heappop(heap)


def _negated_facts(task: GroundTask) -> dict[int, int]:
    """Every fact some condition needs false, numbered after the task's facts."""
    needed = task.goal_neg
    for action in task.actions:
        needed |= action.pre_neg
        for effect in action.conditional:
            needed |= effect.condition_neg
    for axiom in task.axioms:
        needed |= axiom.body_neg
    # A derived fact needed false may need the negations of its rules' literals in turn.
    rules: dict[int, list[tuple[int, int]]] = {}
    for axiom in task.axioms:
        rules.setdefault(axiom.head, []).append((axiom.body_pos, axiom.body_neg))
    pending = list(bits(needed))
    while pending:
        fact = pending.pop()
        for body_pos, body_neg in rules.get(fact, ()):
            if (
                body_pos.bit_count() + body_neg.bit_count() == 1
                and body_pos
                and not needed >> body_pos.bit_length() - 1 & 1
            ):
                needed |= body_pos
                pending.append(body_pos.bit_length() - 1)
    first = len(task.facts)
    return {fact: first + index for index, fact in enumerate(bits(needed))}


def _negated_axioms(task: GroundTask, negated: dict[int, int]) -> dict[int, list[int]]:
    """What the negation of each derived fact needed false needs: if each of its rules has one
    literal, the negation of every such literal; otherwise nothing (the negation counts as
    reachable, as if the condition were ignored). Both keep the relaxation an over-approximation:
    a real state where the fact is false has every rule's literal false."""
    rules: dict[int, list[tuple[int, int]]] = {}
    for axiom in task.axioms:
        rules.setdefault(axiom.head, []).append((axiom.body_pos, axiom.body_neg))
    result: dict[int, list[int]] = {}
    for fact in negated:
        if fact < task.num_fluents or fact not in rules:
            continue
        body: list[int] = []
        for body_pos, body_neg in rules[fact]:
            if body_pos.bit_count() + body_neg.bit_count() != 1:
                body = []
                break
            if body_pos:
                literal = body_pos.bit_length() - 1
                if literal not in negated:
                    body = []
                    break
                body.append(negated[literal])
            else:
                body.append(body_neg.bit_length() - 1)
        else:
            result[fact] = sorted(set(body))
            continue
        result[fact] = []  # too complex to negate: assumed reachable, as before
    return result


HEURISTICS = ("ff", "add", "max", "goal-count", "blind")


def make_heuristic(name: str, task: GroundTask, costs: Sequence[float]) -> Heuristic:
    if name in ("ff", "add", "max"):
        return RelaxationHeuristic(task, costs, name)
    if name == "goal-count":
        return GoalCountHeuristic(task, costs)
    if name == "blind":
        return BlindHeuristic(task, costs)
    raise ValueError(f"unknown heuristic {name!r}; expected one of {', '.join(HEURISTICS)}")
