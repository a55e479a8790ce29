"""How near Coffee's evaluation episodes come to the close expert's choice of way round.

    python coffee-close-flip-margin.py FIRST END

For each seed in [FIRST, END) (benchmarks/bc.py evaluates on 1000..1049): the first plan, as
`run_episode` makes it (`plan_seed(0, seed, 0)`); the hand at its pre-insert configuration;
its angle (degrees) to the close's contact orientation (`FINGERS_DOWN` in the machine frame)
and to the same turned a half turn about the hand's axis. The expert takes the nearer; the two
are equally near at 90 / 90. Also printed: the wrist's last joint (rad).
"""

import math
import sys

from tamp.execution import plan_seed
from tamp.streams import SolveConfig, solve
from worlds.pose import Pose
from worlds.robot import HAND_LINK, X_HandGrasp
from worlds.tasks import TASKS, sample_task
from worlds.tasks.coffee.task import FINGERS_DOWN

HALF_TURN = Pose.from_rpy(rpy=(0.0, 0.0, math.pi))

for seed in range(int(sys.argv[1]), int(sys.argv[2])):
    instance = sample_task(TASKS["coffee"], seed, "default")
    scene = instance.scene()
    problem = instance.stream_problem(scene, instance.initial_state())
    result = solve(problem, SolveConfig(max_time=60, seed=plan_seed(0, seed, 0)))
    insert = next(a for a in result.plan if a.name == "insert")
    scene.world.set_arm(insert.values[2])
    X_WG = scene.world.link_pose(HAND_LINK) @ X_HandGrasp
    X_WC = scene.world.pose("machine") @ FINGERS_DOWN
    as_named = math.degrees(X_WG.angle_to(X_WC))
    turned = math.degrees(X_WG.angle_to(X_WC @ HALF_TURN))
    print(f"{seed} {as_named:5.1f} {turned:5.1f} {insert.values[2][6]:+.2f}", flush=True)
