"""What a plan does on a task, computed straight from the parsed formulas.

This interpreter shares no code with grounding or search: quantifiers range over the objects,
derived predicates are evaluated by a stratified fixpoint over the lifted axioms. It checks the
planners (every plan in the tests goes through it) and it explains plans: with a set of *tracked*
atoms (a stream planner's optimistic facts) it reports which of them a plan relies on, and which
atoms of *external* predicates it relies on being false.

Quantifiers over a conjunction (``exists``) or an implication (``forall``) whose anchor is a
positive atom of an ordinary predicate only visit the bindings that make the anchor true: the
other bindings are decided by the anchor alone, and its falsity needs no support.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Collection, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Protocol

from tamp.language._formulas import function_terms, head_anchors, mentions, substitute_numeric
from tamp.language._strata import literals, stratify
from tamp.language._syntax import (
    EQUALITY,
    AddEffect,
    And,
    Atom,
    Axiom,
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

Support = frozenset[tuple[bool, GroundAtom]]
"""``(True, atom)``: a tracked atom relied on being true; ``(False, atom)``: an atom of an
external predicate relied on being false."""

NO_SUPPORT: Support = frozenset()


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


@dataclass
class StateView:
    """A state with its derived atoms and an index by predicate, built once per state."""

    atoms: State
    static: Mapping[str, list[GroundAtom]]
    """The task's static atoms by predicate (shared by every state)."""
    derived: dict[GroundAtom, Support]
    """Every derived atom that holds, with the support of its first derivation."""
    by_predicate: dict[str, list[GroundAtom]] = field(default_factory=dict)
    false_support: dict[GroundAtom, Support] = field(default_factory=dict)
    indexes: dict[tuple[str, tuple[int, ...]], dict[tuple[str, ...], list[GroundAtom]]] = field(
        default_factory=dict
    )
    static_indexes: dict[tuple[str, tuple[int, ...]], dict[tuple[str, ...], list[GroundAtom]]] = (
        field(default_factory=dict)
    )
    """Shared by every state, like `static`."""
    complete_layers: int = 0
    """Strata whose derived atoms are final: a derived atom absent from a complete stratum is
    false; one from a stratum still being computed may yet become true."""

    def __contains__(self, atom: GroundAtom) -> bool:
        return atom in self.atoms or atom in self.derived

    def matching(
        self, predicate: str, positions: tuple[int, ...], key: tuple[str, ...]
    ) -> list[GroundAtom]:
        """The atoms of `predicate` whose arguments at `positions` (1-based in the atom) are
        `key`, from an index built on first use."""
        if not positions:
            return self.of(predicate)
        indexes = self.static_indexes if predicate in self.static else self.indexes
        index = indexes.get((predicate, positions))
        if index is None:
            index = {}
            for atom in self.of(predicate):
                index.setdefault(tuple(atom[p] for p in positions), []).append(atom)
            indexes[(predicate, positions)] = index
        return index.get(key, [])

    def of(self, predicate: str) -> list[GroundAtom]:
        static = self.static.get(predicate)
        if static is not None:
            return static
        atoms = self.by_predicate.get(predicate)
        if atoms is None:
            # Sorted, so that which support is found first does not depend on the hash seed.
            atoms = sorted(
                a for a in itertools.chain(self.atoms, self.derived) if a[0] == predicate
            )
            self.by_predicate[predicate] = atoms
        return atoms


@dataclass(frozen=True)
class PlanExplanation:
    """What a plan relies on, from `Semantics.explain`."""

    valid: bool
    message: str
    support: Support
    """Tracked atoms relied on being true, external atoms relied on being false."""
    functions: frozenset[tuple[str, tuple[str, ...]]]
    """The function terms the plan's cost reads, as ``(name, args)``."""
    step_support: tuple[Support, ...]
    """The support of each step's precondition and effects (the goal's is not included)."""


