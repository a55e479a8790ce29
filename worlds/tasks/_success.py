"""Helpers the tasks' success tests share: contacts and grasps read from PyBullet."""

from __future__ import annotations

from worlds.pybullet_world import PyBulletWorld, p
from worlds.robot import FINGER_LINKS


def touching(world: PyBulletWorld, a: str, b: str, distance: float = 0.002) -> bool:
    """Whether bodies `a` and `b` ("robot" for the robot) are within `distance`."""
    ids = [world.robot if n == "robot" else world.bodies[n] for n in (a, b)]
    return bool(p.getClosestPoints(ids[0], ids[1], distance, physicsClientId=world.client))


def grasped(world: PyBulletWorld, name: str) -> bool:
    """Whether either finger touches body `name`."""
    body = world.bodies[name]
    for link in FINGER_LINKS:
        index = world.robot_links[link]
        if p.getClosestPoints(
            world.robot, body, 0.001, linkIndexA=index, physicsClientId=world.client
        ):
            return True
    return False


def pinched(world: PyBulletWorld, name: str, distance: float = 0.002) -> bool:
    """Whether both fingers touch body `name`: it is held."""
    body = world.bodies[name]
    return all(
        p.getClosestPoints(
            world.robot,
            body,
            distance,
            linkIndexA=world.robot_links[link],
            physicsClientId=world.client,
        )
        for link in FINGER_LINKS
    )
