"""Every SNOPT solve of a run of episodes, timed and sorted by kind (plain or with the
minimum-distance constraint) and outcome, under a given `IkConfig.distance_iterations`
("none" for SNOPT's own limit of 1000), and the episodes' planning time.

    PYTHONPATH=. python benchmarks/results/history/ik-iteration-limit/solve-times.py \
        TASK FIRST_SEED END_SEED LIMIT
"""

from __future__ import annotations

import sys
import time
from collections import Counter, defaultdict
from dataclasses import replace
from typing import Any

import numpy as np

import tamp.kinematics._ik as ik
from skills.episode import EpisodeConfig, run_task

solves: list[tuple[bool, bool, float]] = []
"""(with the distance constraint, solved, seconds) of every solve."""
original = ik.Kinematics._attempt


def timed(self: Any, X_WG: Any, current: Any, guess: Any, config: Any, distance: Any) -> Any:
    config = replace(config, distance_iterations=LIMIT)
    start = time.perf_counter()
    result = original(self, X_WG, current, guess, config, distance)
    solves.append((distance is not None, result is not None, time.perf_counter() - start))
    return result


if __name__ == "__main__":
    task, first, end = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    LIMIT = None if sys.argv[4] == "none" else int(sys.argv[4])
    ik.Kinematics._attempt = timed  # type: ignore[method-assign]
    planning, outcomes = [], Counter()
    for seed in range(first, end):
        _, report = run_task(EpisodeConfig(task=task, seed=seed))
        planning.append(sum(report.planning_seconds))
        outcomes[report.outcome.value] += 1
    groups: defaultdict[tuple[bool, bool], list[float]] = defaultdict(list)
    for constrained, solved, seconds in solves:
        groups[(constrained, solved)].append(seconds)
    print(f"{task} seeds {first}-{end - 1}, distance_iterations {LIMIT}")
    for (constrained, solved), times in sorted(groups.items()):
        kind = "with distance" if constrained else "plain"
        print(
            f"  {kind:13} {'solved' if solved else 'failed'}: {len(times):5} solves,"
            f" {sum(times):7.2f} s, median {np.median(times) * 1000:.0f} ms,"
            f" max {max(times) * 1000:.0f} ms"
        )
    print(
        f"  planning: median {np.median(planning):.2f} s, total {sum(planning):.1f} s, {dict(outcomes)}"
    )
