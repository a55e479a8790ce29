"""The typed, frozen objects a PDDL domain and problem are read into.

Names are lower-cased (PDDL compares names case-insensitively). A term is a plain string: a
variable starts with ``?``, anything else names an object or constant. Every node carries the
`SourceLocation` it was read from (not part of equality), so later stages can point at the input.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property

from tamp.errors import SourceLocation

OBJECT = "object"
"""The root of every type hierarchy."""

EQUALITY = "="
"""The built-in equality predicate (requires ``:equality``)."""

TOTAL_COST = "total-cost"
"""The function `:action-costs` increases."""


def is_variable(term: str) -> bool:
    return term.startswith("?")


# --- Typed names ------------------------------------------------------------------------------


@dataclass(frozen=True)
class Parameter:
    """A typed variable: ``?x - t`` has types ``("t",)``; ``(either a b)`` gives ``("a", "b")``."""

    name: str
    types: tuple[str, ...] = (OBJECT,)
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class TypedObject:
    """An object of the problem or a constant of the domain, with its (single) type."""

    name: str
    type: str = OBJECT
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class TypeDefinition:
    name: str
    parent: str | None
    """None only for the root type ``object``."""
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Predicate:
    name: str
    parameters: tuple[Parameter, ...]
    location: SourceLocation | None = field(default=None, compare=False, repr=False)

    @property
    def arity(self) -> int:
        return len(self.parameters)


@dataclass(frozen=True)
class Function:
    """A numeric function, as used by `:action-costs` (``(total-cost)``, ``(distance ?a ?b)``)."""

    name: str
    parameters: tuple[Parameter, ...]
    location: SourceLocation | None = field(default=None, compare=False, repr=False)

    @property
    def arity(self) -> int:
        return len(self.parameters)


# --- Formulas ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class Atom:
    """``(predicate arg ...)``; equality is the predicate ``=``."""

    predicate: str
    args: tuple[str, ...]
    location: SourceLocation | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return f"({' '.join((self.predicate, *self.args))})"


@dataclass(frozen=True)
class Not:
    operand: Formula
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class And:
    """A conjunction; ``And(())`` is true."""

    operands: tuple[Formula, ...]
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Or:
    """A disjunction; ``Or(())`` is false."""

    operands: tuple[Formula, ...]
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Imply:
    antecedent: Formula
    consequent: Formula
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Exists:
    variables: tuple[Parameter, ...]
    body: Formula
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class ForAll:
    variables: tuple[Parameter, ...]
    body: Formula
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


Formula = Atom | Not | And | Or | Imply | Exists | ForAll

TRUE = And(())


# --- Numeric expressions (action costs) -------------------------------------------------------


@dataclass(frozen=True)
class NumericConstant:
    value: float
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class FunctionTerm:
    """``(f arg ...)``: a function applied to terms; its value comes from the problem's init."""

    function: str
    args: tuple[str, ...]
    location: SourceLocation | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return f"({' '.join((self.function, *self.args))})"


@dataclass(frozen=True)
class Arithmetic:
    """``(+ a b ...)``, ``(- a b)``, ``(- a)``, ``(* a b ...)``, ``(/ a b)``."""

    operator: str
    operands: tuple[NumericExpression, ...]
    location: SourceLocation | None = field(default=None, compare=False, repr=False)

    def combine(self, values: Sequence[float | None]) -> float | None:
        """The operator applied to its operands' `values` (None if one is unknown, or for a
        division by zero)."""
        if any(v is None for v in values):
            return None
        numbers = [v for v in values if v is not None]
        if self.operator == "+":
            return math.fsum(numbers)
        if self.operator == "*":
            return math.prod(numbers)
        if self.operator == "-":
            return -numbers[0] if len(numbers) == 1 else numbers[0] - math.fsum(numbers[1:])
        return numbers[0] / numbers[1] if numbers[1] else None


NumericExpression = NumericConstant | FunctionTerm | Arithmetic


# --- Effects ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class AddEffect:
    atom: Atom
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class DeleteEffect:
    atom: Atom
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class ConjunctiveEffect:
    effects: tuple[Effect, ...]
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class UniversalEffect:
    """``(forall (?x ...) effect)``."""

    variables: tuple[Parameter, ...]
    effect: Effect
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class ConditionalEffect:
    """``(when condition effect)``: the effect applies if the condition holds before the action."""

    condition: Formula
    effect: Effect
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class CostEffect:
    """``(increase (total-cost) amount)``."""

    amount: NumericExpression
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


