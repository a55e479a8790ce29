"""Running a plan's classical actions in PyBullet: moves follow their trajectories, picks and
places follow their approach paths and work the gripper, and each is checked afterwards."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field, replace
from typing import Any

from tamp.execution._controller import ControllerConfig, Tracking, follow, hold
from tamp.kinematics import Grasp, Trajectory
from tamp.streams import Deferred, PlanAction
from worlds.pybullet_world import PyBulletWorld
from worlds.robot import MAX_FINGER_WIDTH


class StepStatus(enum.Enum):
    DONE = "done"
    FAILED = "failed"


@dataclass(frozen=True)
class ExecutionConfig:
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    holding_speed: float = 0.5
    """Fraction of the controller's speed and acceleration for motions holding an object: a
    friction grip on a long object (Tool Hang's frame) slips under fast turns."""
    max_final_error: float = 0.02
    """Radians: a trajectory whose end is missed by more than this on any joint failed."""
    max_grasp_turn: float = 0.5
    """Radians a held object may turn in the hand over a holding motion before the motion
    counts as failed: the learned action after it was planned for the grasp it started with
    (a Tool Hang frame that swung 75 degrees sent the insert expert into the joint limits).
    Turns of up to 15 degrees are common and the skills absorb them."""


@dataclass(frozen=True)
class StepReport:
    action: str
    args: tuple[str, ...]
    status: StepStatus
    reason: str = ""
    tracking: tuple[Tracking, ...] = ()
    """One entry per trajectory the action ran (a pick runs two: down and up)."""

    @property
    def done(self) -> bool:
        return self.status is StepStatus.DONE


def execute_classical(
    world: PyBulletWorld, action: PlanAction, role: str, config: ExecutionConfig
) -> StepReport:
    """Run one classical action, in its `role` (`ROLES`), from the world's current state."""
    runner = _RUNNERS.get(role)
    if runner is None:
        raise ValueError(f"'{role}' is not a classical role ({', '.join(_RUNNERS)})")
    tracking: list[Tracking] = []
    reason = runner(world, action.values, config, tracking)
    status = StepStatus.FAILED if reason else StepStatus.DONE
    return StepReport(action.name, action.args, status, reason, tuple(tracking))


def _run(
    world: PyBulletWorld,
    trajectory: Trajectory | Deferred,
    config: ExecutionConfig,
    tracking: list[Tracking],
    gripper: tuple[float, float],
    *,
    reverse: bool = False,
    speed: float = 1.0,
) -> str:
    if isinstance(trajectory, Deferred):
        return "the plan left this trajectory to a replan (it follows a learned action)"
    if trajectory.unknown_start:
        return "the trajectory starts where a learned action ended (replan from there)"
    path = trajectory.path[::-1] if reverse else trajectory.path
    controller = config.controller
    if speed != 1.0:
        limits = replace(controller.limits, scale=controller.limits.scale * speed)
        controller = replace(controller, limits=limits)
    result = follow(world, path, controller, gripper=gripper)
    tracking.append(result)
    if result.final_joint_error > config.max_final_error:
        return f"missed the trajectory's end by {result.final_joint_error:.3f} rad"
    return ""


def _open(grasp: Grasp | None, config: ExecutionConfig) -> tuple[float, float]:
    """Wide open with an empty hand; around a grasp, as IK planned the approach."""
    return (MAX_FINGER_WIDTH if grasp is None else grasp.opening), config.controller.grip_force


def _closed(config: ExecutionConfig) -> tuple[float, float]:
    return 0.0, config.controller.grip_force


def _move(
    world: PyBulletWorld, values: tuple[Any, ...], config: ExecutionConfig, tracking: list[Tracking]
) -> str:
    _, trajectory, _ = values
    return _run(world, trajectory, config, tracking, _open(None, config))


def _move_holding(
    world: PyBulletWorld, values: tuple[Any, ...], config: ExecutionConfig, tracking: list[Tracking]
) -> str:
    _, trajectory, _, obj, grasp = values
    reason = _run(world, trajectory, config, tracking, _closed(config), speed=config.holding_speed)
    if not reason and not world.pinched(obj):
        return f"dropped {obj}"
    if not reason:
        X_GO = world.grasp_pose().inverse() @ world.pose(obj)
        turn = X_GO.angle_to(grasp.X_GO)
        if turn > config.max_grasp_turn:
            return f"{obj} turned {math.degrees(turn):.0f} degrees in the hand"
    return reason


def _pick(
    world: PyBulletWorld, values: tuple[Any, ...], config: ExecutionConfig, tracking: list[Tracking]
) -> str:
    obj, _, grasp, _, approach = values
    reason = _run(world, approach, config, tracking, _open(grasp, config))
    if reason:
        return reason
    hold(world, config.controller, config.controller.grip_steps, _closed(config))
    if not world.pinched(obj):
        return f"the fingers closed without {obj} between them"
    reason = _run(world, approach, config, tracking, _closed(config), reverse=True)
    if not reason and not world.pinched(obj):
        return f"{obj} slipped out while lifting"
    return reason


def _place(
    world: PyBulletWorld, values: tuple[Any, ...], config: ExecutionConfig, tracking: list[Tracking]
) -> str:
    obj, X_WO, grasp, _, approach = values
    reason = _run(world, approach, config, tracking, _closed(config))
    if reason:
        return reason
    hold(world, config.controller, config.controller.grip_steps, _open(grasp, config))
    reason = _run(world, approach, config, tracking, _open(grasp, config), reverse=True)
    if reason:
        return reason
    if world.pinched(obj):
        return f"{obj} stayed in the hand"
    if world.pose(obj).distance_to(X_WO) > 0.03:
        return f"{obj} came to rest {world.pose(obj).distance_to(X_WO):.3f} m from its placement"
    return ""


_RUNNERS = {"move": _move, "move_holding": _move_holding, "pick": _pick, "place": _place}
