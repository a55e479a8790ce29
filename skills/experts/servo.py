"""The scripted expert of a learned action that carries the held object to its place: insert,
hang, place-on.

It reads its targets from the task's `PreActionSpec` relative to the holder's *actual* pose (a
frame that went into its stand a little off is hung on where it is): the line-up pose (the
spec's start frame, raised to the height the object starts at when it goes in from above), then
the outcome pose. Phases: line up, move in along the line, open the fingers, back off along the gripper's
axis. Gaussian noise on every action stands in for a human operator's imprecision.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from skills.control import ControlConfig, rotation_vector, servo_action
from skills.observation import Observation
from skills.section import Section
from tamp.errors import require
from tamp.kinematics import PreActionSpec
from worlds.pose import IDENTITY, Pose
from worlds.pybullet_world import PyBulletWorld


@dataclass(frozen=True)
class ExpertConfig:
    noise: float = 0.05
    """Standard deviation of the Gaussian noise added to each action component."""
    line_up_tolerance: float = 0.002
    """Metres of the object's distance from the line-up pose before it moves in."""
    angle_tolerance: float = 0.05
    """Radians of the object's rotation error before it moves in."""
    speed: float = 0.5
    """Fraction of the top speed used moving in."""
    gain: float = 0.5
    """Fraction of the pose error the servo corrects per step (below 1 it does not overshoot
    the arm's lag)."""
    turn_speed: float = 0.4
    """Fraction of the top turning speed used while carrying the object."""
    release_steps: int = 6
    back_off: float = 0.06
    """Metres the gripper backs off along its axis after letting go."""
    stall_steps: int = 4
    """Steps without progress (under 1 mm each) moving in before it lets go anyway."""
    control: ControlConfig = field(default_factory=ControlConfig)

    def __post_init__(self) -> None:
        for option in ("gain", "turn_speed", "speed"):
            require(0.0 < getattr(self, option) <= 1.0, self, option, "in (0, 1]")


def holder_frame(world: PyBulletWorld, spec: PreActionSpec, holder: str) -> Pose:
    """X_WH: the frame the spec's poses are given in (the holder's base or one of its links)."""
    if spec.link == "base":
        return world.pose(holder)
    return world.link_pose(spec.link, holder)


def _without_yaw(R_goal: NDArray[np.float64], R_now: NDArray[np.float64]) -> NDArray[np.float64]:
    """`R_goal` turned about the world vertical to the yaw of `R_now` (for objects whose yaw does
    not matter: a round pod, a mug on a round spot)."""
    error = rotation_vector(R_now @ R_goal.T)
    yaw = error[2]
    c, s = math.cos(yaw), math.sin(yaw)
    turn = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return np.asarray(turn @ R_goal)


