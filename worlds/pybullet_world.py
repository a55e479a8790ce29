"""The PyBullet side of a world: physics, rendering, and collision answers.

Each `PyBulletWorld` owns its own physics client (``pybullet.DIRECT``) and a private folder for
the URDF files it writes; two worlds in one process do not share anything. Poses in and out are
URDF link frames (PyBullet's own base frame is the centre of mass; the conversion stays here).
"""

from __future__ import annotations

import contextlib
import tempfile
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from worlds.bullet import p
from worlds.pose import Pose
from worlds.robot import (
    ARM_JOINTS,
    FINGER_JOINTS,
    FINGER_LINKS,
    HAND_LINK,
    X_HandGrasp,
    panda_model,
)
from worlds.spec import WorldSpec
from worlds.urdf import body_urdf, table_body

FINGER_FRICTION = 1.5
"""The fingertips' friction coefficient (Bullet's default of 0.5 lets a 0.2 kg nut slip)."""

FIXTURE_JOINT_FRICTION = 0.3
"""Newton-metres (newtons for a drawer) a fixture's joint resists with: enough to hold an open
lid where it was left, little enough for the hand to push it. Bullet otherwise drives every URDF
joint with a velocity motor at zero speed, which held the coffee lid against the arm's push.
"""


@dataclass(frozen=True)
class Camera:
    """A pinhole camera looking at `target` from `eye`."""

    eye: tuple[float, float, float] = (1.15, -0.95, 0.95)
    target: tuple[float, float, float] = (-0.1, 0.0, 0.15)
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)
    fov: float = 50.0
    width: int = 640
    height: int = 480

    def matrices(self) -> tuple[list[float], list[float]]:
        """PyBullet's view and projection matrices (column-major, 16 numbers each)."""
        view = p.computeViewMatrix(self.eye, self.target, self.up)
        projection = p.computeProjectionMatrixFOV(self.fov, self.width / self.height, 0.01, 5.0)
        return list(view), list(projection)

    def project(self, points: NDArray[np.float64]) -> NDArray[np.float64]:
        """Pixel coordinates (N x 2: column, row) of world points (N x 3) in `render`'s image."""
        view, projection = (np.array(m).reshape(4, 4).T for m in self.matrices())
        clip = np.c_[points, np.ones(len(points))] @ (projection @ view).T
        ndc = clip[:, :2] / clip[:, 3:]
        pixels = np.c_[(ndc[:, 0] + 1) / 2 * self.width, (1 - ndc[:, 1]) / 2 * self.height]
        return np.asarray(pixels, dtype=np.float64)


