"""Is the robot (and what it holds) in collision at a configuration?

Drake's `QueryObject.HasCollisions` over a `DrakeWorld`, with collision filters that say which
pairs matter: the environment among itself never does (objects rest on the table, a nut sits on
its peg); a held object counts against the environment but not against the hand that holds it;
an object about to be picked can be ignored against the fingers. Filters are transient
declarations, removed when the check is done, so the world is left as it was found.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import AbstractContextManager, contextmanager
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from pydrake.geometry import (
    CollisionFilterDeclaration,
    CollisionFilterManager,
    GeometryId,
    GeometrySet,
    Role,
)
from pydrake.math import RigidTransform
from pydrake.multibody.tree import BodyIndex
from pydrake.multibody.tree import RigidBody as DrakeBody

from worlds.drake_world import DrakeWorld, to_drake
from worlds.pose import Pose
from worlds.robot import FINGER_LINKS, HAND_LINK, X_HandGrasp

Joints = Sequence[float] | NDArray[np.floating]
"""Arm joint positions, as a tuple or an array."""


@dataclass(frozen=True)
class Attachment:
    """A held object: `body`, at `X_GO` in the gripper's grasp frame G."""

    body: str
    X_GO: Pose


class CollisionChecker:
    def __init__(self, world: DrakeWorld) -> None:
        self.world = world
        plant = world.plant
        inspector = world.query().inspector()
        self._geometries: dict[str, list[GeometryId]] = {}
        for name, instance in world.instances.items():
            ids = []
            for index in plant.GetBodyIndices(instance):
                frame = plant.GetBodyFrameIdOrThrow(BodyIndex(index))
                ids.extend(inspector.GetGeometries(frame, Role.kProximity))
            self._geometries[name] = ids
        gripper = []
        for link in (HAND_LINK, *FINGER_LINKS):
            frame = plant.GetBodyFrameIdOrThrow(plant.GetBodyByName(link, world.robot).index())
            gripper.extend(inspector.GetGeometries(frame, Role.kProximity))
        self._gripper = GeometrySet(gripper)
        self._gripper_ids = gripper
        self._robot = []
        for index in plant.GetBodyIndices(world.robot):
            frame = plant.GetBodyFrameIdOrThrow(BodyIndex(index))
            self._robot.extend(inspector.GetGeometries(frame, Role.kProximity))
        self._hand = plant.GetBodyByName(HAND_LINK, world.robot)
        self._held: dict[Attachment, tuple[DrakeBody, RigidTransform]] = {}
        environment = GeometrySet([g for ids in self._geometries.values() for g in ids])
        self._manager().Apply(CollisionFilterDeclaration().ExcludeWithin(environment))

    @property
    def geometries(self) -> dict[str, list[GeometryId]]:
        """The proximity geometries of each body but the robot, by body name."""
        return self._geometries

    def _manager(self) -> CollisionFilterManager:
        context = self.world.scene_graph.GetMyMutableContextFromRoot(self.world.context)
        return self.world.scene_graph.collision_filter_manager(context)

    @contextmanager
    def _filtered(self, declarations: Sequence[CollisionFilterDeclaration]) -> Iterator[None]:
        """While in the block, the `declarations` apply (transient: removed afterwards, the
        model as it was)."""
        manager = self._manager()
        ids = [manager.ApplyTransient(d) for d in declarations]
        try:
            yield
        finally:
            for declaration in reversed(ids):
                manager.RemoveDeclaration(declaration)

    def holding(
        self, attachment: Attachment | None, ignore: Sequence[str] = ()
    ) -> AbstractContextManager[None]:
        """While in the block, `attachment`'s object counts against the environment (not the
        gripper), and the bodies in `ignore` do not count against the gripper."""
        declarations = []
        if attachment is not None:
            held = GeometrySet(self._geometries[attachment.body])
            others = GeometrySet(
                [
                    g
                    for name, ids in self._geometries.items()
                    if name != attachment.body
                    for g in ids
                ]
            )
            declarations.append(CollisionFilterDeclaration().AllowBetween(held, others))
            declarations.append(CollisionFilterDeclaration().ExcludeBetween(held, self._gripper))
        for name in ignore:
            ignored = GeometrySet(self._geometries[name])
            declarations.append(CollisionFilterDeclaration().ExcludeBetween(ignored, self._gripper))
        return self._filtered(declarations)

    def without(self, names: Sequence[str]) -> AbstractContextManager[None]:
        """While in the block, the bodies in `names` collide with nothing (an optimiser that
        cannot move a held object should not be constrained by where it was left)."""
        everything = GeometrySet(
            self._robot + [g for ids in self._geometries.values() for g in ids]
        )
        return self._filtered(
            [
                CollisionFilterDeclaration().ExcludeBetween(
                    GeometrySet(self._geometries[n]), everything
                )
                for n in names
            ]
        )

    def without_self(self) -> AbstractContextManager[None]:
        """While in the block, the arm's links do not collide with one another (what holds a
        start the simulator let the arm fold into)."""
        return self._filtered(
            [CollisionFilterDeclaration().ExcludeWithin(GeometrySet(self._robot))]
        )

    def grasp_pose(self, q: Joints) -> Pose:
        """X_WG at arm configuration `q` (the world's arm is left at `q`)."""
        self.world.set_arm(q)
        return self.world.link_pose(HAND_LINK) @ X_HandGrasp

    def place(self, q: Joints, attachment: Attachment | None = None) -> NDArray[np.float64] | None:
        """Put the arm at `q` and `attachment`'s object in the hand; the object's position
        p_WO (None without one). In Drake's transforms throughout: this runs for every
        validity check, and going through `Pose` cost more than the collision query."""
        world = self.world
        world.set_arm(q)
        if attachment is None:
            return None
        held = self._held.get(attachment)
        if held is None:
            held = self._held[attachment] = (
                world.body(attachment.body),
                to_drake(X_HandGrasp @ attachment.X_GO),
            )
        body, X_HandO = held
        context = world.plant_context
        X_WO = world.plant.EvalBodyPoseInWorld(context, self._hand).multiply(X_HandO)
        world.plant.SetFreeBodyPose(context, body, X_WO)
        position: NDArray[np.float64] = X_WO.translation()
        return position

    def touching(self, padding: float = 0.0) -> bool:
        """Whether anything is in collision (closer than `padding`) as the world stands, under
        the caller's filters."""
        query = self.world.query()
        if padding <= 0:
            return bool(query.HasCollisions())
        return any(
            d.distance < padding for d in query.ComputeSignedDistancePairwiseClosestPoints(padding)
        )

    def colliding(
        self, q: Joints, attachment: Attachment | None = None, padding: float = 0.0
    ) -> bool:
        """Whether the arm at `q` (holding `attachment`) touches anything or itself; the state
        to check under (filters from `holding`) is the caller's."""
        self.place(q, attachment)
        return self.touching(padding)

    def gripper_penetration(self, q: Joints, attachment: Attachment | None = None) -> float:
        """How deep (metres, 0 if not at all) the gripper or the held object at `q` reaches into
        anything but the arm, under the caller's filters. Both poses follow from the grasp
        frame alone, so no other configuration with the same grasp frame does better."""
        world = self.world
        world.set_arm(q)
        moving = set(self._gripper_ids)
        if attachment is not None:
            world.set_pose(attachment.body, self.grasp_pose(q) @ attachment.X_GO)
            moving |= set(self._geometries[attachment.body])
        robot_or_moving = set(self._robot) | moving
        deepest = 0.0
        for pair in world.query().ComputeSignedDistancePairwiseClosestPoints(0.0):
            ends = {pair.id_A, pair.id_B}
            if ends & moving and not ends <= robot_or_moving:
                deepest = max(deepest, -pair.distance)
        return deepest
