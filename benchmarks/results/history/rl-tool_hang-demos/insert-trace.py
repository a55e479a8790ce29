"""Where Tool Hang's frame is against the stand during each learned insert of one episode, every
5 steps: the frame's origin in the stand's frame (cm), the angle between their z axes (degrees),
and the policy's translation and gripper commands. A record of one diagnosis, run from the
repository root as

    PYTHONPATH=. python benchmarks/results/history/rl-tool_hang-demos/insert-trace.py SEED DIR
"""

import sys

import numpy as np

from skills.episode import EpisodeConfig, run_task
from skills.observation import Observation
from skills.section import Section
from skills.skill import SectionResult, Step
from tamp.execution import RunConfig
from worlds.pose import Pose


class InsertTrace:
    def __init__(self) -> None:
        self.t = 0

    def step(self, section: Section, step: Step) -> None:
        if section.name != "insert":
            return
        o = step.observation
        if self.t % 5 == 0:
            X_GH = Pose(tuple(o["h_pos"]), tuple(o["h_quat"]))
            X_HO = X_GH.inverse() @ Pose(tuple(o["o_pos"]), tuple(o["o_quat"]))
            tilt = np.degrees(np.arccos(np.clip(X_HO.rotation()[2, 2], -1.0, 1.0)))
            print(
                self.t,
                np.round(np.array(X_HO.xyz) * 100, 1),
                round(float(tilt), 1),
                np.round(step.action[:3], 2),
                round(float(step.action[-1]), 2),
            )
        self.t += 1

    def end(self, section: Section, observation: Observation, result: SectionResult) -> None:
        if section.name == "insert":
            print(f"insert: success {result.success} after {self.t} steps")
        self.t = 0


seed, skills = int(sys.argv[1]), sys.argv[2]
run_task(EpisodeConfig("tool_hang", seed, skills=skills, run=RunConfig().counted()), InsertTrace())
