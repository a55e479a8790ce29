"""Time every IK attempt of TASK's first plans by kind (plain or distance-constrained) and
outcome, and every IK call by outcome and attempts.

    python ik-blocked-profile.py TASK SEED,SEED,...
"""

import collections
import sys
import time

import tamp.kinematics._ik as ik
from tamp.streams import SolveConfig, solve
from worlds.tasks import TASKS, sample_task

attempts: dict[tuple[bool, bool], list[float]] = collections.defaultdict(lambda: [0, 0.0])
calls: collections.Counter[tuple[bool, int]] = collections.Counter()
call_seconds: dict[bool, float] = collections.defaultdict(float)
original_attempt, original_solve = ik.Kinematics._attempt, ik.Kinematics.solve


def timed_attempt(self, X_WG, current, guess, config, min_distance):  # type: ignore[no-untyped-def]
    start = time.perf_counter()
    q = original_attempt(self, X_WG, current, guess, config, min_distance)
    row = attempts[(min_distance is not None, q is not None)]
    row[0] += 1
    row[1] += time.perf_counter() - start
    return q


def counted_solve(self, *args, **kwargs):  # type: ignore[no-untyped-def]
    result = original_solve(self, *args, **kwargs)
    calls[(result.solved, result.attempts)] += 1
    call_seconds[result.solved] += result.seconds
    return result


ik.Kinematics._attempt = timed_attempt
ik.Kinematics.solve = counted_solve
task = sys.argv[1]
for seed in map(int, sys.argv[2].split(",")):
    instance = sample_task(TASKS[task], seed, "default")
    start = time.perf_counter()
    problem = instance.stream_problem(instance.scene(), instance.initial_state())
    result = solve(problem, SolveConfig(max_time=120))
    print(seed, result.status.value, round(time.perf_counter() - start, 2))
for (constrained, ok), (count, seconds) in sorted(attempts.items()):
    kind = "min_distance" if constrained else "plain"
    each = round(seconds / max(count, 1) * 1000, 1)
    print(kind, "ok" if ok else "fail", count, round(seconds, 2), "s", each, "ms each")
print(sorted(calls.items()))
print(dict(call_seconds))
