"""One Coffee episode with the scripted experts, printing every step of the close section:
the grasp frame's position, the lid's angle, the finger opening and the action.

    python trace-close.py SEED
"""

import sys

import numpy as np

from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig


class CloseSteps:
    def __init__(self) -> None:
        self.count = 0

    def step(self, section, step) -> None:  # type: ignore[no-untyped-def]
        if section.name != "close":
            return
        o = step.observation
        print(
            f"{self.count:3d} pos={np.round(o['eef_pos'], 3)} lid={o['h_joints'][0]:.2f} "
            f"grip={o['gripper'][0]:.3f} a={np.round(step.action, 2)}"
        )
        self.count += 1

    def end(self, section, observation, result) -> None:  # type: ignore[no-untyped-def]
        print("end", section.name, result)


config = EpisodeConfig(
    task="coffee", seed=int(sys.argv[1]), skills="scripted", run=RunConfig(retry_learned=False)
)
instance, report = run_task(config, CloseSteps())
print(report.outcome)
