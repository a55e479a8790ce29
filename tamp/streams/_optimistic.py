"""Optimistic instantiation: every stream instance pretends to succeed, with placeholders.

Each stream instance whose domain facts hold (over real or optimistic facts) contributes one
optimistic result: placeholder outputs, the same ones every iteration, and its certified facts.
A result's complexity is the largest complexity of its domain facts plus one, plus one for each
earlier call of the instance; results above the limit are left out, which keeps the optimistic
problem small and prefers short chains of streams and instances that have not failed yet.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

from tamp.grounding._join import Database, Join
from tamp.grounding._normalize import Literal
from tamp.language import Atom, Parameter, Problem, StreamDeclaration, Task, TypedObject
from tamp.language._semantics import GroundAtom
from tamp.streams._context import SolveContext, StreamResult


class _Typed:
    """The objects of some types, as they are when asked (objects keep being added)."""

    def __init__(self, context: SolveContext, types: tuple[str, ...]) -> None:
        self._context = context
        self._types = types
        self._hierarchy = context.problem.task.domain.types

    def __contains__(self, name: object) -> bool:
        kind = self._context.types.get(name) if isinstance(name, str) else None
        return kind is not None and any(self._hierarchy.is_subtype(kind, t) for t in self._types)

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
    producers: dict[str, StreamResult] = field(default_factory=dict)
    """Each placeholder and the result that makes it."""
    function_values: dict[tuple[str, tuple[str, ...]], float] = field(default_factory=dict)
    cut: bool = False
    """Some instance was left out for exceeding the complexity limit."""


def instantiate(context: SolveContext, limit: int, joins: dict[str, Join]) -> Optimistic:
    """The optimistic results up to complexity `limit` (see the module docstring)."""
    # Real facts above the limit stay out too: samples drawn late (the k-th call of a sampler has
    # complexity k or more) only join the optimistic problem as the limit rises, which keeps it
    # from growing with every sample ever drawn.
    optimistic = Optimistic(real={a: c for a, c in context.facts.items() if c <= limit})
    database = Database()
    complexity = dict(optimistic.real)
    for atom in complexity:
        database.add(atom[0], atom[1:])
    streams = context.problem.streams.streams
    eager = {s.name: context.bindings[s.name].eager for s in streams}
    made: set[int] = set()
    changed = True
    while changed:
        changed = False
        for stream in streams:
            context.deadline.check()
            for binding in joins[stream.name].bindings(database):
                inputs = tuple(binding[p.name] for p in stream.inputs)
                instance = context.instance(stream, inputs)
                if (
                    eager[stream.name]
                    and not instance.calls
                    and not any(context.is_placeholder(i) for i in inputs)
                    and all(a in context.facts for a in _domain_facts(stream, binding))
                ):
                    for result in context.call(instance):
                        for atom in result.certified:
                            if atom not in complexity:
                                complexity[atom] = result.complexity
                                optimistic.real[atom] = result.complexity
                                database.add(atom[0], atom[1:])
                                changed = True
                if instance.exhausted or id(instance) in made:
                    continue
                domain = [
                    (a.predicate, *(binding.get(t, t) for t in a.args)) for a in stream.domain
                ]
                level = max((complexity[a] for a in domain), default=0) + 1 + instance.calls
                if level > limit:
                    optimistic.cut = True
                    continue
                made.add(id(instance))
                outputs = context.placeholders(instance)
                mapping = {
                    **binding,
                    **dict(zip((p.name for p in stream.outputs), outputs, strict=True)),
                }
                certified = tuple(
                    (a.predicate, *(mapping.get(t, t) for t in a.args)) for a in stream.certified
                )
                result = StreamResult(instance, outputs, certified, level, optimistic=True)
                for placeholder in outputs:
                    optimistic.producers[placeholder] = result
                for atom in certified:
                    if atom not in complexity:
                        complexity[atom] = level
                        optimistic.facts[atom] = result
                        database.add(atom[0], atom[1:])
                        changed = True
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
