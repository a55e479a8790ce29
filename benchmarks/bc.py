"""TAMP-gated behaviour cloning, the paper's BC baseline, on this machine (issue 7):

    python benchmarks/bc.py [--tasks square,tool_hang] [--demos 200] [--sweep 10,50]
                            [--episodes 50] [--steps 10000] [--lr-schedule cosine]
                            [--workers 2] [--candidates 1] [--variant default] [--counted]

Per task: collect `--demos` episodes of scripted demonstrations (`tamp collect`, two processes
on seeds 0.. and demos/2..; files under benchmarks/data/TASK/ are reused when present, and
continued after their last seed when an interrupted run left them short), train BC
for each learned action on all of them (`tamp train bc`), evaluate `--episodes` whole-task
rollouts on seeds 1000.. (`tamp eval`: each section gets one attempt), then repeat training and
evaluation on the first 10 and 50 sections (the demo-efficiency sweep). The minimum demos for
80 % success is the smallest count of the sweep that reaches it. `--candidates K` trains K
policies per action (training seeds 0..K-1) and deploys the one whose section succeeds most often
on 50 validation rollouts from seed 2000 (`BCConfig.candidates`), apart from the evaluation's.
`--counted` collects with the planning budgets counted in work (`tamp collect --counted`), so
that the same seeds give the same demos on any machine under any load; timed collection can
plan an episode differently when the machine is busy. Demo files reused must have been collected
the same way. The evaluation counts its budgets either way (`EvalConfig.counted`).
`--variant broad` collects and evaluates on the tasks' broad variants (their data under
benchmarks/data/TASK-broad/, their results keyed TASK-broad).
Goal: BC at least the paper's BC success (`docs/tasks.md`). Results: benchmarks/results/bc.json, and a Markdown table beside it.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from provenance import code_version

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "benchmarks" / "data"
PAPER_BC = {
    "square": 0.924,
    "coffee": 0.968,
    "three_piece": 0.636,
    "tool_hang": 0.092,
    "square-broad": 0.964,
    "coffee-broad": 0.416,
    "three_piece-broad": 0.252,
}
"""Mean BC success over 5 seeds in the paper (docs/tasks.md), keyed as the results are; Coffee
Preparation and Tool Hang broad give none."""


def key(task: str, variant: str) -> str:
    """The task's name in the results and under benchmarks/data/."""
    return task if variant == "default" else f"{task}-{variant}"


def collect(task: str, episodes: int, variant: str, counted: bool) -> tuple[list[Path], float]:
    """The task's demo files, collected (two processes side by side) where not already there.
    A file an interrupted run left is continued after the last seed it holds."""
    from learning.datasets.hdf5 import recorded_env_args, recorded_seeds

    folder = DATA / key(task, variant)
    folder.mkdir(parents=True, exist_ok=True)
    half = episodes // 2
    files = [folder / f"demos-{seed}.hdf5" for seed in (0, half)]
    start = time.perf_counter()
    jobs = []
    planning = "counted" if counted else "timed"
    for seed, path in zip((0, half), files, strict=True):
        end = half if seed == 0 else episodes
        recorded = recorded_env_args(path).get("planning", "timed") if path.exists() else planning
        if recorded != planning:
            raise SystemExit(f"{path}: collected with {recorded} planning; move it to collect anew")
        first = max(recorded_seeds(path), default=seed - 1) + 1 if path.exists() else seed
        if first >= end:
            continue
        command = [sys.executable, "-m", "tamp.cli", "collect", task, "--episodes"]
        command += [str(end - first), "--seed", str(first), "--max-seconds", "60"]
        command += ["--variant", variant, *(["--counted"] if counted else []), "--out"]
        jobs.append(subprocess.Popen([*command, str(path)], stdout=subprocess.DEVNULL))
    for job in jobs:
        if job.wait() != 0:
            raise RuntimeError(f"collection for {task} failed ({job.args!r})")
    return files, time.perf_counter() - start


