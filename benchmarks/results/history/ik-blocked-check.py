"""For every BLOCKED IK call of TASK's first plans, run the loop as it was before e3da32d
(constrained then plain, every restart) from the same random state, and count whether it
found a solution.

    python ik-blocked-check.py TASK SEED,SEED,...
"""

import collections
import copy
import sys

import numpy as np

import tamp.kinematics._ik as ik
from tamp.streams import SolveConfig, solve
from worlds.tasks import TASKS, sample_task


def old_solve(self, X_WG, rng, *, seed=None, attachment=None, ignore=(), config=None):  # type: ignore[no-untyped-def]
    config = config or ik.IkConfig()
    world, plant = self.world, self.world.plant
    held = [attachment.body] if attachment is not None else []
    with world.preserved():
        current = plant.GetPositions(world.plant_context).copy()
        initial = np.array(seed if seed is not None else current[self._arm], dtype=float)
        for attempt in range(config.restarts + 1):
            guess = current.copy()
            guess[self._arm] = initial if attempt == 0 else self._restart(X_WG, attempt, rng)
            for min_distance in dict.fromkeys((config.min_distance, None)):
                with self.checker.without(held), self.checker.holding(None, ignore):
                    q = self._attempt(X_WG, current, guess, config, min_distance)
                plant.SetPositions(world.plant_context, current)
                if q is None:
                    continue
                with self.checker.holding(attachment, ignore):
                    free = not self.checker.colliding(q, attachment, config.padding)
                plant.SetPositions(world.plant_context, current)
                if free:
                    return q
    return None


new_solve = ik.Kinematics.solve
counts: collections.Counter[str] = collections.Counter()


def checked_solve(self, X_WG, rng, **kwargs):  # type: ignore[no-untyped-def]
    state = copy.deepcopy(rng.bit_generator.state)
    result = new_solve(self, X_WG, rng, **kwargs)
    counts[result.status.value] += 1
    if result.status is ik.IkStatus.BLOCKED:
        replay = np.random.default_rng()
        replay.bit_generator.state = state
        solved = old_solve(self, X_WG, replay, **kwargs) is not None
        counts["blocked but old solved" if solved else "blocked, old failed too"] += 1
    return result


ik.Kinematics.solve = checked_solve
task = sys.argv[1]
for seed in map(int, sys.argv[2].split(",")):
    instance = sample_task(TASKS[task], seed, "default")
    problem = instance.stream_problem(instance.scene(), instance.initial_state())
    result = solve(problem, SolveConfig(max_time=60))
    print(task, seed, result.status.value, dict(counts), flush=True)
