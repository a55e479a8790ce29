"""Which seeds' first draw `sample_task` rejects because an object the plan must pick has no
reachable grasp where it starts (`TaskDefinition.picked`), and what the check costs.

    PYTHONPATH=. python benchmarks/results/history/reachable-starts/scan.py TASK VARIANT FIRST COUNT \
        [OBJECTS]

OBJECTS (comma-separated) overrides the task's `picked`. One JSON line per seed: the objects out
of reach in the first draw, for each object the grasps drawn up to its first reachable one (of
`REACH_GRASPS`, with `sample_task`'s generator; null if none), and the check's seconds.
"""

import dataclasses
import itertools
import json
import sys
import time

import numpy as np

from tamp.kinematics._streams import RobotStreams
from worlds.tasks import TASKS
from worlds.tasks._task import REACH_GRASPS, TaskInstance, _draw_poses, _unreachable

task, variant, first, count = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
definition = TASKS[task]
if len(sys.argv) > 5:
    definition = dataclasses.replace(definition, picked=tuple(sys.argv[5].split(",")))
spec = definition.world(variant)
for seed in range(first, first + count):
    poses = _draw_poses(spec, np.random.default_rng(seed), 200)
    instance = TaskInstance(definition, spec, seed, poses, variant)
    start = time.perf_counter()
    out = _unreachable(
        instance, definition.picked, np.random.default_rng(np.random.SeedSequence((seed, 0)))
    )
    seconds = time.perf_counter() - start
    # The same draws again, counted: the grasps up to the first reachable one.
    check = np.random.default_rng(np.random.SeedSequence((seed, 0)))
    robot = RobotStreams(instance.scene())
    tries: dict[str, int | None] = {}
    for name in definition.picked:
        tries[name] = None
        grasps = itertools.islice(robot.sample_grasp(name, check), REACH_GRASPS)
        for k, (grasp,) in enumerate(grasps, 1):
            if robot.inverse_kinematics(name, poses[name], grasp, check) is not None:
                tries[name] = k
                break
    row = {"task": task, "variant": variant, "seed": seed, "unreachable": out, "grasps": tries}
    print(json.dumps(row | {"seconds": round(seconds, 2)}), flush=True)
