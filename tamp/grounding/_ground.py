"""Grounding by relaxed reachability, then instantiation of what is reachable.

1. Every action variant, conditional effect and axiom rule becomes a Datalog-style rule over the
   atoms of the task; negative literals over fluent and derived predicates are ignored (the
   relaxation), those over static predicates and equality are exact filters.
2. A semi-naive fixpoint finds every atom reachable in the relaxation: in each round a rule is
   joined only against bindings that use at least one atom new in the previous round.
3. Actions and axioms are instantiated over the reachable atoms; static facts are evaluated
   and disappear, deletes of unreachable atoms are dropped, unreachable actions never appear.
"""

from __future__ import annotations

import time
from collections import defaultdict
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass

from tamp.deadline import Deadline
from tamp.errors import GroundingError
from tamp.grounding._join import Args, Binding, Database, Join, substitute
from tamp.grounding._normalize import Literal, NormalAction, NormalEffect, NormalTask, normalize
from tamp.grounding._task import (
    GroundAction,
    GroundAxiom,
    GroundConditionalEffect,
    GroundingStatistics,
    GroundTask,
)
from tamp.language import (
    EQUALITY,
    TOTAL_COST,
    Arithmetic,
    FunctionTerm,
    NumericConstant,
    NumericExpression,
    Parameter,
    Task,
)


@dataclass
class _Rule:
    join: Join
    heads: tuple[Literal, ...]


