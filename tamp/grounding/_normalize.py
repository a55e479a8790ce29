"""Compiling a task's formulas into conjunctions of literals, the only form grounding handles.

- Negations are pushed down to atoms, `imply` becomes `or`.
- `forall` becomes the negation of a new derived predicate (``forall x. f`` is
  ``not exists x. not f``), as in Fast Downward's translator; this keeps the usual TAMP pattern
  ``(forall (?b ?p) (imply (AtPose ?b ?p) (CFree ...)))`` linear in size.
- Disjunctions are split into variants (an action with ``(or a b)`` becomes two ground variants
  with the same name and arguments); a conjunction of many disjunctions, whose split would be
  exponential, gets its disjunctions compiled into derived predicates instead.
- `exists` variables become extra (internal) parameters of the action, rule or effect.
- A goal that is not a conjunction of literals becomes a derived predicate ``@goal``.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field

from tamp.errors import GroundingError
from tamp.language import (
    OBJECT,
    Action,
    AddEffect,
    And,
    Arithmetic,
    Atom,
    ConditionalEffect,
    ConjunctiveEffect,
    CostEffect,
    DeleteEffect,
    Effect,
    Exists,
    ForAll,
    Formula,
    Imply,
    Not,
    NumericExpression,
    Or,
    Parameter,
    StratificationFailure,
    Task,
    UniversalEffect,
    is_variable,
    stratify,
)

GOAL_PREDICATE = "@goal"

_SPLIT_LIMIT = 16
"""Most variants a conjunction of disjunctions is split into before its disjunctions become
derived predicates instead."""


@dataclass(frozen=True)
class Literal:
    predicate: str
    args: tuple[str, ...]
    positive: bool = True

    def negate(self) -> Literal:
        return Literal(self.predicate, self.args, not self.positive)

    def __str__(self) -> str:
        text = f"({' '.join((self.predicate, *self.args))})"
        return text if self.positive else f"(not {text})"


@dataclass(frozen=True)
class NormalEffect:
    """One add or delete, applied for every binding of `parameters` satisfying `condition`."""

    parameters: tuple[Parameter, ...]
    condition: tuple[Literal, ...]
    literal: Literal


@dataclass(frozen=True)
class NormalAction:
    """One conjunctive variant of an action; `parameters` starts with the action's own."""

    action: Action
    parameters: tuple[Parameter, ...]
    precondition: tuple[Literal, ...]
    effects: tuple[NormalEffect, ...]
    cost: NumericExpression | None


@dataclass(frozen=True)
class NormalRule:
    """``head(head_args) :- body`` for every binding of `parameters` (head args come first)."""

    head: Literal
    parameters: tuple[Parameter, ...]
    body: tuple[Literal, ...]


@dataclass(frozen=True)
class NormalTask:
    actions: tuple[NormalAction, ...]
    rules: tuple[NormalRule, ...]
    goal: tuple[Literal, ...]
    strata: Mapping[str, int]
    """The stratum of every derived predicate, the generated ones included."""


# --- Negation normal form with fresh quantified variables -------------------------------------


@dataclass(frozen=True)
class Junction:
    """A conjunction (``all_of``) or disjunction of formulas in negation normal form."""

    all_of: bool
    parts: tuple[Nnf, ...]


@dataclass(frozen=True)
class Quantified:
    """``exists`` (``universal=False``) or ``forall`` over fresh variables."""

    universal: bool
    variables: tuple[Parameter, ...]
    body: Nnf


Nnf = Literal | Junction | Quantified
"""A formula in negation normal form: negations only on literals, no `imply`."""


@dataclass
class _Context:
    """Per-task counters for fresh names: no state outlives one normalisation."""

    task: Task
    rules: list[NormalRule] = field(default_factory=list)
    counter: itertools.count[int] = field(default_factory=itertools.count)

    def fresh_variable(self, variable: Parameter) -> Parameter:
        return Parameter(f"{variable.name}#{next(self.counter)}", variable.types, variable.location)

    def fresh_predicate(self, kind: str) -> str:
        return f"@{kind}.{next(self.counter)}"


