"""PDDLStream's examples, solved by PDDLStream itself and by this project, side by side (issue 44).

    python benchmarks/pddlstream_suite.py [--seeds 20] [--first-seed 1000] [--timeout 30]
        [--problems continuous_tamp/tight,...] [--algorithms adaptive,focused,incremental]
        [--anchor /work/pddlstream-anchor] [--out benchmarks/results/pddlstream_suite.json]

Every problem of `SUITE` is a task folder of examples/pddlstream/ (this project's files and
bindings) and the same problem built from PDDLStream's example (benchmarks/pddlstream_side.py,
run by the anchor's Python: ../shared/anchors/pddlstream/setup.sh). Each (problem, algorithm,
seed) runs once per planner, the two one after the other, each in a fresh process (PDDLStream
in a fresh working directory too); a run's seconds are those of the solve alone, this project's
including reading the task folder. A run
that overruns its limit by 10 s is killed and counted as a timeout at that time.

For each problem and algorithm it writes the runs answered (solved; for an unsolvable problem:
ended in no plan before the limit), the median and the largest seconds (a run not answered
counts as the whole limit), and the ratio of the medians (ours / PDDLStream's). Goals: on every problem, our adaptive solves at least as many
runs as PDDLStream's adaptive, in at most half its median time; our focused solves at least as
many as PDDLStream's adaptive. The suite's seeds start at 1000: the planner was developed on
seeds 0-4. Results are written after every problem, and a rerun skips the problems already
written with the same settings (--fresh to start over).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from provenance import table, write_result

ROOT = Path(__file__).resolve().parent.parent
FOLDERS = ROOT / "examples" / "pddlstream"
SIDE = ROOT / "benchmarks" / "pddlstream_side.py"


@dataclass(frozen=True)
class Problem:
    folder: str
    """The task folder under examples/pddlstream, and PDDLStream's example of the same name."""
    problem: str
    arguments: dict[str, Any] = field(default_factory=dict)
    solvable: bool = True
    options: dict[str, Any] = field(default_factory=dict)
    """SolveConfig fields this problem's run.py settles (a cost bound, deferred streams)."""
    seeded_instance: bool = False
    """The generator draws the instance from the seed (PDDLStream is given its poses)."""

    @property
    def name(self) -> str:
        args = ",".join(f"{k}={v}" for k, v in self.arguments.items())
        return f"{self.folder}/{self.problem}" + (f"({args})" if args else "")


SUITE = (
    Problem("continuous_tamp", "mirror", {"blocks": 1}),
    Problem("continuous_tamp", "tight", {"blocks": 2}),
    Problem("continuous_tamp", "tight", {"blocks": 4}),
    Problem("continuous_tamp", "blocked", {"blocks": 3}),
    Problem("continuous_tamp", "blocked_cost", {"blocks": 2}),
    Problem("continuous_tamp", "dual", {"blocks": 2}),
    Problem("continuous_tamp", "cook", {"blocks": 2}, seeded_instance=True),
    Problem("continuous_tamp", "two_routes", {"blocks": 3}),
    Problem("continuous_tamp", "unreliable", {"blocks": 2}),
    Problem("continuous_tamp", "unsolvable", {"blocks": 2}, solvable=False),
    Problem("discrete_tamp", "shift_one", {"blocks": 2}),
    Problem("discrete_tamp", "shift_all", {"blocks": 2}),
    Problem("discrete_tamp", "crowded", {"blocks": 2}, solvable=False),
    Problem("blocksworld", "swap"),
    Problem("blocksworld", "tower", {"blocks": 6}),
    Problem("blocksworld_derived", "swap"),
    Problem("blocksworld_derived", "tower", {"blocks": 6}),
    Problem("kitchen", "coffee"),
    Problem("motion", "reach", options={"success_cost": 1.25}),
    Problem(
        "defer",
        "into_region",
        options={"deferred_streams": ["motion"], "replan_after": ["pick"]},
    ),
    Problem("fluent", "clean_and_cook"),
    Problem("adl", "imply"),
    Problem("counting", "large", {"n": 5}),
    Problem("wild", "locations", {"count": 3}),
)


def ours(problem: Problem, algorithm: str, seed: int, timeout: float) -> dict[str, Any]:
    """One run of this project's planner, in a fresh process (`--worker`), as PDDLStream's."""
    job = {"problem": vars(problem), "algorithm": algorithm, "seeds": [seed], "timeout": timeout}
    try:
        process = subprocess.run(
            [sys.executable, __file__, "--worker", json.dumps(job)],
            capture_output=True,
            text=True,
            timeout=timeout + 10,
            check=False,
        )
    except subprocess.TimeoutExpired:
        return {"seed": seed, "solved": False, "status": "killed", "seconds": timeout + 10}
    runs = [json.loads(line) for line in process.stdout.splitlines() if line.startswith("{")]
    if len(runs) != 1:
        raise RuntimeError(f"the worker for {problem.name} failed:\n{process.stderr[-3000:]}")
    return dict(runs[0])


