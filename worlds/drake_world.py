"""The Drake side of a world: a `MultibodyPlant` and `SceneGraph` for kinematics and collisions.

Fixtures are welded where the spec puts them, movable objects are free bodies, and the Panda is
the same URDF PyBullet loads (its ``package://meshes`` mapped to pybullet_data's folder).
Collision pairs between robot links that touch in the nominal configuration (the hand and link 7
share a flange) are filtered, as are pairs of links joined by a joint, which Drake filters itself.
"""

from __future__ import annotations

import logging
from collections.abc import Iterator, Sequence
from contextlib import contextmanager

import numpy as np
from numpy.typing import NDArray
from pydrake.common.eigen_geometry import Quaternion
from pydrake.geometry import (
    CollisionFilterDeclaration,
    GeometrySet,
    Meshcat,
    MeshcatVisualizer,
    MeshcatVisualizerParams,
    QueryObject,
    Role,
)
from pydrake.math import RigidTransform
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.multibody.tree import Frame, ModelInstanceIndex
from pydrake.multibody.tree import RigidBody as DrakeBody
from pydrake.systems.framework import Context, DiagramBuilder

from worlds.pose import Pose
from worlds.robot import ARM_JOINTS, FINGER_JOINTS, panda_model
from worlds.spec import WorldSpec
from worlds.urdf import body_urdf, table_body

logging.getLogger("drake").setLevel(
    logging.ERROR
)  # the Panda's URDF has tags Drake ignores, loudly


def to_drake(pose: Pose) -> RigidTransform:
    return RigidTransform(Quaternion(*pose.wxyz), np.array(pose.xyz))


def from_drake(transform: RigidTransform) -> Pose:
    return Pose.from_matrix(transform.GetAsMatrix4())


