"""First plans of TASKS' seeds 0..N-1 with per-episode sampler seeds, as JSON {task-seed: [status, seconds]}.

python first-plans-side-by-side.py tool_hang,coffee_preparation 6
"""

import json
import sys
import time

from tamp.execution._loop import plan_seed
from tamp.streams import SolveConfig, solve
from worlds.tasks import TASKS, sample_task

out = {}
for task in sys.argv[1].split(","):
    for seed in range(int(sys.argv[2])):
        instance = sample_task(TASKS[task], seed, "default")
        problem = instance.stream_problem(instance.scene(), instance.initial_state())
        start = time.perf_counter()
        result = solve(problem, SolveConfig(max_time=60, seed=plan_seed(0, seed, 0)))
        out[f"{task}-{seed}"] = (result.status.value, round(time.perf_counter() - start, 3))
print(json.dumps(out))
