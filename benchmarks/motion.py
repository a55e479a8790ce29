"""Motion planning on free and holding queries from the task scenes, OMPL's RRT-Connect and
the plain RRT-Connect side by side on the same queries, in one process.

    python benchmarks/motion.py [--queries 50]      (the same as `tamp bench motion --out ...`)

Goal (issue 5): every query solved within 5 s, median under 50 ms, no verified path in
collision when re-checked at 2 mm of sweep. Results: benchmarks/results/motion.json.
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


if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as folder:
        raw = Path(folder) / "motion.json"
        code = main(["bench", "motion", *sys.argv[1:], "--out", str(raw)])
        if code == 0:
            result = json.loads(raw.read_text())
            write_result(
                OUT, result, markdown(result), seeds="the query sampler's, 0 unless --seed"
            )
    sys.exit(code)
