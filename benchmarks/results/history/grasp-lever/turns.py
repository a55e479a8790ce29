"""How far each held object turned in the hand over each holding motion of Tool Hang's scripted
episodes, against where on the object it was grasped.

    python benchmarks/results/history/grasp-lever/turns.py 1000 1030 OUT.json

Episodes run counted (`RunConfig.counted()`), at most 3 plans each. Each row is one holding
motion (the grasp point in the object's frame, the turn in degrees, the failure it gave) or
one episode's outcome.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import Any

import tamp.execution._actions as actions
from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig


def main() -> None:
    first, last, out = int(sys.argv[1]), int(sys.argv[2]), Path(sys.argv[3])
    rows: list[dict[str, Any]] = []
    seed = first
    plain = actions._move_holding

    def logged(world, values, config, tracking):  # type: ignore[no-untyped-def]
        reason = plain(world, values, config, tracking)
        _, _, _, obj, grasp = values
        X_GO = world.grasp_pose().inverse() @ world.pose(obj)
        rows.append(
            {
                "seed": seed,
                "obj": obj,
                "grasp_in_obj": [round(v, 4) for v in grasp.X_GO.inverse().xyz],
                "turn": round(math.degrees(X_GO.angle_to(grasp.X_GO)), 1),
                "reason": reason,
            }
        )
        return reason

    actions._RUNNERS["move_holding"] = logged  # the executor looks its runners up here
    for seed in range(first, last):
        config = EpisodeConfig(
            task="tool_hang", seed=seed, skills="scripted", run=RunConfig(max_plans=3).counted()
        )
        _, report = run_task(config)
        rows.append({"seed": seed, "outcome": report.outcome.value})
        print(json.dumps(rows[-1]), flush=True)
    out.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
