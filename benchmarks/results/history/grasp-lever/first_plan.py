"""Tool Hang broad's first plan for a seed, counted, with the calls of each stream:

python benchmarks/results/history/grasp-lever/first_plan.py SEED SECONDS
"""

from __future__ import annotations

import collections
import sys
from dataclasses import replace

from tamp.execution import RunConfig, plan_seed
from tamp.streams import solve
from worlds.tasks import TASKS, sample_task

seed = int(sys.argv[1])
instance = sample_task(TASKS["tool_hang"], seed, "broad")
run = RunConfig().counted()
scene = instance.scene(motion=run.motion)
sc = replace(run.solve, seed=plan_seed(run.solve.seed, seed, 0), max_time=float(sys.argv[2]))
result = solve(instance.stream_problem(scene), sc)
print(seed, result.status.value, result.reason)
calls, failed = collections.Counter(), collections.Counter()
for c in result.trace.calls:
    calls[c.stream] += 1
    failed[c.stream] += c.failed
for k in calls:
    print(f"  {k}: {calls[k]} calls, {failed[k]} failed")
print(instance.poses["frame"])
