"""The scripted expert of a learned action that moves a fixture's joint with the hand empty:
open a lid, close it, pull a drawer out.

The target is read off the action's PDDL effects: the added fact whose predicate the task maps
to a joint position (`TaskDefinition.fluent_joints`: ``Closed`` -> the lid at 0). The contact
is the spec's start frame on the moving link. The expert reaches it (from wherever the section
starts: after an insertion, the hand is above the machine), then carries the contact point along
the path it takes as the joint moves, a step ahead of the link: pushing (the point moves along
the gripper's axis) with closed fingers pressed a little into the link, pulling (against the
axis) with the fingers closed on the handle. Then it lets go and backs off.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
from numpy.typing import NDArray

from skills.control import servo_action
from skills.experts.servo import ExpertConfig
from skills.observation import Observation
from skills.section import Section
from tamp.kinematics import PreActionSpec
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.spec import Joint

_PRESS = 0.01
"""Metres the pushing hand's target leads into the link."""


def joint_motion(joint: Joint, delta: float) -> Pose:
    """The child link's motion in its own frame when `joint` moves by `delta` (URDF: the axis
    is given in the joint frame, which is the child's)."""
    axis = np.array(joint.axis, dtype=float)
    axis /= np.linalg.norm(axis)
    if joint.kind == "prismatic":
        return Pose(tuple(float(v) for v in axis * delta))  # type: ignore[arg-type]
    half = delta / 2
    return Pose((0.0, 0.0, 0.0), (math.cos(half), *(float(v) for v in axis * math.sin(half))))  # type: ignore[arg-type]


