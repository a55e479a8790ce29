"""From an optimistic plan to a skeleton, and binding a skeleton with real stream outputs.

The stream plan of an optimistic plan is the set of optimistic results whose facts the plan
relies on (found by `Semantics.explain`, which follows preconditions, conditional effects,
derived predicates and the goal), closed under the producers of their placeholder inputs and
ordered so that a result comes after its producers and before the first step that needs it.

A `PartialBinding` walks the stream plan: at each entry it maps the entry's placeholder inputs to real
objects, takes the next real result of that instance (calling it when every result so far is
used), and branches. When every entry is bound, the plan's functions and external predicates are
evaluated on the real values, and the real plan is validated on the real facts.

An entry of a deferred stream that only steps after the first replan-after action need, and
whose outputs nothing else reads, is bound without a call: its outputs are `Deferred` values.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

from tamp.language import GroundAtom, Semantics
from tamp.search import PlanStep
from tamp.streams._config import SolveConfig
from tamp.streams._context import SolveContext, StreamResult
from tamp.streams._optimistic import Optimistic, build_task
from tamp.streams._trace import Deferred, SkeletonTrace


class SharedConflict(Exception):
    """An optimistic plan that uses one of a stream's shared placeholders for two things."""

    def __init__(self, streams: set[str]) -> None:
        super().__init__(", ".join(sorted(streams)))
        self.streams = streams


@dataclass
class Skeleton:
    actions: tuple[PlanStep, ...]
    stream_plan: tuple[StreamResult, ...]
    needed_at: tuple[int, ...]
    """For each stream plan entry, the first plan step that needs it (len(actions): the goal)."""
    negatives: tuple[GroundAtom, ...]
    """External predicate atoms the plan needs false."""
    functions: tuple[tuple[str, tuple[str, ...]], ...]
    optimistic_cost: float
    trace: SkeletonTrace
    deferred: tuple[bool, ...] = ()
    """For each stream plan entry, whether it is taken on trust (`SolveConfig.deferred_streams`)."""
    alive: int = 0
    """Bindings of this skeleton still in the queue."""
    retired: str = ""
    """Why the skeleton was set aside ("" while it is worked on)."""
    progressed_at: int = 0
    """The attempt at which a binding last got further than any before."""
    entry_attempts: list[int] = field(default_factory=list)
    """Per stream plan entry: the attempts to bind it, over all the skeleton's bindings, and
    how many succeeded."""
    entry_successes: list[int] = field(default_factory=list)

    def tried(self, context: SolveContext, index: int, bound: bool) -> None:
        if not self.entry_attempts:
            self.entry_attempts = [0] * len(self.stream_plan)
            self.entry_successes = [0] * len(self.stream_plan)
        self.entry_attempts[index] += 1
        self.entry_successes[index] += bound

    def hopeless(self, context: SolveContext, minimum: int) -> bool:
        """Whether some entry has failed so often that, were it like its stream's other
        instances, the chance of it would be under one in a thousand: the skeleton asks for
        something its streams cannot give (two blocks in a region with room for one: the
        collision test between them failed 250 times while 60 % of the others held)."""
        for index, attempts in enumerate(self.entry_attempts):
            if attempts < minimum or self.entry_successes[index]:
                continue
            p = context.statistics[self.stream_plan[index].instance.stream.name].p_success
            if p < 1 and attempts * math.log1p(-p) < math.log(1e-3):
                return True
        return False

    def retire(self, reason: str) -> None:
        if not self.retired:
            self.retired = reason
            self.trace.outcome = reason

    @property
    def key(self) -> tuple[str, ...]:
        return tuple(str(a) for a in self.actions)


