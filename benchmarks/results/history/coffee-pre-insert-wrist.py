"""The wrist's last joint at the pre-insert of each Coffee episode's first plan, seeds 0-19.

    python coffee-pre-insert-wrist.py [--shared]

--shared plans every episode with sampler seed 0 (the loop before 9a9349c); otherwise each
episode's first plan gets `plan_seed(0, episode, 0)`, as `run_episode` gives it now.
"""

import sys

from tamp.execution._loop import plan_seed
from tamp.streams import SolveConfig, solve
from worlds.tasks import TASKS, sample_task

out = []
for seed in range(20):
    instance = sample_task(TASKS["coffee"], seed, "default")
    sampler_seed = 0 if "--shared" in sys.argv else plan_seed(0, seed, 0)
    problem = instance.stream_problem(instance.scene(), instance.initial_state())
    result = solve(problem, SolveConfig(max_time=60, seed=sampler_seed))
    insert = next(a for a in result.plan if a.name == "insert")
    out.append(f"{seed}:{insert.values[2][6]:+.2f}")
print(" ".join(out))
