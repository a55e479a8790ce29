"""Arm motions in a Drake world: through no wall, with the held object checked."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tamp.kinematics import Attachment, CollisionChecker, Kinematics
from tamp.kinematics._motion import arm_motion_problem, arm_weights
from tamp.motion import MotionConfig, MotionStatus, plan_motion
from worlds.drake_world import DrakeWorld
from worlds.pose import Pose
from worlds.robot import HAND_LINK, X_HandGrasp
from worlds.spec import parse_world

SPEC = parse_world("""
name: wall
robot: {base: {xyz: [-0.5, 0, 0]}}
fixtures:
  wall:
    pose: {xyz: [0.2, 0.0, 0.2]}
    parts: [{box: [0.3, 0.01, 0.2]}]
objects:
  rod:
    mass: 0.1
    region: {x: [0.3, 0.4], y: [0.3, 0.4]}
    parts: [{box: [0.01, 0.01, 0.06]}]
""")
"""A 2 cm thick wall, 40 cm high, between two reachable spots; a rod for the hand to hold."""

DOWN = (math.pi, 0.0, 0.0)
"""The grasp frame's z pointing down: a top-down gripper."""


@pytest.fixture(scope="module")
def kinematics() -> Kinematics:
    world = DrakeWorld(SPEC)
    world.set_pose("rod", Pose((0.35, 0.35, 0.06)))
    return Kinematics(CollisionChecker(world))


def solve(kinematics: Kinematics, xyz: tuple[float, float, float]) -> tuple[float, ...]:
    result = kinematics.solve(Pose.from_rpy(xyz, DOWN), np.random.default_rng(0))
    assert result.solved
    return result.q


def colliding_densely(
    kinematics: Kinematics,
    path: tuple[tuple[float, ...], ...],
    attachment: Attachment | None = None,
) -> bool:
    with arm_motion_problem(kinematics, attachment=attachment) as problem:
        return problem.first_invalid_segment(path, resolution=0.002) is not None


@pytest.mark.parametrize("planner", ["rrt-connect", "plain-rrt-connect"])
def test_a_motion_across_a_thin_wall_goes_around_it(kinematics: Kinematics, planner: str) -> None:
    q1, q2 = solve(kinematics, (0.2, -0.15, 0.15)), solve(kinematics, (0.2, 0.15, 0.15))
    with arm_motion_problem(kinematics) as problem:
        assert problem.first_invalid_segment([q1, q2], resolution=0.01) == 0
        # Planning at a step coarser than the wall: the verification must catch any tunnel.
        config = MotionConfig(planner=planner, resolution=0.1)
        result = plan_motion(problem, q1, q2, np.random.default_rng(0), config)
    assert result.status is MotionStatus.SOLVED, result.reason
    assert not result.direct and len(result.path) > 2
    assert not colliding_densely(kinematics, result.path)
    assert kinematics.world.arm_positions() == pytest.approx(SPEC.robot.home)  # state restored


def test_the_held_object_is_checked(kinematics: Kinematics) -> None:
    q = solve(kinematics, (0.2, 0.0, 0.5))  # the grasp frame 10 cm above the wall
    rod = Attachment("rod", Pose((0.0, 0.0, 0.12)))  # its bottom 18 cm below: into the wall
    with arm_motion_problem(kinematics) as free:
        assert free.valid(np.array(q))
    with arm_motion_problem(kinematics, attachment=rod) as holding:
        assert not holding.valid(np.array(q))
    # Holding the rod, the hand must keep it out of the wall too.
    q1, q2 = solve(kinematics, (0.2, -0.15, 0.3)), solve(kinematics, (0.2, 0.15, 0.3))
    short = Attachment("rod", Pose((0.0, 0.0, 0.06)))
    with arm_motion_problem(kinematics, attachment=short) as holding:
        result = plan_motion(holding, q1, q2, np.random.default_rng(1))
    assert result.solved, result.reason
    assert not colliding_densely(kinematics, result.path, short)
    assert kinematics.world.pose("rod").distance_to(Pose((0.35, 0.35, 0.06))) < 1e-9


def test_a_goal_in_the_wall_is_no_motion(kinematics: Kinematics) -> None:
    q1, q2 = solve(kinematics, (0.2, -0.15, 0.15)), solve(kinematics, (0.2, 0.15, 0.15))
    inside = tuple((a + b) / 2 for a, b in zip(q1, q2, strict=True))
    with arm_motion_problem(kinematics) as problem:
        assert not problem.valid(np.array(inside))
        result = plan_motion(problem, q1, inside, np.random.default_rng(0))
    assert result.status is MotionStatus.NO_MOTION and result.reason == "goal in collision"


def test_the_weights_bound_how_far_the_hand_moves(kinematics: Kinematics) -> None:
    weights = np.array(arm_weights(kinematics.checker))
    rng = np.random.default_rng(0)
    world = kinematics.world
    with world.preserved():
        for _ in range(200):
            q = rng.uniform(kinematics.lower, kinematics.upper)
            step = rng.normal(0, 0.05, 7)
            world.set_arm(q)
            before = np.array((world.link_pose(HAND_LINK) @ X_HandGrasp).xyz)
            world.set_arm(np.clip(q + step, kinematics.lower, kinematics.upper))
            after = np.array((world.link_pose(HAND_LINK) @ X_HandGrasp).xyz)
            moved = np.clip(q + step, kinematics.lower, kinematics.upper) - q
            assert np.linalg.norm(after - before) <= float(np.abs(moved) @ weights) + 1e-9


def test_a_holding_clearance_applies_away_from_the_ends_only(kinematics: Kinematics) -> None:
    from tamp.kinematics._motion import Clearance

    # The rod's bottom 4 mm above the wall's top: free, but inside a 5 mm clearance.
    short = Attachment("rod", Pose((0.0, 0.0, 0.5 - 0.06 - 0.404)))
    q = solve(kinematics, (0.2, 0.0, 0.5))
    X_WO = kinematics.checker.grasp_pose(q) @ short.X_GO
    with arm_motion_problem(kinematics, attachment=short) as plain:
        assert plain.valid(np.array(q))
    with arm_motion_problem(kinematics, attachment=short, clearance=Clearance(0.005)) as kept:
        assert not kept.valid(np.array(q))
    waived = Clearance(0.005, (X_WO.xyz,))
    with arm_motion_problem(kinematics, attachment=short, clearance=waived) as near_an_end:
        assert near_an_end.valid(np.array(q))
