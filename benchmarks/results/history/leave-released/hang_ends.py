"""Counted Tool Hang episodes, printing each hang section's end: its status and every part of
the success test (the stand's tilt, where the frame's end stands in the stand's frame, the
bar's tilt from the stand's axis, whether the bar's line passes between the socket's walls,
and the tool's contact, distance from the arm's line and fraction along it).

    python benchmarks/results/history/leave-released/hang_ends.py SKILLS SEED [SEED ...]
"""

from __future__ import annotations

import math
import sys
from typing import Any

import numpy as np

import skills.skill as skill
from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks._success import grasped, touching
from worlds.tasks.tool_hang.task import ARM_END, ARM_START

try:  # after 3595cbe only
    from worlds.tasks.tool_hang.task import bar_between_walls
except ImportError:
    bar_between_walls = None  # type: ignore[assignment]


def parts(world: PyBulletWorld) -> str:
    stand, frame, tool = (world.pose(n) for n in ("stand", "frame", "tool"))
    X_SF = stand.inverse() @ frame
    X_FT = frame.inverse() @ tool
    centre, axis = np.array(X_FT.xyz), ARM_END - ARM_START
    along = float((centre - ARM_START) @ axis / (axis @ axis))
    distance = float(np.linalg.norm(centre - ARM_START - along * axis))
    bar = X_SF.rotation()[:, 0]
    between = "?" if bar_between_walls is None else bar_between_walls(world)
    return (
        f"stand tilt {math.degrees(math.acos(min(1.0, stand.rotation()[2, 2]))):.1f}, "
        f"frame end {np.round(X_SF.xyz, 4)}, bar tilt {math.degrees(math.acos(min(1.0, bar[2]))):.1f}, "
        f"between walls {between}, tool grasped {grasped(world, 'tool')}, "
        f"touching {touching(world, 'tool', 'frame')}, distance {1000 * distance:.2f} mm, "
        f"along {along:.2f}"
    )


plain = skill.LearnedSkill.run


def run(
    self: skill.LearnedSkill, world: PyBulletWorld, section: Any, rng: Any, recorder: Any = None
) -> Any:
    result = plain(self, world, section, rng, recorder)
    if section.name == "hang":
        print(f"seed {seed}: hang {result.status.value}; {parts(world)}")
    return result


skill.LearnedSkill.run = run  # type: ignore[method-assign]
for seed in map(int, sys.argv[2:]):
    config = EpisodeConfig(
        task="tool_hang",
        seed=seed,
        skills=sys.argv[1],
        run=RunConfig(retry_learned=False).counted(),
    )
    instance, report = run_task(config)
    print(f"seed {seed}: {report.outcome.value} {report.reason}")
