"""Where Tool Hang's objects were held, against how the learned sections went.

    python benchmarks/results/history/grasp-lever/hang_grasps.py SKILLS FIRST LAST OUT.json

Each episode runs as `tamp eval` runs it (counted budgets, one try per section), so its
outcome is the evaluation's. A row per episode: the outcome, every holding motion (object,
grasp point along the object's x in metres, turn in the hand in degrees, failure) and the
handoffs (action, success, control steps).
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

import tamp.execution._actions as actions
from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig


def main() -> None:
    skills, first, last, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), Path(sys.argv[4])
    rows: list[dict[str, Any]] = []
    holds: list[dict[str, Any]] = []
    plain = actions._move_holding

    def logged(world, values, config, tracking):  # type: ignore[no-untyped-def]
        reason = plain(world, values, config, tracking)
        _, _, _, obj, grasp = values
        X_GO = world.grasp_pose().inverse() @ world.pose(obj)
        holds.append(
            {
                "obj": obj,
                "x": round(grasp.X_GO.inverse().xyz[0], 4),
                "turn": round(math.degrees(X_GO.angle_to(grasp.X_GO)), 1),
                "reason": reason,
            }
        )
        return reason

    actions._RUNNERS["move_holding"] = logged  # the executor looks its runners up here
    run = replace(RunConfig(), retry_learned=False).counted()
    for seed in range(first, last):
        holds.clear()
        _, report = run_task(EpisodeConfig(task="tool_hang", seed=seed, skills=skills, run=run))
        row = {
            "seed": seed,
            "outcome": report.outcome.value,
            "holds": list(holds),
            "handoffs": [(h.action, h.success, h.steps) for h in report.handoffs],
        }
        rows.append(row)
        print(json.dumps(row), flush=True)
    out.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
