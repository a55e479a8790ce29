"""Where one episode's planning time goes: each plan's time and optimistic iterations (the first
plan's one by one, with its skeletons), the solve phases summed over its plans, and the six
streams that took longest (seconds in all calls, and in the calls that produced nothing).

    PYTHONPATH=. python benchmarks/results/history/no-plans/planning-time.py TASK SEED
"""

from __future__ import annotations

import sys
from collections import Counter
from typing import Any

import tamp.execution._loop as loop
from skills.episode import EpisodeConfig, run_task

results: list[Any] = []
original = loop.solve


def recorded(problem: Any, config: Any) -> Any:
    result = original(problem, config)
    results.append(result)
    return result


loop.solve = recorded

if __name__ == "__main__":
    seed = int(sys.argv[2])
    instance, report = run_task(EpisodeConfig(task=sys.argv[1], seed=seed))
    phases: Counter[str] = Counter()
    streams: Counter[str] = Counter()
    failed: Counter[str] = Counter()
    for result in results:
        phases.update(result.trace.seconds)
        for call in result.trace.calls:
            streams[call.stream] += call.seconds
            if call.failed:
                failed[call.stream] += call.seconds
    total = round(sum(report.planning_seconds), 2)
    print(seed, report.outcome.value, f"{len(results)} plans, {total} s planning")
    for index, result in enumerate(results):
        searches = sum(it.optimistic_plan is not None for it in result.trace.iterations)
        print(
            f"  plan {index}: {result.trace.seconds['total']:.2f} s,"
            f" {len(result.trace.iterations)} iterations, {searches} with an optimistic plan"
        )
        if index == 0:  # the first plan, iteration by iteration
            for it in result.trace.iterations:
                outcome = (
                    "-" if it.skeleton is None else result.trace.skeletons[it.skeleton].outcome
                )
                print(
                    f"    iteration {it.index}: complexity {it.complexity_limit},"
                    f" {it.optimistic_facts} facts, {it.search_seconds:.3f} s, skeleton {outcome}"
                )
            for skeleton in result.trace.skeletons:
                print(
                    f"    skeleton {skeleton.index}: {skeleton.attempts} attempts, {skeleton.outcome}"
                )
    print("  phases:", {k: round(v, 2) for k, v in phases.items()})
    top = streams.most_common(6)
    print("  streams (all, failed):", {k: (round(v, 2), round(failed[k], 2)) for k, v in top})