def worker(text: str) -> None:
    """Solve one problem with one algorithm on each seed; one JSON line per run."""
    from tamp.errors import PlannerError
    from tamp.streams import SolveConfig, load_task_directory, solve

    job = json.loads(text)
    problem = Problem(**job["problem"])
    options = dict(problem.options)
    for name in ("deferred_streams", "replan_after"):
        if name in options:
            options[name] = frozenset(options[name])
    for seed in job["seeds"]:
        arguments = dict(problem.arguments)
        if problem.seeded_instance:
            arguments["seed"] = seed
        start = time.perf_counter()
        task = load_task_directory(
            FOLDERS / problem.folder, problem=problem.problem, arguments=arguments
        )
        config = SolveConfig(
            algorithm=job["algorithm"], timeout=job["timeout"], seed=seed, **options
        )
        try:
            result = solve(task, config)
        except PlannerError as error:  # the algorithm cannot take this problem (fluents)
            print(
                json.dumps(
                    {
                        "seed": seed,
                        "solved": False,
                        "status": f"refused: {error}",
                        "seconds": round(time.perf_counter() - start, 4),
                    }
                ),
                flush=True,
            )
            continue
        seconds = time.perf_counter() - start
        run = {
            "seed": seed,
            "solved": result.solved,
            "status": result.status.value,
            "seconds": round(seconds, 4),
            "cost": result.cost,
            "length": len(result.plan) if result.solved else None,
        }
        if problem.seeded_instance:
            run["poses"] = {
                name[2:].upper(): list(value)
                for name, value in task.values.items()
                if name.startswith("p-")
            }
        print(json.dumps(run), flush=True)


def theirs(
    problem: Problem, algorithm: str, seed: int, timeout: float, anchor: Path, poses: Any
) -> dict[str, Any]:
    """One PDDLStream run, in a fresh process and working directory."""
    job: dict[str, Any] = {
        "example": problem.folder,
        "problem": problem.problem,
        "arguments": problem.arguments,
        "algorithm": algorithm,
        "seed": seed,
        "timeout": timeout,
    }
    if poses is not None:
        job["poses"] = poses
    environment = {**os.environ, "PYTHONPATH": str(anchor)}
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as scratch:
        try:
            process = subprocess.run(
                [str(anchor / ".venv" / "bin" / "python"), str(SIDE), json.dumps(job)],
                capture_output=True,
                text=True,
                timeout=timeout + 10,
                cwd=scratch,
                env=environment,
                check=False,
            )
        except subprocess.TimeoutExpired:
            return {"seed": seed, "solved": False, "status": "killed", "seconds": timeout + 10}
    lines = [line for line in process.stdout.splitlines() if line.startswith("{")]
    if not lines:
        error = (process.stderr.strip().splitlines() or ["no output"])[-1]
        return {
            "seed": seed,
            "solved": False,
            "status": f"error: {error[:200]}",
            "seconds": round(time.perf_counter() - start, 4),
        }
    run = json.loads(lines[-1])
    run.pop("plan", None)
    run["seed"] = seed
    run["status"] = "solved" if run["solved"] else "no plan"
    return run


