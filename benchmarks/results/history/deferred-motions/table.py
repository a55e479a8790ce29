"""The table of README.md from the two run files in this folder, or of the run files named.

python benchmarks/results/history/deferred-motions/table.py [RUN.json ...]
"""

from __future__ import annotations

import json
import statistics
import sys
from pathlib import Path

HERE = Path(__file__).parent

if __name__ == "__main__":
    names = sys.argv[1:] or ["run-d37e176.json", "run-f5c1559.json"]
    for name in names:
        run = json.loads((HERE / name).read_text())
        print(name)
        for task, summary in run["tasks"].items():
            rows = [r for r in run["runs"] if r["task"] == task]
            plans = [s for r in rows for s in r["planning_seconds"] if s < 100]
            print(
                f"  {task:20s} success {summary['success']}"
                f"  median {summary['median_planning_seconds']:.2f}"
                f"  first {summary['median_first_plan_seconds']:.2f}"
                f"  per-plan median {statistics.median(plans):.2f}"
            )
