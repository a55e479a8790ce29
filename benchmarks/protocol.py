"""The learned skills measured as the paper measures them (issue 46): every row of
benchmarks/protocol.yaml trained from several training seeds under one recipe written down
beforehand, each evaluated on the same 50 evaluation seeds.

    python benchmarks/protocol.py [--rows square,coffee] [--seeds 0,1,2] [--methods bc,spire,scratch]
                                  [--data benchmarks/data/protocol] [--results benchmarks/results/protocol]

Per row: the demonstrations are collected once (seeds 0.., budgets counted, two processes). Per
row and training seed: BC is trained for every learned action and evaluated (``bc``); every
learned action is finetuned from its BC policy with RL, the others running their BC policies
while it trains, and the finetuned set evaluated (``spire``); RL from scratch learns every action
with the scripted experts before it, and is evaluated (``scratch``). Each cell writes
``<results>/<row>/<method>-seed<k>.json`` as soon as it ends (its recipe, the seed ranges it
used, its training seconds and frames, the evaluation, the commit) and is skipped when that file
exists with the same recipe, so a stopped run started again goes on where it was: the trainings
resume from their checkpoints under ``<data>``. benchmarks/rl_summary.py renders the table.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import yaml
from provenance import code_version

ROOT = Path(__file__).resolve().parent.parent
MANIFEST = ROOT / "benchmarks" / "protocol.yaml"
METHODS = ("bc", "spire", "scratch")


def load_manifest(path: Path = MANIFEST) -> tuple[dict[str, Any], dict[str, dict[str, Any]]]:
    """The recipe and the rows (name -> task and variant)."""
    manifest = yaml.safe_load(path.read_text())
    rows = {
        name: {"task": row["task"], "variant": row.get("variant", "default")}
        for name, row in manifest["rows"].items()
    }
    return dict(manifest["recipe"]), rows


def cell_recipe(recipe: dict[str, Any], row: dict[str, Any], method: str) -> dict[str, Any]:
    """What a cell's result must have been made with to stand for it."""
    keys = {"bc": ("observation", "demos", "bc_steps", "eval_episodes")}.get(
        method, ("observation", "demos", "bc_steps", "rl_frames", "rl_workers", "eval_episodes")
    )
    return {**row, "method": method, **{k: recipe[k] for k in keys}}


def collect(folder: Path, task: str, variant: str, episodes: int) -> list[Path]:
    """The row's demo files, collected where missing (two processes side by side), each
    continued after the last seed it holds when a stopped run left it short."""
    from learning.datasets.hdf5 import recorded_seeds

    folder.mkdir(parents=True, exist_ok=True)
    half = episodes // 2
    parts = [(0, half), (half, episodes)]
    files = [folder / f"demos-{first}.hdf5" for first, _ in parts]
    jobs = []
    for (first, end), path in zip(parts, files, strict=True):
        start = max(recorded_seeds(path), default=first - 1) + 1 if path.exists() else first
        if start >= end:
            continue
        command = [sys.executable, "-m", "tamp.cli", "collect", task, "--variant", variant]
        command += ["--episodes", str(end - start), "--seed", str(start), "--counted"]
        jobs.append(subprocess.Popen([*command, "--out", str(path)], stdout=subprocess.DEVNULL))
    for job in jobs:
        if job.wait() != 0:
            raise RuntimeError(f"collection failed: {' '.join(map(str, job.args))}")
    return files


def train_bc(folder: Path, task: str, files: list[Path], steps: int, seed: int) -> float:
    """BC for every learned action of `task` into `folder`; the seconds trained."""
    from learning.bc import BCConfig
    from learning.bc import train_bc as train
    from tamp.tasks import load_task

    seconds = 0.0
    for action in load_task(task).learned:
        config = BCConfig(
            task=task, action=action, data=tuple(files), out=folder, steps=steps, seed=seed
        )
        seconds += train(config).seconds
    return seconds


def train_rl(
    folder: Path, row: dict[str, Any], bc: Path | None, recipe: dict[str, Any], seed: int
) -> tuple[float, int]:
    """RL for every learned action, finetuned from `bc` (from scratch without); the seconds
    trained and the frames played."""
    from learning.rl import AgentConfig, RLConfig
    from learning.rl import train_rl as train
    from tamp.tasks import load_task

    if bc is None:  # DrQ-v2's schedule and no anchor: there is no BC to explore around
        agent = AgentConfig(mode="scratch", kl_alpha=0.0, std_start=1.0, std_end=0.1)
    else:
        agent = AgentConfig(mode="init")
    seconds, frames = 0.0, 0
    for action in load_task(row["task"]).learned:
        config = RLConfig(
            task=row["task"],
            action=action,
            variant=row["variant"],
            bc=bc,
            out=folder,
            agent=agent,
            frames=recipe["rl_frames"],
            workers=recipe["rl_workers"],
            counted=True,
            fill="scripted" if bc is None else str(bc),
            seed=seed,
        )
        result = train(config)
        seconds += result.seconds
        frames += result.frames
    return seconds, frames


