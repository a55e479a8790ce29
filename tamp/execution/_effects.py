"""A plan action's effects, grounded: which facts it adds and deletes, with the objects' names
and Python values (what a nominal outcome sets and what a learned action's success tests)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

from tamp.errors import UnsupportedFeatureError
from tamp.language import (
    AddEffect,
    ConditionalEffect,
    ConjunctiveEffect,
    DeleteEffect,
    Domain,
    Effect,
    UniversalEffect,
)
from tamp.streams import PlanAction


@dataclass(frozen=True)
class GroundEffect:
    added: bool
    predicate: str
    """Lower case."""
    args: tuple[str, ...]
    """Object names."""
    values: tuple[Any, ...]
    """The objects' Python values (the name where an object has none)."""

    @property
    def fact(self) -> str:
        """The fact as PDDL text, lower case: ``(inserted nut peg insert-policy)``."""
        return f"({' '.join((self.predicate, *self.args))})".lower()


def _literals(effect: Effect, action: str) -> Iterator[tuple[bool, str, tuple[str, ...]]]:
    if isinstance(effect, AddEffect):
        yield True, effect.atom.predicate.lower(), effect.atom.args
    elif isinstance(effect, DeleteEffect):
        yield False, effect.atom.predicate.lower(), effect.atom.args
    elif isinstance(effect, ConjunctiveEffect):
        for part in effect.effects:
            yield from _literals(part, action)
    elif isinstance(effect, ConditionalEffect | UniversalEffect):
        # What a robot's action sets, or a learned one must reach, is read off its effects
        # without a state to test a `when` in or objects to range a `forall` over.
        kind = "when" if isinstance(effect, ConditionalEffect) else "forall"
        raise UnsupportedFeatureError(
            f"action {action!r} has a {kind} effect: an executed action's effects are plain"
            " adds and deletes",
            effect.location,
        )


def ground_effects(domain: Domain, action: PlanAction) -> tuple[GroundEffect, ...]:
    """`action`'s add and delete effects with its arguments substituted."""
    schema = next((a for a in domain.actions if a.name == action.name), None)
    if schema is None:
        raise ValueError(f"domain {domain.name!r} has no action {action.name!r}")
    names = {p.name: n for p, n in zip(schema.parameters, action.args, strict=True)}
    values = {p.name: v for p, v in zip(schema.parameters, action.values, strict=True)}
    return tuple(
        GroundEffect(
            added,
            predicate,
            tuple(names.get(a, a) for a in args),
            tuple(values.get(a, a) for a in args),
        )
        for added, predicate, args in _literals(schema.effect, schema.name)
    )
