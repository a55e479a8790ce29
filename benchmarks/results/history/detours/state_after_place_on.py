"""Stop an episode at its first failed learned action, then ask the streams about an object:
how it lies, how many of 30 grasps have a pick, and what a solve finds from there, with the
steps after the first learned action left to the replan and with every step computed.

    PYTHONPATH=. python benchmarks/results/history/detours/state_after_place_on.py TASK VARIANT SEED SKILLS
"""

import contextlib
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

from learning.bc.policy import load_skills
from tamp.execution import Handoff, RunConfig, run_episode
from tamp.kinematics._streams import RobotStreams
from tamp.streams import PlanAction, solve
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks import TASKS, sample_task

OBJECT = "piece_2"
task, variant, seed, skills = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
definition = TASKS[task]
registry = load_skills(Path(skills), task, None)
instance = sample_task(definition, seed, variant)


class Stop(Exception):
    """The first learned action failed."""


with PyBulletWorld(instance.spec) as world:
    for name, pose in instance.poses.items():
        world.set_pose(name, pose)
    inner = registry.handler(instance, np.random.default_rng(seed))

    def handle(world: PyBulletWorld, action: PlanAction, *, last: bool = True) -> Handoff:
        handoff = inner(world, action, last=last)
        if not handoff.success:
            raise Stop
        return handoff

    with contextlib.suppress(Stop):
        run_episode(world, instance, handle, RunConfig().counted())
    state = instance.observe(world)
    print("held", state.held)
    X = state.poses[OBJECT]
    R = X.rotation()
    tilt = np.degrees(np.arccos(np.clip(R[2, 2], -1, 1))).round(1)
    print(
        OBJECT,
        np.round(X.xyz, 3),
        "tilt deg",
        tilt,
        "x-axis z",
        R[2, 0].round(2),
        "y-axis z",
        R[2, 1].round(2),
    )
    scene = instance.scene()
    robot = RobotStreams(scene)
    rng = np.random.default_rng(0)
    grasps = zip(range(30), robot.sample_grasp(OBJECT, rng), strict=False)
    ok = sum(robot.inverse_kinematics(OBJECT, X, g, rng) is not None for _, (g,) in grasps)
    print("grasps with IK", ok, "of 30")
    for deferred in (None, frozenset()):
        config = RunConfig().counted().solve
        if deferred is not None:
            config = replace(config, deferred_streams=deferred)
        result = solve(instance.stream_problem(scene, state), replace(config, seed=1))
        plan = [(a.name, a.args[:2]) for a in result.plan] if result.solved else ""
        print("deferred" if deferred is None else "full", result.status, result.reason, plan)
