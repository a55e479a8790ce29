"""Joins: the bindings of a conjunction of literals over a growing set of atoms.

Grounding uses them for relaxed reachability and instantiation; the stream planner uses them to
find the stream instances whose domain facts hold.
"""

from __future__ import annotations

import itertools
from collections import defaultdict
from collections.abc import Collection, Iterator, Mapping, Sequence
from dataclasses import dataclass

from tamp.grounding._normalize import Literal
from tamp.language import EQUALITY, Parameter, is_variable

Args = tuple[str, ...]
Binding = dict[str, str]


class Database:
    """The atoms known so far, by predicate, with hash indexes for the joins."""

    def __init__(self) -> None:
        # Dicts, not sets: iteration follows insertion, so grounding is the same in every process
        # whatever the string hash seed.
        self.atoms: dict[str, dict[Args, None]] = defaultdict(dict)
        self._indexes: dict[tuple[str, tuple[int, ...]], dict[Args, list[Args]]] = {}

    def __contains__(self, atom: tuple[str, Args]) -> bool:
        return atom[1] in self.atoms.get(atom[0], ())

    def add(self, predicate: str, args: Args) -> None:
        self.atoms[predicate][args] = None
        for (indexed, positions), index in self._indexes.items():
            if indexed == predicate:
                index.setdefault(tuple(args[p] for p in positions), []).append(args)

    def lookup(self, predicate: str, positions: tuple[int, ...], key: Args) -> Sequence[Args]:
        if not positions:
            return tuple(self.atoms.get(predicate, ()))
        index = self._indexes.get((predicate, positions))
        if index is None:
            index = {}
            for args in self.atoms.get(predicate, ()):
                index.setdefault(tuple(args[p] for p in positions), []).append(args)
            self._indexes[(predicate, positions)] = index
        return index.get(key, ())


@dataclass(frozen=True)
class _Step:
    """One literal of a join, with what is already bound when it is reached."""

    predicate: str
    bound: tuple[int, ...]
    key: tuple[str, ...]
    """For each bound position, the constant or the (already bound) variable."""
    free: tuple[tuple[int, str], ...]


class Join:
    """The bindings of `variables` under which every positive literal holds in a database,
    every filter holds, and each variable ranges over the objects of its type."""

    def __init__(
        self,
        variables: Sequence[Parameter],
        positive: Sequence[Literal],
        filters: Sequence[Literal],
        domains: Mapping[str, Collection[str]],
        static: Mapping[str, set[Args]],
        prebound: frozenset[str] = frozenset(),
    ) -> None:
        self.variables = [v.name for v in variables]
        self.positive = list(positive)
        self.filters = list(filters)
        self.domains = domains
        self.static = static
        self.prebound = prebound
        self._plans: dict[int | None, tuple[list[_Step], list[str]]] = {}

    def _plan(self, first: int | None) -> tuple[list[_Step], list[str]]:
        plan = self._plans.get(first)
        if plan is not None:
            return plan
        bound = set(self.prebound)
        remaining = list(range(len(self.positive)))
        order: list[int] = []
        if first is not None:
            order.append(first)
            remaining.remove(first)
            bound.update(a for a in self.positive[first].args if is_variable(a))
        while remaining:
            # Most bound arguments first, static predicates (small, fixed) breaking ties.
            def score(i: int) -> tuple[int, int, int]:
                literal = self.positive[i]
                known = sum(1 for a in literal.args if not is_variable(a) or a in bound)
                return (known - len(literal.args), int(literal.predicate in self.static), -i)

            best = max(remaining, key=score)
            remaining.remove(best)
            order.append(best)
            bound.update(a for a in self.positive[best].args if is_variable(a))
        steps = []
        bound = set(self.prebound)
        for i in order:
            literal = self.positive[i]
            positions, key, free = [], [], []
            seen_here: set[str] = set()
            for position, arg in enumerate(literal.args):
                if not is_variable(arg) or arg in bound:
                    positions.append(position)
                    key.append(arg)
                elif arg in seen_here:
                    free.append((position, arg))  # repeated: checked against the first
                else:
                    seen_here.add(arg)
                    free.append((position, arg))
            bound.update(seen_here)
            steps.append(_Step(literal.predicate, tuple(positions), tuple(key), tuple(free)))
        unbound = [v for v in self.variables if v not in bound]
        plan = (steps, unbound)
        self._plans[first] = plan
        return plan

    def bindings(
        self,
        database: Database,
        binding: Binding | None = None,
        first: tuple[int, Sequence[Args]] | None = None,
    ) -> Iterator[Binding]:
        """Every complete binding; `first` restricts literal ``first[0]`` to the atoms given."""
        steps, unbound = self._plan(None if first is None else first[0])
        start = dict(binding or {})
        domains = self.domains

        def extend(depth: int, current: Binding) -> Iterator[Binding]:
            if depth == len(steps):
                yield from self._finish(current, unbound)
                return
            step = steps[depth]
            if depth == 0 and first is not None:
                candidates: Sequence[Args] = first[1]
                check_bound = True
            else:
                key = tuple(current.get(k, k) for k in step.key)
                candidates = database.lookup(step.predicate, step.bound, key)
                check_bound = False
            for args in candidates:
                if check_bound and any(
                    args[p] != current.get(k, k) for p, k in zip(step.bound, step.key, strict=True)
                ):
                    continue
                added = []
                ok = True
                for position, variable in step.free:
                    value = args[position]
                    known = current.get(variable)
                    if known is not None:
                        if known != value:
                            ok = False
                            break
                    elif value in domains[variable]:
                        current[variable] = value
                        added.append(variable)
                    else:
                        ok = False
                        break
                if ok:
                    yield from extend(depth + 1, current)
                for variable in added:
                    del current[variable]

        yield from extend(0, start)

    def _finish(self, current: Binding, unbound: list[str]) -> Iterator[Binding]:
        if not unbound:
            if self._filters_hold(current):
                yield dict(current)
            return
        pools = [sorted(self.domains[v]) for v in unbound]
        if not all(pools):
            return
        for values in itertools.product(*pools):
            current.update(zip(unbound, values, strict=True))
            if self._filters_hold(current):
                yield dict(current)
        for variable in unbound:
            del current[variable]

    def _filters_hold(self, binding: Binding) -> bool:
        for literal in self.filters:
            args = tuple(binding.get(a, a) for a in literal.args)
            if literal.predicate == EQUALITY:
                holds = args[0] == args[1]
            else:
                holds = args in self.static.get(literal.predicate, ())
            if holds != literal.positive:
                return False
        return True


def substitute(literal: Literal, binding: Binding) -> Args:
    return tuple(binding.get(a, a) for a in literal.args)
