"""The first plan of one task instance, with the planner's phase times (one line):

    python benchmarks/results/history/instantiation_first_plan.py TASK SEED TAG

Run once per seed with the old code on PYTHONPATH (tag "old") and once with the new ("new"),
seeds 0-9 of coffee_preparation and tool_hang, to give instantiation-side-by-side.log (code
f575501 against 40f3ca4), which docs/decisions.md's optimistic-instantiation section cites.
"""

import sys
import time

from tamp.streams import SolveConfig, solve
from worlds.tasks import TASKS, sample_task

task, seed, tag = sys.argv[1], int(sys.argv[2]), sys.argv[3]
inst = sample_task(TASKS[task], seed)
t = time.perf_counter()
r = solve(inst.stream_problem(inst.scene()), SolveConfig(max_time=60, seed=seed))
print(
    tag,
    task,
    seed,
    r.status.name,
    round(time.perf_counter() - t, 2),
    len(r.trace.iterations),
    {
        k: round(v, 2)
        for k, v in r.trace.seconds.items()
        if k in ("instantiate", "search", "sample")
    },
    len(r.plan),
    flush=True,
)
