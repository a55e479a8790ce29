"""The stream planner on every robot task: 20 seeds per task and variant.

    python benchmarks/task_planning.py [--seeds 20] [--max-time 60] [--out benchmarks/results/task_planning.json]

Each seed samples the task's initial scene and plans with the adaptive algorithm, the
kinematic streams (grasps, IK, learned actions' start states) bound to a Drake model of the
scene, motions as straight-line placeholders (the motion issue replaces them). Records success,
planning time, plan length and stream calls. Goal (issue 4): a plan for every task and seed.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

from provenance import table, write_result

from tamp.streams import SolveConfig, solve
from tamp.tasks import VARIANTS, builtin_tasks, load_task, sample_task

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--max-time", type=float, default=60.0)
    parser.add_argument("--tasks", default=",".join(builtin_tasks()))
    parser.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks" / "results" / "task_planning.json"
    )
    args = parser.parse_args()
    rows, summary = [], {}
    for name in args.tasks.split(","):
        for variant in VARIANTS:
            times, solved = [], 0
            for seed in range(args.seeds):
                instance = sample_task(load_task(name), seed, variant)
                start = time.perf_counter()
                result = solve(
                    instance.stream_problem(instance.scene()),
                    SolveConfig(timeout=args.timeout, seed=seed),
                )
                seconds = time.perf_counter() - start
                times.append(seconds)
                solved += result.solved
                rows.append(
                    {
                        "task": name,
                        "variant": variant,
                        "seed": seed,
                        "status": result.status.value,
                        "seconds": round(seconds, 3),
                        "length": len(result.plan),
                        "stream_calls": len(result.trace.calls),
                        "plan": [str(a) for a in result.plan],
                    }
                )
            key = f"{name}/{variant}"
            summary[key] = {
                "solved": solved,
                "seeds": args.seeds,
                "median_seconds": round(statistics.median(times), 3),
                "max_seconds": round(max(times), 3),
            }
            print(key, summary[key], flush=True)
    goals = {
        "plan_for_every_task_and_seed": all(s["solved"] == s["seeds"] for s in summary.values())
    }
    output = {
        "benchmark": "task_planning",
        "timeout": args.timeout,
        "goals": goals,
        "summary": summary,
        "runs": rows,
    }
    lines = [
        (k, f"{s['solved']}/{s['seeds']}", s["median_seconds"], s["max_seconds"])
        for k, s in summary.items()
    ]
    markdown = table(("task/variant", "solved", "median s", "max s"), lines)
    write_result(args.out, output, markdown, seeds=f"0-{args.seeds - 1} per task and variant")
    print(json.dumps(goals, indent=2))


if __name__ == "__main__":
    main()
