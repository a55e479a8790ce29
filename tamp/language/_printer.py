"""Writing domains and problems back as PDDL text (for Fast Downward, and round-trip tests)."""

from __future__ import annotations

from collections.abc import Iterable

from tamp.language._syntax import (
    TOTAL_COST,
    AddEffect,
    And,
    Arithmetic,
    Atom,
    ConditionalEffect,
    ConjunctiveEffect,
    CostEffect,
    DeleteEffect,
    Domain,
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
    Problem,
    TypedObject,
    UniversalEffect,
)


def _number(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else repr(value)


def _types(types: tuple[str, ...]) -> str:
    return types[0] if len(types) == 1 else f"(either {' '.join(types)})"


def _parameters(parameters: Iterable[Parameter]) -> str:
    return " ".join(f"{p.name} - {_types(p.types)}" for p in parameters)


def _objects(objects: Iterable[TypedObject]) -> str:
    return " ".join(f"{o.name} - {o.type}" for o in objects)


def formula_to_pddl(formula: Formula) -> str:
    if isinstance(formula, Atom):
        return str(formula)
    if isinstance(formula, Not):
        return f"(not {formula_to_pddl(formula.operand)})"
    if isinstance(formula, And | Or):
        keyword = "and" if isinstance(formula, And) else "or"
        return f"({keyword} {' '.join(formula_to_pddl(f) for f in formula.operands)})".replace(
            f"({keyword} )", f"({keyword})"
        )
    if isinstance(formula, Imply):
        return (
            f"(imply {formula_to_pddl(formula.antecedent)} {formula_to_pddl(formula.consequent)})"
        )
    keyword = "exists" if isinstance(formula, Exists) else "forall"
    assert isinstance(formula, Exists | ForAll)
    return f"({keyword} ({_parameters(formula.variables)}) {formula_to_pddl(formula.body)})"


def numeric_to_pddl(expression: NumericExpression) -> str:
    if isinstance(expression, NumericConstant):
        return _number(expression.value)
    if isinstance(expression, FunctionTerm):
        return str(expression)
    assert isinstance(expression, Arithmetic)
    return f"({expression.operator} {' '.join(numeric_to_pddl(o) for o in expression.operands)})"


def effect_to_pddl(effect: Effect) -> str:
    if isinstance(effect, AddEffect):
        return str(effect.atom)
    if isinstance(effect, DeleteEffect):
        return f"(not {effect.atom})"
    if isinstance(effect, ConjunctiveEffect):
        return f"(and {' '.join(effect_to_pddl(e) for e in effect.effects)})".replace(
            "(and )", "(and)"
        )
    if isinstance(effect, UniversalEffect):
        return f"(forall ({_parameters(effect.variables)}) {effect_to_pddl(effect.effect)})"
    if isinstance(effect, ConditionalEffect):
        return f"(when {formula_to_pddl(effect.condition)} {effect_to_pddl(effect.effect)})"
    assert isinstance(effect, CostEffect)
    return f"(increase ({TOTAL_COST}) {numeric_to_pddl(effect.amount)})"


def domain_to_pddl(domain: Domain) -> str:
    """The domain as PDDL with every requirement it uses declared."""
    lines = [f"(define (domain {domain.name})"]
    requirements = sorted(
        domain.requirements
        | {":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality"}
        | {":existential-preconditions", ":universal-preconditions", ":conditional-effects"}
        | ({":derived-predicates"} if domain.axioms else set())
        | ({":action-costs"} if _uses_costs(domain) else set())
    )
    lines.append(f"  (:requirements {' '.join(requirements)})")
    subtypes = [d for d in domain.types.definitions if d.parent is not None]
    if subtypes:
        lines.append(f"  (:types {' '.join(f'{d.name} - {d.parent}' for d in subtypes)})")
    if domain.constants:
        lines.append(f"  (:constants {_objects(domain.constants)})")
    lines.append("  (:predicates")
    for predicate in domain.predicates:
        lines.append(
            f"    ({' '.join((predicate.name, _parameters(predicate.parameters)))})".replace(
                " )", ")"
            )
        )
    lines.append("  )")
    lines.append("  (:functions")
    for function in domain.functions:
        signature = " ".join((function.name, _parameters(function.parameters))).strip()
        lines.append(f"    ({signature}) - number")
    lines.append("  )")
    for axiom in domain.axioms:
        head = " ".join((axiom.head.name, _parameters(axiom.head.parameters))).strip()
        lines.append(f"  (:derived ({head}) {formula_to_pddl(axiom.body)})")
    for action in domain.actions:
        lines.append(f"  (:action {action.name}")
        lines.append(f"    :parameters ({_parameters(action.parameters)})")
        lines.append(f"    :precondition {formula_to_pddl(action.precondition)}")
        lines.append(f"    :effect {effect_to_pddl(action.effect)})")
    lines.append(")")
    return "\n".join(lines) + "\n"


def problem_to_pddl(problem: Problem) -> str:
    lines = [f"(define (problem {problem.name})", f"  (:domain {problem.domain_name})"]
    if problem.objects:
        lines.append(f"  (:objects {_objects(problem.objects)})")
    lines.append("  (:init")
    for atom in sorted(problem.init, key=str):
        lines.append(f"    {atom}")
    for (function, args), value in sorted(problem.function_values.items()):
        if function != TOTAL_COST:
            lines.append(f"    (= ({' '.join((function, *args))}) {_number(value)})")
    if problem.metric is not None:
        lines.append(f"    (= ({TOTAL_COST}) 0)")
    lines.append("  )")
    lines.append(f"  (:goal {formula_to_pddl(problem.goal)})")
    if problem.metric is not None:
        lines.append(f"  (:metric minimize ({TOTAL_COST}))")
    lines.append(")")
    return "\n".join(lines) + "\n"


def _uses_costs(domain: Domain) -> bool:
    def walk(effect: Effect) -> bool:
        if isinstance(effect, CostEffect):
            return True
        if isinstance(effect, ConjunctiveEffect):
            return any(walk(e) for e in effect.effects)
        return False

    return any(walk(a.effect) for a in domain.actions)
