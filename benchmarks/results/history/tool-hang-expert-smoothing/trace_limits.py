"""The arm's joints and their distance from the limits while the Tool Hang insert expert lines
up (steps 5, 20, 40, 60), in the episode of seed SEED:

    python trace_limits.py SEED
"""

import sys

import numpy as np

from skills.episode import EpisodeConfig, run_task
from skills.experts import servo

act = servo.ServoExpert.act


def traced(self, observation, world):  # type: ignore[no-untyped-def]
    action = act(self, observation, world)
    if self.counter in (5, 20, 40, 60) and self.phase == "line up":
        q = np.array(world.arm_positions())
        lower, upper = world.arm_limits()
        print(
            "counter",
            self.counter,
            "q",
            np.round(q, 3),
            "margin lo",
            np.round(q - lower, 3),
            "hi",
            np.round(upper - q, 3),
        )
        print("   finger contacts", world.finger_contacts())
    return action


servo.ServoExpert.act = traced
_, report = run_task(EpisodeConfig(task="tool_hang", seed=int(sys.argv[1])))
print(report.outcome)
