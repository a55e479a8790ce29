"""The bindings and problems of PDDLStream's advanced/counting example, in this project's format.

``large(n)``: reach an integer of at least `n` from 0 (its run.py has n = 5); decrements lead
the other way, and the tests only hold at the far ends.
"""

from __future__ import annotations

from tamp.streams import GeneratedProblem, from_fn, from_test


def large(n: int = 5) -> GeneratedProblem:
    problem = GeneratedProblem(
        f"(define (problem large-{n}) (:domain counting)\n"
        "  (:objects zero)\n"
        "  (:init (Integer zero))\n"
        "  (:goal (Goal)))\n",
        {"zero": 0},
        {
            "test-large": from_test(lambda x: x >= n),
            "test-small": from_test(lambda x: x <= -n),
        },
    )
    return problem


STREAMS = {
    "increment": from_fn(lambda x: (x + 1,)),
    "decrement": from_fn(lambda x: (x - 1,)),
    **large().streams,
}
PROBLEMS = {"large": large}
VALUES = large().values
