"""What a plan does on a task, computed straight from the parsed formulas.

This interpreter shares no code with grounding or search: quantifiers range over the objects,
derived predicates are evaluated by a stratified fixpoint over the lifted axioms. It is slow and
simple on purpose, so that it can check the planners (every plan in the tests goes through it).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

from tamp.language._strata import literals, stratify
from tamp.language._syntax import (
    EQUALITY,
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
    FunctionTerm,
    Imply,
    Not,
    NumericConstant,
    NumericExpression,
    Or,
    Parameter,
)
from tamp.language._task import Task

GroundAtom = tuple[str, ...]
"""``(predicate, arg, ...)``."""

State = frozenset[GroundAtom]


class Step(Protocol):
    @property
    def name(self) -> str: ...

    @property
    def args(self) -> tuple[str, ...]: ...


@dataclass(frozen=True)
class ValidationResult:
    valid: bool
    """Every step applicable and the goal reached."""
    cost: float
    """Total cost under the task's metric (plan length without one), up to the failure."""
    message: str
    """Why the plan is invalid, or "" if it is valid."""
    failed_step: int = -1
    """The 0-based index of the first inapplicable step; -1 if none failed."""


class Semantics:
    def __init__(self, task: Task) -> None:
        self.task = task
        axioms = task.domain.axioms
        strata = stratify((a.head.name, literals(a.body)) for a in axioms)
        self._layers = [
            [a for a in axioms if strata[a.head.name] == level]
            for level in sorted(set(strata.values()))
        ]
        self._recursive = [
            any(p in {a.head.name for a in layer} for a in layer for p, _ in literals(a.body))
            for layer in self._layers
        ]
        """Whether a layer's axioms use its own predicates (else one pass computes it)."""
        self._derived: tuple[State, State] | None = None
        """The last state derived and its result: `step` is often asked about one state."""

    def initial_state(self) -> State:
        return frozenset((a.predicate, *a.args) for a in self.task.problem.init)

    def _bindings(self, parameters: Sequence[Parameter]) -> Iterable[dict[str, str]]:
        pools = [self.task.objects_of(p.types) for p in parameters]
        for values in itertools.product(*pools):
            yield {p.name: v for p, v in zip(parameters, values, strict=True)}

    def derive(self, state: State) -> State:
        """`state` with every derived atom that holds in it."""
        if self._derived is not None and self._derived[0] == state:
            return self._derived[1]
        current = set(state)
        for layer, recursive in zip(self._layers, self._recursive, strict=True):
            while True:
                added = False
                for axiom in layer:
                    for binding in self._bindings(axiom.head.parameters):
                        atom = (axiom.head.name, *(binding[p.name] for p in axiom.head.parameters))
                        if atom not in current and self.holds(axiom.body, current, binding):
                            current.add(atom)
                            added = True
                if not (added and recursive):
                    break
        result = frozenset(current)
        self._derived = (state, result)
        return result

    def holds(
        self, formula: Formula, state: set[GroundAtom] | State, binding: Mapping[str, str]
    ) -> bool:
        if isinstance(formula, Atom):
            args = tuple(binding.get(a, a) for a in formula.args)
            if formula.predicate == EQUALITY:
                return args[0] == args[1]
            return (formula.predicate, *args) in state
        if isinstance(formula, Not):
            return not self.holds(formula.operand, state, binding)
        if isinstance(formula, And):
            return all(self.holds(f, state, binding) for f in formula.operands)
        if isinstance(formula, Or):
            return any(self.holds(f, state, binding) for f in formula.operands)
        if isinstance(formula, Imply):
            return not self.holds(formula.antecedent, state, binding) or self.holds(
                formula.consequent, state, binding
            )
        assert isinstance(formula, Exists | ForAll)
        if isinstance(formula, Exists) and isinstance(formula.body, And):
            # Conjuncts that ignore the quantified variables are checked once, not per binding.
            names = {v.name for v in formula.variables}
            outer = [f for f in formula.body.operands if not _mentions(f, names)]
            if outer and not all(self.holds(f, state, binding) for f in outer):
                return False
        inner = (
            self.holds(formula.body, state, {**binding, **extra})
            for extra in self._bindings(formula.variables)
        )
        return any(inner) if isinstance(formula, Exists) else all(inner)

    def _effects(
        self,
        effect: Effect,
        state: State,
        binding: Mapping[str, str],
        adds: set[GroundAtom],
        deletes: set[GroundAtom],
        costs: list[float | None],
    ) -> None:
        if isinstance(effect, AddEffect | DeleteEffect):
            atom = (effect.atom.predicate, *(binding.get(a, a) for a in effect.atom.args))
            (adds if isinstance(effect, AddEffect) else deletes).add(atom)
        elif isinstance(effect, ConjunctiveEffect):
            for part in effect.effects:
                self._effects(part, state, binding, adds, deletes, costs)
        elif isinstance(effect, ConditionalEffect):
            if self.holds(effect.condition, state, binding):
                self._effects(effect.effect, state, binding, adds, deletes, costs)
        elif isinstance(effect, CostEffect):
            costs.append(self._number(effect.amount, binding))
        else:
            for extra in self._bindings(effect.variables):
                self._effects(effect.effect, state, {**binding, **extra}, adds, deletes, costs)

    def _number(self, expression: NumericExpression, binding: Mapping[str, str]) -> float | None:
        if isinstance(expression, NumericConstant):
            return expression.value
        if isinstance(expression, FunctionTerm):
            key = (expression.function, tuple(binding.get(a, a) for a in expression.args))
            return self.task.problem.function_values.get(key)
        assert isinstance(expression, Arithmetic)
        values = [self._number(o, binding) for o in expression.operands]
        if any(v is None for v in values):
            return None
        numbers = [v for v in values if v is not None]
        if expression.operator == "+":
            return sum(numbers)
        if expression.operator == "*":
            return math.prod(numbers)
        if expression.operator == "-":
            return -numbers[0] if len(numbers) == 1 else numbers[0] - sum(numbers[1:])
        return numbers[0] / numbers[1] if numbers[1] else None

    def step(self, state: State, name: str, args: Sequence[str]) -> tuple[State, float] | str:
        """The successor of `state` and the action's cost, or why the action cannot apply."""
        action = self.task.domain.actions_by_name.get(name)
        if action is None:
            return f"there is no action '{name}'"
        if len(args) != len(action.parameters):
            return f"'{name}' takes {len(action.parameters)} arguments, got {len(args)}"
        types = self.task.object_types
        for parameter, arg in zip(action.parameters, args, strict=True):
            if arg not in types:
                return f"'{arg}' is not an object"
            if not any(self.task.domain.types.is_subtype(types[arg], t) for t in parameter.types):
                return f"'{arg}' is not of type {' or '.join(parameter.types)}"
        binding = {p.name: a for p, a in zip(action.parameters, args, strict=True)}
        extended = self.derive(state)
        if not self.holds(action.precondition, extended, binding):
            return "its precondition does not hold"
        adds: set[GroundAtom] = set()
        deletes: set[GroundAtom] = set()
        costs: list[float | None] = []
        self._effects(action.effect, extended, binding, adds, deletes, costs)
        if any(c is None for c in costs):
            return "its cost is undefined (a function value is missing)"
        cost = sum(c for c in costs if c is not None) if self.task.uses_action_costs else 1.0
        return (state - deletes) | adds, cost


def _mentions(formula: Formula, names: set[str]) -> bool:
    if isinstance(formula, Atom):
        return any(a in names for a in formula.args)
    if isinstance(formula, Not):
        return _mentions(formula.operand, names)
    if isinstance(formula, And | Or):
        return any(_mentions(f, names) for f in formula.operands)
    if isinstance(formula, Imply):
        return _mentions(formula.antecedent, names) or _mentions(formula.consequent, names)
    assert isinstance(formula, Exists | ForAll)
    return _mentions(formula.body, names - {v.name for v in formula.variables})


def validate_plan(task: Task, plan: Sequence[Step]) -> ValidationResult:
    """Simulate `plan` from the initial state and check that it reaches the goal."""
    semantics = Semantics(task)
    state = semantics.initial_state()
    total = 0.0
    for index, step in enumerate(plan):
        result = semantics.step(state, step.name, step.args)
        if isinstance(result, str):
            text = f"({' '.join((step.name, *step.args))})"
            return ValidationResult(False, total, f"step {index + 1} {text}: {result}", index)
        state, cost = result
        total += cost
    if not semantics.holds(task.problem.goal, semantics.derive(state), {}):
        return ValidationResult(False, total, "the plan does not reach the goal")
    return ValidationResult(True, total, "")
