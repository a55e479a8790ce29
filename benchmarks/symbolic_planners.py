"""The symbolic planner against Fast Downward (lama-first) and pyperplan, side by side.

    python benchmarks/symbolic_planners.py [--out benchmarks/results/symbolic_planners.json]
                                           [--repeat 3] [--timeout 300] [--quick]

Every measurement runs in a fresh subprocess, one after the other on the same instances, so the
ratios compare like with like on this shared, noisy machine:
- ours (lazy GBFS + FF with preferred operators): seconds in-process (parse + ground + search) and
  wall seconds of the whole process (interpreter start-up and imports included);
- Fast Downward, ``--alias lama-first``: wall seconds of its driver (start-up, translator and
  search included), and its expansions;
- pyperplan (its ``gbf`` + ``hff``): seconds in-process (parse + ground + search) and wall seconds.
The median of `--repeat` runs is kept. Goals (issue 2): on blocksworld 16, gripper 16 and
logistics 4 cities / 6 packages, ours within 3x Fast Downward's wall time and at least 5x faster
than pyperplan.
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
from pathlib import Path
from typing import Any

from provenance import table, write_result

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from instances import SUITE  # noqa: E402

DOMAINS = {name: ROOT / "examples" / "pddl" / name / "domain.pddl" for name in SUITE}
GOAL_INSTANCES = {
    "bw-16-s1",
    "bw-16-s2",
    "bw-16-s3",
    "gripper-16",
    "logistics-4-6-s1",
    "logistics-4-6-s2",
    "logistics-4-6-s3",
}


def _measure_ours(domain: str, problem: str) -> dict[str, Any]:
    from tamp.language import load_task
    from tamp.search import PlannerConfig, plan

    start = time.perf_counter()  # after the imports: start-up counts in the wall time only
    task = load_task(domain, problem)
    result = plan(task, PlannerConfig())
    seconds = time.perf_counter() - start
    stats = result.statistics
    return {
        "status": result.status.value,
        "length": len(result.plan),
        "seconds": seconds,
        "expansions": stats.expansions,
        "evaluations": stats.evaluations,
        "search_seconds": stats.seconds.get("search", 0.0),
        "ground_seconds": stats.seconds.get("ground", 0.0),
        "expansions_per_second": stats.expansions_per_second,
    }


def _measure_pyperplan(domain: str, problem: str) -> dict[str, Any]:
    import logging

    expanded = []

    class Capture(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            message = record.getMessage()
            if message.endswith("Nodes expanded"):
                expanded.append(int(message.split()[0]))

    logging.basicConfig(level=logging.INFO, handlers=[Capture()])
    from pyperplan.heuristics.relaxation import hFFHeuristic
    from pyperplan.planner import search_plan
    from pyperplan.search import greedy_best_first_search

    start = time.perf_counter()
    solution = search_plan(domain, problem, greedy_best_first_search, hFFHeuristic)
    seconds = time.perf_counter() - start
    return {
        "status": "solved" if solution is not None else "unsolvable",
        "length": len(solution or []),
        "seconds": seconds,
        "expansions": expanded[-1] if expanded else 0,
    }


def _subprocess(
    mode: str, domain: Path, problem: Path, timeout: float, hash_seed: int
) -> dict[str, Any]:
    # pyperplan's search order follows set iteration, which follows the string hash seed: each
    # repetition gets its own seed, and the median is reported (ours is seed-independent).
    environment = {**os.environ, "PYTHONHASHSEED": str(hash_seed)}
    start = time.perf_counter()
    try:
        completed = subprocess.run(
            [sys.executable, __file__, "--measure", mode, str(domain), str(problem)],
            capture_output=True,
            text=True,
            timeout=timeout,
            check=True,
            env=environment,
        )
    except subprocess.TimeoutExpired:
        # The limit is a lower bound on the time it would have taken.
        return {"status": "timeout", "wall_seconds": timeout, "seconds": timeout}
    wall = time.perf_counter() - start
    result: dict[str, Any] = json.loads(completed.stdout.strip().splitlines()[-1])
    result["wall_seconds"] = wall
    return result


def _fast_downward(domain: Path, problem: Path, timeout: float) -> dict[str, Any]:
    from tamp.search import driver_path

    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        try:
            completed = subprocess.run(
                [
                    sys.executable,
                    str(driver_path()),
                    "--alias",
                    "lama-first",
                    str(domain),
                    str(problem),
                ],
                cwd=folder,
                capture_output=True,
                text=True,
                timeout=timeout,
                check=False,
            )
        except subprocess.TimeoutExpired:
            return {"status": "timeout", "wall_seconds": timeout}
        wall = time.perf_counter() - start
        plan = Path(folder, "sas_plan")
        length = (
            sum(1 for line in plan.read_text().splitlines() if line.startswith("("))
            if plan.exists()
            else 0
        )
    output = completed.stdout

    def number(prefix: str) -> float:
        lines = [line for line in output.splitlines() if prefix in line]
        return float(lines[-1].split(prefix)[1].split()[0].rstrip("s")) if lines else 0.0

    return {
        "status": "solved" if completed.returncode == 0 else f"exit {completed.returncode}",
        "length": length,
        "wall_seconds": wall,
        "expansions": int(number("Expanded ")),
        "search_seconds": number("Search time: "),
    }


def _median(runs: list[dict[str, Any]], key: str) -> float:
    values = [r[key] for r in runs if key in r]
    return statistics.median(values) if values else float("nan")


def _summarise(runs: list[dict[str, Any]]) -> dict[str, Any]:
    summary = dict(runs[0])
    summary["status"] = (
        "solved"
        if all(r["status"] == "solved" for r in runs)
        else "/".join(sorted({r["status"] for r in runs}))
    )
    for key in (
        "seconds",
        "wall_seconds",
        "search_seconds",
        "ground_seconds",
        "expansions_per_second",
    ):
        if key in summary:
            summary[key] = round(_median(runs, key), 4)
    summary["runs"] = len(runs)
    return summary


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks" / "results" / "symbolic_planners.json"
    )
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--timeout", type=float, default=120.0, help="seconds per planner run")
    parser.add_argument(
        "--quick", action="store_true", help="only the goal instances, one run each"
    )
    parser.add_argument(
        "--measure", nargs=3, metavar=("MODE", "DOMAIN", "PROBLEM"), help=argparse.SUPPRESS
    )
    args = parser.parse_args()
    if args.measure:
        mode, domain, problem = args.measure
        measure = _measure_ours if mode == "ours" else _measure_pyperplan
        print(json.dumps(measure(domain, problem)))
        return

    repeat = 1 if args.quick else args.repeat
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for domain_name, instances in SUITE.items():
            for name, text in instances:
                if args.quick and name not in GOAL_INSTANCES:
                    continue
                problem = Path(folder) / f"{name}.pddl"
                problem.write_text(text)
                domain = DOMAINS[domain_name]
                ours, fd, pyperplan = [], [], []
                for seed in range(repeat):
                    ours.append(_subprocess("ours", domain, problem, args.timeout, seed))
                    fd.append(_fast_downward(domain, problem, args.timeout))
                    pyperplan.append(_subprocess("pyperplan", domain, problem, args.timeout, seed))
                    if pyperplan[-1].get("wall_seconds", 0) > 10:
                        break  # slow runs vary little relative to their length
                row = {
                    "domain": domain_name,
                    "instance": name,
                    "goal_instance": name in GOAL_INSTANCES,
                    "ours": _summarise(ours),
                    "fast_downward": _summarise(fd),
                    "pyperplan": _summarise(pyperplan),
                }
                o, f, p = row["ours"], row["fast_downward"], row["pyperplan"]
                row["ours_wall_over_fd_wall"] = round(o["wall_seconds"] / f["wall_seconds"], 3)
                row["ours_inprocess_over_fd_wall"] = round(
                    o.get("seconds", float("nan")) / f["wall_seconds"], 3
                )
                row["pyperplan_over_ours_inprocess"] = round(
                    p.get("seconds", p["wall_seconds"]) / o.get("seconds", float("nan")), 1
                )
                row["pyperplan_over_ours_wall"] = round(p["wall_seconds"] / o["wall_seconds"], 2)
                rows.append(row)
                print(
                    f"{name:22s} ours {o.get('seconds', float('nan')):7.3f}s in-process {o['wall_seconds']:6.3f}s wall"
                    f" ({o.get('expansions', 0)} exp, {o.get('expansions_per_second', 0):.0f}/s) | "
                    f"fd {f['wall_seconds']:6.3f}s wall | pyperplan {p.get('seconds', float('nan')):8.3f}s "
                    f"({p.get('status')}) | ours/fd {row['ours_wall_over_fd_wall']:.2f} "
                    f"pyperplan/ours {row['pyperplan_over_ours_inprocess']:.1f}",
                    flush=True,
                )

    goals = [r for r in rows if r["goal_instance"]]
    all_solved = all(r["ours"]["status"] == "solved" for r in goals)
    within_fd = all(r["ours_wall_over_fd_wall"] <= 3 for r in goals)
    over_pyperplan = all(r["pyperplan_over_ours_inprocess"] >= 5 for r in goals)
    result = {
        "benchmark": "symbolic_planners",
        "repeat": repeat,
        "timeout_seconds": args.timeout,
        "goals": {
            "ours_solves_every_goal_instance": all_solved,
            "ours_wall_within_3x_fast_downward_wall": within_fd,
            "ours_at_least_5x_faster_than_pyperplan_in_process": over_pyperplan,
            "worst_ours_wall_over_fd_wall": max(r["ours_wall_over_fd_wall"] for r in goals),
            "worst_pyperplan_over_ours_inprocess": min(
                r["pyperplan_over_ours_inprocess"] for r in goals
            ),
        },
        "instances": rows,
    }
    lines = [
        (
            r["instance"],
            r["ours"]["status"],
            r["ours"]["wall_seconds"],
            r["fast_downward"]["wall_seconds"],
            r["ours_wall_over_fd_wall"],
            r["pyperplan_over_ours_inprocess"],
        )
        for r in rows
    ]
    headers = ("instance", "ours", "ours wall s", "FD wall s", "ours / FD", "pyperplan / ours")
    write_result(args.out, result, table(headers, lines), seeds=f"PYTHONHASHSEED 0-{repeat - 1}")
    print(json.dumps(result["goals"], indent=2))


if __name__ == "__main__":
    main()
