"""PDDLStream's derived-predicate blocksworld: no streams; the problems of ../blocksworld
without its clear facts."""

from __future__ import annotations

import itertools

from tamp.streams import GeneratedProblem

STREAMS: dict[str, object] = {}


def _problem(name: str, blocks: list[str], init: list[str], goal: list[str]) -> GeneratedProblem:
    return GeneratedProblem(
        f"(define (problem {name}) (:domain blocksworld)\n"
        f"  (:objects {' '.join(blocks)})\n"
        f"  (:init {' '.join(init)})\n"
        f"  (:goal (and {' '.join(goal)})))\n"
    )


def swap() -> GeneratedProblem:
    return _problem("swap", ["a", "b"], ["(on-table a)", "(on b a)", "(arm-empty)"], ["(on a b)"])


def tower(blocks: int = 4) -> GeneratedProblem:
    """b1 on b2 on ... on bN, bN on the table; the goal: the same tower upside down."""
    names = [f"b{i}" for i in range(1, blocks + 1)]
    init = [f"(on {upper} {lower})" for upper, lower in itertools.pairwise(names)]
    init += [f"(on-table {names[-1]})", "(arm-empty)"]
    goal = [f"(on {lower} {upper})" for upper, lower in itertools.pairwise(names)]
    return _problem(f"tower-{blocks}", names, init, goal)


PROBLEMS = {"swap": swap, "tower": tower}
