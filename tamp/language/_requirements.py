"""Which `:requirements` flags exist, what they imply, and which this stack implements."""

from __future__ import annotations

from collections.abc import Iterable

SUPPORTED = frozenset(
    {
        ":strips",
        ":typing",
        ":negative-preconditions",
        ":disjunctive-preconditions",
        ":equality",
        ":existential-preconditions",
        ":universal-preconditions",
        ":quantified-preconditions",
        ":conditional-effects",
        ":derived-predicates",
        ":action-costs",
        ":adl",
        # Commonly declared for action costs only; numeric conditions are still rejected where used.
        ":fluents",
        ":numeric-fluents",
    }
)

UNSUPPORTED = frozenset(
    {
        ":durative-actions",
        ":duration-inequalities",
        ":continuous-effects",
        ":timed-initial-literals",
        ":preferences",
        ":constraints",
        ":object-fluents",
        ":time",
        ":non-deterministic",
        ":probabilistic-effects",
    }
)

_IMPLIES: dict[str, tuple[str, ...]] = {
    ":adl": (
        ":strips",
        ":typing",
        ":negative-preconditions",
        ":disjunctive-preconditions",
        ":equality",
        ":quantified-preconditions",
        ":conditional-effects",
    ),
    ":quantified-preconditions": (":existential-preconditions", ":universal-preconditions"),
    ":fluents": (":numeric-fluents",),
    ":numeric-fluents": (":action-costs",),
}


def expand(requirements: Iterable[str]) -> frozenset[str]:
    """The flags declared plus every flag they imply."""
    result: set[str] = set()
    pending = list(requirements)
    while pending:
        flag = pending.pop()
        if flag not in result:
            result.add(flag)
            pending.extend(_IMPLIES.get(flag, ()))
    return frozenset(result)