Effect = (
    AddEffect | DeleteEffect | ConjunctiveEffect | UniversalEffect | ConditionalEffect | CostEffect
)

NO_EFFECT = ConjunctiveEffect(())


# --- Actions, axioms, domains and problems ----------------------------------------------------


@dataclass(frozen=True)
class Action:
    name: str
    parameters: tuple[Parameter, ...]
    precondition: Formula = TRUE
    effect: Effect = NO_EFFECT
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Axiom:
    """``(:derived (head ?x ...) body)``: the head holds wherever the body does."""

    head: Predicate
    body: Formula
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Diagnostic:
    """A warning about the input that does not stop it from being read."""

    message: str
    location: SourceLocation | None = None

    def __str__(self) -> str:
        prefix = f"{self.location}: " if self.location is not None else ""
        return f"{prefix}warning: {self.message}"


@dataclass(frozen=True)
class TypeHierarchy:
    """The declared types, each with its parent; answers subtype questions."""

    definitions: tuple[TypeDefinition, ...]

    @cached_property
    def parents(self) -> Mapping[str, str | None]:
        return {d.name: d.parent for d in self.definitions}

    def __contains__(self, name: object) -> bool:
        return name in self.parents

    def __iter__(self) -> Iterator[str]:
        return iter(self.parents)

    def ancestors(self, name: str) -> tuple[str, ...]:
        """`name` followed by its parent, grandparent, ... up to ``object``."""
        chain = [name]
        parent = self.parents.get(name)
        while parent is not None:
            chain.append(parent)
            parent = self.parents.get(parent)
        return tuple(chain)

    def is_subtype(self, name: str, ancestor: str) -> bool:
        return ancestor in self.ancestors(name)

    def compatible(self, types_a: tuple[str, ...], types_b: tuple[str, ...]) -> bool:
        """Whether an object could have one of `types_a` and one of `types_b` at once."""
        return any(self.is_subtype(a, b) or self.is_subtype(b, a) for a in types_a for b in types_b)


@dataclass(frozen=True)
class Domain:
    name: str
    requirements: frozenset[str]
    types: TypeHierarchy
    constants: tuple[TypedObject, ...]
    predicates: tuple[Predicate, ...]
    functions: tuple[Function, ...]
    actions: tuple[Action, ...]
    axioms: tuple[Axiom, ...]
    source: str = "<string>"
    """The file it was read from."""
    warnings: tuple[Diagnostic, ...] = field(default=(), compare=False)

    @cached_property
    def predicates_by_name(self) -> Mapping[str, Predicate]:
        return {p.name: p for p in self.predicates}

    @cached_property
    def functions_by_name(self) -> Mapping[str, Function]:
        return {f.name: f for f in self.functions}

    @cached_property
    def actions_by_name(self) -> Mapping[str, Action]:
        return {a.name: a for a in self.actions}

    @cached_property
    def derived_predicates(self) -> frozenset[str]:
        return frozenset(axiom.head.name for axiom in self.axioms)

    @cached_property
    def fluent_predicates(self) -> frozenset[str]:
        """The predicates some action adds or deletes."""
        return frozenset().union(*(_effect_predicates(a.effect) for a in self.actions))


def _effect_predicates(effect: Effect) -> set[str]:
    if isinstance(effect, AddEffect | DeleteEffect):
        return {effect.atom.predicate}
    if isinstance(effect, ConjunctiveEffect):
        return set().union(*(_effect_predicates(e) for e in effect.effects))
    if isinstance(effect, UniversalEffect | ConditionalEffect):
        return _effect_predicates(effect.effect)
    return set()


@dataclass(frozen=True)
class Metric:
    """``(:metric minimize expression)``; only minimisation of total cost is supported."""

    expression: NumericExpression
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Problem:
    name: str
    domain_name: str
    objects: tuple[TypedObject, ...]
    init: frozenset[Atom]
    """The true ground atoms (closed world: every other atom is false)."""
    function_values: Mapping[tuple[str, tuple[str, ...]], float]
    """``(= (f a b) 3)`` in the init, keyed by ``("f", ("a", "b"))``."""
    goal: Formula
    metric: Metric | None = None
    source: str = "<string>"
    warnings: tuple[Diagnostic, ...] = field(default=(), compare=False)

    def __hash__(self) -> int:
        return hash((self.name, self.domain_name, self.objects, self.init, self.goal))
