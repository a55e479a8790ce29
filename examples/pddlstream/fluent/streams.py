"""The bindings and problem of PDDLStream's advanced/fluent example, in this project's format.

A block other than b2 cannot be picked while b2 is on the table, so b2 must be taken first.
"""

from __future__ import annotations

from collections.abc import Sequence

from tamp.streams import GeneratedProblem, from_fn, from_test

TRAJECTORY = (0, 1)


def pickable(block: str, fluents: Sequence[tuple[str, ...]]) -> tuple[tuple[int, ...]] | None:
    blocked = any(f[0] == "ontable" and f[1] == "b2" != block for f in fluents)
    return None if blocked else (TRAJECTORY,)


STREAMS = {
    "sample-pickable": from_fn(pickable),
    "test-cleanable": from_test(lambda block, fluents: True),
}


def clean_and_cook() -> GeneratedProblem:
    return GeneratedProblem(
        "(define (problem clean-and-cook) (:domain fluent)\n"
        "  (:objects b1 b2)\n"
        "  (:init (Block b1) (Block b2) (OnTable b1) (OnTable b2))\n"
        "  (:goal (and (Clean b1) (Cooked b1))))\n"
    )


PROBLEMS = {"clean_and_cook": clean_and_cook}
