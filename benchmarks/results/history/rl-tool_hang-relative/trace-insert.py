"""Print a Tool Hang rollout's learned sections step by step: the frame in G (o_pos), the stand
in G (h_pos) and the command. Run from the repository root:

    python benchmarks/results/history/rl-tool_hang-relative/trace-insert.py SKILLS SEED
"""

import sys

import numpy as np

from skills.episode import EpisodeConfig, run_task


class Tracer:
    def __init__(self) -> None:
        self.t = 0

    def step(self, section, step) -> None:  # type: ignore[no-untyped-def]
        o = step.observation
        print(
            f"{section.name} {self.t:3d} o_pos={np.round(o['o_pos'], 3)} "
            f"h_pos={np.round(o['h_pos'], 3)} action={np.round(step.action, 2)}"
        )
        self.t += 1

    def end(self, section, observation, result) -> None:  # type: ignore[no-untyped-def]
        print("end of", section.name, "success" if result.success else "failure")
        self.t = 0


_, report = run_task(
    EpisodeConfig(task="tool_hang", seed=int(sys.argv[2]), skills=sys.argv[1]), Tracer()
)
print(report.outcome)