def retrace(
    context: SolveContext,
    optimistic: Optimistic,
    plan: Sequence[PlanStep],
    index: int,
    iteration: int,
    config: SolveConfig,
) -> Skeleton:
    facts: dict[GroundAtom, object] = {**optimistic.real, **optimistic.facts}
    task = build_task(context, facts, optimistic.function_values, "optimistic")
    semantics = Semantics(
        task,
        tracked=optimistic.facts.keys(),
        external={p.name for p in context.problem.streams.predicates},
        function_values=task.problem.function_values,
    )
    explanation = semantics.explain(plan)
    if not explanation.valid:  # the symbolic planner and the interpreter disagree: a bug
        raise AssertionError(f"optimistic plan does not validate: {explanation.message}")
    optimistic_cost = _cost(semantics, plan)
    needed: dict[StreamResult, int] = {}
    for step, support in enumerate((*explanation.step_support, explanation.support)):
        for positive, atom in sorted(support):  # sorted: the same stream plan in every process
            if positive and atom in optimistic.facts:
                result = optimistic.facts[atom]
                needed[result] = min(needed.get(result, step), step)
    conflicts: set[str] = set()

    def producer(name: str) -> StreamResult | None:
        """The result that makes placeholder `name` in this plan: the one already needed, or
        the only one; several candidates (a stream's shared placeholders) is a conflict."""
        candidates = optimistic.producers.get(name, [])
        chosen = next((r for r in candidates if r in needed), None)
        if chosen is None and len(candidates) > 1:
            conflicts.update(r.instance.stream.name for r in candidates)
        return chosen or (candidates[0] if candidates else None)

    def need(result: StreamResult, step: int) -> None:
        if needed.get(result, math.inf) <= step and result in closed:
            return
        needed[result] = min(needed.get(result, step), step)
        closed.add(result)
        for name in result.instance.inputs:
            source = producer(name)
            if source is not None:
                need(source, needed[result])

    closed: set[StreamResult] = set()
    for result, step in sorted(needed.items(), key=lambda item: (item[1], str(item[0]))):
        need(result, step)
    for step, action in enumerate(plan):
        for arg in action.args:
            if (source := producer(arg)) is not None:
                need(source, step)
    for _, args in explanation.functions:
        for arg in args:
            if (source := producer(arg)) is not None:
                need(source, len(plan))
    makers: dict[str, list[StreamResult]] = {}
    for result in needed:
        for name in result.outputs:
            makers.setdefault(name, []).append(result)
    for results in makers.values():
        if len(results) > 1:  # one shared placeholder in two roles: the plan conflates them
            conflicts.update(r.instance.stream.name for r in results)
    if conflicts:
        raise SharedConflict(conflicts)
    source_of = {name: results[0] for name, results in makers.items()}

    # Topological order, choosing among the ready results tests first (cheap, and they prune),
    # then by the step that needs them: a sample is tested before IK and motions are spent on it.
    ordered: list[StreamResult] = []
    placed: set[StreamResult] = set()
    remaining = sorted(needed, key=lambda r: (needed[r], r.complexity))
    while remaining:
        ready = [
            r
            for r in remaining
            if all(source_of[n] in placed for n in r.instance.inputs if n in source_of)
        ]
        choice = min(ready, key=lambda r: (not r.instance.stream.is_test, needed[r], r.complexity))
        remaining.remove(choice)
        placed.add(choice)
        ordered.append(choice)
    negatives = tuple(sorted(atom for positive, atom in explanation.support if not positive))
    computed = {f.name for f in context.problem.streams.functions}  # the others are in :init
    functions = tuple(sorted(f for f in explanation.functions if f[0] in computed))
    deferred = _deferred(ordered, needed, plan, negatives, functions, config)
    trace = SkeletonTrace(
        index=index,
        iteration=iteration,
        actions=tuple(str(a) for a in plan),
        stream_plan=tuple(str(r) for r in ordered),
        deferred=tuple(str(r) for r, d in zip(ordered, deferred, strict=True) if d),
    )
    return Skeleton(
        tuple(plan),
        tuple(ordered),
        tuple(needed[r] for r in ordered),
        negatives,
        functions,
        optimistic_cost,
        trace,
        deferred,
    )


def _cost(semantics: Semantics, plan: Sequence[PlanStep]) -> float:
    """The plan's cost under the domain's own costs (the searched ones may include effort)."""
    state, total = semantics.initial_state(), 0.0
    for step in plan:
        outcome = semantics.step(state, step.name, step.args)
        assert not isinstance(outcome, str), outcome
        state, cost = outcome
        total += cost
    return total


