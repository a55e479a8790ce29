"""The kinematic samplers as stream bindings for the robot tasks' ``stream.pddl`` files.

A `RobotStreams` is bound to one world (`Scene`); its methods are the bindings. Values: object
and fixture names are strings, poses are `worlds.pose.Pose`, grasps `Grasp`, configurations are
tuples of the arm's seven joint positions, trajectories `Trajectory`. The learned actions' start
states come from `PreActionSpec`s: where the held object should be relative to a fixture frame.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field

import numpy as np

from tamp.kinematics._collisions import Attachment, CollisionChecker
from tamp.kinematics._grasps import Grasp, sample_grasps
from tamp.kinematics._ik import IkConfig, Kinematics
from tamp.kinematics._placements import sample_above, sample_placements
from worlds.drake_world import DrakeWorld
from worlds.pose import IDENTITY, Pose
from worlds.spec import Region, WorldSpec

Conf = tuple[float, ...]

UNKNOWN_CONF = "qhat"
"""The configuration a learned action ends in, unknown until it runs (a PDDL constant)."""


@dataclass(frozen=True)
class Trajectory:
    """A joint-space path; `unknown_start` when it leaves from a learned action's end, which
    the executor replaces by the observed configuration when it replans."""

    path: tuple[Conf, ...]
    unknown_start: bool = False


@dataclass(frozen=True)
class PreActionSpec:
    """Where a held object starts a learned action: its frame above fixture frame
    `X_FT` (`fixture`'s base frame times `X_FT`), within `radius`, `height` above, yawed by one
    of `yaws` (plus up to `yaw_noise`)."""

    fixture: str
    X_FT: Pose = IDENTITY
    height: tuple[float, float] = (0.02, 0.05)
    radius: float = 0.005
    yaws: tuple[float, ...] = (0.0,)
    yaw_noise: float = 0.05
    link: str = "base"
    """The fixture link the frame is on (a hinged lid, a drawer)."""


@dataclass
class Scene:
    """The world handle the bindings share: the spec, the Drake model, its checker and IK."""

    spec: WorldSpec
    world: DrakeWorld
    checker: CollisionChecker
    kinematics: Kinematics
    pre_actions: Mapping[str, PreActionSpec] = field(default_factory=dict)
    """Per learned action name."""
    grasp_parts: Mapping[str, str] = field(default_factory=dict)
    """Objects grasped by a named part only (the nut by its handle)."""
    ik: IkConfig = field(default_factory=IkConfig)

    @classmethod
    def build(cls, spec: WorldSpec, **options: object) -> Scene:
        world = DrakeWorld(spec)
        checker = CollisionChecker(world)
        return cls(spec, world, checker, Kinematics(checker), **options)  # type: ignore[arg-type]

    def set_poses(self, poses: Mapping[str, Pose]) -> None:
        for name, pose in poses.items():
            self.world.set_pose(name, pose)


class RobotStreams:
    def __init__(self, scene: Scene) -> None:
        self.scene = scene

    def sample_grasp(self, obj: str, rng: np.random.Generator) -> Iterator[tuple[Grasp]]:
        body = self.scene.spec.body(obj)
        for grasp in sample_grasps(body, rng, kind="top", part=self.scene.grasp_parts.get(obj)):
            yield (grasp,)

    def inverse_kinematics(
        self, obj: str, X_WO: Pose, grasp: Grasp, rng: np.random.Generator
    ) -> tuple[Conf] | None:
        X_WG = X_WO @ grasp.X_GO.inverse()
        result = self.scene.kinematics.solve(X_WG, rng, ignore=(obj,), config=self.scene.ik)
        return (result.q,) if result.solved else None

    def plan_free_motion(self, q1: Conf | str, q2: Conf | str) -> tuple[Trajectory] | None:
        return (_straight(q1, q2),)

    def plan_holding_motion(
        self, q1: Conf | str, q2: Conf | str, obj: str, grasp: Grasp
    ) -> tuple[Trajectory] | None:
        return (_straight(q1, q2),)

    def sample_placement(
        self, obj: str, region: Region, rng: np.random.Generator
    ) -> Iterator[tuple[Pose]]:
        for pose in sample_placements(self.scene.spec.body(obj), region, rng):
            yield (pose,)

    def pre_action(self, action: str) -> object:
        """The binding of the stream that samples `action`'s start states."""
        spec = self.scene.pre_actions[action]

        def sample(
            obj: str, grasp: Grasp, fixture: str, rng: np.random.Generator
        ) -> Iterator[tuple[Conf] | None]:
            scene = self.scene
            target = scene.world.link_pose(spec.link, fixture) @ spec.X_FT
            for X_WO in sample_above(
                target,
                rng,
                height=spec.height,
                radius=spec.radius,
                yaw=(-spec.yaw_noise, spec.yaw_noise),
            ):
                X_WO = X_WO @ Pose.from_rpy(
                    rpy=(0, 0, spec.yaws[int(rng.integers(len(spec.yaws)))])
                )
                X_WG = X_WO @ grasp.X_GO.inverse()
                result = scene.kinematics.solve(
                    X_WG, rng, attachment=Attachment(obj, grasp.X_GO), config=scene.ik
                )
                yield (result.q,) if result.solved else None

        return sample


def _straight(q1: Conf | str, q2: Conf | str) -> Trajectory:
    """A straight-line placeholder until motion planning replaces it."""
    start_unknown = isinstance(q1, str)
    path = tuple(q for q in (q1, q2) if not isinstance(q, str))
    return Trajectory(path, start_unknown)


def yaw_symmetries(order: int) -> tuple[float, ...]:
    """Yaws of an object with `order`-fold symmetry about the vertical (4 for a square nut)."""
    return tuple(2 * math.pi * k / order for k in range(order))
