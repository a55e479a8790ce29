"""The main job over many seeds: every task run end to end (`tamp run TASK --seed S`) with the
scripted experts, 20 seeds per task, two worker processes (each episode plans on one core).

    python benchmarks/run.py [--seeds 20] [--tasks square,coffee]

Per task: end-to-end success, replans, handoffs, whole-task planning time (the sum over an
episode's plans), and each expert's section success rate; their product is what end-to-end
success should reach when sections fail independently. Goals (issue 6): never "no plan" from a
reachable state, median whole-task planning under 2 s, success at least that product.
Results: benchmarks/results/run.json.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import statistics
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

from provenance import table, write_result

ROOT = Path(__file__).resolve().parent.parent


def episode(task: str, seed: int) -> dict[str, Any]:
    from learning.episode import EpisodeConfig, report_json, run_task

    instance, report = run_task(EpisodeConfig(task=task, seed=seed))
    return report_json(instance, report)


def summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    attempts: Counter[str] = Counter()
    successes: Counter[str] = Counter()
    for row in rows:
        for handoff in row["handoffs"]:
            attempts[handoff["action"]] += 1
            successes[handoff["action"]] += handoff["success"]
    rates = {a: successes[a] / attempts[a] for a in attempts}
    planning = [row["total_planning_seconds"] for row in rows]
    return {
        "episodes": len(rows),
        "success": sum(row["success"] for row in rows),
        "success_rate": sum(row["success"] for row in rows) / len(rows),
        "outcomes": dict(Counter(row["outcome"] for row in rows)),
        "no_plan": sum(row["outcome"] == "no plan" for row in rows),
        "mean_replans": statistics.mean(row["replans"] for row in rows),
        "mean_handoffs": statistics.mean(len(row["handoffs"]) for row in rows),
        "median_planning_seconds": round(statistics.median(planning), 4),
        "max_planning_seconds": max(planning),
        "median_first_plan_seconds": round(
            statistics.median(
                row["planning_seconds"][0] for row in rows if row["planning_seconds"]
            ),
            4,
        ),
        "section_success_rates": rates,
        "section_attempts": dict(attempts),
        "product_of_section_rates": math.prod(rates.values()) if rates else None,
        "failures": [
            {"seed": row["seed"], "outcome": row["outcome"], "reason": row["reason"]}
            for row in rows
            if not row["success"]
        ],
    }


def main() -> None:
    from tamp.tasks import builtin_tasks

    parser = argparse.ArgumentParser()
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--tasks", default=",".join(builtin_tasks()))
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "run.json")
    args = parser.parse_args()
    tasks = [t for t in args.tasks.split(",") if t]
    jobs = [(task, seed) for task in tasks for seed in range(args.seeds)]
    start = time.perf_counter()
    spawn = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(args.workers, mp_context=spawn) as pool:
        rows = []
        for row in pool.map(episode, *zip(*jobs, strict=True)):  # in order, as they finish
            rows.append(row)
            print(
                f"{row['task']} seed {row['seed']}: {row['outcome']}"
                f" ({row['total_planning_seconds']:.1f} s planning)",
                flush=True,
            )
    result = {
        "benchmark": "run",
        "skills": "scripted",
        "seeds": args.seeds,
        "workers": args.workers,
        "seconds": round(time.perf_counter() - start, 1),
        "tasks": {t: summary([r for r in rows if r["task"] == t]) for t in tasks},
        "runs": rows,
    }
    lines = [
        (
            t,
            f"{r['success']}/{r['episodes']}",
            r["median_first_plan_seconds"],
            r["median_planning_seconds"],
            r["max_planning_seconds"],
        )
        for t, r in result["tasks"].items()
    ]
    headers = ("task", "success", "first plan median s", "planning median s", "planning max s")
    write_result(args.out, result, table(headers, lines), seeds=f"0-{args.seeds - 1} per task")
    for task, row in result["tasks"].items():
        rates = ", ".join(f"{a} {r:.0%}" for a, r in row["section_success_rates"].items())
        product = row["product_of_section_rates"]
        expected = f"  (product {product:.0%})" if product is not None else ""
        print(
            f"{task:20s} success {row['success']}/{row['episodes']}"
            f"  planning median {row['median_planning_seconds']:.2f} s"
            f"  replans {row['mean_replans']:.2f}  sections: {rates}{expected}"
        )


if __name__ == "__main__":
    main()
