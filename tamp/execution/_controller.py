"""Following joint trajectories and working the gripper in PyBullet, at the physics rate.

The arm runs under position control with a velocity feed-forward, the Panda's torque limits
and gains that track a gentle trapezoidal profile to a few milliradians; the fingers close by
position control against a force limit, so an object is held by friction, not by a constraint.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tamp.motion import JointLimits, TimedTrajectory, retime
from worlds.pybullet_world import PyBulletWorld
from worlds.robot import HAND_LINK, X_HandGrasp

PANDA_TORQUES = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)
"""N m, from the Panda's URDF."""


@dataclass(frozen=True)
class ControllerConfig:
    rate: float = 240.0
    """Hz: one command per physics step."""
    position_gain: float = 0.3
    """PyBullet's position gain (its error term's weight, not a stiffness in N m/rad)."""
    velocity_gain: float = 1.0
    torques: tuple[float, ...] = PANDA_TORQUES
    limits: JointLimits = field(default_factory=JointLimits)
    """The retiming limits of every trajectory."""
    settle_steps: int = 60
    """Steps holding the last configuration after a trajectory ends (0.25 s at 240 Hz)."""
    grip_force: float = 40.0
    """Newtons each finger pushes with when closing."""
    grip_steps: int = 120
    """Steps to close or open the fingers."""


@dataclass(frozen=True)
class Tracking:
    """How closely a trajectory was followed."""

    duration: float
    """Seconds of the trajectory (settling excluded)."""
    max_joint_error: float
    """Radians: the largest error of any joint at any step."""
    final_joint_error: float
    """Radians: the largest joint error after settling."""
    max_position_error: float
    """Metres: the grasp frame's largest distance from where the plan had it."""


def follow(
    world: PyBulletWorld,
    path: tuple[tuple[float, ...], ...],
    config: ControllerConfig,
    *,
    gripper: tuple[float, float] | None = None,
) -> Tracking:
    """Run the retimed `path` from the arm's current state; the gripper keeps `gripper`
    (width, force) as its command meanwhile."""
    trajectory: TimedTrajectory = retime(path, config.limits)
    positions, velocities = trajectory.at_rate(config.rate)
    stay = np.repeat(positions[-1:], config.settle_steps, axis=0)
    commands = np.concatenate([positions, stay])
    speeds = np.concatenate([velocities, np.zeros_like(stay)])
    planned_hand = _hand_positions(world, positions)
    joint_error = position_error = 0.0
    for step, (q, qd) in enumerate(zip(commands, speeds, strict=True)):
        world.drive_arm(
            q,
            qd,
            position_gain=config.position_gain,
            velocity_gain=config.velocity_gain,
            forces=config.torques,
        )
        if gripper is not None:
            world.drive_gripper(*gripper)
        world.step()
        actual = np.array(world.arm_positions())
        joint_error = max(joint_error, float(np.abs(actual - q).max()))
        if step < len(planned_hand) and step % 8 == 0:  # every 33 ms: FK is not free
            hand = np.array((world.link_pose(HAND_LINK) @ X_HandGrasp).xyz)
            position_error = max(position_error, float(np.linalg.norm(hand - planned_hand[step])))
    final = float(np.abs(np.array(world.arm_positions()) - commands[-1]).max())
    return Tracking(trajectory.duration, joint_error, final, position_error)


def _hand_positions(world: PyBulletWorld, positions: np.ndarray) -> np.ndarray:
    """The grasp frame's planned positions (every step; computed on a scratch copy of the arm
    state, then restored)."""
    saved = world.arm_positions(), world.arm_velocities()
    planned = []
    for k, q in enumerate(positions):
        if k % 8:
            planned.append(np.zeros(3))
            continue
        world.set_arm(q)
        planned.append(np.array((world.link_pose(HAND_LINK) @ X_HandGrasp).xyz))
    world.set_arm(saved[0], saved[1])
    return np.array(planned)


def hold(
    world: PyBulletWorld, config: ControllerConfig, steps: int, gripper: tuple[float, float]
) -> None:
    """Keep the arm where it is while the gripper moves to `gripper` (width, force)."""
    q = world.arm_positions()
    for _ in range(steps):
        world.drive_arm(
            q,
            (0.0,) * len(q),
            position_gain=config.position_gain,
            velocity_gain=config.velocity_gain,
            forces=config.torques,
        )
        world.drive_gripper(*gripper)
        world.step()