class _Grounder:
    def __init__(self, task: Task, normal: NormalTask, deadline: Deadline) -> None:
        self.task = task
        self.normal = normal
        self.deadline = deadline
        self.fluent = {e.literal.predicate for a in normal.actions for e in a.effects}
        self.derived = {r.head.predicate for r in normal.rules}
        self.static: dict[str, set[Args]] = defaultdict(set)
        self.database = Database()
        for atom in sorted(task.problem.init, key=lambda a: (a.predicate, a.args)):
            if atom.predicate not in self.fluent:
                self.static[atom.predicate].add(atom.args)
            self.database.add(atom.predicate, atom.args)
        self._domains: dict[tuple[str, ...], frozenset[str]] = {}

    def domain(self, types: tuple[str, ...]) -> frozenset[str]:
        domain = self._domains.get(types)
        if domain is None:
            domain = frozenset(self.task.objects_of(types))
            self._domains[types] = domain
        return domain

    def is_static(self, predicate: str) -> bool:
        return predicate not in self.fluent and predicate not in self.derived

    def join(
        self,
        variables: Sequence[Parameter],
        literals: Sequence[Literal],
        prebound: Sequence[Parameter] = (),
    ) -> Join:
        positive = [lit for lit in literals if lit.positive and lit.predicate != EQUALITY]
        filters = [
            lit
            for lit in literals
            if lit.predicate == EQUALITY or (not lit.positive and self.is_static(lit.predicate))
        ]
        domains = {v.name: self.domain(v.types) for v in (*prebound, *variables)}
        return Join(
            variables,
            positive,
            filters,
            domains,
            self.static,
            frozenset(v.name for v in prebound),
        )

    # -- 1 and 2: relaxed reachability --

    def reachability_rules(self) -> list[_Rule]:
        rules = []
        for action in self.normal.actions:
            simple = tuple(
                e.literal
                for e in action.effects
                if e.literal.positive and not e.parameters and not e.condition
            )
            rules.append(_Rule(self.join(action.parameters, action.precondition), simple))
            for effect in action.effects:
                if effect.literal.positive and (effect.parameters or effect.condition):
                    join = self.join(
                        action.parameters + effect.parameters,
                        action.precondition + effect.condition,
                    )
                    rules.append(_Rule(join, (effect.literal,)))
        for rule in self.normal.rules:
            rules.append(_Rule(self.join(rule.parameters, rule.body), (rule.head,)))
        return rules

    def explore(self) -> None:
        rules = self.reachability_rules()
        database = self.database
        delta: dict[str, list[Args]] | None = None
        while True:
            new: dict[str, dict[Args, None]] = defaultdict(dict)
            for rule in rules:
                self.deadline.check()
                if not rule.heads:
                    continue
                for binding in self._rule_bindings(rule, delta):
                    for head in rule.heads:
                        args = substitute(head, binding)
                        if (head.predicate, args) not in database:
                            new[head.predicate][args] = None
            if not new:
                return
            for predicate, atoms in new.items():
                for args in atoms:
                    database.add(predicate, args)
            delta = {p: list(a) for p, a in new.items()}

    def _rule_bindings(self, rule: _Rule, delta: dict[str, list[Args]] | None) -> Iterator[Binding]:
        if delta is None:
            yield from rule.join.bindings(self.database)
            return
        for index, literal in enumerate(rule.join.positive):
            atoms = delta.get(literal.predicate)
            if atoms:
                yield from rule.join.bindings(self.database, first=(index, atoms))

    # -- 3: instantiation --

    def ground(self) -> GroundTask:
        start = time.perf_counter()
        self.explore()
        database = self.database
        fact_atoms: list[tuple[str, Args]] = []
        for predicate in sorted(self.fluent - self.derived):
            fact_atoms.extend(
                (predicate, args) for args in sorted(database.atoms.get(predicate, ()))
            )
        num_fluents = len(fact_atoms)
        for predicate in sorted(self.derived):
            fact_atoms.extend(
                (predicate, args) for args in sorted(database.atoms.get(predicate, ()))
            )
        self.fact_index = {atom: i for i, atom in enumerate(fact_atoms)}

        initial = 0
        for atom in self.task.problem.init:
            index = self.fact_index.get((atom.predicate, atom.args))
            if index is not None:
                initial |= 1 << index

        actions: dict[tuple[object, ...], GroundAction] = {}
        for action in self.normal.actions:
            for ground in self._instantiate_action(action):
                key = (
                    ground.name,
                    ground.args,
                    ground.pre_pos,
                    ground.pre_neg,
                    ground.add,
                    ground.delete,
                    ground.conditional,
                    ground.cost,
                )
                actions.setdefault(key, ground)

        layers: dict[int, dict[tuple[int, int, int], GroundAxiom]] = defaultdict(dict)
        for rule in self.normal.rules:
            self.deadline.check()
            join = self.join(rule.parameters, rule.body)
            for binding in join.bindings(database):
                body = self._ground_literals(rule.body, binding)
                if body is None:
                    continue
                head = self.fact_index[(rule.head.predicate, substitute(rule.head, binding))]
                axiom = GroundAxiom(head, body[0], body[1])
                layers[self.normal.strata[rule.head.predicate]][(head, body[0], body[1])] = axiom

        goal = self._ground_literals(self.normal.goal, {})
        unsolvable = goal is None
        goal_pos, goal_neg = goal if goal is not None else (0, 0)

        facts = tuple(f"({' '.join((p, *args))})" for p, args in fact_atoms)
        ground_actions = tuple(actions.values())
        axiom_layers = tuple(tuple(layers[s].values()) for s in sorted(layers))
        statistics = GroundingStatistics(
            reachable_atoms=sum(len(a) for a in database.atoms.values()),
            fluent_facts=num_fluents,
            derived_facts=len(fact_atoms) - num_fluents,
            actions=len(ground_actions),
            axioms=sum(len(layer) for layer in axiom_layers),
            static_predicates=len({p for p in self.static if self.is_static(p)}),
            seconds=time.perf_counter() - start,
        )
        return GroundTask(
            facts=facts,
            atoms=tuple((p, *args) for p, args in fact_atoms),
            num_fluents=num_fluents,
            initial_state=initial,
            goal_pos=goal_pos,
            goal_neg=goal_neg,
            actions=ground_actions,
            axiom_layers=axiom_layers,
            action_costs=self.task.uses_action_costs,
            relaxed_unsolvable=unsolvable,
            statistics=statistics,
        )

    def _ground_literals(
        self, literals: Sequence[Literal], binding: Binding
    ) -> tuple[int, int] | None:
        """Positive and negative fact masks of a conjunction, or None if it can never hold."""
        pos = neg = 0
        for literal in literals:
            args = substitute(literal, binding)
            if literal.predicate == EQUALITY:
                if (args[0] == args[1]) != literal.positive:
                    return None
                continue
            if self.is_static(literal.predicate):
                if (args in self.static.get(literal.predicate, ())) != literal.positive:
                    return None
                continue
            index = self.fact_index.get((literal.predicate, args))
            if literal.positive:
                if index is None:
                    return None  # unreachable
                pos |= 1 << index
            elif index is not None:
                neg |= 1 << index
        if pos & neg:
            return None
        return pos, neg

    def _instantiate_action(self, action: NormalAction) -> Iterator[GroundAction]:
        self.deadline.check()
        join = self.join(action.parameters, action.precondition)
        arity = len(action.action.parameters)
        effect_joins = [
            self.join(e.parameters, e.condition, prebound=action.parameters)
            if e.parameters
            else None
            for e in action.effects
        ]
        for binding in join.bindings(self.database):
            precondition = self._ground_literals(action.precondition, binding)
            if precondition is None:
                continue
            cost = 0.0 if action.cost is None else self._evaluate(action.cost, binding, action)
            if cost is None:
                continue  # an undefined function value makes the action inapplicable
            add = delete = 0
            conditional: list[GroundConditionalEffect] = []
            for effect, effect_join in zip(action.effects, effect_joins, strict=True):
                for effect_binding in self._effect_bindings(effect, effect_join, binding):
                    ground = self._ground_effect(effect, effect_binding)
                    if ground is None:
                        continue
                    (cond_pos, cond_neg), fact, positive = ground
                    cond_pos &= ~precondition[0]  # implied by the precondition
                    if cond_neg & precondition[0] or cond_pos & precondition[1]:
                        continue  # contradicts the precondition: never fires
                    if cond_neg & precondition[1]:
                        cond_neg &= ~precondition[1]
                    bit = 1 << fact
                    if not cond_pos and not cond_neg:
                        if positive:
                            add |= bit
                        else:
                            delete |= bit
                    else:
                        conditional.append(
                            GroundConditionalEffect(
                                cond_pos, cond_neg, bit if positive else 0, 0 if positive else bit
                            )
                        )
            delete &= ~add  # an atom both added and deleted ends up true
            if not add & ~precondition[0] and not delete and not conditional:
                continue  # changes nothing
            args = tuple(binding[p.name] for p in action.action.parameters[:arity])
            yield GroundAction(
                action.action.name,
                args,
                precondition[0],
                precondition[1],
                add,
                delete,
                tuple(conditional),
                cost,
            )

    def _effect_bindings(
        self, effect: NormalEffect, join: Join | None, binding: Binding
    ) -> Iterator[Binding]:
        if join is None:
            yield binding
        else:
            yield from join.bindings(self.database, binding)

    def _ground_effect(
        self, effect: NormalEffect, binding: Binding
    ) -> tuple[tuple[int, int], int, bool] | None:
        condition = self._ground_literals(effect.condition, binding)
        if condition is None:
            return None
        fact = self.fact_index.get((effect.literal.predicate, substitute(effect.literal, binding)))
        if fact is None:
            return None  # deleting an atom that is never true
        return condition, fact, effect.literal.positive

    def _evaluate(
        self, expression: NumericExpression, binding: Binding, action: NormalAction
    ) -> float | None:
        value = _numeric(expression, binding, self.task.problem.function_values)
        if value is not None and value < 0:
            raise GroundingError(
                f"action '{action.action.name}' gets the negative cost {value:g} for arguments "
                f"{', '.join(binding[p.name] for p in action.action.parameters)}",
                action.action.location,
            )
        return value


def _numeric(
    expression: NumericExpression,
    binding: Binding,
    values: Mapping[tuple[str, tuple[str, ...]], float],
) -> float | None:
    if isinstance(expression, NumericConstant):
        return expression.value
    if isinstance(expression, FunctionTerm):
        if expression.function == TOTAL_COST:
            return None
        return values.get((expression.function, tuple(binding.get(a, a) for a in expression.args)))
    assert isinstance(expression, Arithmetic)
    return expression.combine([_numeric(o, binding, values) for o in expression.operands])


def ground(task: Task, deadline: Deadline | None = None) -> GroundTask:
    """Compile `task` for search. Raises `DeadlineExceeded` if `deadline` passes first."""
    return _Grounder(task, normalize(task), deadline or Deadline()).ground()