def nnf(formula: Formula, positive: bool, renaming: Mapping[str, str], context: _Context) -> Nnf:
    if isinstance(formula, Atom):
        args = tuple(renaming.get(a, a) for a in formula.args)
        return Literal(formula.predicate, args, positive)
    if isinstance(formula, Not):
        return nnf(formula.operand, not positive, renaming, context)
    if isinstance(formula, And | Or):
        parts = tuple(nnf(f, positive, renaming, context) for f in formula.operands)
        return Junction(isinstance(formula, And) == positive, parts)
    if isinstance(formula, Imply):
        antecedent = nnf(formula.antecedent, not positive, renaming, context)
        consequent = nnf(formula.consequent, positive, renaming, context)
        return Junction(not positive, (antecedent, consequent))
    assert isinstance(formula, Exists | ForAll)
    fresh = tuple(context.fresh_variable(v) for v in formula.variables)
    inner = {**renaming, **{v.name: f.name for v, f in zip(formula.variables, fresh, strict=True)}}
    universal = isinstance(formula, ForAll) == positive
    return Quantified(universal, fresh, nnf(formula.body, positive, inner, context))


def free_variables(node: Nnf) -> set[str]:
    if isinstance(node, Literal):
        return {a for a in node.args if is_variable(a)}
    if isinstance(node, Junction):
        return set().union(*(free_variables(p) for p in node.parts))
    return free_variables(node.body) - {v.name for v in node.variables}


def _negate(node: Nnf) -> Nnf:
    if isinstance(node, Literal):
        return node.negate()
    if isinstance(node, Junction):
        return Junction(not node.all_of, tuple(_negate(p) for p in node.parts))
    return Quantified(not node.universal, node.variables, _negate(node.body))


# --- Disjunctive normal form --------------------------------------------------------------------

Conjunction = tuple[tuple[Parameter, ...], tuple[Literal, ...]]
"""Existential variables and the literals over them."""


def dnf(node: Nnf, types: Mapping[str, tuple[str, ...]], context: _Context) -> list[Conjunction]:
    """`types` gives the type of every variable free in `node`."""
    if isinstance(node, Literal):
        return [((), (node,))]
    if isinstance(node, Quantified):
        if node.universal:
            # forall x. f  ==  not (exists x. not f): a derived predicate over the free variables.
            witness = Quantified(False, node.variables, _negate(node.body))
            return [((), (_derived(witness, types, "forall", context).negate(),))]
        inner_types = {**types, **{v.name: v.types for v in node.variables}}
        return [(node.variables + vs, ls) for vs, ls in dnf(node.body, inner_types, context)]
    if not node.all_of:
        return [c for part in node.parts for c in dnf(part, types, context)]
    parts = [dnf(part, types, context) for part in node.parts]
    while math.prod(len(p) for p in parts) > _SPLIT_LIMIT:
        widest = max(range(len(parts)), key=lambda i: len(parts[i]))
        parts[widest] = [((), (_derived(node.parts[widest], types, "or", context),))]
    result: list[Conjunction] = []
    for combination in itertools.product(*parts):
        variables = tuple(v for vs, _ in combination for v in vs)
        literals = tuple(lit for _, ls in combination for lit in ls)
        result.append((variables, literals))
    return result


def _derived(
    node: Nnf, types: Mapping[str, tuple[str, ...]], kind: str, context: _Context
) -> Literal:
    """A new derived predicate equivalent to `node` over its free variables."""
    free = sorted(free_variables(node))
    head = Literal(context.fresh_predicate(kind), tuple(free))
    parameters = tuple(Parameter(v, types.get(v, (OBJECT,))) for v in free)
    _add_rules(head, parameters, node, types, context)
    return head


