"""Every solve of counted episodes, one line each: its status, seconds, searches (optimistic
plans looked for), binding attempts and stream calls; then a line with the episode's outcome.
The episodes of a task's policies, seeds FIRST to LAST - 1, each section one attempt as
`tamp eval` plays them:

    python benchmarks/results/history/search-limit/solve_log.py policies TASK VARIANT SKILLS FIRST LAST

or the scripted episodes of TASKS (comma-separated), as `tamp run --counted` plays them (the
learned sections retried):

    python benchmarks/results/history/search-limit/solve_log.py scripted TASKS FIRST LAST
"""

from __future__ import annotations

import json
import sys
import time
from typing import Any

import tamp.execution._loop as loop
from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig
from tamp.streams import SolveConfig, SolveResult, StreamProblem, solve


def log_solves(label: dict[str, Any]) -> None:
    """Every solve the episode loop makes from now on prints its line, tagged with `label` as
    it is then."""

    def logged(problem: StreamProblem, config: SolveConfig) -> SolveResult:
        start = time.perf_counter()
        result = solve(problem, config)
        trace = result.trace
        row = {
            **label,
            "status": result.status.value,
            "seconds": round(time.perf_counter() - start, 2),
            "searches": len(trace.iterations),
            "attempts": sum(s.attempts for s in trace.skeletons),
            "calls": len(trace.calls),
            "reason": result.reason,
        }
        print(json.dumps(row), flush=True)
        return result

    vars(loop)["solve"] = logged


def main() -> None:
    mode, *args = sys.argv[1:]
    if mode == "policies":
        task, variant, skills, first, last = args[0], args[1], args[2], int(args[3]), int(args[4])
        run = RunConfig(retry_learned=False).counted()
        episodes = [(task, seed, variant, skills, run) for seed in range(first, last)]
    else:
        first, last = int(args[1]), int(args[2])
        episodes = [
            (task, seed, "default", "scripted", RunConfig().counted())
            for task in args[0].split(",")
            for seed in range(first, last)
        ]
    label: dict[str, Any] = {}
    log_solves(label)
    for task, seed, variant, skills, run in episodes:
        label.update(task=task, seed=seed)
        config = EpisodeConfig(
            task=task, seed=seed, variant=variant, skills=skills, fill_scripted=True, run=run
        )
        _, report = run_task(config)
        print(json.dumps({"episode": task, "seed": seed, "outcome": report.outcome.value}))


if __name__ == "__main__":
    main()
