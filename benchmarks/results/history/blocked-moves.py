"""Each classical trajectory of an episode that misses its end: the per-joint error, and every
contact of the robot in Bullet at that moment (body, robot link index, body link index,
distance, and the contact point in the body link's frame).

    PYTHONPATH=. python benchmarks/results/history/blocked-moves.py TASK SEED
"""

from __future__ import annotations

import sys
from typing import Any

import numpy as np
import pybullet as p

import tamp.execution._actions as actions
from skills.episode import EpisodeConfig, run_task

original = actions._run


def reported(
    world: Any, trajectory: Any, config: Any, tracking: Any, gripper: Any, **kw: Any
) -> str:
    reason: str = original(world, trajectory, config, tracking, gripper, **kw)
    if reason:
        goal = np.array(trajectory.path[0 if kw.get("reverse") else -1])
        print(reason, "; joint errors:", np.round(np.array(world.arm_positions()) - goal, 3))
        for name, body in world.bodies.items():
            for point in p.getContactPoints(world.robot, body, physicsClientId=world.client):
                link = point[4]
                if link >= 0:
                    frame = p.getLinkState(body, link, physicsClientId=world.client)[:2]
                else:
                    frame = p.getBasePositionAndOrientation(body, physicsClientId=world.client)
                inverse = p.invertTransform(*frame)
                local = p.multiplyTransforms(*inverse, point[6], (0, 0, 0, 1))[0]
                print(
                    f"  {name}: robot link {point[3]}, its link {link}, distance {point[8]:.4f},"
                    f" at {np.round(local, 4)} in that link's frame"
                )
    return reason


actions._run = reported

if __name__ == "__main__":
    instance, report = run_task(EpisodeConfig(task=sys.argv[1], seed=int(sys.argv[2])))
    print(report.outcome.value, report.reason)