class DrakeWorld:
    def __init__(self, spec: WorldSpec, *, meshcat: Meshcat | None = None) -> None:
        """`meshcat`: draw the world there (its illustration geometry) on each `publish`."""
        self.spec = spec
        builder = DiagramBuilder()
        plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
        self.plant: MultibodyPlant = plant
        self.scene_graph = scene_graph
        parser = Parser(plant)
        robot = panda_model(spec.robot.urdf)
        parser.package_map().Add("meshes", str(robot.meshes))
        (self.robot,) = parser.AddModelsFromString(robot.urdf.read_text(), "urdf")
        plant.WeldFrames(
            plant.world_frame(),
            plant.GetFrameByName("panda_link0", self.robot),
            to_drake(spec.robot.base),
        )
        self.instances: dict[str, ModelInstanceIndex] = {}
        for body in (table_body(spec.table), *spec.bodies):
            (instance,) = parser.AddModelsFromString(
                body_urdf(body, lambda path: f"file://{path}"), "urdf"
            )
            self.instances[body.name] = instance
            if not body.movable:
                base = plant.GetFrameByName(body.base.name, instance)
                plant.WeldFrames(plant.world_frame(), base, to_drake(body.pose))
        plant.Finalize()
        if meshcat is not None:
            # The Panda as the planner sees it (its collision geometry: the URDF's visual meshes
            # come out misplaced in Drake), everything else with its colours.
            for role, prefix in (
                (Role.kIllustration, "illustration"),
                (Role.kProximity, "proximity"),
            ):
                MeshcatVisualizer.AddToBuilder(
                    builder, scene_graph, meshcat, MeshcatVisualizerParams(role=role, prefix=prefix)
                )
        self.meshcat = meshcat
        self.diagram = builder.Build()
        self.context: Context = self.diagram.CreateDefaultContext()
        self.plant_context: Context = plant.GetMyMutableContextFromRoot(self.context)
        self.arm_joints = [plant.GetJointByName(n, self.robot) for n in ARM_JOINTS]
        self.finger_joints = [plant.GetJointByName(n, self.robot) for n in FINGER_JOINTS]
        # The robot's positions as one vector (setting them at once is a third faster than joint
        # by joint, which the collision checker notices), and where the arm's sit in it.
        starts = sorted(
            plant.get_joint(j).position_start()
            for j in plant.GetJointIndices(self.robot)
            if plant.get_joint(j).num_positions()
        )
        self._arm_slots = [starts.index(j.position_start()) for j in self.arm_joints]
        self._query_port = plant.get_geometry_query_input_port()
        self._filter_robot_contacts()
        for body in spec.fixtures:
            for link in body.links[1:]:
                assert link.joint is not None
                self.set_joint(body.name, f"{link.name}_joint", link.joint.initial)
        for body in spec.objects:
            self.set_pose(body.name, body.pose)
        self.set_arm(spec.robot.home)
        self.set_gripper(0.08)

    def publish(self) -> None:
        """Send the current state to the Meshcat given at construction (if any)."""
        if self.meshcat is None:
            return
        self.diagram.ForcedPublish(self.context)
        self.meshcat.SetProperty("/drake/illustration/panda", "visible", False)
        for name in ("table", *(b.name for b in self.spec.bodies)):
            self.meshcat.SetProperty(f"/drake/proximity/{name}", "visible", False)

    # -- frames and bodies --

    def frame(self, name: str, body: str | None = None) -> Frame:
        instance = self.robot if body is None else self.instances[body]
        return self.plant.GetFrameByName(name, instance)

    def body(self, name: str) -> DrakeBody:
        spec = self.spec.body(name)
        return self.plant.GetBodyByName(spec.base.name, self.instances[name])

    # -- state --

    @contextmanager
    def preserved(self) -> Iterator[None]:
        """Restore every position (arm, fingers, objects, fixture joints) after the block."""
        saved = self.plant.GetPositions(self.plant_context).copy()
        try:
            yield
        finally:
            self.plant.SetPositions(self.plant_context, saved)

    def arm_indices(self) -> list[int]:
        """Where the arm joints sit in the plant's position vector."""
        return [j.position_start() for j in self.arm_joints]

    def set_arm(self, q: Sequence[float] | NDArray[np.floating]) -> None:
        positions = self.plant.GetPositions(self.plant_context, self.robot)
        positions[self._arm_slots] = q
        self.plant.SetPositions(self.plant_context, self.robot, positions)

    def arm_positions(self) -> tuple[float, ...]:
        return tuple(float(j.get_angle(self.plant_context)) for j in self.arm_joints)

    def set_gripper(self, width: float) -> None:
        for joint in self.finger_joints:
            joint.set_translation(self.plant_context, width / 2)

    def set_pose(self, name: str, X_WB: Pose) -> None:
        self.plant.SetFreeBodyPose(self.plant_context, self.body(name), to_drake(X_WB))

    def pose(self, name: str) -> Pose:
        return from_drake(self.plant.EvalBodyPoseInWorld(self.plant_context, self.body(name)))

    def set_joint(self, body: str, joint: str, value: float) -> None:
        element = self.plant.GetJointByName(joint, self.instances[body])
        if element.type_name() == "revolute":
            element.set_angle(self.plant_context, value)
        else:
            element.set_translation(self.plant_context, value)

    def link_pose(self, link: str, body: str | None = None) -> Pose:
        frame = self.frame(link, body)
        return from_drake(frame.CalcPoseInWorld(self.plant_context))

    # -- collisions --

    def query(self) -> QueryObject:
        return self._query_port.Eval(self.plant_context)

    def _owner(self, query: QueryObject, geometry: object) -> str:
        inspector = query.inspector()
        body = self.plant.GetBodyFromFrameId(inspector.GetFrameId(geometry))
        instance = body.model_instance()
        if instance == self.robot:
            return "robot"
        return next(name for name, i in self.instances.items() if i == instance)

    def collisions(self, padding: float = 0.0) -> list[tuple[str, str]]:
        """Pairs of bodies ("robot" for any robot link) closer than `padding` (penetrating at 0)."""
        query = self.query()
        pairs: set[tuple[str, str]] = set()
        if padding > 0:
            for distance in query.ComputeSignedDistancePairwiseClosestPoints(padding):
                if distance.distance < padding:
                    a, b = self._owner(query, distance.id_A), self._owner(query, distance.id_B)
                    pairs.add((min(a, b), max(a, b)))
        else:
            for contact in query.ComputePointPairPenetration():
                a, b = self._owner(query, contact.id_A), self._owner(query, contact.id_B)
                pairs.add((min(a, b), max(a, b)))
        return sorted(pairs)

    def robot_distances(self, max_distance: float) -> dict[str, float]:
        """For each body within `max_distance` of the robot, the signed distance (< 0: overlap)."""
        query = self.query()
        result: dict[str, float] = {}
        for distance in query.ComputeSignedDistancePairwiseClosestPoints(max_distance):
            a, b = self._owner(query, distance.id_A), self._owner(query, distance.id_B)
            if (a == "robot") != (b == "robot"):
                other = b if a == "robot" else a
                result[other] = min(result.get(other, np.inf), float(distance.distance))
        return result

    def robot_collisions(self, padding: float = 0.0) -> list[str]:
        return sorted(
            {
                a if b == "robot" else b
                for a, b in self.collisions(padding)
                if "robot" in (a, b) and a != b
            }
        )

    def _filter_robot_contacts(self) -> None:
        """Filter robot-robot pairs that touch at the home configuration with open fingers."""
        self.set_arm(self.spec.robot.home)
        self.set_gripper(0.08)
        query = self.query()
        manager = self.scene_graph.collision_filter_manager(
            self.scene_graph.GetMyMutableContextFromRoot(self.context)
        )
        for contact in query.ComputeSignedDistancePairwiseClosestPoints(0.005):
            if self._owner(query, contact.id_A) == "robot" == self._owner(query, contact.id_B):
                manager.Apply(
                    CollisionFilterDeclaration().ExcludeBetween(
                        GeometrySet(contact.id_A), GeometrySet(contact.id_B)
                    )
                )
