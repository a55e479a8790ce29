"""For every BLOCKED IK call, run the old loop (min-distance first, all restarts) on a copy."""
import sys, copy, time, collections
import numpy as np
import tamp.kinematics._ik as ik
from tamp.streams import solve, SolveConfig
from worlds.tasks import TASKS, sample_task

def old_solve(self, X_WG, rng, *, seed=None, attachment=None, ignore=(), config=None):
    config = config or ik.IkConfig()
    world, plant = self.world, self.world.plant
    held = [attachment.body] if attachment is not None else []
    with world.preserved():
        current = plant.GetPositions(world.plant_context).copy()
        initial = np.array(seed if seed is not None else current[self._arm], dtype=float)
        for attempt in range(config.restarts + 1):
            guess = current.copy()
            guess[self._arm] = initial if attempt == 0 else self._restart(X_WG, attempt, rng)
            for md in dict.fromkeys((config.min_distance, None)):
                with self.checker.without(held), self.checker.holding(None, ignore):
                    q = self._attempt(X_WG, current, guess, config, md)
                plant.SetPositions(world.plant_context, current)
                if q is None: continue
                with self.checker.holding(attachment, ignore):
                    free = not self.checker.colliding(q, attachment, config.padding)
                plant.SetPositions(world.plant_context, current)
                if free: return q
    return None

new = ik.Kinematics.solve
counts = collections.Counter()
def solve_(self, X_WG, rng, **k):
    state = copy.deepcopy(rng.bit_generator.state)
    r = new(self, X_WG, rng, **k)
    counts[r.status.value] += 1
    if r.status is ik.IkStatus.BLOCKED:
        g = np.random.default_rng(); g.bit_generator.state = state
        q = old_solve(self, X_WG, g, **k)
        counts['blocked but old solved' if q is not None else 'blocked, old failed too'] += 1
    return r
ik.Kinematics.solve = solve_
task = sys.argv[1]
for seed in map(int, sys.argv[2].split(',')):
    inst = sample_task(TASKS[task], seed, "default")
    r = solve(inst.stream_problem(inst.scene(), inst.initial_state()), SolveConfig(max_time=60))
    print(task, seed, r.status.value, dict(counts), flush=True)
