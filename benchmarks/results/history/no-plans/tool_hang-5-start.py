"""Why every free motion of Tool Hang seed 5's last plan fails: replay the episode (15 s per
plan), then check the arm's start in the Drake model: in collision, with what and how deep,
and how far the nearest free configuration is (the single-joint and random directions of
`MotionConfig.self_escape`, out to 20, 40 and 80 cm of sweep).

    PYTHONPATH=. python benchmarks/results/history/no-plans/tool_hang-5-start.py
"""

from __future__ import annotations

import numpy as np
from replay import last_plan_state, scene_at

from tamp.kinematics._motion import arm_motion_problem
from tamp.motion import plan_motion
from tamp.motion._plan import _nearest_free

if __name__ == "__main__":
    instance, report, state = last_plan_state("tool_hang", 5, plan_seconds=15)
    print(report.outcome.value, [str(failure) for failure in report.failures])
    scene = scene_at(instance, state)
    world, q0 = scene.world, np.array(state.conf)
    with arm_motion_problem(scene.kinematics) as problem:
        assert problem.self_free is not None
        print(
            "start free:", problem.valid(q0), "free but for the arm itself:", problem.self_free(q0)
        )
        home = np.array(scene.spec.robot.home)
        result = plan_motion(problem, q0, home, np.random.default_rng(0), scene.motion)
        print("a motion home:", result.status.value, result.reason)
        world.set_arm(q0)
        query = world.query()
        for pair in query.ComputePointPairPenetration():
            a, b = (
                world.plant.GetBodyFromFrameId(query.inspector().GetFrameId(g)).name()
                for g in (pair.id_A, pair.id_B)
            )
            print(f"  {a} into {b} by {pair.depth:.4f} m")
        rings = tuple(k / 10 for k in range(1, 11))
        for reach in (0.2, 0.4, 0.8):
            found = _nearest_free(problem, q0, np.random.default_rng(0), reach, rings, 30)
            step = None if found is None else np.round(found - q0, 3)
            print(f"  nearest free within {reach} m of sweep: {step}")
