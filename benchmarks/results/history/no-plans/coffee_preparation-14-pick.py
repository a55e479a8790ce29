"""Can Coffee Preparation seed 14's dropped pod be picked? Replay the episode (15 s per plan),
put the Drake model in the state its last plan started from, and for six sampled grasps of the
pod (the planner's `sample-grasp`) run the planner's pick IK, then IK for the same grasp frame
ignoring the pod, the pod and the machine, and the pod and the mug.

    PYTHONPATH=. python benchmarks/results/history/no-plans/coffee_preparation-14-pick.py
"""

from __future__ import annotations

import numpy as np
from replay import last_plan_state, scene_at

from tamp.kinematics._streams import RobotStreams

if __name__ == "__main__":
    instance, report, state = last_plan_state("coffee_preparation", 14, plan_seconds=15)
    print(report.outcome.value, [str(failure) for failure in report.failures])
    scene = scene_at(instance, state)
    X_WO = state.poses["pod"]
    print("pod:", X_WO, "its axis in the world:", np.round(X_WO.rotation()[:, 2], 3))
    robot, rng = RobotStreams(scene), np.random.default_rng(0)
    for (grasp,), _ in zip(robot.sample_grasp("pod", rng), range(6), strict=False):
        X_WG = X_WO @ grasp.X_GO.inverse()
        pick = robot.inverse_kinematics("pod", X_WO, grasp, rng)
        print(
            f"grasp {grasp.kind}: approach {np.round(X_WG.rotation()[:, 2], 2)},"
            f" at {np.round(X_WG.xyz, 3)}; pick IK: {'solved' if pick else 'none'}"
        )
        for ignore in (("pod",), ("pod", "machine"), ("pod", "mug")):
            result = scene.kinematics.solve(X_WG, rng, ignore=ignore, config=scene.ik)
            print(f"  ignoring {', '.join(ignore)}: {result.status.value}")
