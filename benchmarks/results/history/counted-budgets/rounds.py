"""How many binding attempts does a timed round of adaptive sampling make? First plans only.

    PYTHONPATH=. python benchmarks/results/history/counted-budgets/rounds.py \
        coffee,tool_hang,three_piece,coffee_preparation 3          # rounds.log
"""

from __future__ import annotations

import sys
import time

import tamp.streams._algorithms as algorithms
from tamp.streams import SolveConfig, solve
from worlds.tasks import TASKS, sample_task

ends: list[int] = []
round_on = algorithms._round_on


def spy(config: SolveConfig, processed: int, until: float) -> bool:
    """`_round_on`, noting how many attempts each round made when it ends."""
    going = round_on(config, processed, until)
    if not going:
        ends.append(processed)
    return going


algorithms._round_on = spy
for task in sys.argv[1].split(","):
    for seed in range(int(sys.argv[2])):
        ends.clear()
        instance = sample_task(TASKS[task], seed, "default")
        start = time.perf_counter()
        result = solve(
            instance.stream_problem(instance.scene()), SolveConfig(max_time=120, seed=seed)
        )
        seconds = time.perf_counter() - start
        print(task, seed, result.status.value, f"{seconds:.1f}s", "rounds ended after", ends)