def _deferred(
    ordered: Sequence[StreamResult],
    needed: dict[StreamResult, int],
    plan: Sequence[PlanStep],
    negatives: Sequence[GroundAtom],
    functions: Sequence[tuple[str, tuple[str, ...]]],
    config: SolveConfig,
) -> tuple[bool, ...]:
    """Which entries to take on trust: a deferred stream's, needed only after the plan's first
    replan-after step, whose outputs no function or external predicate reads, and no stream
    that is itself computed (a grasp only a deferred motion reads is deferred with it)."""
    first = next((i for i, a in enumerate(plan) if a.name in config.replan_after), len(plan))
    read = {n for _, args in functions for n in args}
    read.update(n for atom in negatives for n in atom[1:])
    deferred = [False] * len(ordered)
    # Readers come after what they read: from the last entry back, every reader is decided.
    for index in reversed(range(len(ordered))):
        result = ordered[index]
        deferred[index] = (
            result.instance.stream.name in config.deferred_streams
            and needed[result] > first
            and not read.intersection(result.outputs)
        )
        if not deferred[index]:
            read.update(result.instance.inputs)
    return tuple(deferred)


@dataclass
class PartialBinding:
    """A partial binding of a skeleton: its first `index` stream plan entries are bound."""

    skeleton: Skeleton
    index: int = 0
    mapping: dict[str, str] = field(default_factory=dict)
    local_facts: tuple[GroundAtom, ...] = ()
    """Facts certified by fluent streams: they hold only in this binding's plan."""
    consumed: int = 0
    """How many results of the current entry's instance this binding has branched on."""
    visits: int = 0
    """How many times the adaptive queue has advanced it."""

    @property
    def complete(self) -> bool:
        return self.index == len(self.skeleton.stream_plan)

    def real(self, names: Sequence[str]) -> tuple[str, ...]:
        return tuple(self.mapping.get(n, n) for n in names)


def remaining_effort(context: SolveContext, binding: PartialBinding) -> float:
    """The effort of the entries `binding` has still to bind: the next one's instance's, if its
    inputs are real, and each later one's stream's as for a fresh instance."""
    total = 0.0
    for index in range(binding.index, len(binding.skeleton.stream_plan)):
        if binding.skeleton.deferred[index]:
            continue
        result = binding.skeleton.stream_plan[index]
        inputs = binding.real(result.instance.inputs)
        if index == binding.index and not any(context.is_placeholder(i) for i in inputs):
            total += context.effort(context.instance(result.instance.stream, inputs))
        else:
            total += context.fresh_effort(result.instance.stream)
    return total


def _state_before(
    context: SolveContext, binding: PartialBinding, step: int
) -> frozenset[GroundAtom]:
    """The real state before plan step `step` under `binding` (for fluent streams)."""
    facts = list(context.facts) + list(binding.local_facts)
    task = build_task(context, facts, {}, "prefix")
    semantics = Semantics(task)
    state = semantics.initial_state()
    for action in binding.skeleton.actions[:step]:
        args = binding.real(action.args)
        if any(context.is_placeholder(a) for a in args):
            break  # not bound yet: the state so far is the best available
        outcome = semantics.transition(state, action.name, args)
        if isinstance(outcome, str):
            break
        state = outcome[0]
    return state