def evaluate(skills: Path, row: dict[str, Any], episodes: int, workers: int) -> dict[str, Any]:
    from learning.eval import EvalConfig, evaluate

    result = evaluate(
        EvalConfig(
            task=row["task"],
            variant=row["variant"],
            skills=str(skills),
            episodes=episodes,
            workers=workers,
        )
    )
    payload = result.to_json()
    del payload["runs"]
    return {**payload, "failures": result.failures()}


def run_cell(
    name: str, method: str, seed: int, recipe: dict[str, Any], row: dict[str, Any], args: Any
) -> dict[str, Any]:
    from learning.seeds import DEMONSTRATIONS

    data = args.data / name
    start = time.perf_counter()
    files = collect(data / "demos", row["task"], row["variant"], recipe["demos"])
    bc = data / f"bc-seed{seed}"
    seconds, frames = train_bc(bc, row["task"], files, recipe["bc_steps"], seed), 0
    skills = bc
    if method != "bc":
        skills = data / f"{method}-seed{seed}"
        rl_seconds, frames = train_rl(skills, row, bc if method == "spire" else None, recipe, seed)
        seconds = rl_seconds if method == "scratch" else seconds + rl_seconds
    evaluation = evaluate(skills, row, recipe["eval_episodes"], args.workers)
    return {
        "row": name,
        "method": method,
        "training_seed": seed,
        "recipe": cell_recipe(recipe, row, method),
        "demonstration_seeds": DEMONSTRATIONS.episodes(0, recipe["demos"]).to_json(),
        "training_seconds": round(seconds, 1),
        "rl_frames": frames,
        "evaluation": evaluation,
        "seconds": round(time.perf_counter() - start, 1),
        "code": code_version(),
        "command": " ".join(["python", *sys.argv]),
        "machine": f"{platform.machine()}, {os.cpu_count()} cores, {platform.python_version()}",
        "date": datetime.now(UTC).strftime("%Y-%m-%d"),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rows", default="", help="comma-separated rows (default: all)")
    parser.add_argument("--seeds", default="", help="training seeds (default: the manifest's)")
    parser.add_argument("--methods", default="bc,spire", help=f"of {', '.join(METHODS)}")
    parser.add_argument("--data", type=Path, default=ROOT / "benchmarks" / "data" / "protocol")
    parser.add_argument(
        "--results", type=Path, default=ROOT / "benchmarks" / "results" / "protocol"
    )
    parser.add_argument("--workers", type=int, default=2, help="evaluation processes")
    parser.add_argument("--manifest", type=Path, default=MANIFEST, help="rows and recipe")
    args = parser.parse_args()
    recipe, rows = load_manifest(args.manifest)
    names = [r for r in args.rows.split(",") if r] or list(rows)
    seeds = [int(s) for s in args.seeds.split(",") if s] or list(recipe["training_seeds"])
    methods = [m for m in args.methods.split(",") if m]
    unknown = [n for n in names if n not in rows] + [m for m in methods if m not in METHODS]
    if unknown:
        print(f"protocol.py: unknown row or method {unknown[0]!r}", file=sys.stderr)
        return 2
    for name in names:
        for method in methods:
            for seed in seeds:
                out = args.results / name / f"{method}-seed{seed}.json"
                wanted = cell_recipe(recipe, rows[name], method)
                if out.is_file():
                    recorded = json.loads(out.read_text())["recipe"]
                    if recorded != wanted:
                        print(f"{out}: made with another recipe; a new recipe is a new row")
                        return 2
                    continue
                result = run_cell(name, method, seed, recipe, rows[name], args)
                out.parent.mkdir(parents=True, exist_ok=True)
                partial = out.with_name(out.name + ".partial")
                partial.write_text(json.dumps(result, indent=2) + "\n")
                os.replace(partial, out)
                evaluation = result["evaluation"]
                print(
                    f"{name} {method} seed {seed}: {evaluation['success_rate']:.0%}, "
                    f"{evaluation['mean_steps']} steps, {result['training_seconds']} s trained",
                    flush=True,
                )
    return 0


if __name__ == "__main__":
    sys.exit(main())
