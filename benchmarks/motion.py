"""Motion planning on free and holding queries from the task scenes, OMPL's RRT-Connect and
the plain RRT-Connect side by side on the same queries, in one process.

    python benchmarks/motion.py [--queries 50]      (the same as `tamp bench motion --out ...`)
    python benchmarks/motion.py --suite hard [--planners rrt-connect]

Goal (issue 5): every query solved within 5 s, median under 50 ms, no verified path in
collision when re-checked at 2 mm of sweep. Results: benchmarks/results/motion.json.
Goal of the hard suite (issue 49): OMPL's RRT-Connect solves at least 99 % of each scene's
queries within 5 s, median under 50 ms, none in collision at 2 mm; fewer than 10 % of the
queries have a free straight segment. Results: benchmarks/results/motion_hard.json.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path
from typing import Any

from provenance import table, write_result

from tamp.cli import main

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "benchmarks" / "results" / "motion.json"


def markdown(result: dict[str, Any]) -> str:
    if result["suite"] == "hard":
        return hard_markdown(result)
    rows = [
        (
            planner,
            kind,
            f"{r['solved']}/{r['queries']}",
            r["median_seconds"],
            r["max_seconds"],
            r["checks_per_second"],
            r["in_collision"],
        )
        for planner, kinds in result["planners"].items()
        for kind, r in kinds.items()
    ]
    headers = ("planner", "queries", "solved", "median s", "max s", "checks/s", "in collision")
    return table(headers, rows)


def _rounded(value: float | None, digits: int = 3) -> float | str:
    return "-" if value is None else round(value, digits)


def hard_markdown(result: dict[str, Any]) -> str:
    rows = [
        (
            scene,
            planner,
            kind,
            f"{r['solved_within_limit']}/{r['queries']}",
            _rounded(r["median_seconds"]),
            _rounded(r["max_seconds"]),
            _rounded(r["median_length"], 2),
            r["checks_per_second"],
            r["in_collision"],
            group["straight_free_fraction"] if kind == "all" else "",
        )
        for scene, group in result["scenes"].items()
        for planner, kinds in group["planners"].items()
        for kind, r in kinds.items()
    ]
    headers = (
        "scene",
        "planner",
        "kind",
        "solved in limit",
        "median s",
        "max s",
        "length m",
        "checks/s",
        "in collision",
        "straight free",
    )
    return table(headers, rows)


if __name__ == "__main__":
    hard = "hard" in sys.argv[1:]
    with tempfile.TemporaryDirectory() as folder:
        raw = Path(folder) / "motion.json"
        code = main(["bench", "motion", *sys.argv[1:], "--out", str(raw)])
        if code == 0:
            result = json.loads(raw.read_text())
            if hard:  # 1,000 rows of runs: `tamp bench motion --out` keeps them, the tree not
                result.pop("runs")
            write_result(
                OUT.with_name("motion_hard.json") if hard else OUT,
                result,
                markdown(result),
                seeds="the query sampler's, 0 unless --seed",
            )
    sys.exit(code)
