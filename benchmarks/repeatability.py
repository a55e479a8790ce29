"""Does a seeded episode play the same when the machine is busy? Timed budgets against counted
ones (`RunConfig.counted`), the scripted experts on every task.

    python benchmarks/repeatability.py [--seeds 8] [--tasks square,coffee] [--load 3]

Every episode runs four times in one process, side by side: timed and counted on a quiet
machine, then both again while `--load` processes spin on the cores. An episode repeats when
its fingerprint (outcome, every plan's actions, every handoff's arguments, success and control
steps, every failure, every trajectory's duration and largest tracking error, which differ
with the path) is the same in both passes. Goal: every counted episode repeats; the
timed ones are the comparison. Also reported: the planning seconds of both budgets in the
quiet pass, so what counting costs is measured beside what it buys.
Results: benchmarks/results/repeatability.json.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import statistics
import time
from pathlib import Path
from typing import Any

from provenance import table, write_result

ROOT = Path(__file__).resolve().parent.parent
BUDGETS = ("timed", "counted")


def _spin() -> None:
    while True:
        pass


def episode(task: str, seed: int, budget: str) -> dict[str, Any]:
    from learning.episode import EpisodeConfig, report_json, run_task
    from tamp.execution import RunConfig

    run = RunConfig().counted() if budget == "counted" else RunConfig()
    instance, report = run_task(EpisodeConfig(task=task, seed=seed, run=run))
    # Each trajectory's duration and tracking error: a different path gives different floats.
    trajectories = [
        [step.action, *((t.duration, t.max_joint_error) for t in step.tracking)]
        for step in report.steps
    ]
    return report_json(instance, report) | {"trajectories": trajectories}


def fingerprint(row: dict[str, Any]) -> str:
    """What the episode did, without its timings."""
    keys = ("outcome", "reason", "plans", "handoffs", "failures", "trajectories")
    kept = {key: row[key] for key in keys}
    return json.dumps(kept, sort_keys=True)


def main() -> None:
    from tamp.tasks import builtin_tasks

    parser = argparse.ArgumentParser()
    parser.add_argument("--seeds", type=int, default=8)
    parser.add_argument("--tasks", default=",".join(builtin_tasks()))
    parser.add_argument("--load", type=int, default=3, help="busy processes in the second pass")
    parser.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks" / "results" / "repeatability.json"
    )
    args = parser.parse_args()
    tasks = [t for t in args.tasks.split(",") if t]
    jobs = [(task, seed) for task in tasks for seed in range(args.seeds)]
    start = time.perf_counter()
    passes: dict[str, dict[str, list[dict[str, Any]]]] = {}
    for name in ("quiet", "loaded"):
        spinners = [
            multiprocessing.get_context("spawn").Process(target=_spin, daemon=True)
            for _ in range(args.load if name == "loaded" else 0)
        ]
        for spinner in spinners:
            spinner.start()
        try:
            rows: dict[str, list[dict[str, Any]]] = {budget: [] for budget in BUDGETS}
            for task, seed in jobs:
                for budget in BUDGETS:
                    row = episode(task, seed, budget)
                    rows[budget].append(row)
                    print(
                        f"{name} {budget} {task} seed {seed}: {row['outcome']}"
                        f" ({row['total_planning_seconds']:.2f} s planning)",
                        flush=True,
                    )
            passes[name] = rows
        finally:
            for spinner in spinners:
                spinner.terminate()
    summary: dict[str, Any] = {}
    for budget in BUDGETS:
        quiet, loaded = passes["quiet"][budget], passes["loaded"][budget]
        differing = [
            {"task": a["task"], "seed": a["seed"], "quiet": a["outcome"], "loaded": b["outcome"]}
            for a, b in zip(quiet, loaded, strict=True)
            if fingerprint(a) != fingerprint(b)
        ]
        summary[budget] = {
            "episodes": len(quiet),
            "repeated": len(quiet) - len(differing),
            "success_quiet": sum(r["success"] for r in quiet),
            "success_loaded": sum(r["success"] for r in loaded),
            "median_planning_seconds_quiet": statistics.median(
                r["total_planning_seconds"] for r in quiet
            ),
            "median_planning_seconds_loaded": statistics.median(
                r["total_planning_seconds"] for r in loaded
            ),
            "differing": differing,
        }
    ratio = [
        c["total_planning_seconds"] / t["total_planning_seconds"]
        for t, c in zip(passes["quiet"]["timed"], passes["quiet"]["counted"], strict=True)
        if t["total_planning_seconds"] > 0
    ]
    result = {
        "benchmark": "repeatability",
        "skills": "scripted",
        "tasks": tasks,
        "seeds": args.seeds,
        "load": args.load,
        "seconds": round(time.perf_counter() - start, 1),
        "budgets": summary,
        "median_planning_ratio_counted_to_timed": statistics.median(ratio) if ratio else None,
        "runs": passes,
    }
    keys = ("episodes", "repeated", "success_quiet", "success_loaded")
    lines = ([budget, *(row[k] for k in keys)] for budget, row in summary.items())
    markdown = table(("budgets", *keys), lines)
    write_result(args.out, result, markdown, seeds=f"0-{args.seeds - 1} per task")
    for budget, row in summary.items():
        print(
            f"{budget:8s} repeated {row['repeated']}/{row['episodes']}"
            f"  success quiet {row['success_quiet']}, loaded {row['success_loaded']}"
            f"  planning median {row['median_planning_seconds_quiet']:.2f} s quiet,"
            f" {row['median_planning_seconds_loaded']:.2f} s loaded"
        )
    ratio_text = result["median_planning_ratio_counted_to_timed"]
    print(f"counted / timed planning seconds, median per episode: {ratio_text}")


if __name__ == "__main__":
    main()