class PyBulletWorld:
    def __init__(self, spec: WorldSpec, *, time_step: float = 1 / 240) -> None:
        self.spec = spec
        self.client = p.connect(p.DIRECT)
        self._folder = tempfile.TemporaryDirectory(prefix=f"world-{spec.name}-")
        c = self.client
        p.setGravity(0, 0, -9.81, physicsClientId=c)
        p.setTimeStep(time_step, physicsClientId=c)
        robot = panda_model(spec.robot.urdf)
        position, orientation = spec.robot.base.to_pybullet()
        self.robot = p.loadURDF(
            str(robot.urdf),
            position,
            orientation,
            useFixedBase=True,
            flags=p.URDF_USE_INERTIA_FROM_FILE,
            physicsClientId=c,
        )
        self.bodies: dict[str, int] = {}
        self.steps = 0
        """Physics steps taken."""
        self.step_hooks: list[Callable[[PyBulletWorld], None]] = []
        """Called after every physics step (recording frames for an animation, say)."""
        for body in (table_body(spec.table), *spec.bodies):
            file = Path(self._folder.name) / f"{body.name}.urdf"
            file.write_text(body_urdf(body))
            position, orientation = body.pose.to_pybullet()
            self.bodies[body.name] = p.loadURDF(
                str(file), position, orientation, useFixedBase=not body.movable, physicsClientId=c
            )
        self._joints: dict[int, dict[str, int]] = {}
        self._links: dict[int, dict[str, int]] = {}
        for body_id in (self.robot, *self.bodies.values()):
            joints, links = {}, {}
            for index in range(p.getNumJoints(body_id, physicsClientId=c)):
                info = p.getJointInfo(body_id, index, physicsClientId=c)
                joints[info[1].decode()] = index
                links[info[12].decode()] = index
            self._joints[body_id] = joints
            self._links[body_id] = links
        self.arm = [self._joints[self.robot][n] for n in ARM_JOINTS]
        self.fingers = [self._joints[self.robot][n] for n in FINGER_JOINTS]
        infos = [
            p.getJointInfo(self.robot, i, physicsClientId=c)
            for i in range(p.getNumJoints(self.robot, physicsClientId=c))
        ]
        self._movable = [info[0] for info in infos if info[2] != p.JOINT_FIXED]
        """The robot's non-fixed joints, the order PyBullet's Jacobian takes them in."""
        self._arm_limits = (
            np.array([infos[i][8] for i in self.arm]),
            np.array([infos[i][9] for i in self.arm]),
        )
        for body in spec.fixtures:
            for link in body.links[1:]:
                assert link.joint is not None
                self.set_joint(body.name, f"{link.name}_joint", link.joint.initial)
                body_id = self.bodies[body.name]
                p.setJointMotorControl2(
                    body_id,
                    self._joints[body_id][f"{link.name}_joint"],
                    p.VELOCITY_CONTROL,
                    targetVelocity=0.0,
                    force=FIXTURE_JOINT_FRICTION,
                    physicsClientId=c,
                )
        for finger in FINGER_LINKS:  # rubber fingertips: objects are held by friction
            p.changeDynamics(
                self.robot,
                self._links[self.robot][finger],
                lateralFriction=FINGER_FRICTION,
                spinningFriction=0.01,
                physicsClientId=c,
            )
        # The Panda's fingers share one drive: without the coupling the first finger to touch a
        # light object pushes it to the far finger's joint limit and pinches it off-centre.
        coupling = p.createConstraint(
            self.robot,
            self.fingers[0],
            self.robot,
            self.fingers[1],
            jointType=p.JOINT_GEAR,
            jointAxis=(1, 0, 0),
            parentFramePosition=(0, 0, 0),
            childFramePosition=(0, 0, 0),
            physicsClientId=c,
        )
        p.changeConstraint(coupling, gearRatio=-1, erp=0.1, maxForce=50, physicsClientId=c)
        self.set_arm(spec.robot.home)
        self.set_gripper(0.08)

    # -- state --

    def set_arm(self, q: Sequence[float], velocities: Sequence[float] | None = None) -> None:
        speeds = velocities if velocities is not None else [0.0] * len(self.arm)
        for index, value, speed in zip(self.arm, q, speeds, strict=True):
            p.resetJointState(
                self.robot, index, float(value), float(speed), physicsClientId=self.client
            )

    def arm_positions(self) -> tuple[float, ...]:
        states = p.getJointStates(self.robot, self.arm, physicsClientId=self.client)
        return tuple(float(s[0]) for s in states)

    def set_gripper(self, width: float) -> None:
        for index in self.fingers:
            p.resetJointState(self.robot, index, width / 2, physicsClientId=self.client)

    def finger_positions(self) -> tuple[float, float]:
        """Each finger's travel from the centre, in metres."""
        states = p.getJointStates(self.robot, self.fingers, physicsClientId=self.client)
        return float(states[0][0]), float(states[1][0])

    def gripper_width(self) -> float:
        return sum(self.finger_positions())

    def _com_offset(self, body_id: int) -> Pose:
        """X_LC: the base's centre-of-mass frame in its URDF link frame."""
        info = p.getDynamicsInfo(body_id, -1, physicsClientId=self.client)
        return Pose.from_pybullet(info[3], info[4])

    def set_pose(self, name: str, X_WB: Pose) -> None:
        """Place body `name` so that its base link frame is at `X_WB`."""
        body_id = self.bodies[name]
        X_WC = X_WB @ self._com_offset(body_id)
        position, orientation = X_WC.to_pybullet()
        p.resetBasePositionAndOrientation(
            body_id, position, orientation, physicsClientId=self.client
        )
        p.resetBaseVelocity(body_id, (0, 0, 0), (0, 0, 0), physicsClientId=self.client)

    def pose(self, name: str) -> Pose:
        """X_WB: body `name`'s base link frame."""
        body_id = self.bodies[name]
        position, orientation = p.getBasePositionAndOrientation(
            body_id, physicsClientId=self.client
        )
        return Pose.from_pybullet(position, orientation) @ self._com_offset(body_id).inverse()

    def set_joint(self, body: str, joint: str, value: float) -> None:
        body_id = self.bodies[body]
        p.resetJointState(body_id, self._joints[body_id][joint], value, physicsClientId=self.client)

    def joint(self, body: str, joint: str) -> float:
        body_id = self.bodies[body]
        return float(
            p.getJointState(body_id, self._joints[body_id][joint], physicsClientId=self.client)[0]
        )

    def link_pose(self, link: str, body: str | None = None) -> Pose:
        """X_WL of a robot link (or of a link of `body`), its URDF link frame."""
        body_id = self.robot if body is None else self.bodies[body]
        index = self._links[body_id][link]
        state = p.getLinkState(
            body_id, index, computeForwardKinematics=True, physicsClientId=self.client
        )
        return Pose.from_pybullet(state[4], state[5])

    @property
    def robot_links(self) -> Mapping[str, int]:
        return self._links[self.robot]

    def grasp_pose(self) -> Pose:
        """X_WG: the grasp frame between the fingertips."""
        return self.link_pose(HAND_LINK) @ X_HandGrasp

    def arm_limits(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The arm joints' lower and upper limits (radians), from the URDF."""
        return self._arm_limits

    def grasp_jacobian(self) -> NDArray[np.float64]:
        """6 x 7: the grasp frame's linear (rows 0-2) and angular (rows 3-5) velocity in the
        world frame per unit velocity of each arm joint, at the current configuration."""
        movable = self._movable
        states = p.getJointStates(self.robot, movable, physicsClientId=self.client)
        positions = [float(s[0]) for s in states]
        zeros = [0.0] * len(movable)
        linear, angular = p.calculateJacobian(
            self.robot,
            self._links[self.robot][HAND_LINK],
            list(X_HandGrasp.xyz),
            positions,
            zeros,
            zeros,
            physicsClientId=self.client,
        )
        columns = [movable.index(i) for i in self.arm]
        return np.vstack([np.asarray(linear)[:, columns], np.asarray(angular)[:, columns]])

    # -- control --

    def arm_velocities(self) -> tuple[float, ...]:
        states = p.getJointStates(self.robot, self.arm, physicsClientId=self.client)
        return tuple(float(s[1]) for s in states)

    def drive_arm(
        self,
        q: Sequence[float],
        qd: Sequence[float],
        *,
        position_gain: float,
        velocity_gain: float,
        forces: Sequence[float],
    ) -> None:
        """Command the arm's motors (position control with a velocity feed-forward) until the
        next command; `step` advances the physics."""
        p.setJointMotorControlArray(
            self.robot,
            self.arm,
            p.POSITION_CONTROL,
            targetPositions=[float(v) for v in q],
            targetVelocities=[float(v) for v in qd],
            positionGains=[position_gain] * len(self.arm),
            velocityGains=[velocity_gain] * len(self.arm),
            forces=[float(f) for f in forces],
            physicsClientId=self.client,
        )

    def drive_gripper(self, width: float, force: float) -> None:
        """Command both fingers towards an opening of `width`, pushing with at most `force`
        newtons each (closing on an object stalls them against it)."""
        p.setJointMotorControlArray(
            self.robot,
            self.fingers,
            p.POSITION_CONTROL,
            targetPositions=[width / 2] * 2,
            forces=[force] * 2,
            physicsClientId=self.client,
        )

    # -- collisions --

    def robot_distances(self, max_distance: float) -> dict[str, float]:
        """For each body within `max_distance` of the robot's moving links, the signed distance
        (< 0: overlap). The base link, bolted to the table, does not count (Drake filters it)."""
        result = {}
        for name, body_id in self.bodies.items():
            points = p.getClosestPoints(
                self.robot, body_id, max_distance, physicsClientId=self.client
            )
            distances = [float(point[8]) for point in points if point[3] != -1]
            if distances:
                result[name] = min(distances)
        return result

    def state_layout(self) -> tuple[tuple[str, int], ...]:
        """(name, size) of each part of `state`: the arm, the fingers, each object's pose
        (x y z, then the quaternion w x y z) and each fixture joint."""
        layout = [("arm", len(self.arm)), ("fingers", 2)]
        layout += [(f"{b.name}_pose", 7) for b in self.spec.objects]
        layout += [
            (f"{b.name}.{link.name}_joint", 1) for b in self.spec.fixtures for link in b.links[1:]
        ]
        return tuple(layout)

    def state(self) -> NDArray[np.float64]:
        """The configuration of everything as one vector (see `state_layout`); velocities are
        not part of it (a restored world starts at rest)."""
        values: list[float] = [*self.arm_positions(), *self.finger_positions()]
        for body in self.spec.objects:
            pose = self.pose(body.name)
            values += [*pose.xyz, *pose.wxyz]
        for body in self.spec.fixtures:
            values += [self.joint(body.name, f"{link.name}_joint") for link in body.links[1:]]
        return np.array(values)

    def set_state(self, state: NDArray[np.float64]) -> None:
        """Put everything as `state` (from `state`) says, at rest."""
        expected = sum(size for _, size in self.state_layout())
        if len(state) != expected:
            raise ValueError(f"a state of {self.spec.name} has {expected} values, not {len(state)}")
        values = [float(v) for v in state]
        self.set_arm(values[: len(self.arm)])
        at = len(self.arm)
        for index, value in zip(self.fingers, values[at : at + 2], strict=True):
            p.resetJointState(self.robot, index, value, physicsClientId=self.client)
        at += 2
        for body in self.spec.objects:
            xyz, wxyz = values[at : at + 3], values[at + 3 : at + 7]
            self.set_pose(body.name, Pose(tuple(xyz), tuple(wxyz)))  # type: ignore[arg-type]
            at += 7
        for body in self.spec.fixtures:
            for link in body.links[1:]:
                self.set_joint(body.name, f"{link.name}_joint", values[at])
                at += 1

    @contextlib.contextmanager
    def snapshot(self) -> Iterator[Callable[[], None]]:
        """The simulation as it is now, velocities and contacts included (unlike `state`);
        the function yielded puts the world back to it, as often as called. Motor commands
        are not part of it: the next control step sets them."""
        saved = p.saveState(physicsClientId=self.client)
        try:
            yield lambda: p.restoreState(stateId=saved, physicsClientId=self.client)
        finally:
            p.removeState(saved, physicsClientId=self.client)

    def top(self, name: str) -> float:
        """The highest z of body `name`'s collision shapes (every link)."""
        body_id = self.bodies[name]
        links = range(-1, p.getNumJoints(body_id, physicsClientId=self.client))
        return float(max(p.getAABB(body_id, i, physicsClientId=self.client)[1][2] for i in links))

    def finger_contacts(self) -> set[str]:
        """The bodies in contact with either finger."""
        fingers = {self._links[self.robot][f] for f in FINGER_LINKS}
        touching = set()
        for name, body_id in self.bodies.items():
            points = p.getContactPoints(self.robot, body_id, physicsClientId=self.client)
            if any(point[3] in fingers for point in points):
                touching.add(name)
        return touching

    def touching(self, a: str, b: str, distance: float = 0.002) -> bool:
        """Whether bodies `a` and `b` ("robot" for the robot) are within `distance` metres."""
        ids = [self.robot if n == "robot" else self.bodies[n] for n in (a, b)]
        return bool(p.getClosestPoints(ids[0], ids[1], distance, physicsClientId=self.client))

    def grasped(self, name: str) -> bool:
        """Whether either finger touches body `name` (within a millimetre)."""
        body = self.bodies[name]
        return any(
            p.getClosestPoints(
                self.robot,
                body,
                0.001,
                linkIndexA=self.robot_links[link],
                physicsClientId=self.client,
            )
            for link in FINGER_LINKS
        )

    def pinched(self, name: str, distance: float = 0.002) -> bool:
        """Whether both fingers touch body `name`: it is held."""
        body = self.bodies[name]
        return all(
            p.getClosestPoints(
                self.robot,
                body,
                distance,
                linkIndexA=self.robot_links[link],
                physicsClientId=self.client,
            )
            for link in FINGER_LINKS
        )

    def robot_collisions(self, padding: float = 0.0) -> list[str]:
        """The bodies some moving robot link is within `padding` of (penetrating when 0)."""
        return sorted(name for name, d in self.robot_distances(padding).items() if d < padding)

    def body_distances(self, name: str, max_distance: float) -> dict[str, float]:
        """For each other body (and "robot") within `max_distance` of body `name`, the signed
        distance. Bullet's shapes carry a collision margin: resting cylinders read about -1 mm."""
        body_id = self.bodies[name]
        result = {}
        for other, other_id in (("robot", self.robot), *self.bodies.items()):
            if other_id != body_id:
                points = p.getClosestPoints(
                    body_id, other_id, max_distance, physicsClientId=self.client
                )
                if points:
                    result[other] = min(float(point[8]) for point in points)
        return result

    def body_collisions(self, name: str, padding: float = 0.0) -> list[str]:
        """The other bodies (and "robot") that body `name` is within `padding` of."""
        return sorted(
            other
            for other, d in self.body_distances(name, max(padding, 0.0)).items()
            if d < padding
        )

    # -- physics and pictures --

    def step(self, steps: int = 1) -> None:
        for _ in range(steps):
            p.stepSimulation(physicsClientId=self.client)
            self.steps += 1
            for hook in self.step_hooks:
                hook(self)

    def render(self, camera: Camera | None = None) -> NDArray[np.uint8]:
        """An RGB image (height x width x 3) from PyBullet's TinyRenderer (works headless)."""
        camera = camera or Camera()
        view, projection = camera.matrices()
        _, _, rgba, _, _ = p.getCameraImage(
            camera.width,
            camera.height,
            view,
            projection,
            renderer=p.ER_TINY_RENDERER,
            physicsClientId=self.client,
        )
        return np.asarray(rgba, dtype=np.uint8).reshape(camera.height, camera.width, 4)[:, :, :3]

    def close(self) -> None:
        if self.client >= 0:
            p.disconnect(physicsClientId=self.client)
            self.client = -1
            self._folder.cleanup()

    def __enter__(self) -> PyBulletWorld:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
