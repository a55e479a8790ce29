"""Trace each handoff of one episode (`tamp run`'s loop, counted, retrying failed learned
actions): the objects' positions and the tested facts after it, then the plans and steps.

    PYTHONPATH=. python benchmarks/results/history/detours/trace_handoffs.py TASK VARIANT SEED SKILLS
"""

import sys
from pathlib import Path

import numpy as np

from learning.bc.policy import load_skills
from tamp.execution import Handoff, RunConfig, run_episode
from tamp.streams import PlanAction
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks import TASKS, sample_task

task, variant, seed, skills = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
definition = TASKS[task]
registry = load_skills(Path(skills), task, None)
instance = sample_task(definition, seed, variant)
with PyBulletWorld(instance.spec) as world:
    for name, pose in instance.poses.items():
        world.set_pose(name, pose)
    inner = registry.handler(instance, np.random.default_rng(seed))

    def handle(world: PyBulletWorld, action: PlanAction, *, last: bool = True) -> Handoff:
        handoff = inner(world, action, last=last)
        where = {
            b.name: np.round(world.pose(b.name).xyz, 3).tolist() for b in instance.spec.objects
        }
        facts = {fact: test(world) for fact, test in definition.achievements.items()}
        print(action.name, handoff.success, handoff.steps, handoff.reason, where, facts, flush=True)
        return handoff

    report = run_episode(world, instance, handle, RunConfig().counted())
    print(report.outcome, report.reason)
    for failure in report.failures:
        print("failure", failure)
    print("plans", report.plans)
    for step in report.steps:
        print("step", step.action, step.args[:3], step.status, step.reason)
