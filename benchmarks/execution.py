"""Every task's full TAMP plan executed open loop in PyBullet with the learned actions skipped
(their nominal outcomes set), 20 seeds per task, two worker processes.

    python benchmarks/execution.py [--seeds 20]     (the same as `tamp bench execution --out ...`)

Goal (issue 5): the classical part (moves, picks, places) succeeds in at least 95 % of the
seeds of every task. Results: benchmarks/results/execution.json.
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
OUT = ROOT / "benchmarks" / "results" / "execution.json"


def markdown(result: dict[str, Any]) -> str:
    rows = [
        (
            task,
            f"{r['success']}/{r['episodes']}",
            r["median_first_plan_seconds"],
            r["max_joint_error"],
        )
        for task, r in result["tasks"].items()
    ]
    return table(("task", "success", "first plan median s", "max joint error rad"), rows)


if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as folder:
        raw = Path(folder) / "execution.json"
        code = main(["bench", "execution", *sys.argv[1:], "--out", str(raw)])
        if code == 0:
            result = json.loads(raw.read_text())
            write_result(OUT, result, markdown(result), seeds=f"0-{result['seeds'] - 1} per task")
    sys.exit(code)
