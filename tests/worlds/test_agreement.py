"""Drake and PyBullet, built from one spec, agree on link poses and on collisions."""

from __future__ import annotations

import numpy as np
import pytest

from worlds.drake_world import DrakeWorld
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.spec import parse_world

SPEC = """
name: agreement
robot: {base: {xyz: [-0.56, 0, 0]}}
fixtures:
  peg:
    pose: {xyz: [0.0, 0.0, 0.1]}
    parts: [{box: [0.016, 0.016, 0.1]}]
  machine:
    pose: {xyz: [-0.1, -0.3, 0.0], rpy: [0, 0, -0.5]}
    links:
      body: {parts: [{box: [0.05, 0.05, 0.08], at: {xyz: [0, 0, 0.08]}}, {cylinder: [0.03, 0.04], at: {xyz: [0.06, 0, 0.04]}}]}
      lid:
        parent: body
        joint: {type: revolute, axis: [0, 1, 0], origin: {xyz: [-0.05, 0, 0.16]}, range: [0, 2.0], initial: 0.5}
        parts: [{box: [0.05, 0.05, 0.005], at: {xyz: [0.05, 0, 0.005]}}]
objects:
  nut:
    mass: 0.05
    region: {x: [-0.12, -0.08], y: [-0.22, -0.18], yaw: [-3.14, 3.14]}
    parts:
      - {box: [0.0105, 0.04375, 0.01], at: {xyz: [0.03325, 0, 0]}}
      - {name: handle, box: [0.02525, 0.015875, 0.01], at: {xyz: [0.054, 0, 0]}}
  can:
    mass: 0.1
    region: {x: [0.1, 0.2], y: [0.1, 0.2]}
    parts: [{cylinder: [0.03, 0.05], at: {xyz: [0, 0, 0.05]}}]
"""

LOWER = np.array([-2.8, -1.7, -2.8, -3.0, -2.8, 0.0, -2.8])
UPPER = np.array([2.8, 1.7, 2.8, -0.1, 2.8, 3.7, 2.8])


@pytest.fixture(scope="module")
def worlds():  # type: ignore[no-untyped-def]
    spec = parse_world(SPEC)
    bullet, drake = PyBulletWorld(spec), DrakeWorld(spec)
    X = Pose.from_rpy((-0.05, -0.15, 0.0), (0, 0, 0.8))
    for world in (bullet, drake):
        world.set_pose("nut", X)
        world.set_pose("can", Pose((0.15, 0.1, 0.0)))
    yield bullet, drake
    bullet.close()


def test_object_and_joint_poses_agree(worlds) -> None:  # type: ignore[no-untyped-def]
    bullet, drake = worlds
    for name in ("nut", "can", "peg"):
        assert bullet.pose(name).distance_to(drake.pose(name)) < 1e-6
    for angle in (0.0, 0.7, 1.9):
        bullet.set_joint("machine", "lid_joint", angle)
        drake.set_joint("machine", "lid_joint", angle)
        a, b = bullet.link_pose("lid", "machine"), drake.link_pose("lid", "machine")
        assert a.distance_to(b) < 1e-6 and a.angle_to(b) < 1e-5


def test_robot_link_poses_agree(worlds) -> None:  # type: ignore[no-untyped-def]
    bullet, drake = worlds
    rng = np.random.default_rng(0)
    links = [f"panda_link{i}" for i in range(1, 8)] + [
        "panda_hand",
        "panda_leftfinger",
        "panda_rightfinger",
    ]
    for _ in range(50):
        q = rng.uniform(LOWER, UPPER)
        bullet.set_arm(q)
        drake.set_arm(q)
        for link in links:
            a, b = bullet.link_pose(link), drake.link_pose(link)
            assert a.distance_to(b) < 1e-5, link
            assert a.angle_to(b) < 1e-4, link


def test_collision_answers_agree(worlds) -> None:  # type: ignore[no-untyped-def]
    bullet, drake = worlds
    rng = np.random.default_rng(1)
    compared = colliding = 0
    for _ in range(1000):
        q = rng.uniform(LOWER, UPPER)
        bullet.set_arm(q)
        drake.set_arm(q)
        a, b = bullet.robot_distances(0.05), drake.robot_distances(0.05)
        for body in set(a) | set(b):
            da, db = a.get(body, 0.05), b.get(body, 0.05)
            assert abs(da - db) < 0.003, (body, da, db)
            if min(da, db) < 0.04:
                compared += 1
                colliding += max(da, db) < -0.003
            if abs(da) > 0.003 and abs(db) > 0.003:
                assert (da < 0) == (db < 0), (body, da, db)
    assert compared > 50 and colliding > 20, (
        compared,
        colliding,
    )  # samples came near and into things
