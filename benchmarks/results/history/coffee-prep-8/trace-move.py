"""Coffee Preparation seed 8: where the arm stops on the moves that miss their end.

    python benchmarks/results/history/coffee-prep-8/trace-move.py [SEED]

Runs the episode with the scripted experts; for every trajectory whose end is missed, prints
the joints' errors, what the robot touches and the lid's angle.
"""

from __future__ import annotations

import itertools
import sys
from typing import Any

import numpy as np
import pybullet

import tamp.execution._actions as actions
from skills.episode import EpisodeConfig, run_task
from worlds.drake_world import DrakeWorld
from worlds.robot import MAX_FINGER_WIDTH

if __name__ == "__main__":
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 8
    original = actions.follow

    def traced(world: Any, path: Any, config: Any, **kwargs: Any) -> Any:
        result = original(world, path, config, **kwargs)
        if result.final_joint_error > 0.02:
            error = np.subtract(world.arm_positions(), path[-1])
            print(
                f"missed by {result.final_joint_error:.3f} rad; joint errors {np.round(error, 3)}"
            )
            print(f"  planned end {np.round(path[-1], 3)}")
            print(f"  touching {world.robot_collisions()}")
            print(f"  within 1 cm {world.robot_distances(0.01)}")
            print(f"  lid {world.joint('machine', 'lid_joint'):.3f} rad")
            names = {i: n for n, i in world.robot_links.items()}
            for other, body in world.bodies.items():
                for point in pybullet.getClosestPoints(
                    world.robot, body, 0.0, physicsClientId=world.client
                ):
                    robot_link, other_link = names.get(point[3], point[3]), point[4]
                    print(f"  {robot_link} on {other} link {other_link}: {point[8] * 1000:.1f} mm")
            compare(world, path)
        return result

    drake: list[DrakeWorld] = []

    def compare(world: Any, path: Any) -> None:
        """The planned end in both engines, fingers wide open as the move commands them, and
        the planned path's nearest approach to the cabinet in Drake."""
        q = path[-1]
        if not drake:
            drake.append(DrakeWorld(world.spec))
        twin = drake[0]
        for body in world.spec.objects:
            twin.set_pose(body.name, world.pose(body.name))
        twin.set_joint("cabinet", "drawer_joint", world.joint("cabinet", "drawer_joint"))
        twin.set_joint("machine", "lid_joint", world.joint("machine", "lid_joint"))
        twin.set_arm(q)
        twin.set_gripper(MAX_FINGER_WIDTH)
        with world.snapshot() as restore:
            world.set_arm(q)
            world.set_gripper(MAX_FINGER_WIDTH)
            bullet = world.robot_distances(0.01)
            restore()
        print(f"  at the planned end: Bullet {bullet}; Drake {twin.robot_distances(0.01)}")
        nearest = []
        for a, b in itertools.pairwise(path):
            for t in np.linspace(0.0, 1.0, 21):
                twin.set_arm(np.add(a, t * np.subtract(b, a)))
                nearest.append(twin.robot_distances(0.05).get("cabinet", 0.05))
        at = int(np.argmin(nearest))
        print(
            f"  planned path ({len(path)} waypoints): nearest the cabinet {min(nearest) * 1000:.1f} mm"
            f" at {at / (len(nearest) - 1):.0%} of the samples; last 10%: "
            f"{np.round(np.array(nearest[-len(nearest) // 10 :]) * 1000, 1)}"
        )

    actions.follow = traced
    instance, report = run_task(EpisodeConfig(task="coffee_preparation", seed=seed))
    print(report.outcome if hasattr(report, "outcome") else report)
