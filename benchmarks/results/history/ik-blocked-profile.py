import sys, time, collections
import tamp.kinematics._ik as ik
from tamp.streams import solve, SolveConfig
from worlds.tasks import TASKS, sample_task
stats = collections.defaultdict(lambda: [0, 0, 0.0])
orig = ik.Kinematics._attempt
def attempt(self, X_WG, current, guess, config, min_distance):
    t = time.perf_counter(); q = orig(self, X_WG, current, guess, config, min_distance)
    s = stats[(min_distance is not None, q is not None)]; s[0] += 1; s[2] += time.perf_counter() - t
    return q
ik.Kinematics._attempt = attempt
orig_solve = ik.Kinematics.solve
res = collections.Counter(); rt = collections.defaultdict(float)
def solve_(self, *a, **k):
    r = orig_solve(self, *a, **k); res[(r.solved, r.attempts)] += 1; rt[r.solved] += r.seconds; return r
ik.Kinematics.solve = solve_
task = sys.argv[1]
for seed in map(int, sys.argv[2].split(',')):
    inst = sample_task(TASKS[task], seed, "default")
    t = time.perf_counter()
    r = solve(inst.stream_problem(inst.scene(), inst.initial_state()), SolveConfig(max_time=120))
    print(seed, r.status.value, round(time.perf_counter() - t, 2))
for k, v in sorted(stats.items()): print('min_distance' if k[0] else 'plain', 'ok' if k[1] else 'fail', v[0], round(v[2], 2), 's', round(v[2]/max(v[0],1)*1000,1), 'ms each')
print(sorted(res.items())); print(dict(rt))
