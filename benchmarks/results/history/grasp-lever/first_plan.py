"""Tool Hang broad's first plan for a seed, counted, with the calls of each stream:

python benchmarks/results/history/grasp-lever/first_plan.py SEED SECONDS
"""

from __future__ import annotations

import sys
from dataclasses import replace

from tamp.execution import RunConfig, plan_seed
from tamp.streams import solve
from tamp.viz import stream_summaries
from worlds.tasks import TASKS, sample_task

seed = int(sys.argv[1])
instance = sample_task(TASKS["tool_hang"], seed, "broad")
run = RunConfig().counted()
scene = instance.scene(motion=run.motion)
sc = replace(run.solve, seed=plan_seed(run.solve.seed, seed, 0), max_time=float(sys.argv[2]))
result = solve(instance.stream_problem(scene), sc)
print(seed, result.status.value, result.reason)
for row in stream_summaries(result.trace):
    print(f"  {row.stream}: {row.calls} calls, {row.failed} failed")
print(instance.poses["frame"])