def advance(
    context: SolveContext, binding: PartialBinding, *, fresh: bool = False
) -> tuple[PartialBinding | None, bool]:
    """Bind one more stream plan entry: the child binding (or None) and whether `binding` can
    still branch later. With `fresh`, an instance that can still produce is called for a new
    result instead of reusing its earlier ones (which the optimistic planner already knew of)."""
    skeleton = binding.skeleton
    result = skeleton.stream_plan[binding.index]
    stream = result.instance.stream
    inputs = binding.real(result.instance.inputs)
    if any(context.is_placeholder(i) for i in inputs):
        return None, False  # an input's producer failed to bind it (should not happen)
    if skeleton.deferred[binding.index]:
        return _trusted(context, binding, result, inputs), False
    fluent_facts: frozenset[GroundAtom] = frozenset()
    if stream.fluents:
        state = _state_before(context, binding, skeleton.needed_at[binding.index])
        fluent_facts = frozenset(a for a in state if a[0] in stream.fluents)
    instance = context.instance(stream, inputs, fluent_facts)
    if fresh and not instance.exhausted:
        produced = context.call(instance)
        if not produced:
            return None, not instance.exhausted
        binding.consumed = instance.results.index(produced[0])
    if binding.consumed >= len(instance.results):
        if instance.exhausted:
            if fluent_facts:
                # Planned again where it is known to have nothing more. The optimistic problem
                # knows a fluent stream by its inputs alone, so unless this counts there, an
                # instance that always fails (a motion to `qhat`) keeps its level and returns in
                # every optimistic plan (Coffee: 5900 plans in 60 s, all the same). Counted only
                # on such a repeat: a first failure in one state says little about the others.
                context.instance(stream, inputs).calls += 1
            if stream.fluents and not instance.results:  # `tamp.streams._blocked`
                context.blocked.setdefault((stream.name, inputs), set()).add(fluent_facts)
            return None, False
        context.call(instance)
        if binding.consumed >= len(instance.results):
            return None, not instance.exhausted
    real = instance.results[binding.consumed]
    binding.consumed += 1
    mapping = {**binding.mapping, **dict(zip(result.outputs, real.outputs, strict=True))}
    local = binding.local_facts + (real.certified if stream.fluents else ())
    child = PartialBinding(skeleton, binding.index + 1, mapping, local)
    skeleton.trace.bound = max(skeleton.trace.bound, child.index)
    alive = binding.consumed < len(instance.results) or not instance.exhausted
    return child, alive


def _trusted(
    context: SolveContext, binding: PartialBinding, result: StreamResult, inputs: tuple[str, ...]
) -> PartialBinding:
    """`binding` with a deferred entry bound: its outputs `Deferred` values, its facts local."""
    stream = result.instance.stream
    outputs = tuple(
        context.intern(Deferred(stream.name, inputs, p.name), p) for p in stream.outputs
    )
    mapping = {**binding.mapping, **dict(zip(result.outputs, outputs, strict=True))}
    local = {p.name: i for p, i in zip(stream.inputs, inputs, strict=True)}
    local.update((p.name, o) for p, o in zip(stream.outputs, outputs, strict=True))
    certified = tuple((a.predicate, *(local.get(t, t) for t in a.args)) for a in stream.certified)
    child = PartialBinding(
        binding.skeleton, binding.index + 1, mapping, binding.local_facts + certified
    )
    binding.skeleton.trace.bound = max(binding.skeleton.trace.bound, child.index)
    return child


def finish(context: SolveContext, binding: PartialBinding) -> tuple[list[PlanStep], float] | str:
    """The real plan of a complete binding and its cost, or why it fails."""
    skeleton = binding.skeleton
    plan = [PlanStep(a.name, binding.real(a.args)) for a in skeleton.actions]
    if any(context.is_placeholder(arg) for step in plan for arg in step.args):
        return "a plan argument is still a placeholder"
    values: dict[tuple[str, tuple[str, ...]], float] = {}
    for name, args in skeleton.functions:
        real = binding.real(args)
        value = context.evaluate_function(name, real)
        if value is None:
            return f"function ({name} {' '.join(real)}) has no value"
        values[(name, real)] = value
    for atom in skeleton.negatives:
        real_atom = (atom[0], *binding.real(atom[1:]))
        if context.evaluate_external(real_atom):
            return f"external predicate ({' '.join(real_atom)}) holds"
    facts = list(context.facts) + list(binding.local_facts)
    known = {(f.name, f.inputs): f.value for f in context.functions.values() if f.value is not None}
    task = build_task(context, facts, {**known, **values}, "real")
    semantics = Semantics(task)
    state = semantics.initial_state()
    total = 0.0
    for index, step in enumerate(plan):
        outcome = semantics.step(state, step.name, step.args)
        if isinstance(outcome, str):
            return f"step {index + 1} {step}: {outcome}"
        state, cost = outcome
        total += cost
    if not semantics.holds(task.problem.goal, state, {}):
        return "the real plan does not reach the goal"
    return plan, total