def summarize(runs: list[dict[str, Any]], solvable: bool, timeout: float) -> dict[str, Any]:
    """Runs answered well (solved; for an unsolvable problem: no plan before the limit), and
    the median and largest seconds, a run answered badly counting as the whole limit (else a
    planner that fails fast would look fast)."""
    if solvable:
        answered = [bool(r["solved"]) for r in runs]
    else:
        answered = [not r["solved"] and r["seconds"] < timeout for r in runs]
    seconds = [
        r["seconds"] if ok else max(r["seconds"], timeout)
        for r, ok in zip(runs, answered, strict=True)
    ]
    good = sum(answered)
    return {
        "runs": len(runs),
        "good": good,
        "rate": good / len(runs),
        "median_seconds": round(statistics.median(seconds), 4),
        "max_seconds": round(max(seconds), 4),
    }


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--worker", help=argparse.SUPPRESS)
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--first-seed", type=int, default=1000)
    parser.add_argument("--timeout", type=float, default=30.0)
    parser.add_argument("--problems", default="", help="comma-separated names (default: all)")
    parser.add_argument("--algorithms", default="adaptive,focused,incremental")
    parser.add_argument(
        "--their-algorithms",
        default="adaptive,focused,incremental",
        help="those of --algorithms PDDLStream runs too (the goals need only its adaptive)",
    )
    parser.add_argument("--anchor", type=Path, default=Path("/work/pddlstream-anchor"))
    parser.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks" / "results" / "pddlstream_suite.json"
    )
    parser.add_argument("--fresh", action="store_true", help="ignore results already written")
    args = parser.parse_args()
    if args.worker:
        worker(args.worker)
        return 0
    if not (args.anchor / ".venv" / "bin" / "python").exists():
        print(
            f"no PDDLStream at {args.anchor}: run ../shared/anchors/pddlstream/setup.sh "
            f"{args.anchor} first",
            file=sys.stderr,
        )
        return 2
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    algorithms = args.algorithms.split(",")
    compared = [a for a in args.their_algorithms.split(",") if a in algorithms]
    wanted = set(filter(None, args.problems.split(",")))
    settings = {
        "seeds": seeds,
        "timeout": args.timeout,
        "algorithms": algorithms,
        "pddlstream_algorithms": compared,
    }
    done: dict[str, Any] = {}
    if args.out.exists() and not args.fresh:
        previous = json.loads(args.out.read_text())
        if previous.get("settings") == settings:
            done = previous.get("problems", {})
    for problem in SUITE:
        if (wanted and problem.name not in wanted) or problem.name in done:
            continue
        entry: dict[str, Any] = {"solvable": problem.solvable, "ours": {}, "pddlstream": {}}
        for algorithm in algorithms:
            mine, other = [], []
            for seed in seeds:  # the two planners one after the other, seed by seed
                mine.append(ours(problem, algorithm, seed, args.timeout))
                if algorithm in compared:
                    poses = mine[-1].get("poses")
                    other.append(theirs(problem, algorithm, seed, args.timeout, args.anchor, poses))
            entry["ours"][algorithm] = a = summarize(mine, problem.solvable, args.timeout)
            a["statuses"] = _count(r["status"] for r in mine)
            line = f"{problem.name:42s} {algorithm:11s} ours {a['good']:2d}/{a['runs']} "
            line += f"{a['median_seconds']:7.3f} s"
            if other:
                entry["pddlstream"][algorithm] = b = summarize(
                    other, problem.solvable, args.timeout
                )
                b["statuses"] = _count(r["status"] for r in other)
                a["ratio"] = round(a["median_seconds"] / max(b["median_seconds"], 1e-4), 3)
                line += f" | pddlstream {b['good']:2d}/{b['runs']} {b['median_seconds']:7.3f} s"
                line += f" | ratio {a['ratio']:.2f}"
            print(line, flush=True)
        done[problem.name] = entry
        _write(args, settings, done)
    _write(args, settings, done)
    return 0


def _count(items: Any) -> dict[str, int]:
    counts: dict[str, int] = {}
    for item in items:
        counts[item] = counts.get(item, 0) + 1
    return counts


def goals(done: dict[str, Any]) -> dict[str, Any]:
    failing_adaptive, failing_focused = [], []
    for name, entry in done.items():
        ours, theirs = entry["ours"], entry["pddlstream"]
        if "adaptive" in ours:
            a, b = ours["adaptive"], theirs["adaptive"]
            if a["good"] < b["good"] or (
                b["good"] and a["median_seconds"] > 0.5 * b["median_seconds"]
            ):
                failing_adaptive.append(name)
            if "focused" in ours and ours["focused"]["good"] < b["good"]:
                failing_focused.append(name)
    return {
        "adaptive_at_least_as_many_and_half_the_median": not failing_adaptive,
        "adaptive_misses": failing_adaptive,
        "focused_solves_what_pddlstream_adaptive_solves": not failing_focused,
        "focused_misses": failing_focused,
    }


def _write(args: argparse.Namespace, settings: dict[str, Any], done: dict[str, Any]) -> None:
    rows = []
    for name, entry in done.items():
        for algorithm, a in entry["ours"].items():
            b = entry["pddlstream"].get(algorithm)
            refused = all(status.startswith("refused") for status in a.get("statuses", {}))
            rows.append(
                (
                    name,
                    algorithm,
                    "refused" if refused else f"{a['good']}/{a['runs']}",
                    a["median_seconds"],
                    f"{b['good']}/{b['runs']}" if b else "not run",
                    b["median_seconds"] if b else "",
                    a.get("ratio", ""),
                )
            )
    markdown = table(
        ("problem", "algorithm", "ours", "median s", "PDDLStream", "median s", "ratio"), rows
    )
    payload = {
        "benchmark": "pddlstream_suite",
        "settings": settings,
        "goals": goals(done),
        "problems": done,
    }
    write_result(
        args.out,
        payload,
        markdown,
        seeds=f"{settings['seeds'][0]}-{settings['seeds'][-1]}",
    )


if __name__ == "__main__":
    sys.exit(main())
