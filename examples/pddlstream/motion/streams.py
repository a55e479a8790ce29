"""The bindings and problem of PDDLStream's motion example, in this project's format.

The world is its run.py's: the unit square, an obstacle 0.2 wide at its centre, the green region
the top-right 0.4 x 0.4 corner; the point starts at the origin. Two configurations connect when
they are at most 0.25 apart and the segment between them misses the obstacle (checked every
0.02). A plan must cost less than 1.25 (`SolveConfig.success_cost`), as run.py's PlanConstraints
ask.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np

from tamp.streams import GeneratedProblem, from_gen_fn, from_test

Point = tuple[float, float]
Box = tuple[Point, Point]

STEP = 0.02
MAX_COST = 1.25


def box(center: Point, extent: Point) -> Box:
    return (
        (center[0] - extent[0] / 2, center[1] - extent[1] / 2),
        (center[0] + extent[0] / 2, center[1] + extent[1] / 2),
    )


REGIONS = {"env": box((0.5, 0.5), (1.0, 1.0)), "green": box((0.8, 0.8), (0.4, 0.4))}
OBSTACLES = (box((0.5, 0.5), (0.2, 0.2)),)


def inside(point: Point, region: Box) -> bool:
    (x0, y0), (x1, y1) = region
    return x0 <= point[0] <= x1 and y0 <= point[1] <= y1


def sample_region(region: Box, rng: np.random.Generator) -> Iterator[tuple[Point]]:
    (x0, y0), (x1, y1) = region
    while True:
        yield ((float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1))),)


def connected(q1: Point, q2: Point, max_distance: float = 0.25) -> bool:
    length = math.dist(q1, q2)
    if length > max_distance:
        return False
    steps = max(int(length / STEP), 1)
    points = [
        (q1[0] + (q2[0] - q1[0]) * i / steps, q1[1] + (q2[1] - q1[1]) * i / steps)
        for i in range(steps + 1)
    ]
    return not any(inside(p, o) for p in points for o in OBSTACLES)


STREAMS = {"sample-region": from_gen_fn(sample_region), "connect": from_test(connected)}
FUNCTIONS = {"distance": math.dist}


def reach() -> GeneratedProblem:
    """From the origin into the green region."""
    return GeneratedProblem(
        "(define (problem reach) (:domain motion)\n"
        "  (:objects q0 env green)\n"
        "  (:init (Conf q0) (AtConf q0) (Region env) (Region green) (= (total-cost) 0))\n"
        "  (:goal (In green))\n"
        "  (:metric minimize (total-cost)))\n",
        {"q0": (0.0, 0.0), **REGIONS},
    )


PROBLEMS = {"reach": reach}
VALUES = reach().values
