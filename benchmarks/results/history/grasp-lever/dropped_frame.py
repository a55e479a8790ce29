"""Tool Hang seed 1001 under the scripted experts, run until the frame has fallen (3 plans),
then one replan from the state it fell into, with the planner's trace summarised.

    python benchmarks/results/history/grasp-lever/dropped_frame.py 1001 3 60   # at 77f621c

Arguments: the seed, the plans to run first, the replan's seconds.
"""

from __future__ import annotations

import sys
from dataclasses import replace

import numpy as np

from skills.episode import EpisodeConfig, load_registry
from tamp.execution import RunConfig, plan_seed, run_episode
from tamp.streams import solve
from tamp.viz import stream_summaries
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks import TASKS, sample_task


def main() -> None:
    seed, plans, seconds = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3])
    config = EpisodeConfig(task="tool_hang", seed=seed, skills="scripted")
    config = replace(config, run=RunConfig(max_plans=plans))
    instance = sample_task(TASKS["tool_hang"], seed, "default")
    with PyBulletWorld(instance.spec) as world:
        for name, pose in instance.poses.items():
            world.set_pose(name, pose)
        handler = load_registry(config).handler(instance, np.random.default_rng(seed), None)
        report = run_episode(world, instance, handler, config.run)
        print(report.outcome.value, [str(f) for f in report.failures])
        state = instance.observe(world)
    for name, pose in state.poses.items():
        print(
            f"{name}: xyz {np.round(pose.xyz, 3)}, rpy (deg) {np.round(np.degrees(pose.rpy()), 1)}"
        )
    print("held:", state.held)
    solve_config = replace(RunConfig().solve, seed=plan_seed(0, seed, plans), max_time=seconds)
    result = solve(instance.stream_problem(instance.scene(), state), solve_config)
    print(f"replan: {result.status.value} ({result.reason})")
    for row in stream_summaries(result.trace):
        print(f"  {row.stream}: {row.calls} calls, {row.failed} failed")


if __name__ == "__main__":
    main()
