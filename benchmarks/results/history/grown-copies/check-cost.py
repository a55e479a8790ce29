"""What a holding motion's validity check costs, part by part: for the first three holding
motions of an episode, 300 random arm configurations, each checked by the motion problem's
validity, by placing the arm and the held object alone, and by placing them and then running
Drake's boolean query, its signed-distance query within 5 mm (with the pairs it returns per
check), or its penetration query. Milliseconds per check.

    PYTHONPATH=. python benchmarks/results/history/grown-copies/check-cost.py TASK SEED
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np

import tamp.kinematics._streams as streams
from skills.episode import EpisodeConfig, run_task

original = streams.arm_motion_problem
measured: list[str] = []


def per_check(configurations: list[Any], check: Callable[[Any], object]) -> float:
    start = time.perf_counter()
    for q in configurations:
        check(q)
    return (time.perf_counter() - start) / len(configurations) * 1000


@contextmanager
def timed(kinematics: Any, **options: Any) -> Iterator[Any]:
    with original(kinematics, **options) as problem:
        attachment = options.get("attachment")
        if attachment is not None and len(measured) < 3:
            checker, rng = kinematics.checker, np.random.default_rng(0)
            world = checker.world
            qs = [problem.space.sample(rng) for _ in range(300)]
            free = np.mean([problem.validity(q) for q in qs])
            pairs = 0

            def distance(q: Any) -> None:
                nonlocal pairs
                checker.place(q, attachment)
                pairs += len(world.query().ComputeSignedDistancePairwiseClosestPoints(0.005))

            costs = {
                "validity": per_check(qs, problem.validity),
                "place": per_check(qs, lambda q: checker.place(q, attachment)),
                "place+boolean": per_check(
                    qs, lambda q: (checker.place(q, attachment), world.query().HasCollisions())
                ),
                "place+distance": per_check(qs, distance),
                "place+penetration": per_check(
                    qs,
                    lambda q: (
                        checker.place(q, attachment),
                        world.query().ComputePointPairPenetration(),
                    ),
                ),
            }
            line = ", ".join(f"{k} {v:.3f}" for k, v in costs.items())
            measured.append(
                f"{attachment.body}: {free:.0%} free; ms per check: {line};"
                f" {pairs / len(qs):.1f} pairs within 5 mm per check"
            )
            print(measured[-1])
        yield problem


streams.arm_motion_problem = timed  # type: ignore[assignment]

if __name__ == "__main__":
    run_task(EpisodeConfig(task=sys.argv[1], seed=int(sys.argv[2])))
