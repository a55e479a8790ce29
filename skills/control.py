"""How a policy's action moves the robot: a 7-D command at 20 Hz, turned into joint targets.

An action is ``(dx, dy, dz, rx, ry, rz, grip)`` in [-1, 1]: a translation of the grasp frame G in
the world frame (scaled by `ControlConfig.max_translation`), a rotation of G about world axes
given as a rotation vector (scaled by `max_rotation`), and the gripper (> 0 closes, <= 0
opens). Each action is held for one control period: one damped-least-squares step of the
grasp-frame Jacobian gives the arm's joint targets, and the physics runs under position control
until the next action, as robosuite's operational-space controller does with deltas from the
measured pose.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from tamp.execution import ControllerConfig
from worlds.pybullet_world import PyBulletWorld
from worlds.robot import MAX_FINGER_WIDTH

ACTION_DIM = 7
"""dx, dy, dz, rx, ry, rz, grip."""


@dataclass(frozen=True)
class ControlConfig:
    rate: float = 20.0
    """Hz: actions per second of simulated time."""
    physics_rate: float = 240.0
    """Hz of the physics: each action is held for physics_rate / rate steps."""
    max_translation: float = 0.015
    """Metres the grasp frame moves per action at |d| = 1 (0.3 m/s at 20 Hz)."""
    max_rotation: float = 0.15
    """Radians the grasp frame turns per action at |r| = 1."""
    damping: float = 0.02
    """Damping of the least-squares step (in metres and radians): keeps it bounded near
    singular configurations."""
    arm: ControllerConfig = field(default_factory=ControllerConfig)
    """Gains, torques and grip force (the same as for planned trajectories)."""

    @property
    def substeps(self) -> int:
        return max(1, round(self.physics_rate / self.rate))


def rotation_vector(R: NDArray[np.float64]) -> NDArray[np.float64]:
    """The rotation vector (axis times angle, radians) of rotation matrix `R`."""
    cosine = np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0)
    angle = float(np.arccos(cosine))
    axis = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    if angle < 1e-6:
        return axis / 2.0
    if angle > np.pi - 1e-4:  # near pi the skew part vanishes: read the axis off R + I
        column = int(np.argmax(np.diag(R)))
        vector = (R[:, column] + np.eye(3)[column]) / np.sqrt(2.0 * (1.0 + R[column, column]))
        return np.asarray(vector * angle, dtype=np.float64)
    return np.asarray(axis * angle / (2.0 * np.sin(angle)), dtype=np.float64)


def joint_targets(
    world: PyBulletWorld, twist: NDArray[np.float64], config: ControlConfig
) -> NDArray[np.float64]:
    """Arm joint targets that move the grasp frame by `twist` (metres, then a rotation vector)."""
    J = world.grasp_jacobian()
    damping = config.damping**2 * np.eye(6)
    step = J.T @ np.linalg.solve(J @ J.T + damping, twist)
    lower, upper = world.arm_limits()
    return np.asarray(np.clip(np.array(world.arm_positions()) + step, lower, upper))


def apply_action(world: PyBulletWorld, action: NDArray[np.float64], config: ControlConfig) -> None:
    """Hold `action` for one control period."""
    command = np.clip(np.asarray(action, dtype=float).reshape(ACTION_DIM), -1.0, 1.0)
    twist = np.concatenate(
        [command[:3] * config.max_translation, command[3:6] * config.max_rotation]
    )
    q = joint_targets(world, twist, config)
    width = 0.0 if command[6] > 0 else MAX_FINGER_WIDTH
    arm = config.arm
    targets, zeros = q.tolist(), [0.0] * len(q)
    for _ in range(config.substeps):
        world.drive_arm(
            targets,
            zeros,
            position_gain=arm.position_gain,
            velocity_gain=arm.velocity_gain,
            forces=arm.torques,
        )
        world.drive_gripper(width, arm.grip_force)
        world.step()


def servo_action(
    world: PyBulletWorld,
    X_WG_goal_xyz: NDArray[np.float64],
    R_WG_goal: NDArray[np.float64],
    grip: float,
    config: ControlConfig,
    gain: float = 1.0,
) -> NDArray[np.float64]:
    """The action that moves the grasp frame towards a goal pose, proportionally, saturated."""
    X_WG = world.grasp_pose()
    translation = (X_WG_goal_xyz - np.array(X_WG.xyz)) * gain / config.max_translation
    rotation = rotation_vector(R_WG_goal @ X_WG.rotation().T) * gain / config.max_rotation
    return np.concatenate([_saturate(translation), _saturate(rotation), [grip]])


def _saturate(vector: NDArray[np.float64]) -> NDArray[np.float64]:
    """`vector` scaled down to norm 1 if longer (keeps the direction, unlike clipping)."""
    norm = float(np.linalg.norm(vector))
    return vector / norm if norm > 1.0 else vector


def retreat(
    world: PyBulletWorld, distance: float, grip: float, config: ControlConfig, steps: int = 20
) -> None:
    """Raise the grasp frame `distance` metres straight up, orientation kept, the gripper
    commanded `grip` throughout (for at most `steps` control steps)."""
    X_WG = world.grasp_pose()
    goal = np.array(X_WG.xyz) + np.array([0.0, 0.0, distance])
    _servo_to(world, goal, X_WG.rotation(), grip, config, steps)


def let_go(world: PyBulletWorld, distance: float, config: ControlConfig, steps: int = 20) -> None:
    """Open the fingers, then back the grasp frame `distance` metres out along its approach axis
    (orientation kept), for at most `steps` control steps in all."""
    X_WG = world.grasp_pose()
    opening = 6
    release = np.zeros(ACTION_DIM)
    release[6] = -1.0
    for _ in range(opening):
        apply_action(world, release, config)
    goal = np.array(X_WG.xyz) - X_WG.rotation()[:, 2] * distance
    _servo_to(world, goal, X_WG.rotation(), -1.0, config, steps - opening)


def _servo_to(
    world: PyBulletWorld,
    goal: NDArray[np.float64],
    R_WG: NDArray[np.float64],
    grip: float,
    config: ControlConfig,
    steps: int,
) -> None:
    """Servo the grasp frame to within 5 mm of `goal`, for at most `steps` control steps."""
    for _ in range(steps):
        if float(np.linalg.norm(goal - np.array(world.grasp_pose().xyz))) < 0.005:
            break
        apply_action(world, servo_action(world, goal, R_WG, grip, config), config)