class Semantics:
    """Evaluates formulas, actions and plans of one task.

    `tracked` atoms are those whose use `support` reports (a stream planner's optimistic facts);
    `external` predicates are tested on demand and assumed false until then.
    """

    def __init__(
        self,
        task: Task,
        tracked: Collection[GroundAtom] = (),
        external: Collection[str] = (),
        function_values: Mapping[tuple[str, tuple[str, ...]], float] | None = None,
    ) -> None:
        self.task = task
        self.tracked = tracked
        self.external = frozenset(external)
        self.function_values = (
            task.problem.function_values if function_values is None else function_values
        )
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
        self._stratum = {
            name: index
            for index, layer in enumerate(self._layers)
            for name in {a.head.name for a in layer}
        }
        self._derived_predicates = frozenset(strata)
        fluent = task.domain.fluent_predicates
        self._fluent = fluent
        self._static: frozenset[GroundAtom] = frozenset(
            (a.predicate, *a.args) for a in task.problem.init if a.predicate not in fluent
        )
        index: dict[str, list[GroundAtom]] = {}
        for atom in self._static:
            index.setdefault(atom[0], []).append(atom)
        for name in task.domain.predicates_by_name:
            if name not in fluent and name not in self._derived_predicates:
                index.setdefault(name, [])
        self._static_index = {name: sorted(atoms) for name, atoms in index.items()}
        self._static_indexes: dict[
            tuple[str, tuple[int, ...]], dict[tuple[str, ...], list[GroundAtom]]
        ] = {}
        self._last: StateView | None = None
        self._anchors: dict[int, list[tuple[Atom, tuple[int, ...]]]] = {}
        """Per axiom, the body atoms that bind every head variable (`head_anchors`)."""

    # -- states --

    def initial_state(self) -> State:
        """The initial atoms of fluent predicates: static atoms live in the `Semantics` itself,
        so that states stay small whatever the number of static facts."""
        return frozenset(
            (a.predicate, *a.args) for a in self.task.problem.init if a.predicate in self._fluent
        )

    def view(self, state: State) -> StateView:
        """`state` with its derived atoms (cached for the last state asked about)."""
        if self._last is not None and self._last.atoms == state:
            return self._last
        view = StateView(state, self._static_index, {}, static_indexes=self._static_indexes)
        for layer, recursive in zip(self._layers, self._recursive, strict=True):
            view.false_support.clear()  # explanations from an unfinished stratum are provisional
            while True:
                added = False
                for axiom in layer:
                    for binding in self._head_bindings(axiom, view):
                        atom = (axiom.head.name, *(binding[p.name] for p in axiom.head.parameters))
                        if atom in view.derived:
                            continue
                        value, support = self.support(axiom.body, view, binding)
                        if value:
                            view.derived[atom] = support
                            view.by_predicate.pop(axiom.head.name, None)
                            added = True
                if not (added and recursive):
                    break
            view.complete_layers += 1
        view.false_support.clear()
        self._last = view
        return view

    def derive(self, state: State) -> State:
        """`state` with every derived atom that holds in it (static atoms not included)."""
        return state | frozenset(self.view(state).derived)

    def _head_bindings(self, axiom: Axiom, view: StateView) -> Iterator[dict[str, str]]:
        """The bindings of `axiom`'s head that its body could hold for: those of the matching
        atoms of the body's conjunct (past its outer ``exists``) over every head variable with
        the fewest atoms, else every binding of the head's types. Enumerating the types alone
        was quadratic in the objects for a two-place head (Kitchen's ``On``, over 12,000
        placeholder objects: minutes per optimistic plan)."""
        anchors = self._anchors.get(id(axiom))
        if anchors is None:
            anchors = self._anchors[id(axiom)] = head_anchors(axiom, self._derived_predicates)
        parameters = axiom.head.parameters
        if not anchors:
            yield from self._bindings(parameters)
            return
        atom, positions = min(anchors, key=lambda a: len(view.of(a[0].predicate)))
        seen: set[tuple[str, ...]] = set()
        for ground in view.of(atom.predicate):
            values = tuple(ground[i] for i in positions)
            if values in seen or any(
                atom.args[i - 1] == atom.args[j - 1] and ground[i] != ground[j]
                for i in positions
                for j in positions
            ):
                continue
            seen.add(values)
            binding = {p.name: v for p, v in zip(parameters, values, strict=True)}
            if all(self.task.is_of(v, p.types) for p, v in zip(parameters, values, strict=True)):
                yield binding

    def _bindings(self, parameters: Sequence[Parameter]) -> Iterator[dict[str, str]]:
        pools = [self.task.objects_of(p.types) for p in parameters]
        for values in itertools.product(*pools):
            yield {p.name: v for p, v in zip(parameters, values, strict=True)}

    # -- formulas --

    def holds(self, formula: Formula, state: StateView | State, binding: Mapping[str, str]) -> bool:
        view = state if isinstance(state, StateView) else self.view(state)
        return self.support(formula, view, binding)[0]

    def support(
        self, formula: Formula, view: StateView, binding: Mapping[str, str]
    ) -> tuple[bool, Support]:
        """Whether `formula` holds, and the tracked and external atoms that decide it."""
        if isinstance(formula, Atom):
            return self._atom(formula, view, binding)
        if isinstance(formula, Not):
            value, support = self.support(formula.operand, view, binding)
            return not value, support
        if isinstance(formula, And):
            return self._all(self.support(f, view, binding) for f in formula.operands)
        if isinstance(formula, Or):
            return self._any(self.support(f, view, binding) for f in formula.operands)
        if isinstance(formula, Imply):
            antecedent = self.support(formula.antecedent, view, binding)
            if not antecedent[0]:
                return True, antecedent[1]
            return self.support(formula.consequent, view, binding)
        assert isinstance(formula, Exists | ForAll)
        return self._quantified(formula, view, binding)

    @staticmethod
    def _all(parts: Iterable[tuple[bool, Support]]) -> tuple[bool, Support]:
        supports = []
        for value, support in parts:
            if not value:
                return False, support
            if support:
                supports.append(support)
        return True, frozenset().union(*supports) if supports else NO_SUPPORT

    @staticmethod
    def _any(parts: Iterable[tuple[bool, Support]]) -> tuple[bool, Support]:
        supports = []
        for value, support in parts:
            if value:
                return True, support
            if support:
                supports.append(support)
        return False, frozenset().union(*supports) if supports else NO_SUPPORT

    def _atom(
        self, atom: Atom, view: StateView, binding: Mapping[str, str]
    ) -> tuple[bool, Support]:
        args = tuple(binding.get(a, a) for a in atom.args)
        if atom.predicate == EQUALITY:
            return args[0] == args[1], NO_SUPPORT
        ground = (atom.predicate, *args)
        if atom.predicate in self._derived_predicates:
            if ground in view.derived:
                return True, view.derived[ground]
            if self._stratum[atom.predicate] >= view.complete_layers:
                return False, NO_SUPPORT  # not derived yet: only positive uses reach here
            return False, self._false_support(ground, view, set())
        if ground in view.atoms or ground in self._static:
            return True, frozenset({(True, ground)}) if ground in self.tracked else NO_SUPPORT
        if atom.predicate in self.external:
            return False, frozenset({(False, ground)})
        return False, NO_SUPPORT

    def _false_support(self, atom: GroundAtom, view: StateView, stack: set[GroundAtom]) -> Support:
        """Why a derived atom does not hold: the support of every rule body's falsity."""
        known = view.false_support.get(atom)
        if known is not None:
            return known
        if atom in stack:
            return NO_SUPPORT  # an atom on a cycle has no support from outside: false
        stack.add(atom)
        supports = []
        for axiom in self.task.domain.axioms:
            if axiom.head.name != atom[0]:
                continue
            binding = {p.name: a for p, a in zip(axiom.head.parameters, atom[1:], strict=True)}
            value, support = self.support(axiom.body, view, binding)
            assert not value, f"{atom} is derivable but was not derived"
            if support:
                supports.append(support)
        stack.discard(atom)
        result = frozenset().union(*supports) if supports else NO_SUPPORT
        view.false_support[atom] = result
        return result

    def _quantified(
        self, formula: Exists | ForAll, view: StateView, binding: Mapping[str, str]
    ) -> tuple[bool, Support]:
        names = {v.name for v in formula.variables}
        exists = isinstance(formula, Exists)
        body = formula.body
        # The anchors: for exists, the positive conjuncts; for forall, the antecedent of an
        # implication; the variables are bound by joining them, fewest matches first.
        conjuncts: tuple[Formula, ...] = ()
        if exists:
            conjuncts = body.operands if isinstance(body, And) else (body,)
            outer = [f for f in conjuncts if not mentions(f, names)]
            if outer:
                value, support = self._all(self.support(f, view, binding) for f in outer)
                if not value:
                    return False, support
        elif isinstance(body, Imply):
            antecedent = body.antecedent
            conjuncts = antecedent.operands if isinstance(antecedent, And) else (antecedent,)
        candidates = self._join(conjuncts, formula.variables, view, binding)
        evaluations = (self.support(body, view, {**binding, **extra}) for extra in candidates)
        return self._any(evaluations) if exists else self._all(evaluations)

    def _join(
        self,
        conjuncts: tuple[Formula, ...],
        variables: tuple[Parameter, ...],
        view: StateView,
        binding: Mapping[str, str],
    ) -> Iterator[dict[str, str]]:
        """Bindings of `variables` that could make the positive atoms among `conjuncts` hold: the
        atom with the fewest matches binds its variables, then the next one the rest. Binding
        the rest over every object of their types instead took minutes on Kitchen's ``On``
        (``AtPose ?c ?p`` bound ``?p``, and ``?p2`` ran over 12,000 objects)."""
        if not variables:
            yield {}
            return
        names = {v.name for v in variables}
        anchor = self._anchor(conjuncts, names, view, binding)
        if anchor is None:
            yield from self._bindings(variables)
            return
        for extra in self._candidates(variables, anchor, view, binding):
            rest = tuple(v for v in variables if v.name not in extra)
            inner = {**binding, **extra}
            for more in self._join(conjuncts, rest, view, inner):
                yield {**extra, **more}

    def _anchor(
        self,
        formulas: Iterable[Formula],
        names: set[str],
        view: StateView,
        binding: Mapping[str, str],
    ) -> Atom | None:
        """Of the positive atoms of ordinary predicates over some of the quantified `names`, the
        one with the fewest matching atoms in `view`."""
        best: Atom | None = None
        fewest = 0
        for formula in formulas:
            if (
                isinstance(formula, Atom)
                and formula.predicate != EQUALITY
                and formula.predicate not in self._derived_predicates
                and formula.predicate not in self.external
                and any(a in names for a in formula.args)
            ):
                count = len(self._matches(formula, names, view, binding))
                if best is None or count < fewest:
                    best, fewest = formula, count
        return best

    @staticmethod
    def _matches(
        anchor: Atom, names: set[str], view: StateView, binding: Mapping[str, str]
    ) -> list[GroundAtom]:
        positions = tuple(i + 1 for i, t in enumerate(anchor.args) if t not in names)
        key = tuple(binding.get(anchor.args[p - 1], anchor.args[p - 1]) for p in positions)
        return view.matching(anchor.predicate, positions, key)

    def _candidates(
        self,
        variables: tuple[Parameter, ...],
        anchor: Atom | None,
        view: StateView,
        binding: Mapping[str, str],
    ) -> Iterator[dict[str, str]]:
        if anchor is None:
            yield from self._bindings(variables)
            return
        types = {v.name: v for v in variables}
        object_types = self.task.object_types
        hierarchy = self.task.domain.types
        for atom in self._matches(anchor, set(types), view, binding):
            extra: dict[str, str] = {}
            for term, value in zip(anchor.args, atom[1:], strict=True):
                if term in types:
                    if extra.get(term, value) != value:
                        break
                    extra[term] = value
            else:
                if all(
                    any(
                        hierarchy.is_subtype(object_types.get(value, ""), t)
                        for t in types[name].types
                    )
                    for name, value in extra.items()
                ):
                    yield extra

    # -- actions and plans --

    def _effects(
        self,
        effect: Effect,
        view: StateView,
        binding: Mapping[str, str],
        adds: set[GroundAtom],
        deletes: set[GroundAtom],
        costs: list[NumericExpression],
        supports: list[Support],
    ) -> None:
        if isinstance(effect, AddEffect | DeleteEffect):
            atom = (effect.atom.predicate, *(binding.get(a, a) for a in effect.atom.args))
            (adds if isinstance(effect, AddEffect) else deletes).add(atom)
        elif isinstance(effect, ConjunctiveEffect):
            for part in effect.effects:
                self._effects(part, view, binding, adds, deletes, costs, supports)
        elif isinstance(effect, ConditionalEffect):
            value, support = self.support(effect.condition, view, binding)
            supports.append(support)  # the outcome depends on it either way
            if value:
                self._effects(effect.effect, view, binding, adds, deletes, costs, supports)
        elif isinstance(effect, CostEffect):
            costs.append(substitute_numeric(effect.amount, binding))
        else:
            for extra in self._bindings(effect.variables):
                self._effects(
                    effect.effect, view, {**binding, **extra}, adds, deletes, costs, supports
                )

    def number(self, expression: NumericExpression) -> float | None:
        """The value of a ground numeric expression (None if a function value is missing)."""
        if isinstance(expression, NumericConstant):
            return expression.value
        if isinstance(expression, FunctionTerm):
            return self.function_values.get((expression.function, expression.args))
        return expression.combine([self.number(o) for o in expression.operands])

    def transition(
        self, state: State, name: str, args: Sequence[str]
    ) -> tuple[State, list[NumericExpression], Support] | str:
        """The successor, the ground cost terms and the support, or why the action cannot apply."""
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
        view = self.view(state)
        value, support = self.support(action.precondition, view, binding)
        if not value:
            return "its precondition does not hold"
        adds: set[GroundAtom] = set()
        deletes: set[GroundAtom] = set()
        costs: list[NumericExpression] = []
        supports = [support]
        self._effects(action.effect, view, binding, adds, deletes, costs, supports)
        return (state - deletes) | adds, costs, frozenset().union(*supports)

    def step(self, state: State, name: str, args: Sequence[str]) -> tuple[State, float] | str:
        """The successor of `state` and the action's cost, or why the action cannot apply."""
        outcome = self.transition(state, name, args)
        if isinstance(outcome, str):
            return outcome
        successor, costs, _ = outcome
        values = [self.number(c) for c in costs]
        if any(v is None for v in values):
            return "its cost is undefined (a function value is missing)"
        cost = math.fsum(v for v in values if v is not None) if self.task.uses_action_costs else 1.0
        return successor, cost

    def explain(self, plan: Sequence[Step], state: State | None = None) -> PlanExplanation:
        """Simulate `plan` and collect what it relies on (see `PlanExplanation`)."""
        state = self.initial_state() if state is None else state
        supports: list[Support] = []
        functions: set[tuple[str, tuple[str, ...]]] = set()
        for index, step in enumerate(plan):
            outcome = self.transition(state, step.name, step.args)
            if isinstance(outcome, str):
                text = f"({' '.join((step.name, *step.args))})"
                return PlanExplanation(
                    False,
                    f"step {index + 1} {text}: {outcome}",
                    NO_SUPPORT,
                    frozenset(),
                    tuple(supports),
                )
            state, costs, support = outcome
            supports.append(support)
            for cost in costs:
                functions.update(function_terms(cost))
        value, goal_support = self.support(self.task.problem.goal, self.view(state), {})
        if not value:
            return PlanExplanation(
                False, "the plan does not reach the goal", NO_SUPPORT, frozenset(), tuple(supports)
            )
        everything = frozenset().union(goal_support, *supports)
        return PlanExplanation(True, "", everything, frozenset(functions), tuple(supports))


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
    if not semantics.holds(task.problem.goal, state, {}):
        return ValidationResult(False, total, "the plan does not reach the goal")
    return ValidationResult(True, total, "")