def train_and_evaluate(
    task: str, files: list[Path], demos: int | None, args: argparse.Namespace
) -> dict[str, Any]:
    from learning.bc import BCConfig, train_bc
    from learning.bc.train import result_summary
    from learning.eval import EvalConfig, evaluate
    from tamp.tasks import load_task

    out = DATA / key(task, args.variant) / f"bc-{demos or 'all'}"
    trained = {}
    start = time.perf_counter()
    for action in load_task(task).learned:
        config = BCConfig(
            task=task,
            action=action,
            data=tuple(files),
            out=out,
            steps=args.steps,
            lr_schedule=args.lr_schedule,
            max_demos=demos,
            candidates=args.candidates,
        )
        trained[action] = result_summary(train_bc(config))
    training = time.perf_counter() - start
    result = evaluate(
        EvalConfig(
            task=task,
            skills=str(out),
            episodes=args.episodes,
            workers=args.workers,
            variant=args.variant,
        )
    )
    payload = result.to_json()
    del payload["runs"]
    return {
        "demos": demos,
        "training": trained,
        "training_seconds": round(training, 1),
        "evaluation": payload,
        "failures": result.failures(),
    }


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--tasks", default="square")
    parser.add_argument("--demos", type=int, default=200, help="episodes collected per task")
    parser.add_argument("--sweep", default="10,50", help="smaller section counts to train on")
    parser.add_argument("--episodes", type=int, default=50, help="evaluation rollouts")
    parser.add_argument("--steps", type=int, default=10000, help="gradient steps per action")
    parser.add_argument("--lr-schedule", default="cosine", help="cosine or constant")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument(
        "--candidates", type=int, default=1, help="BC policies per action, best on validation"
    )
    parser.add_argument("--variant", default="default", choices=("default", "broad"))
    parser.add_argument(
        "--counted", action="store_true", help="collect with the planning budgets counted"
    )
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "bc.json")
    args = parser.parse_args()
    from learning.eval import EvalResult, markdown_table

    results: dict[str, Any] = {}
    if args.out.exists():  # tasks run earlier stay in the file
        results = json.loads(args.out.read_text()).get("tasks", {})

    def save() -> None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        payload = {
            "benchmark": "bc",
            "code": code_version(),
            "steps": args.steps,
            "lr_schedule": args.lr_schedule,
            "candidates": args.candidates,
            "tasks": results,
        }
        args.out.write_text(json.dumps(payload, indent=2) + "\n")

    save()  # before any task: an --out that cannot be written fails now, not after one
    for task in [t for t in args.tasks.split(",") if t]:
        name = key(task, args.variant)
        start = time.perf_counter()
        files, collecting = collect(task, args.demos, args.variant, args.counted)
        runs = [train_and_evaluate(task, files, None, args)]
        for count in sorted(int(n) for n in args.sweep.split(",") if n):
            runs.append(train_and_evaluate(task, files, count, args))
        sections = runs[0]["training"]
        reached = [
            r["training"][next(iter(r["training"]))]["demos"]
            for r in sorted(runs, key=lambda r: r["demos"] or 10**9)
            if r["evaluation"]["success_rate"] >= 0.8
        ]
        results[name] = {
            "variant": args.variant,
            "collected_episodes": args.demos,
            "collection_planning": "counted" if args.counted else "timed",
            "sections_per_action": {a: s["demos"] for a, s in sections.items()},
            "collection_seconds": round(collecting, 1),
            "success_rate": runs[0]["evaluation"]["success_rate"],
            "mean_steps": runs[0]["evaluation"]["mean_steps"],
            "paper_bc_success": PAPER_BC.get(name),
            "min_demos_for_80_percent": reached[0] if reached else None,
            "runs": runs,
            "seconds": round(time.perf_counter() - start, 1),
        }
        save()
        print(
            f"{name}: BC {results[name]['success_rate']:.0%} over {args.episodes} rollouts "
            f"(paper {PAPER_BC.get(name)}), min demos for 80 %: "
            f"{results[name]['min_demos_for_80_percent']}",
            flush=True,
        )
    tables, labels = [], []
    for row in results.values():
        for run in row["runs"]:
            tables.append(EvalResult.from_json(run["evaluation"]))
            variant = "" if row.get("variant", "default") == "default" else f" {row['variant']},"
            labels.append(f"BC,{variant} {run['demos'] or 'all'} demos")
    args.out.with_suffix(".md").write_text(markdown_table(tables, labels))


if __name__ == "__main__":
    main()