class ServoExpert:
    def __init__(self, spec: PreActionSpec, config: ExpertConfig | None = None) -> None:
        if spec.outcome is None or not spec.holding:
            raise ValueError("a servo expert carries a held object to an outcome pose")
        self.spec = spec
        self.config = config or ExpertConfig()
        self.rng = np.random.default_rng(0)
        self.phase = "line up"
        self.height = 0.0
        self.counter = 0
        self.best = math.inf
        self.stalled = 0
        self.back_off_from: Pose | None = None
        self.turn = IDENTITY

    def reset(self, section: Section, rng: np.random.Generator) -> None:
        self.section = section
        self.rng = rng
        self.phase = "line up"
        self.counter = 0
        self.best = math.inf
        self.back_off_from = None
        self.height = 0.0
        self.stalled = 0
        self.turn = IDENTITY

    def _targets(self, world: PyBulletWorld) -> tuple[Pose, Pose, Pose]:
        """X_WO now, at the line-up pose and at the outcome."""
        X_WH = holder_frame(world, self.spec, self.section.holder)
        assert self.spec.outcome is not None
        assert self.section.held is not None
        X_WO = world.pose(self.section.held)
        outcome = X_WH @ self.spec.outcome @ self.turn
        x, y, z = (X_WH @ self.spec.X_HT).xyz
        # Lined up means oriented as it will end: the spec's start frame only places it.
        return X_WO, Pose((x, y, z + self.height), outcome.wxyz), outcome

    def _start_height(self, X_WO: Pose, line_up: Pose, outcome: Pose) -> float:
        """How far above the spec's start frame to line up: the height the section starts at
        (within the spec's range: the plan put the object there) when the object goes in from
        above; none for one that goes in sideways (a ring onto an arm)."""
        start = line_up.xyz[2] - self.height
        frame = np.array([line_up.xyz[0], line_up.xyz[1], start])
        reach = float(np.linalg.norm(np.array(outcome.xyz) - frame))
        drop = start - outcome.xyz[2]
        if reach >= 0.001 and drop <= 0.7 * reach:  # a start frame apart from the outcome
            return 0.0
        low, high = self.spec.height
        return float(np.clip(X_WO.xyz[2] - start, low, high))

    def _nearest_symmetry(self, X_WO: Pose, outcome: Pose) -> Pose:
        """The turn about the object's vertical, among its symmetries (`PreActionSpec.yaws`),
        that brings the outcome closest to how the object is held: the plan may have lined a
        square piece up a quarter turn from the nominal outcome, and turning it back would run
        the wrist into its joint limit."""
        turns = [Pose.from_rpy(rpy=(0, 0, yaw - self.spec.yaws[0])) for yaw in self.spec.yaws]
        return min(turns, key=lambda turn: (outcome @ turn).angle_to(X_WO))

    def act(self, observation: Observation, world: PyBulletWorld) -> NDArray[np.float64]:
        config = self.config
        X_WG = world.grasp_pose()
        X_WO, line_up, outcome = self._targets(world)
        if self.phase == "line up" and self.counter == 0:
            self.height = self._start_height(X_WO, line_up, outcome)
            self.turn = self._nearest_symmetry(X_WO, outcome)
            X_WO, line_up, outcome = self._targets(world)
        X_OG = X_WO.inverse() @ X_WG
        free_yaw = self.spec.yaw_noise >= math.pi / 2
        action: NDArray[np.float64]
        if self.phase in ("line up", "move in"):
            target = line_up if self.phase == "line up" else outcome
            R_goal = target.rotation()
            if free_yaw:
                R_goal = _without_yaw(R_goal, X_WO.rotation())
            X_WG_goal = (
                Pose.from_matrix(
                    np.block(
                        [
                            [R_goal, np.array(target.xyz)[:, None]],
                            [np.zeros((1, 3)), np.ones((1, 1))],
                        ]
                    )
                )
                @ X_OG
            )
            action = servo_action(
                world,
                np.array(X_WG_goal.xyz),
                X_WG_goal.rotation(),
                1.0,
                config.control,
                config.gain,
            )
            if self.phase == "move in":
                # Along the line at a capped speed, across it at full gain: a pod drifting
                # sideways into its well's rim is corrected before it jams.
                error = np.array(target.xyz) - np.array(X_WO.xyz)
                axis = np.array(outcome.xyz) - np.array(line_up.xyz)
                axis /= max(float(np.linalg.norm(axis)), 1e-9)
                along = float(error @ axis)
                across = error - along * axis
                # Slowing down near the goal keeps the arm from ramming the object into it
                # (Bullet answers a deep penetration by flinging the object away).
                step = min(config.speed * config.control.max_translation, 0.002 + 0.5 * abs(along))
                motion = across + axis * float(np.clip(along, -step, step))
                action[:3] = np.clip(motion / config.control.max_translation, -1.0, 1.0)
            turn = float(np.linalg.norm(action[3:6]))
            if turn > config.turn_speed:
                action[3:6] *= config.turn_speed / turn
            distance = float(np.linalg.norm(np.array(X_WO.xyz) - np.array(target.xyz)))
            angle = float(np.linalg.norm(rotation_vector(R_goal @ X_WO.rotation().T)))
            self.counter += 1
            if self.phase == "line up":
                if distance < config.line_up_tolerance and angle < config.angle_tolerance:
                    self.phase, self.best, self.stalled = "move in", math.inf, 0
            else:
                if distance < self.best - 0.001:
                    self.best, self.stalled = distance, 0
                else:
                    self.stalled += 1
                # Let go at the goal, when stuck, or when the fingers meet something (the rim of
                # a well the object fits but they do not): it drops the rest of the way.
                blocked = bool(world.finger_contacts() - {self.section.held})
                if distance < 0.003 or self.stalled >= config.stall_steps or blocked:
                    self.phase, self.counter = "release", 0
        elif self.phase == "release":
            action = np.zeros(7)
            action[6] = -1.0
            self.counter += 1
            if self.counter >= config.release_steps:
                self.phase, self.back_off_from = "back off", X_WG
        else:
            assert self.back_off_from is not None
            released = self.back_off_from
            goal = np.array(released.xyz) - released.rotation()[:, 2] * config.back_off
            action = servo_action(world, goal, released.rotation(), -1.0, config.control)
        noise = self.rng.normal(0.0, config.noise, 7)
        noise[6] = 0.0  # the gripper command is a decision, not a quantity
        return np.asarray(action + noise)
