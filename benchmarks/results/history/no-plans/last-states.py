"""How episodes that end with no plan left the objects: for each seed, replay the episode
(each plan given 10 s, not 120, which ends the same way sooner: the earlier plans took under
1 s), and print the state its last plan started from with each object's tilt, the angle between
its z axis now and at the episode's start.

    PYTHONPATH=. python benchmarks/results/history/no-plans/last-states.py TASK SEED ...
"""

from __future__ import annotations

import math
import sys

import numpy as np
from replay import last_plan_state

if __name__ == "__main__":
    for seed in (int(s) for s in sys.argv[2:]):
        instance, report, state = last_plan_state(sys.argv[1], seed, plan_seconds=10.0)
        print(f"seed {seed}: {report.outcome.value} ({report.reason})")
        print("  failures:", [str(failure) for failure in report.failures])
        print("  held:", state.held and state.held[0], " achieved:", state.achieved)
        for name, X_WO in state.poses.items():
            z_start = instance.poses[name].rotation()[:, 2]
            z_now = X_WO.rotation()[:, 2]
            tilt = math.degrees(math.acos(float(np.clip(z_start @ z_now, -1.0, 1.0))))
            xyz = ", ".join(f"{v:.3f}" for v in X_WO.xyz)
            print(f"  {name}: at ({xyz}), tilted {tilt:.0f} degrees from its start")
