"""Stratifying derived predicates: which must be computed before which.

A derived predicate that depends on another one negatively must be computed strictly after it (the
negation is only meaningful once the other is complete). Domains whose derived predicates depend
negatively on themselves through a cycle have no such order and are rejected.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping

from tamp.language._syntax import (
    And,
    Atom,
    Exists,
    ForAll,
    Formula,
    Imply,
    Not,
    Or,
)


def literals(formula: Formula, positive: bool = True) -> Iterator[tuple[str, bool]]:
    """Each predicate occurrence in `formula` with its polarity in negation normal form."""
    if isinstance(formula, Atom):
        yield formula.predicate, positive
    elif isinstance(formula, Not):
        yield from literals(formula.operand, not positive)
    elif isinstance(formula, And | Or):
        for operand in formula.operands:
            yield from literals(operand, positive)
    elif isinstance(formula, Imply):
        yield from literals(formula.antecedent, not positive)
        yield from literals(formula.consequent, positive)
    elif isinstance(formula, Exists | ForAll):
        yield from literals(formula.body, positive)


class StratificationFailure(Exception):
    """Raised with the name of a derived predicate on a negative cycle."""

    def __init__(self, predicate: str) -> None:
        super().__init__(predicate)
        self.predicate = predicate


def stratify(rules: Iterable[tuple[str, Iterable[tuple[str, bool]]]]) -> Mapping[str, int]:
    """The stratum (0, 1, ...) of each derived predicate, given each rule's head and the
    predicates its body uses with their polarity. Predicates that are not rule heads are base
    facts and do not constrain the order."""
    edges: list[tuple[str, str, int]] = []
    heads: set[str] = set()
    rule_list = [(head, list(body)) for head, body in rules]
    for head, _ in rule_list:
        heads.add(head)
    for head, body in rule_list:
        for predicate, positive in body:
            if predicate in heads:
                edges.append((head, predicate, 0 if positive else 1))
    stratum = dict.fromkeys(heads, 0)
    limit = len(heads)
    changed = True
    while changed:
        changed = False
        for head, dependency, step in edges:
            required = stratum[dependency] + step
            if stratum[head] < required:
                if required > limit:
                    raise StratificationFailure(head)
                stratum[head] = required
                changed = True
    return stratum
