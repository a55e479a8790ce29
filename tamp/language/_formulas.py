"""What a formula mentions, and formulas with arguments substituted: the syntax-level helpers
of the plan interpreter (`_semantics`)."""

from __future__ import annotations

from collections.abc import Iterator, Mapping

from tamp.language._syntax import (
    EQUALITY,
    And,
    Arithmetic,
    Atom,
    Axiom,
    Exists,
    ForAll,
    Formula,
    FunctionTerm,
    Imply,
    Not,
    NumericConstant,
    NumericExpression,
    Or,
    is_variable,
)


def substitute_numeric(
    expression: NumericExpression, binding: Mapping[str, str]
) -> NumericExpression:
    if isinstance(expression, NumericConstant):
        return expression
    if isinstance(expression, FunctionTerm):
        return FunctionTerm(expression.function, tuple(binding.get(a, a) for a in expression.args))
    return Arithmetic(
        expression.operator, tuple(substitute_numeric(o, binding) for o in expression.operands)
    )


def function_terms(expression: NumericExpression) -> Iterator[tuple[str, tuple[str, ...]]]:
    if isinstance(expression, FunctionTerm):
        yield expression.function, expression.args
    elif isinstance(expression, Arithmetic):
        for operand in expression.operands:
            yield from function_terms(operand)


def mentions(formula: Formula, names: set[str]) -> bool:
    if isinstance(formula, Atom):
        return any(a in names for a in formula.args if is_variable(a))
    if isinstance(formula, Not):
        return mentions(formula.operand, names)
    if isinstance(formula, And | Or):
        return any(mentions(f, names) for f in formula.operands)
    if isinstance(formula, Imply):
        return mentions(formula.antecedent, names) or mentions(formula.consequent, names)
    assert isinstance(formula, Exists | ForAll)
    return mentions(formula.body, names - {v.name for v in formula.variables})


def head_anchors(axiom: Axiom, derived: frozenset[str]) -> list[tuple[Atom, tuple[int, ...]]]:
    """The positive atoms of ordinary predicates among the conjuncts of `axiom`'s body (inside
    one outer ``exists``) that mention every head variable, each with the position (1-based in
    the ground atom) of each head variable."""
    body = axiom.body
    if isinstance(body, Exists):
        body = body.body
    conjuncts = body.operands if isinstance(body, And) else (body,)
    head = [p.name for p in axiom.head.parameters]
    anchors = []
    for formula in conjuncts:
        if (
            isinstance(formula, Atom)
            and formula.predicate != EQUALITY
            and formula.predicate not in derived
            and all(name in formula.args for name in head)
        ):
            anchors.append((formula, tuple(formula.args.index(name) + 1 for name in head)))
    return anchors
