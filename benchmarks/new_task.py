"""A task made from the task-folder interface alone, end to end (issue 45):

    python benchmarks/new_task.py [--task examples/tasks/peg_in_drawer] [--seeds 20] [--demos 50]
                                  [--episodes 50] [--workers 2]

The task runs with the scripted skills on seeds 0.. (counted budgets); demonstrations are
collected on `--demos` episodes from seed 0 (counted); BC is trained for each learned action on
them (the defaults) and evaluated on `--episodes` whole-task episodes from seed 1000 (each section
one attempt). Goals: the scripted run succeeds on at least 19 of 20 seeds; BC from at most 50
demonstrations reaches at least 80 %. Results: benchmarks/results/new_task.json and .md.
"""

from __future__ import annotations

import argparse
import multiprocessing
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

from provenance import table, write_result

ROOT = Path(__file__).resolve().parent.parent


def scripted(task: str, seed: int) -> dict[str, Any]:
    from learning.episode import EpisodeConfig, report_json, run_task
    from tamp.execution import RunConfig

    instance, report = run_task(EpisodeConfig(task=task, seed=seed, run=RunConfig().counted()))
    return report_json(instance, report)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--task", default=str(ROOT / "examples" / "tasks" / "peg_in_drawer"))
    parser.add_argument("--seeds", type=int, default=20, help="scripted episodes, seeds 0..")
    parser.add_argument("--demos", type=int, default=50, help="demonstration episodes")
    parser.add_argument("--episodes", type=int, default=50, help="evaluation episodes")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks" / "results" / "new_task.json"
    )
    args = parser.parse_args()
    from learning.bc import BCConfig, train_bc
    from learning.datasets.collect import CollectConfig, collect
    from learning.eval import EvalConfig, evaluate
    from tamp.execution import RunConfig
    from tamp.tasks import load_task

    definition = load_task(args.task)
    start = time.perf_counter()
    spawn = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(args.workers, mp_context=spawn) as pool:
        runs = list(pool.map(scripted, [args.task] * args.seeds, range(args.seeds)))
    scripted_seconds = time.perf_counter() - start
    with tempfile.TemporaryDirectory() as folder:
        demos = Path(folder) / "demos.hdf5"
        start = time.perf_counter()
        collected = collect(
            CollectConfig(task=args.task, episodes=args.demos, out=demos, run=RunConfig().counted())
        )
        collect_seconds = time.perf_counter() - start
        policies = Path(folder) / "policies"
        start = time.perf_counter()
        trained = {
            action: train_bc(BCConfig(task=args.task, action=action, data=(demos,), out=policies))
            for action in definition.learned
        }
        train_seconds = time.perf_counter() - start
        evaluation = evaluate(
            EvalConfig(
                task=args.task, skills=str(policies), episodes=args.episodes, workers=args.workers
            )
        )
    successes = sum(r["success"] for r in runs)
    payload = evaluation.to_json()
    del payload["runs"]
    result = {
        "benchmark": "new_task",
        "task": definition.name,
        "folder": str(Path(args.task).resolve().relative_to(ROOT)),
        "scripted": {
            "seeds": args.seeds,
            "success": successes,
            "seconds": round(scripted_seconds, 1),
            "failures": [
                {"seed": r["seed"], "outcome": r["outcome"], "reason": r["reason"]}
                for r in runs
                if not r["success"]
            ],
        },
        "demos": {**collected, "seconds": round(collect_seconds, 1)},
        "bc": {
            action: {"steps": r.steps, "demos": r.demos, "samples": r.samples}
            for action, r in trained.items()
        },
        "bc_training_seconds": round(train_seconds, 1),
        "evaluation": {**payload, "failures": evaluation.failures()},
        "goals": {
            "scripted_at_least_19_of_20": successes >= round(0.95 * args.seeds),
            "bc_from_at_most_50_demos_at_least_80_percent": args.demos <= 50
            and evaluation.success_rate >= 0.8,
        },
    }
    rows = [
        ("scripted skills", f"{successes}/{args.seeds}", "-"),
        (
            f"BC, {args.demos} demos",
            f"{evaluation.successes}/{evaluation.episodes}",
            "-" if evaluation.mean_steps is None else f"{evaluation.mean_steps:.1f}",
        ),
    ]
    seeds = f"scripted 0-{args.seeds - 1}, demos 0-{args.demos - 1}, evaluation 1000-{999 + args.episodes}"
    write_result(args.out, result, table(("skills", "success", "mean steps"), rows), seeds=seeds)
    print(table(("skills", "success", "mean steps"), rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
