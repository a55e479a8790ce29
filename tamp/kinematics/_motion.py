"""The Panda's motion problems in a Drake world: its joint space with physical weights, and
validity from the collision checker (with a held object attached).

The weights bound how far any point of the arm, hand or held object moves per radian of each
joint: the distance from the joint's axis to the furthest point beyond it, bounded along the
kinematic chain (joint origin to joint origin, then to the grasp frame, plus the hand's or the
held object's extent). `tamp.motion` turns them into a checking resolution in metres.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from tamp.kinematics._collisions import Attachment, CollisionChecker
from tamp.kinematics._ik import Kinematics
from tamp.kinematics._spheres import SphereChecker
from tamp.motion import Array, JointSpace, MotionProblem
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


@dataclass(frozen=True)
class Clearance:
    """A margin kept from everything, except where the held object is near one of `waived`
    points: where it was picked up and where it is going, close to other things by design (a
    piece 2 cm above the hole it goes into). The arm and the hand keep it too: with the held
    object's pairs alone, Tool Hang's hand brushed the frame on the way to hanging the tool
    (docs/experiments.md, grown-copies)."""

    distance: float
    waived: tuple[tuple[float, float, float], ...] = ()
    radius: float = 0.04
    """Metres from a waived point within which the margin does not apply."""


def end_clearance(
    checker: CollisionChecker, attachment: Attachment, q1: Array, q2: Array, distance: float
) -> Clearance:
    """`distance` kept along a holding motion from `q1` to `q2`, waived near its two ends
    (the world's arm is left at `q2`)."""
    ends = tuple(tuple((checker.grasp_pose(q) @ attachment.X_GO).xyz) for q in (q1, q2))
    return Clearance(distance, ends)  # type: ignore[arg-type]


@contextmanager
def arm_motion_problem(
    kinematics: Kinematics,
    *,
    attachment: Attachment | None = None,
    ignore: Sequence[str] = (),
    padding: float = 0.0,
    clearance: Clearance | None = None,
) -> Iterator[MotionProblem]:
    """While in the block, the arm's motion problem in the world as it stands
    (objects where they are), holding `attachment`, with `ignore`d bodies not counting against
    the gripper, everything kept `padding` apart (and `clearance` where it applies). The
    world's positions and filters are restored afterwards."""
    checker = kinematics.checker
    space = JointSpace(
        tuple(float(v) for v in kinematics.lower),
        tuple(float(v) for v in kinematics.upper),
        arm_weights(checker, attachment),
    )
    waived = np.array(clearance.waived if clearance is not None else ()).reshape(-1, 3)

    def margin(p_WO: Array | None) -> float:
        if clearance is None or clearance.distance <= padding:
            return padding
        near = len(waived) and p_WO is not None
        if near and np.min(np.linalg.norm(waived - p_WO, axis=1)) < clearance.radius:
            return padding
        return clearance.distance

    def validity(q: Array) -> bool:
        return not checker.touching(margin(checker.place(q, attachment)))

    def self_free(q: Array) -> bool:
        with checker.without_self():
            return validity(q)

    screen = None if ignore else _screen(kinematics, attachment, padding, clearance, validity)
    with checker.world.preserved(), checker.holding(attachment, ignore):
        yield MotionProblem(space, validity, self_free, screen)


def _screen(
    kinematics: Kinematics,
    attachment: Attachment | None,
    padding: float,
    clearance: Clearance | None,
    validity: Callable[[Array], bool],
) -> Callable[[Array], NDArray[np.bool_]]:
    """Validity of many configurations at once: the sphere check of the world as it stands
    (built on the first call), each configuration kept `padding` from the scene (`clearance`
    away from its waived points, judged by the held object's frame), and `validity` for those
    the spheres cannot tell: where they are sure they agree with it."""
    built: list[SphereChecker] = []
    waived = np.array(clearance.waived if clearance is not None else ()).reshape(-1, 3)

    def screen(q: Array) -> NDArray[np.bool_]:
        if not built:
            with kinematics.world.preserved():
                built.append(SphereChecker(kinematics.spheres, kinematics.checker, attachment))
        checker = built[0]
        q = np.atleast_2d(q)
        margin = np.full(len(q), padding)
        if clearance is not None and clearance.distance > padding:
            margin[:] = clearance.distance
            if len(waived):
                gaps = checker.held_positions(q)[:, None] - waived[None]
                margin[np.min(np.linalg.norm(gaps, axis=2), axis=1) < clearance.radius] = padding
        free, hit = checker.classify(q, margin)
        for row in np.flatnonzero(~free & ~hit):
            free[row] = validity(q[row])
        return free

    return screen
