"""The bindings and problems of PDDLStream's advanced/wild example, in this project's format.

A carrot is an interval (a, b); a split is a fraction s; cutting (a, b) at s gives (a, m) and
(m, b) with m = s a + (1 - s) b, at a cost of one over the shorter piece's length.
"""

from __future__ import annotations

from tamp.streams import GeneratedProblem, from_fn, from_sampler

Interval = tuple[float, float]


def split_at(carrot: Interval, s: float) -> float:
    return s * carrot[0] + (1 - s) * carrot[1]


def compute_split(carrot: Interval, s: float) -> tuple[Interval, Interval]:
    middle = split_at(carrot, s)
    return ((carrot[0], middle), (middle, carrot[1]))


def split_cost(carrot: Interval, s: float) -> float:
    middle = split_at(carrot, s)
    return round(1.0 / min(middle - carrot[0], carrot[1] - middle), 3)


STREAMS = {
    "sample-split": from_sampler(lambda rng: (round(float(rng.random()), 2),)),
    "compute-split": from_fn(compute_split),
}
FUNCTIONS = {"splitcost": split_cost}


def locations(count: int = 3) -> GeneratedProblem:
    """A carrot (0, 1) at loc0; a piece at each of `count` locations."""
    names = [f"loc{i}" for i in range(count)]
    goal = " ".join(f"(exists (?c) (and (Loc {n}) (AtLoc ?c {n})))" for n in names)
    return GeneratedProblem(
        f"(define (problem locations-{count}) (:domain wild)\n"
        f"  (:objects carrot {' '.join(names)})\n"
        f"  (:init (Carrot carrot) (AtLoc carrot loc0) {' '.join(f'(Loc {n})' for n in names)}\n"
        "         (= (total-cost) 0))\n"
        f"  (:goal (and {goal}))\n"
        "  (:metric minimize (total-cost)))\n",
        {"carrot": (0.0, 1.0)},
    )


PROBLEMS = {"locations": locations}
VALUES = locations().values
