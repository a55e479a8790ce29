"""Counted Coffee episodes, printing the end of each section: its status and steps, the lid's
hinge angle and where the pod stands against the success test (off the holder's axis, its
bottom above the holder's floor, the gap under the lid).

    python benchmarks/results/history/coffee-close/section_ends.py SKILLS SEED [SEED ...]
"""

from __future__ import annotations

import math
import sys
from typing import Any

import skills.skill as skill
from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks.coffee.task import (
    HOLDER,
    HOLDER_BOTTOM,
    HOLDER_HALF,
    LID_BOTTOM,
    POD_HEIGHT,
    POD_RADIUS,
)

plain = skill.LearnedSkill.run


def run(
    self: skill.LearnedSkill, world: PyBulletWorld, section: Any, rng: Any, recorder: Any = None
) -> Any:
    result = plain(self, world, section, rng, recorder)
    x, y, z = (world.pose("machine").inverse() @ world.pose("pod")).xyz
    off = math.hypot(x - HOLDER.xyz[0], y - HOLDER.xyz[1])
    print(
        f"seed {seed} {section.name}: {result.status.value} after {result.steps} steps; lid "
        f"{math.degrees(world.joint('machine', 'lid_joint')):.1f} degrees (closed below 15), pod "
        f"{1000 * off:.1f} mm off the axis (< {1000 * (HOLDER_HALF - POD_RADIUS):.1f}), bottom "
        f"{1000 * (z - HOLDER_BOTTOM):.1f} mm above the floor, {1000 * (LID_BOTTOM - z - POD_HEIGHT):.1f} "
        "mm under the lid"
    )
    return result


skill.LearnedSkill.run = run  # type: ignore[method-assign]
for seed in map(int, sys.argv[2:]):
    config = EpisodeConfig(
        task="coffee", seed=seed, skills=sys.argv[1], run=RunConfig(retry_learned=False).counted()
    )
    run_task(config)