def _add_rules(
    head: Literal,
    parameters: tuple[Parameter, ...],
    body: Nnf,
    types: Mapping[str, tuple[str, ...]],
    context: _Context,
) -> None:
    for variables, literals in dnf(body, types, context):
        context.rules.append(NormalRule(head, parameters + variables, literals))


# --- Actions, effects, axioms and the goal -----------------------------------------------------


def normalize(task: Task) -> NormalTask:
    """Compile `task` into conjunctive actions and rules (see the module docstring)."""
    context = _Context(task)
    for axiom in task.domain.axioms:
        head = Literal(axiom.head.name, tuple(p.name for p in axiom.head.parameters))
        types = {p.name: p.types for p in axiom.head.parameters}
        _add_rules(head, axiom.head.parameters, nnf(axiom.body, True, {}, context), types, context)

    actions = [variant for action in task.domain.actions for variant in _actions(action, context)]

    goal_node = nnf(task.problem.goal, True, {}, context)
    conjunctions = dnf(goal_node, {}, context)
    if len(conjunctions) == 1 and not conjunctions[0][0]:
        goal = conjunctions[0][1]
    else:
        head = Literal(GOAL_PREDICATE, ())
        for variables, literals in conjunctions:
            context.rules.append(NormalRule(head, variables, literals))
        goal = (head,)

    try:
        strata = stratify(
            (rule.head.predicate, ((lit.predicate, lit.positive) for lit in rule.body))
            for rule in context.rules
        )
    except StratificationFailure as failure:  # the parser rejects user cycles; this is a guard
        raise GroundingError(
            f"derived predicate '{failure.predicate}' cannot be stratified"
        ) from None
    return NormalTask(tuple(actions), tuple(context.rules), goal, strata)


def _actions(action: Action, context: _Context) -> list[NormalAction]:
    types = {p.name: p.types for p in action.parameters}
    effects: list[NormalEffect] = []
    costs: list[NumericExpression] = []
    _flatten_effect(action.effect, (), (), {}, types, effects, costs, context)
    cost: NumericExpression | None
    if not costs:
        cost = None
    elif len(costs) == 1:
        cost = costs[0]
    else:
        cost = Arithmetic("+", tuple(costs))
    return [
        NormalAction(action, action.parameters + variables, literals, tuple(effects), cost)
        for variables, literals in dnf(nnf(action.precondition, True, {}, context), types, context)
    ]


def _flatten_effect(
    effect: Effect,
    variables: tuple[Parameter, ...],
    condition: tuple[Literal, ...],
    renaming: Mapping[str, str],
    types: Mapping[str, tuple[str, ...]],
    out: list[NormalEffect],
    costs: list[NumericExpression],
    context: _Context,
) -> None:
    if isinstance(effect, ConjunctiveEffect):
        for part in effect.effects:
            _flatten_effect(part, variables, condition, renaming, types, out, costs, context)
    elif isinstance(effect, UniversalEffect):
        fresh = tuple(context.fresh_variable(v) for v in effect.variables)
        inner = {
            **renaming,
            **{v.name: f.name for v, f in zip(effect.variables, fresh, strict=True)},
        }
        inner_types = {**types, **{f.name: f.types for f in fresh}}
        _flatten_effect(
            effect.effect, variables + fresh, condition, inner, inner_types, out, costs, context
        )
    elif isinstance(effect, ConditionalEffect):
        node = nnf(effect.condition, True, renaming, context)
        for extra, literals in dnf(node, types, context):
            inner_types = {**types, **{v.name: v.types for v in extra}}
            _flatten_effect(
                effect.effect,
                variables + extra,
                condition + literals,
                renaming,
                inner_types,
                out,
                costs,
                context,
            )
    elif isinstance(effect, AddEffect | DeleteEffect):
        args = tuple(renaming.get(a, a) for a in effect.atom.args)
        literal = Literal(effect.atom.predicate, args, isinstance(effect, AddEffect))
        out.append(NormalEffect(variables, condition, literal))
    else:
        assert isinstance(effect, CostEffect)
        costs.append(effect.amount)  # the reader allows costs only outside forall and when
