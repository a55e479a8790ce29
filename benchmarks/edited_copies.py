"""Copies of the built-in tasks with their geometry edited run from their paths (issue 45):

    python benchmarks/edited_copies.py [--seeds 5] [--out benchmarks/results/edited_copies.json]

Each built-in task folder is copied with `tamp.tasks.copy_task`, renamed, and edited in its
world.yaml alone: its first fixture moved 2 cm along y (a task without fixtures has its first
object's placement region moved instead) and its first object's first part 3 % thicker (a box's
two shorter sides, a cylinder's radius: the task's poses are set along its length). Each copy
then runs with the scripted skills on seeds 0.. (counted budgets), through `tamp run PATH`, as a
user would. Nothing else changes.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import yaml
from provenance import table, write_result

ROOT = Path(__file__).resolve().parent.parent


def edit(folder: Path, name: str) -> list[str]:
    """Rename the task in `folder`, move a fixture (or a region) and grow an object; what was
    done, in words."""
    path = folder / "world.yaml"
    world = yaml.safe_load(path.read_text())
    done = []
    world["name"] = name
    fixtures = world.get("fixtures") or {}
    if fixtures:
        fixture = next(iter(fixtures))
        xyz = fixtures[fixture]["pose"]["xyz"]
        xyz[1] = round(xyz[1] + 0.02, 6)
        done.append(f"fixture {fixture} moved to y = {xyz[1]:g}")
    objects = world["objects"]
    body = next(iter(objects))
    if not fixtures:
        region = objects[body]["region"]
        region["y"] = [round(v + 0.02, 6) for v in region["y"]]
        done.append(f"{body}'s region moved to y in {region['y']}")
    part = objects[body]["parts"][0]
    if "box" in part:  # thicker: its length alone sets where the task's poses are
        longest = max(range(3), key=lambda i: part["box"][i])
        part["box"] = [v if i == longest else round(v * 1.03, 6) for i, v in enumerate(part["box"])]
        done.append(f"{body}'s first part 3 % thicker: box {part['box']}")
    else:
        part["cylinder"][0] = round(part["cylinder"][0] * 1.03, 6)
        done.append(f"{body}'s first part's radius 3 % larger: {part['cylinder'][0]}")
    path.write_text(yaml.safe_dump(world, sort_keys=False))
    task = folder / "task.yaml"
    text = task.read_text()
    if "\nname:" in f"\n{text}":
        lines = [
            f"name: {name}" if line.startswith("name:") else line for line in text.splitlines()
        ]
        task.write_text("\n".join(lines) + "\n")
    return done


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks" / "results" / "edited_copies.json"
    )
    args = parser.parse_args()
    from tamp.tasks import builtin_tasks, copy_task

    rows: dict[str, Any] = {}
    with tempfile.TemporaryDirectory() as scratch:
        for task in builtin_tasks():
            name = f"{task}_edited"
            folder = copy_task(task, Path(scratch) / name)
            edits = edit(folder, name)
            runs = []
            for seed in range(args.seeds):
                run = subprocess.run(
                    [
                        sys.executable,
                        "-m",
                        "tamp.cli",
                        "run",
                        str(folder),
                        "--seed",
                        str(seed),
                        "--counted",
                    ],
                    capture_output=True,
                    text=True,
                    cwd=ROOT,
                    check=False,
                )
                line = (run.stdout.strip().splitlines() or [run.stderr.strip()])[0]
                runs.append({"seed": seed, "exit": run.returncode, "result": line[:300]})
            successes = sum(": success" in r["result"] for r in runs)
            rows[task] = {"edits": edits, "successes": successes, "runs": runs}
            print(f"{task:20s} {successes}/{args.seeds}  ({'; '.join(edits)})", flush=True)
    markdown = table(
        ("task", "success", "edits"),
        [(t, f"{r['successes']}/{args.seeds}", "; ".join(r["edits"])) for t, r in rows.items()],
    )
    write_result(
        args.out,
        {"benchmark": "edited_copies", "tasks": rows},
        markdown,
        seeds=f"0-{args.seeds - 1} per task",
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
