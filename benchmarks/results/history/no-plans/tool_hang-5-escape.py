"""Tool Hang seed 5's last start (the wrist folded into link 5): a motion home from it with
`MotionConfig.self_escape` at 0.2, 0.3, 0.4 and 0.5 m of sweep (status, reason, escaped,
seconds, checks).

    PYTHONPATH=. python benchmarks/results/history/no-plans/tool_hang-5-escape.py
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from replay import last_plan_state, scene_at

from tamp.kinematics._motion import arm_motion_problem
from tamp.motion import plan_motion

if __name__ == "__main__":
    instance, report, state = last_plan_state("tool_hang", 5, plan_seconds=15)
    scene = scene_at(instance, state)
    q0, home = np.array(state.conf), np.array(scene.spec.robot.home)
    for reach in (0.2, 0.3, 0.4, 0.5):
        config = replace(scene.motion, self_escape=reach)
        with arm_motion_problem(scene.kinematics) as problem:
            result = plan_motion(problem, q0, home, np.random.default_rng(0), config)
        print(
            reach,
            result.status.value,
            result.reason,
            result.escaped,
            f"{result.seconds:.3f}",
            result.checks,
        )
