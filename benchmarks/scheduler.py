"""The multi-worker TAMP scheduler's throughput (issue 9): learner-side frames per second with
1, 2 and 4 workers on Square, random arm motions with the gripper closed (every section runs
to its step limit unsolved, every episode is planned afresh), and the same with a deliberately slow planner against the paper's
formula (speed-up k + 1, k = T / (t H)).

    python benchmarks/scheduler.py [--workers 1,2,4] [--sections 24] [--slow-delay 1.5]
                                   (the same as `tamp bench scheduler --out ...`)

Goals: 2 workers give at least 1.8x one worker's rate; with the slow planner, enough workers
give the formula's speed-up within 15 %. Results: benchmarks/results/scheduler.json.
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
OUT = ROOT / "benchmarks" / "results" / "scheduler.json"


def markdown(result: dict[str, Any]) -> str:
    rows = [
        (run["workers"], run["fps"], run.get("speedup", ""), run.get("predicted_speedup", ""))
        for run in result["real"]["runs"]
    ]
    return table(("workers", "frames/s", "speed-up", "predicted"), rows)


if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as folder:
        raw = Path(folder) / "scheduler.json"
        code = main(["bench", "scheduler", *sys.argv[1:], "--out", str(raw)])
        if code == 0:
            result = json.loads(raw.read_text())
            write_result(OUT, result, markdown(result), seeds="RL training seeds from 1,000,000")
    sys.exit(code)
