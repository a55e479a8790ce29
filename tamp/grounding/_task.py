"""The grounded task the searches work on: facts as bit positions, states as Python ints.

A state is an ``int`` whose bit ``i`` says whether fact ``i`` holds. Facts ``0 .. num_fluents-1``
are the state variables; the remaining ones are derived facts, computed from a state by the
axioms (`AxiomEvaluator`). Preconditions, goals and axiom bodies may mention both; effects touch
fluent facts only. Static facts are compiled away: they no longer appear anywhere.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field


def bits(mask: int) -> Iterator[int]:
    """The positions of the set bits of `mask`, lowest first."""
    while mask:
        low = mask & -mask
        yield low.bit_length() - 1
        mask ^= low


@dataclass(frozen=True)
class GroundConditionalEffect:
    condition_pos: int
    condition_neg: int
    add: int
    delete: int


@dataclass(frozen=True)
class GroundAction:
    name: str
    args: tuple[str, ...]
    pre_pos: int
    pre_neg: int
    add: int
    delete: int
    conditional: tuple[GroundConditionalEffect, ...]
    cost: float

    def __str__(self) -> str:
        return f"({' '.join((self.name, *self.args))})"

    def applicable(self, extended_state: int) -> bool:
        """Whether the precondition holds in a state whose derived facts are already set."""
        return extended_state & self.pre_pos == self.pre_pos and not extended_state & self.pre_neg

    def apply(self, state: int, extended_state: int) -> int:
        """The successor of `state`; conditions are read from `extended_state` (derived facts
        set), and deletes come before adds as PDDL specifies."""
        add, delete = self.add, self.delete
        for effect in self.conditional:
            if (
                extended_state & effect.condition_pos == effect.condition_pos
                and not extended_state & effect.condition_neg
            ):
                add |= effect.add
                delete |= effect.delete
        return (state & ~delete) | add


@dataclass(frozen=True)
class GroundAxiom:
    """``head :- body``: the derived fact `head` holds if every `body_pos` fact and no
    `body_neg` fact does."""

    head: int
    body_pos: int
    body_neg: int


@dataclass(frozen=True)
class GroundingStatistics:
    reachable_atoms: int
    """Atoms found by relaxed reachability, static ones included."""
    fluent_facts: int
    derived_facts: int
    actions: int
    axioms: int
    static_predicates: int
    seconds: float


@dataclass(frozen=True)
class GroundTask:
    facts: tuple[str, ...]
    """Each fact printed as an atom, e.g. ``(on a b)``; the index is its bit position."""
    atoms: tuple[tuple[str, ...], ...]
    """Each fact as ``(predicate, arg, ...)``."""
    num_fluents: int
    initial_state: int
    goal_pos: int
    goal_neg: int
    actions: tuple[GroundAction, ...]
    axiom_layers: tuple[tuple[GroundAxiom, ...], ...]
    """Ground axioms by stratum, to be evaluated in order."""
    action_costs: bool
    """Whether `GroundAction.cost` is the cost to minimise (else every action costs 1)."""
    relaxed_unsolvable: bool
    """The goal is unreachable even ignoring deletes: no plan exists."""
    statistics: GroundingStatistics = field(compare=False)

    @property
    def axioms(self) -> tuple[GroundAxiom, ...]:
        return tuple(a for layer in self.axiom_layers for a in layer)

    def is_goal(self, extended_state: int) -> bool:
        return (
            extended_state & self.goal_pos == self.goal_pos and not extended_state & self.goal_neg
        )

    def describe(self, state: int) -> list[str]:
        return [self.facts[i] for i in bits(state)]

    def cost_of(self, action: GroundAction) -> float:
        return action.cost if self.action_costs else 1.0


class AxiomEvaluator:
    """Computes the derived facts of a state, stratum by stratum (a least fixpoint in each).

    Rules with the same body are merged into one, which sets all their heads at once (a forall
    precondition compiles into hundreds of rules per body fact). Each merged rule is filed under
    one of its positive body facts from an earlier stratum or the state (final when its stratum
    starts) and under each body fact of its own stratum (which may become true later); a stratum
    then only looks at the rules filed under true facts, and again at those filed under each fact
    it derives.
    """

    def __init__(self, task: GroundTask) -> None:
        Rule = tuple[int, int, int]  # heads mask, positive body, negative body
        self._layers: list[tuple[list[Rule], dict[int, list[Rule]], int]] = []
        for layer in task.axiom_layers:
            heads = 0
            merged: dict[tuple[int, int], int] = {}
            for axiom in layer:
                heads |= 1 << axiom.head
                body = (axiom.body_pos, axiom.body_neg)
                merged[body] = merged.get(body, 0) | 1 << axiom.head
            always: list[Rule] = []
            by_fact: dict[int, list[Rule]] = {}
            for (body_pos, body_neg), head_mask in merged.items():
                rule = (head_mask, body_pos, body_neg)
                own = body_pos & heads
                outside = body_pos & ~heads
                keys = list(bits(own))
                if outside:
                    keys.append(outside.bit_length() - 1)
                if not keys:
                    always.append(rule)
                for fact in keys:
                    by_fact.setdefault(fact, []).append(rule)
            keyed = 0
            for fact in by_fact:
                keyed |= 1 << fact
            self._layers.append((always, by_fact, keyed))
        self.trivial = not self._layers

    def __call__(self, state: int) -> int:
        """`state` with its derived facts set."""
        for always, by_fact, keyed in self._layers:
            pending = list(bits(state & keyed))
            rules = always
            while True:
                for head_mask, body_pos, body_neg in rules:
                    new = head_mask & ~state
                    if new and state & body_pos == body_pos and not state & body_neg:
                        state |= new
                        pending.extend(bits(new & keyed))
                if not pending:
                    break
                rules = by_fact[pending.pop()]
        return state
