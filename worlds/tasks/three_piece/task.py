"""Three Piece: insert piece 1 into the base, then put piece 2 on piece 1 (mimicgen)."""

from __future__ import annotations

from pathlib import Path

from tamp.kinematics._streams import PreActionSpec, yaw_symmetries
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks._success import grasped
from worlds.tasks._task import TaskDefinition

INSERTED = Pose((0.0, 0.0, 0.0001))
"""Piece 1 in the base frame once inserted: standing on the table in the base's hole."""

STACKED = Pose((0.0, 0.0, 0.0681))
"""Piece 2 across the top of piece 1, in piece 1's frame."""


def piece_1_inserted(world: PyBulletWorld) -> bool:
    base, one = world.pose("base").xyz, world.pose("piece_1").xyz
    return (
        abs(one[0] - base[0]) < 0.02
        and abs(one[1] - base[1]) < 0.02
        and not grasped(world, "piece_1")
    )


def success(world: PyBulletWorld) -> bool:
    """docs/tasks.md: piece 1 within 2 cm of the base in xy and not grasped; piece 2 within 2 cm of
    piece 1 in xy, |z - (base_z + 4 * 0.02)| < 2 cm, and not grasped."""
    base, one, two = (world.pose(n).xyz for n in ("base", "piece_1", "piece_2"))

    def near(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
        return abs(a[0] - b[0]) < 0.02 and abs(a[1] - b[1]) < 0.02

    return (
        near(one, base)
        and not grasped(world, "piece_1")
        and near(two, one)
        and abs(two[2] - (base[2] + 4 * 0.02)) < 0.02
        and not grasped(world, "piece_2")
    )


DEFINITION = TaskDefinition(
    name="three_piece",
    folder=Path(__file__).parent,
    goal="(and (Inserted piece_1 base insert-policy) (Stacked piece_2 piece_1 stack-policy))",
    description="insert piece 1 into the base's hole, then stack piece 2 on it",
    learned=("insert", "place-on"),
    success=success,
    static_facts=("(Inserts piece_1 base)", "(Stacks piece_2 piece_1)"),
    pre_actions={
        "insert": PreActionSpec(
            INSERTED, height=(0.045, 0.06), yaws=yaw_symmetries(4), outcome=INSERTED
        ),
        "place-on": PreActionSpec(
            STACKED, height=(0.02, 0.04), yaws=yaw_symmetries(4), outcome=STACKED
        ),
    },
    grasp_parts={"piece_1": "top"},
    picked=("piece_1", "piece_2"),
    achievements={
        "(Inserted piece_1 base insert-policy)": piece_1_inserted,
        "(Stacked piece_2 piece_1 stack-policy)": success,
    },
    pre_streams={"sample-pre-insert": "insert", "sample-pre-stack": "place-on"},
    outcome_streams={"predict-insertion": "insert", "predict-stacking": "place-on"},
)
