"""One counted episode of a task's policies (each section one attempt); for every solve that
finds no plan, what the planner did: its stream calls and which failed, its skeletons and how
far each bound, and its optimistic searches.

    PYTHONPATH=. python benchmarks/results/history/blocked-piece/replan_trace.py TASK VARIANT SKILLS SEED
"""

from __future__ import annotations

import sys
from collections import Counter

import tamp.execution._loop as loop
from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig
from tamp.streams import SolveConfig, SolveResult, StreamProblem, solve


def traced(problem: StreamProblem, config: SolveConfig) -> SolveResult:
    result = solve(problem, config)
    if not result.solved:
        trace = result.trace
        print(result.status.value, result.reason)
        print("calls (stream, failed):", Counter((c.stream, c.failed) for c in trace.calls))
        for s in trace.skeletons:
            print(
                f"  skeleton {s.index} (search {s.iteration}): {s.actions}, bound"
                f" {s.bound}/{len(s.stream_plan)}, {s.attempts} attempts, {s.outcome}"
            )
        for i in trace.iterations:
            print(
                f"  search {i.index}: complexity {i.complexity_limit}, {i.optimistic_facts}"
                f" facts, {i.search_seconds:.1f} s, plan {i.optimistic_plan}"
            )
    return result


def main() -> None:
    task, variant, skills, seed = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    vars(loop)["solve"] = traced
    config = EpisodeConfig(
        task=task,
        seed=seed,
        variant=variant,
        skills=skills,
        fill_scripted=True,
        run=RunConfig(retry_learned=False).counted(),
    )
    _, report = run_task(config)
    print(report.outcome.value, report.reason, report.plans)


if __name__ == "__main__":
    main()
