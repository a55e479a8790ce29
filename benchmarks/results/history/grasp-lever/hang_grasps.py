"""Where Tool Hang's objects were held, against how the learned sections went.

    python benchmarks/results/history/grasp-lever/hang_grasps.py SKILLS FIRST LAST OUT.json

Each episode runs as `tamp eval` runs it (counted budgets, one try per section), so its
outcome is the evaluation's. A row per episode: the outcome, every holding motion (object,
grasp point along the object's x in metres, turn in the hand in degrees, failure) and the
handoffs (action, success, control steps).
"""

from __future__ import annotations

import json
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

from holding_log import holding_motions

from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig


def main() -> None:
    skills, first, last, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), Path(sys.argv[4])
    rows: list[dict[str, Any]] = []
    run = replace(RunConfig(), retry_learned=False).counted()
    with holding_motions() as holds:
        for seed in range(first, last):
            _, report = run_task(EpisodeConfig(task="tool_hang", seed=seed, skills=skills, run=run))
            row = {
                "seed": seed,
                "outcome": report.outcome.value,
                "holds": [
                    {
                        "obj": h["obj"],
                        "x": h["grasp_in_obj"][0],
                        "turn": h["turn"],
                        "reason": h["reason"],
                    }
                    for h in holds
                ],
                "handoffs": [(h.action, h.success, h.steps) for h in report.handoffs],
            }
            holds.clear()
            rows.append(row)
            print(json.dumps(row), flush=True)
    out.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
