"""What a task folder's ``hooks.py`` may use: the tests the task file's vocabulary cannot say.

A hook is a function of the physics state, named in ``task.yaml`` by ``{hook: NAME}`` wherever a
condition goes::

    # hooks.py
    from tamp.tasks.hooks import State

    def lid_above_handle(state: State) -> bool:
        return state.pose("lid").xyz[2] > state.pose("handle").xyz[2]

Hooks read the state only: nothing here moves the world. Poses are `Pose` (``X_WB``: body B in
the world W; ``wxyz`` quaternions, scalar first).
"""

from __future__ import annotations

from collections.abc import Callable

from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.spec import Part, WorldSpec

__all__ = ["Hook", "Pose", "State"]

Hook = Callable[["State"], bool]
"""A hook's type: the state in, whether its condition holds out."""


class State:
    """The physics state a hook tests: the bodies' poses, the fixtures' joints, and contacts."""

    def __init__(self, world: PyBulletWorld) -> None:
        self._world = world

    @property
    def spec(self) -> WorldSpec:
        """The world the state is of (its bodies, their parts and joints)."""
        return self._world.spec

    def pose(self, body: str) -> Pose:
        """X_WB: where body `body`'s frame (its base link's, as world.yaml gives it) is."""
        return self._world.pose(body)

    def joint(self, body: str, joint: str) -> float:
        """The position of fixture `body`'s joint `joint` (``<link>_joint``): radians for a
        hinge, metres for a slide."""
        return self._world.joint(body, joint)

    def link_pose(self, body: str, link: str) -> Pose:
        """X_WL: where link `link` of fixture `body` is."""
        return self._world.link_pose(link, body)

    def part(self, body: str, name: str) -> Part:
        """The part `name` of `body`'s base link, as world.yaml gives it: its shape and its pose
        in the link's frame (`Part.pose`)."""
        for part in self.spec.body(body).base.parts:
            if part.name == name:
                return part
        raise KeyError(f"body {body!r} has no part named {name!r}")

    def touching(self, a: str, b: str, distance: float = 0.002) -> bool:
        """Whether bodies `a` and `b` (``robot`` for the robot) are within `distance` metres."""
        return self._world.touching(a, b, distance)

    def grasped(self, body: str) -> bool:
        """Whether either finger touches `body`."""
        return self._world.grasped(body)

    def held(self, body: str) -> bool:
        """Whether both fingers touch `body`: the hand holds it."""
        return self._world.pinched(body)
