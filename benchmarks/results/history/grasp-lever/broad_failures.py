"""Tool Hang broad under the scripted experts, one try per section, counted: each episode's
outcome, its holding motions (object, grasp point along its x, turn in degrees, failure) and
handoffs (action, success, steps).

    python benchmarks/results/history/grasp-lever/broad_failures.py 0 22 26 3 10
"""

from __future__ import annotations

import math
import sys
from dataclasses import replace

import tamp.execution._actions as actions
from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig

holds = []
plain = actions._move_holding


def logged(world, values, config, tracking):
    reason = plain(world, values, config, tracking)
    _, _, _, obj, grasp = values
    X_GO = world.grasp_pose().inverse() @ world.pose(obj)
    holds.append(
        (
            obj,
            round(grasp.X_GO.inverse().xyz[0], 4),
            round(math.degrees(X_GO.angle_to(grasp.X_GO)), 1),
            reason,
        )
    )
    return reason


actions._RUNNERS["move_holding"] = logged
run = replace(RunConfig(), retry_learned=False).counted()
for seed in map(int, sys.argv[1:]):
    holds.clear()
    _, report = run_task(
        EpisodeConfig(task="tool_hang", seed=seed, variant="broad", skills="scripted", run=run)
    )
    print(
        seed,
        report.outcome.value,
        holds,
        [(h.action, h.success, h.steps) for h in report.handoffs],
        flush=True,
    )
