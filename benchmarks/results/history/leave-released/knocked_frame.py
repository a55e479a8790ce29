"""One counted Tool Hang episode, printing where the frame stands in the stand's frame after
every classical action, and for each free move after the first: how near the planned path
passes the frame in Drake, and the first physics step at which PyBullet has the robot touch it.

    python benchmarks/results/history/leave-released/knocked_frame.py SEED [SKILLS]

SKILLS: scripted (default) or a policy folder.
"""

from __future__ import annotations

import itertools
import sys
from typing import Any

import numpy as np
import pybullet as p

import tamp.execution._actions as actions
from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig
from worlds.drake_world import DrakeWorld
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks.tool_hang.task import frame_inserted

moves: list[dict[str, Any]] = []


def logged(name: str, plain: Any) -> Any:
    def run(world: PyBulletWorld, values: tuple[Any, ...], config: Any, tracking: list) -> str:
        step = world.step
        if name == "move":
            moves.append(_move_log(world, values))
        try:
            reason = plain(world, values, config, tracking)
        finally:
            world.step = step  # type: ignore[method-assign]  # the watch ends with the move
        X_SF = world.pose("stand").inverse() @ world.pose("frame")
        print(
            f"after {name}: frame at {np.round(X_SF.xyz, 3)} in the stand, "
            f"inserted {frame_inserted(world)} {reason}"
        )
        if name == "move" and "touch" in moves[-1]:
            print(f"  the robot touched the frame: {moves[-1]['touch']}")
        return reason

    return run


def _move_log(world: PyBulletWorld, values: tuple[Any, ...]) -> dict[str, Any]:
    """Wraps the world's step for this move to catch the first touch of the frame (`logged`
    unwraps it when the move ends)."""
    log: dict[str, Any] = {"path": values[1].path, "width": world.gripper_width()}
    log["poses"] = {b.name: world.pose(b.name) for b in world.spec.objects}
    step = world.step
    names = {index: link for link, index in world.robot_links.items()}
    count = [0]

    def watched(steps: int = 1) -> None:
        step(steps)
        count[0] += 1
        contacts = p.getContactPoints(
            world.robot, world.bodies["frame"], physicsClientId=world.client
        )
        if contacts and "touch" not in log:
            links = sorted({names.get(c[3], str(c[3])) for c in contacts})
            log["touch"] = f"step {count[0]}, {', '.join(links)}"

    world.step = watched  # type: ignore[method-assign]
    return log


for key, plain in list(actions._RUNNERS.items()):
    actions._RUNNERS[key] = logged(key, plain)

seed, skills = int(sys.argv[1]), sys.argv[2] if len(sys.argv) > 2 else "scripted"
config = EpisodeConfig(
    task="tool_hang", seed=seed, skills=skills, run=RunConfig(retry_learned=False).counted()
)
instance, report = run_task(config)
print(report.outcome.value, report.reason)
drake = DrakeWorld(instance.spec)
for k, log in enumerate(moves[1:], start=1):
    for name, pose in log["poses"].items():
        drake.set_pose(name, pose)
    drake.set_gripper(0.08)  # as the move planner has the fingers: wide open
    path = [np.array(q) for q in log["path"]]
    nearest = min(
        drake.robot_distances(0.05).get("frame", 0.05)
        for a, b in itertools.pairwise(path)
        for t in np.linspace(0.0, 1.0, 100)
        if drake.set_arm(a + t * (b - a)) is None
    )
    print(
        f"move {k}: started with the fingers {log['width']:.3f} m apart; the planned path "
        f"passes {1000 * nearest:.1f} mm from the frame (Drake, fingers open)"
    )
