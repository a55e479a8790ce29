"""The Panda's motion problems in a Drake world: its joint space with physical weights, and
validity from the collision checker (with a held object attached).

The weights bound how far any point of the arm, hand or held object moves per radian of each
joint: the distance from the joint's axis to the furthest point beyond it, bounded along the
kinematic chain (joint origin to joint origin, then to the grasp frame, plus the hand's or the
held object's extent). `tamp.motion` turns them into a checking resolution in metres.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Sequence
from contextlib import contextmanager

import numpy as np

from tamp.kinematics._collisions import Attachment, CollisionChecker
from tamp.kinematics._ik import Kinematics
from tamp.motion import JointSpace, MotionProblem
from tamp.motion._space import Array
from worlds.mass import bounding_radius
from worlds.robot import HAND_LINK, X_HandGrasp

HAND_EXTENT = 0.12
"""Metres: the hand and fingers reach this far from the grasp frame (the hand is 0.2 wide)."""


def arm_weights(
    checker: CollisionChecker, attachment: Attachment | None = None
) -> tuple[float, ...]:
    world = checker.world
    with world.preserved():
        origins = [
            j.frame_on_child().CalcPoseInWorld(world.plant_context).translation()
            for j in world.arm_joints
        ]
        X_WG = world.link_pose(HAND_LINK) @ X_HandGrasp
    origins.append(np.array(X_WG.xyz))
    extent = HAND_EXTENT
    if attachment is not None:
        body = world.spec.body(attachment.body)
        held = float(np.linalg.norm(attachment.X_GO.xyz)) + bounding_radius(body.base.parts)
        extent = max(extent, held)
    links = [float(np.linalg.norm(b - a)) for a, b in itertools.pairwise(origins)]
    # From joint i's origin, the chain beyond it is at most this long.
    return tuple(sum(links[i:]) + extent for i in range(len(world.arm_joints)))


@contextmanager
def arm_motion_problem(
    kinematics: Kinematics,
    *,
    attachment: Attachment | None = None,
    ignore: Sequence[str] = (),
    padding: float = 0.0,
) -> Iterator[MotionProblem]:
    """While in the block, the arm's motion problem in the world as it stands
    (objects where they are), holding `attachment`, with `ignore`d bodies not counting against
    the gripper. The world's positions and filters are restored afterwards."""
    checker = kinematics.checker
    space = JointSpace(
        tuple(float(v) for v in kinematics.lower),
        tuple(float(v) for v in kinematics.upper),
        arm_weights(checker, attachment),
    )

    def validity(q: Array) -> bool:
        return not checker.colliding(q, attachment, padding)

    with checker.world.preserved(), checker.holding(attachment, ignore):
        yield MotionProblem(space, validity)
