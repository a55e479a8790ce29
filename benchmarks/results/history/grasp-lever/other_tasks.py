"""Each named task's counted episode (scripted experts, seed 3) as JSON without its timings,
one line per task, for comparing two commits:

    python benchmarks/results/history/grasp-lever/other_tasks.py square coffee three_piece
"""

from __future__ import annotations

import json
import sys

from skills.episode import EpisodeConfig, report_json, run_task
from tamp.execution import RunConfig

TIMINGS = ("seconds", "planning_seconds", "total_planning_seconds")


def main() -> None:
    for task in sys.argv[1:]:
        instance, report = run_task(EpisodeConfig(task=task, seed=3, run=RunConfig().counted()))
        row = {k: v for k, v in report_json(instance, report).items() if k not in TIMINGS}
        print(json.dumps(row), flush=True)


if __name__ == "__main__":
    main()
