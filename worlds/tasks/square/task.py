"""Square: put the square nut on the peg (robosuite NutAssembly, square nut only)."""

from __future__ import annotations

import math
from pathlib import Path

from tamp.kinematics._streams import PreActionSpec
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks._task import TaskDefinition

PEG_TOP = Pose((0.0, 0.0, 0.1))
"""The top of the peg in the peg's frame (its centre, 0.1 below the top)."""

INSERTED = Pose((0.0, 0.0, -0.0899), (0.0, 0.0, 0.0, 1.0))
"""The nut on the table around the peg, handle towards the robot (yawed by pi)."""


def success(world: PyBulletWorld) -> bool:
    """docs/tasks.md: the nut's centre within 3 cm of the peg in x and in y, and below table + 0.05."""
    nut, peg = world.pose("nut").xyz, world.pose("peg").xyz
    return abs(nut[0] - peg[0]) < 0.03 and abs(nut[1] - peg[1]) < 0.03 and nut[2] < 0.05


DEFINITION = TaskDefinition(
    name="square",
    folder=Path(__file__).parent,
    goal="(Inserted nut peg insert-policy)",
    description="pick the square nut by its handle and insert it onto the peg",
    learned=("insert",),
    success=success,
    static_facts=("(Peg peg)",),
    # The handle towards the robot (the nut's +x axis points away from the peg's -x side).
    pre_actions={
        "insert": PreActionSpec(PEG_TOP, height=(0.02, 0.04), yaws=(math.pi,), outcome=INSERTED)
    },
    grasp_parts={"nut": "handle"},
    picked=("nut",),
    achievements={"(Inserted nut peg insert-policy)": success},
    pre_streams={"sample-pre-insert": "insert"},
    outcome_streams={"predict-insertion": "insert"},
)
