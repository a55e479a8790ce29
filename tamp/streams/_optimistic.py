"""Optimistic instantiation: every stream instance pretends to succeed, with placeholders.

Each stream instance whose domain facts hold (over real or optimistic facts) contributes one
optimistic result: placeholder outputs, the same ones every iteration, and its certified facts.
A result's complexity is the largest complexity of its domain facts plus one, plus one for each
earlier result of the instance (`later`); results above the limit are left out, which keeps the
optimistic problem small and prefers short chains of streams and samples drawn early.

Each result's effort (`SolveContext.effort`) is recorded with it; `tamp.streams._effort` turns
them into what the optimistic planner pays.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterator
from dataclasses import dataclass, field

from tamp.grounding import Database, Join, Literal
from tamp.language import Atom, GroundAtom, Parameter, Problem, StreamDeclaration, Task, TypedObject
from tamp.streams._context import SolveContext, StreamResult, later


class _Typed:
    """The objects of some types, as they are when asked (objects keep being added)."""

    def __init__(self, context: SolveContext, types: tuple[str, ...]) -> None:
        self._context = context
        self._types = types
        self._hierarchy = context.problem.task.domain.types
        self._members: dict[str, bool] = {}

    def __contains__(self, name: object) -> bool:
        if not isinstance(name, str):
            return False
        member = self._members.get(name)
        if member is None:
            kind = self._context.types.get(name)
            if kind is None:
                return False
            member = any(self._hierarchy.is_subtype(kind, t) for t in self._types)
            self._members[name] = member  # an object's type never changes once it exists
        return member

    def __iter__(self) -> Iterator[str]:
        return (n for n in self._context.types if n in self)

    def __len__(self) -> int:
        return sum(1 for _ in self)


def domain_join(
    context: SolveContext, inputs: tuple[Parameter, ...], domain: tuple[Atom, ...]
) -> Join:
    literals = [Literal(a.predicate, a.args) for a in domain]
    domains = {p.name: _Typed(context, p.types) for p in inputs}
    return Join(inputs, literals, [], domains, {})


@dataclass
class Optimistic:
    real: dict[GroundAtom, int] = field(default_factory=dict)
    """The real facts within the complexity limit (all of the initial state among them)."""
    facts: dict[GroundAtom, StreamResult] = field(default_factory=dict)
    """Optimistic facts and the optimistic result certifying each."""
    producers: dict[str, list[StreamResult]] = field(default_factory=dict)
    """Each placeholder and the results that make it (several for a stream's shared ones)."""
    function_values: dict[tuple[str, tuple[str, ...]], float] = field(default_factory=dict)
    cut: bool = False
    """Some instance was left out for exceeding the complexity limit."""
    efforts: dict[StreamResult, float] = field(default_factory=dict)
    """Each optimistic result's effort, in the order the results were made (every result comes
    after the results its domain facts need)."""


def instantiate(context: SolveContext, limit: int, joins: dict[str, Join]) -> Optimistic:
    """The optimistic results up to complexity `limit` (see the module docstring).

    Facts enter the join database in order of complexity, and each instance is first met when
    its last domain fact enters, so every optimistic fact gets the least complexity of its
    derivations; each round joins only over the facts that have just entered (semi-naive
    evaluation), not over the whole database again.
    """
    # Real facts above the limit stay out too: samples drawn late (the k-th call of a sampler has
    # complexity k or more) only join the optimistic problem as the limit rises, which keeps it
    # from growing with every sample ever drawn.
    optimistic = Optimistic(real={a: c for a, c in context.facts.items() if c <= limit})
    optimistic.cut = len(optimistic.real) < len(context.facts)
    database = Database()
    # Facts in the database, whose complexity is final; facts waiting to enter, by complexity,
    # each with its optimistic certifier (None: real); and the complexity each waits at.
    complexity: dict[GroundAtom, int] = {}
    pending: dict[int, dict[GroundAtom, StreamResult | None]] = defaultdict(dict)
    offered: dict[GroundAtom, int] = {}

    def offer(atom: GroundAtom, level: int, result: StreamResult | None) -> None:
        if atom in complexity:
            return
        known = offered.get(atom)
        if known is not None:
            real_over_optimistic = result is None and pending[known][atom] is not None
            if known < level or (known == level and not real_over_optimistic):
                return
            del pending[known][atom]
        offered[atom] = level
        pending[level][atom] = result

    for atom, level in optimistic.real.items():
        offer(atom, level, None)
    streams = context.problem.streams.streams
    eager = {s.name: context.bindings[s.name].eager for s in streams}
    optimistic_streams = {s.name for s in streams if context.bindings[s.name].optimistic}
    made: set[int] = set()

    def visit(stream: StreamDeclaration, binding: dict[str, str], floor: int) -> None:
        inputs = tuple(binding[p.name] for p in stream.inputs)
        instance = context.instance(stream, inputs)
        if (
            eager[stream.name]
            and not instance.calls
            and not any(context.is_placeholder(i) for i in inputs)
            and all(a in context.facts for a in _domain_facts(stream, binding))
        ):
            for real in context.call(instance):
                for atom in real.certified:
                    if atom not in optimistic.real and atom not in complexity:
                        optimistic.real[atom] = real.complexity
                    # Facts below the current complexity still enter next, not in the past.
                    offer(atom, max(real.complexity, floor), None)
        if instance.exhausted or id(instance) in made or stream.name not in optimistic_streams:
            return
        domain = _domain_facts(stream, binding)
        effort = context.effort(instance)
        level = max((complexity[a] for a in domain), default=0) + 1 + later(instance)
        if level > limit:
            optimistic.cut = True
            return
        made.add(id(instance))
        outputs = context.placeholders(instance)
        mapping = {**binding, **dict(zip((p.name for p in stream.outputs), outputs, strict=True))}
        certified = tuple(
            (a.predicate, *(mapping.get(t, t) for t in a.args)) for a in stream.certified
        )
        result = StreamResult(instance, outputs, certified, level, optimistic=True)
        optimistic.efforts[result] = effort
        for placeholder in outputs:
            optimistic.producers.setdefault(placeholder, []).append(result)
        for atom in certified:
            offer(atom, level, result)

    for stream in streams:  # instances that need no facts at all
        if not joins[stream.name].positive:
            for binding in joins[stream.name].bindings(database):
                visit(stream, binding, 0)
    while pending:
        level = min(pending)
        entering = pending.pop(level)
        if not entering:
            continue
        context.deadline.check()
        delta: dict[str, list[tuple[str, ...]]] = defaultdict(list)
        for atom, result in entering.items():
            complexity[atom] = level
            del offered[atom]
            if result is not None:
                optimistic.facts[atom] = result
            database.add(atom[0], atom[1:])
            delta[atom[0]].append(atom[1:])
        for stream in streams:
            join = joins[stream.name]
            for index, literal in enumerate(join.positive):
                atoms = delta.get(literal.predicate)
                if atoms:
                    for binding in join.bindings(database, first=(index, atoms)):
                        visit(stream, binding, level)
    for function in context.problem.streams.functions:
        for binding in joins[function.name].bindings(database):
            inputs = tuple(binding[p.name] for p in function.inputs)
            known = context.functions.get((function.name, inputs))
            value = known.value if known is not None and known.evaluated else None
            optimistic.function_values[(function.name, inputs)] = 0.0 if value is None else value
    return optimistic


def _domain_facts(stream: StreamDeclaration, binding: dict[str, str]) -> list[GroundAtom]:
    return [(a.predicate, *(binding.get(t, t) for t in a.args)) for a in stream.domain]


def make_joins(context: SolveContext) -> dict[str, Join]:
    files = context.problem.streams
    joins = {s.name: domain_join(context, s.inputs, s.domain) for s in files.streams}
    joins.update({f.name: domain_join(context, f.inputs, f.domain) for f in files.functions})
    return joins


def build_task(
    context: SolveContext,
    facts: dict[GroundAtom, object] | list[GroundAtom],
    function_values: dict[tuple[str, tuple[str, ...]], float],
    name_suffix: str,
) -> Task:
    """The symbolic task over every object the facts mention, with `facts` as its init."""
    base = context.problem.task
    known = {o.name for o in base.objects}
    used = {a for atom in facts for a in atom[1:]} - known
    objects = base.problem.objects + tuple(TypedObject(n, context.types[n]) for n in sorted(used))
    init = frozenset(Atom(atom[0], tuple(atom[1:])) for atom in facts)
    values = {**base.problem.function_values, **function_values}
    problem = Problem(
        name=f"{base.problem.name}-{name_suffix}",
        domain_name=base.problem.domain_name,
        objects=objects,
        init=init,
        function_values=values,
        goal=base.problem.goal,
        metric=base.problem.metric,
        source=base.problem.source,
    )
    return Task(base.domain, problem)
