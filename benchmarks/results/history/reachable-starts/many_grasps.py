"""How many of N grasps of one object reach it, where the first draw of TASK VARIANT SEED starts
it (`sample_task` before its reach check).

    PYTHONPATH=. python benchmarks/results/history/reachable-starts/many_grasps.py TASK VARIANT SEED OBJECT N
"""

import itertools
import sys

import numpy as np

from tamp.kinematics._streams import RobotStreams
from worlds.tasks import TASKS
from worlds.tasks._task import TaskInstance, _draw_poses

task, variant, seed, name, n = (
    sys.argv[1],
    sys.argv[2],
    int(sys.argv[3]),
    sys.argv[4],
    int(sys.argv[5]),
)
definition = TASKS[task]
spec = definition.world(variant)
poses = _draw_poses(spec, np.random.default_rng(seed), 200)
instance = TaskInstance(definition, spec, seed, poses, variant)
robot = RobotStreams(instance.scene())
rng = np.random.default_rng(5)
grasps = itertools.islice(robot.sample_grasp(name, rng), n)
ok = [k for k, (g,) in enumerate(grasps) if robot.inverse_kinematics(name, poses[name], g, rng)]
where = {k: np.round(p.xyz, 3).tolist() for k, p in poses.items()}
print(seed, name, "reachable grasps", len(ok), "of", n, "first", ok[:5], where)