class ArticulateExpert:
    def __init__(
        self,
        spec: PreActionSpec,
        fluent_joints: Mapping[str, tuple[str, float]],
        config: ExpertConfig | None = None,
    ) -> None:
        if spec.holding:
            raise ValueError("an articulation expert works with the hand empty")
        self.spec = spec
        self.fluent_joints = fluent_joints
        self.config = config or ExpertConfig()
        self.rng = np.random.default_rng(0)
        self.phase = "reach"
        self.counter = 0
        self.contact: Pose | None = None
        self.last: Pose | None = None
        self.waypoints: list[NDArray[np.float64]] = []
        self.held_rotation = np.eye(3)
        self.flip = Pose()

    def reset(self, section: Section, rng: np.random.Generator) -> None:
        self.section, self.rng = section, rng
        self.fixture = section.holder
        targets = [
            self.fluent_joints[e.predicate]
            for e in section.effects
            if e.added and e.predicate in self.fluent_joints
        ]
        if not targets:
            raise ValueError(f"'{section.name}' adds no fact mapped to a joint position")
        joint_name, self.goal = targets[0]
        body = section.instance.spec.body(self.fixture)
        link = next(link for link in body.links if f"{link.name}_joint" == joint_name)
        assert link.joint is not None
        self.link, self.joint, self.joint_name = link.name, link.joint, joint_name
        self.phase, self.counter, self.contact, self.last = "reach", 0, None, None
        self.flip = Pose()

    def _start(self, world: PyBulletWorld) -> Pose:
        X_WT = world.link_pose(self.link, self.fixture) @ self.spec.X_HT
        return Pose(X_WT.xyz, self._rotation(world, X_WT).wxyz)

    def _rotation(self, world: PyBulletWorld, turned: Pose) -> Pose:
        """G's orientation at a point of the link's path: turned with the link, or held in the
        fixture's base frame (`PreActionSpec.base_rotation`); turned a half turn about G's
        axis if that is nearer the hand (`_choose_flip`)."""
        if self.spec.base_rotation is None:
            return turned @ self.flip
        return world.pose(self.fixture) @ self.spec.base_rotation @ self.flip

    def _choose_flip(self, world: PyBulletWorld, X_WG: Pose) -> None:
        """The hand is the same under a half turn about its axis (two like fingers), so the
        contact can be taken either way round: the one nearer the hand's orientation. From the
        other, after an insertion that left the wrist near a limit of its last joint, turning
        stalled there and the lid stayed open (Coffee's close failed in 3 of 23 sections)."""
        self.flip = Pose()
        start = self._start(world)
        half_turn = Pose.from_rpy(rpy=(0.0, 0.0, math.pi))
        turned = Pose(start.xyz, (start @ half_turn).wxyz)
        if X_WG.angle_to(turned) < X_WG.angle_to(start):
            self.flip = half_turn

    def _approach(self, world: PyBulletWorld, start: Pose) -> NDArray[np.float64]:
        """The unit direction the hand comes in along to the contact: its own axis, or for
        fingers that push sideways (`PreActionSpec.base_rotation`) the way the contact will
        move. Coming down its axis onto an open lid's back, the fingers passed 1.5 cm behind
        the lid's top edge, and a hand a little forward of its path landed on the edge."""
        if self.spec.base_rotation is None:
            return start.rotation()[:, 2]
        X_WL = world.link_pose(self.link, self.fixture)
        toward = math.copysign(0.05, self.goal - world.joint(self.fixture, self.joint_name))
        ahead = X_WL @ joint_motion(self.joint, toward) @ X_WL.inverse() @ start
        motion = np.array(ahead.xyz, dtype=float) - np.array(start.xyz, dtype=float)
        return np.asarray(motion / max(float(np.linalg.norm(motion)), 1e-9), dtype=np.float64)

    def act(self, observation: Observation, world: PyBulletWorld) -> NDArray[np.float64]:
        config = self.config
        X_WG = world.grasp_pose()
        self.counter += 1
        if self.phase == "reach":
            # Over the fixture, down to a point backed off along the way in (`_approach`), then in:
            # from after an insertion the straight way to a lid's back goes through the lid.
            if self.counter == 1:
                self._choose_flip(world, X_WG)
            start = self._start(world)
            here = np.array(X_WG.xyz)
            backed = np.array(start.xyz) - self._approach(world, start) * 0.05
            if self.counter == 1:
                self.held_rotation = X_WG.rotation()
                far = np.linalg.norm(here - backed) > 0.03
                self.waypoints = []
                if far:
                    clear = max(world.top(self.fixture), here[2], backed[2]) + 0.05
                    self.waypoints = [
                        np.array([here[0], here[1], clear]),
                        np.array([backed[0], backed[1], clear]),
                    ]
                self.waypoints.append(backed)
            goal = self.waypoints[0] if self.waypoints else np.array(start.xyz)
            # Turn to the contact's orientation only once over it: turning on the way, the
            # arm swung wide through its joint limits.
            turn = len(self.waypoints) <= 1
            R = start.rotation() if turn else self.held_rotation
            # Fingers open while lifting clear: after an insertion they still straddle the pod,
            # and closing them there carried it off. Open too on the way to what they will pinch
            # (a lid's edge, a knob): closed early, they meet it as a fist.
            lifting = len(self.waypoints) == 3
            grip = -1.0 if lifting or self.spec.pinch else 1.0
            action = servo_action(world, goal, R, grip, config.control)
            if self.waypoints and (np.linalg.norm(here - goal) < 0.01 or self.counter > 60):
                self.waypoints.pop(0)
            if not self.waypoints and np.linalg.norm(here - np.array(start.xyz)) < 0.006:
                self.phase, self.counter = "grip", 0
        elif self.phase == "grip":
            start = self._start(world)
            action = servo_action(world, np.array(start.xyz), start.rotation(), 1.0, config.control)
            if self.counter >= config.release_steps:
                X_WL = world.link_pose(self.link, self.fixture)
                self.contact = X_WL.inverse() @ world.grasp_pose()
                self.phase, self.counter = "move", 0
        elif self.phase == "move":
            assert self.contact is not None
            position = world.joint(self.fixture, self.joint_name)
            step = 0.15 if self.joint.kind == "revolute" else 0.012
            delta = float(np.clip(self.goal - position, -step, step))
            X_WL = world.link_pose(self.link, self.fixture)
            now = X_WL @ self.contact
            ahead = X_WL @ joint_motion(self.joint, delta) @ self.contact
            motion = np.array(ahead.xyz) - np.array(now.xyz)
            if self.spec.base_rotation is None:
                pushing = float(motion @ now.rotation()[:, 2]) >= 0.0
                press = now.rotation()[:, 2] * (_PRESS if pushing else 0.0)
            else:  # the fingers push sideways: lead along the motion
                press = motion / max(float(np.linalg.norm(motion)), 1e-9) * _PRESS
            R = self._rotation(world, ahead).rotation()
            action = servo_action(world, np.array(ahead.xyz) + press, R, 1.0, config.control)
            tolerance = 0.05 if self.joint.kind == "revolute" else 0.005
            if abs(self.goal - position) < tolerance or self.counter > 60:
                self.phase, self.counter = "release", 0
        elif self.phase == "release":
            action = np.zeros(7)
            action[6] = -1.0
            if self.counter >= config.release_steps:
                self.phase, self.last = "back off", X_WG
        else:
            assert self.last is not None
            goal = np.array(self.last.xyz) - self.last.rotation()[:, 2] * config.back_off
            action = servo_action(world, goal, self.last.rotation(), -1.0, config.control)
        noise = self.rng.normal(0.0, config.noise, 7)
        noise[6] = 0.0
        return np.asarray(action + noise)
