"""One Coffee episode (counted budgets), printing every step of the close section: the grasp
frame in the machine's frame, its angle from fingers-down (either way round), the lid's angle,
the finger opening and the action.

    python trace.py SEED [SKILLS]        # SKILLS: scripted (default) or a policy folder
"""

import math
import sys

import numpy as np

from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig
from worlds.pose import Pose
from worlds.tasks.coffee.task import FINGERS_DOWN

HALF_TURN = Pose.from_rpy(rpy=(0.0, 0.0, math.pi))


class CloseSteps:
    def __init__(self) -> None:
        self.count = 0

    def step(self, section, step) -> None:  # type: ignore[no-untyped-def]
        if section.name != "close":
            return
        o = step.observation
        X_MG = Pose(tuple(o["h_pos"]), tuple(o["h_quat"])).inverse()
        off = min(X_MG.angle_to(FINGERS_DOWN), X_MG.angle_to(FINGERS_DOWN @ HALF_TURN))
        print(
            f"{self.count:3d} G_M={np.round(X_MG.xyz, 3)} off={math.degrees(off):3.0f}"
            f" lid={math.degrees(o['h_joints'][0]):3.0f} grip={o['gripper'][0]:.3f}"
            f" a={np.round(step.action, 2)}"
        )
        self.count += 1

    def end(self, section, observation, result) -> None:  # type: ignore[no-untyped-def]
        print("end", section.name, result)


config = EpisodeConfig(
    task="coffee",
    seed=int(sys.argv[1]),
    skills=sys.argv[2] if len(sys.argv) > 2 else "scripted",
    run=RunConfig(retry_learned=False).counted(),
)
instance, report = run_task(config, CloseSteps())
print(report.outcome)
