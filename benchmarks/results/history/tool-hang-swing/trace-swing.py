"""Log a Tool Hang episode's control steps: the frame's position, linear and angular speed, the
action, the grasp frame's position and what the fingers touch (every 5th step, and every step
where the frame moves faster than 1 m/s).

    PYTHONPATH=. python benchmarks/results/history/tool-hang-swing/trace-swing.py SEED
"""

from __future__ import annotations

import sys
from typing import Any

import numpy as np
import pybullet as p

import skills.control
from skills.episode import EpisodeConfig, run_task

original = skills.control.apply_action
rows: list[tuple[Any, ...]] = []


def traced(world: Any, action: Any, config: Any) -> None:
    original(world, action, config)
    linear, angular = p.getBaseVelocity(world.bodies["frame"], physicsClientId=world.client)
    rows.append(
        (
            np.round(world.pose("frame").xyz, 3),
            round(float(np.linalg.norm(linear)), 2),
            round(float(np.linalg.norm(angular)), 1),
            np.round(action, 2),
            np.round(world.grasp_pose().xyz, 3),
            world.finger_contacts(),
        )
    )


for module in list(sys.modules.values()):  # every module that imported it by name
    if module is not None and getattr(module, "apply_action", None) is original:
        module.apply_action = traced  # type: ignore[attr-defined]

if __name__ == "__main__":
    run_task(EpisodeConfig(task="tool_hang", seed=int(sys.argv[1])))
    print("step, frame xyz, speed m/s, turn rad/s, action, grasp frame xyz, finger contacts")
    for step, row in enumerate(rows):
        if step % 5 == 0 or row[1] > 1.0:
            print(step, *row)
