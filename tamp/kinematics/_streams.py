"""The kinematic samplers as stream bindings for the robot tasks' ``stream.pddl`` files.

A `RobotStreams` is bound to one world (`Scene`); its methods are the bindings. Values: object
and fixture names are strings, poses are `worlds.pose.Pose`, grasps `Grasp`, configurations are
tuples of the arm's seven joint positions, trajectories `Trajectory`. The learned actions' start
states come from `PreActionSpec`s: where the held object should be relative to a fixture frame.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from itertools import chain, islice

import numpy as np

from tamp.errors import require
from tamp.kinematics._collisions import Attachment, CollisionChecker
from tamp.kinematics._grasps import Grasp, sample_grasps
from tamp.kinematics._ik import IkConfig, Kinematics
from tamp.kinematics._motion import arm_motion_problem, end_clearance
from tamp.kinematics._placements import sample_above, sample_placements
from tamp.motion import MotionConfig, MotionResult, plan_motion
from worlds.drake_world import DrakeWorld
from worlds.pose import IDENTITY, Pose
from worlds.robot import MAX_FINGER_WIDTH
from worlds.spec import Region, WorldSpec

Conf = tuple[float, ...]

_APPROACH_DEVIATION = 0.01
"""Metres the gripper may stray from the straight approach line (sampled along the path)."""

UNKNOWN_CONF = "qhat"
"""The configuration a learned action ends in, unknown until it runs (a PDDL constant)."""


@dataclass(frozen=True)
class Trajectory:
    """A joint-space path, straight segments between its waypoints, verified collision-free;
    `unknown_start` when it leaves from a learned action's end, which the executor never runs
    (it replans from the observed configuration)."""

    path: tuple[Conf, ...]
    unknown_start: bool = False


@dataclass(frozen=True)
class PreActionSpec:
    """The start and nominal end states of a learned action, relative to the frame of what it
    acts on (the holder H: a peg, a stand, a lid's link).

    With `holding`, the held object's frame starts at `X_HT` (within `radius`, `height` above,
    yawed by one of `yaws` plus up to `yaw_noise`) and ends at `outcome`; without (opening a
    drawer), the grasp frame G starts at `X_HT`.
    """

    X_HT: Pose = IDENTITY
    height: tuple[float, float] = (0.02, 0.05)
    radius: float = 0.005
    yaws: tuple[float, ...] = (0.0,)
    yaw_noise: float = 0.05
    link: str = "base"
    """The holder's link the frames are on (a hinged lid, a drawer); "base" for the holder's pose."""
    outcome: Pose | None = None
    """X_HO: where the object ends up, nominally (None if the action moves no object)."""
    holding: bool = True
    pinch: bool = False
    """With the hand empty: the fingers close on the link (a knob, a lid's edge) and carry it;
    otherwise they push it, closed into a fist."""
    standoff: float = 0.0
    """Without `holding`: metres G starts backed off from `X_HT` along its own z, where the
    fingers point. The fingertips reach 13.5 mm past G, so a start pinching a knob deep has them
    millimetres from the drawer's face, and the move there (planned to touch nothing, not to keep
    a margin) brushed it and stuck; the skill closes the rest."""
    base_rotation: Pose | None = None
    """G's orientation in the holder's base frame, kept while the link moves, instead of
    X_HT's (which turns with the link): the fingers hang straight down to push a lid shut from
    behind, where a hand turned with the open lid met the arm's joint limits."""

    def __post_init__(self) -> None:
        ok = self.standoff >= 0 and not (self.standoff > 0 and self.holding)
        require(ok, self, "standoff", "at least 0, and 0 when holding")


STREAM_MOTION = MotionConfig(timeout=2.0)
"""Motion planning inside streams: a failed call costs its whole budget, so it is short."""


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
    grasp_levers: Mapping[str, float] = field(default_factory=dict)
    """Objects grasped near their centre of mass: metres a grasp may be from it along the part
    (`sample_grasps`'s `lever`); the others anywhere on it."""
    lever_patience: int = 8
    """Grasps drawn within an object's lever before the rest of its part is drawn as well: on
    Tool Hang broad, the window of the frame's bar lay where every pick's IK failed (40 of 40),
    and the episode found no plan."""
    pick_ignores: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    """Fixtures the gripper may touch when picking an object (a drawer holding it: its state in
    the kinematic model is the initial one, closed)."""
    ik: IkConfig = field(default_factory=IkConfig)
    pre_action_margin: float = 0.15
    """Radians a learned action's start configuration keeps from every joint limit: the skill
    moves the arm from there, and a wrist started at its limit cannot turn the object to line
    it up."""
    motion: MotionConfig = STREAM_MOTION
    """Motion planning inside streams."""
    approach: float = 0.1
    """Metres the gripper backs off from a grasp along its approach axis."""
    holding_clearance: float = 0.005
    """Metres a holding motion keeps from everything away from its two ends (`Clearance`): a
    held object swings a few millimetres off its planned path (tracking error, the grasp
    settling), and a nut that grazed the peg on the way to it was knocked out of the hand."""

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
        self.motions: list[MotionResult] = []
        """Every motion query's result, for statistics."""

    def sample_grasp(self, obj: str, rng: np.random.Generator) -> Iterator[tuple[Grasp]]:
        body = self.scene.spec.body(obj)
        # From above where the object lies now (placements keep its orientation).
        R_WO = self.scene.world.pose(obj).rotation()
        part = self.scene.grasp_parts.get(obj)
        lever = self.scene.grasp_levers.get(obj, math.inf)
        grasps = sample_grasps(body, rng, kind="top", part=part, R_WO=R_WO, lever=lever)
        if math.isfinite(lever):
            anywhere = sample_grasps(body, rng, kind="top", part=part, R_WO=R_WO)
            grasps = chain(islice(grasps, self.scene.lever_patience), anywhere)
        for grasp in grasps:
            yield (grasp,)

    def inverse_kinematics(
        self, obj: str, X_WO: Pose, grasp: Grasp, rng: np.random.Generator
    ) -> tuple[Conf, Trajectory] | None:
        """The approach configuration (the gripper backed off along its approach axis) and the
        straight joint path from it to the grasp configuration, for picking and placing.

        The path is checked with the object where it lies and the fingers allowed to touch it;
        a place runs it with the object in hand, down onto where it will rest."""
        scene = self.scene
        with scene.world.preserved():
            scene.world.set_gripper(grasp.opening)  # as the executor will approach
            return self._pick_path(obj, X_WO, grasp, rng)

    def _pick_path(
        self, obj: str, X_WO: Pose, grasp: Grasp, rng: np.random.Generator
    ) -> tuple[Conf, Trajectory] | None:
        scene = self.scene
        X_WG = X_WO @ grasp.X_GO.inverse()
        # The fingers open wider than the grasp and stop above the table: nothing is ignored
        # but what the task says the pick may brush.
        ignore = scene.pick_ignores.get(obj, ())
        kinematics = scene.kinematics
        X_WA = X_WG @ Pose((0.0, 0.0, -scene.approach))
        # Grasp first, the approach seeded from it so the joint path stays close to the straight
        # Cartesian one. The configuration found at the grasp can sit by a joint limit from
        # which the arm cannot back off in a straight line (a pod in an opened drawer: 5 grasps
        # of 8); from above, where the arm is freer, the other way round often works.
        for grasp_first in (True, False):
            first, second = (X_WG, X_WA) if grasp_first else (X_WA, X_WG)
            solved = kinematics.solve(first, rng, ignore=ignore, config=scene.ik)
            if not solved.solved:
                return None
            seeded = kinematics.solve(
                second, rng, seed=solved.q, ignore=ignore, config=replace(scene.ik, restarts=0)
            )
            if not seeded.solved:
                continue
            q_grasp, q_approach = (solved.q, seeded.q) if grasp_first else (seeded.q, solved.q)
            if self._approach_free(q_approach, q_grasp, X_WA, X_WG, ignore):
                return q_approach, Trajectory((q_approach, q_grasp))
        return None

    def _approach_free(
        self, q_approach: Conf, q_grasp: Conf, X_WA: Pose, X_WG: Pose, ignore: Sequence[str]
    ) -> bool:
        """Whether the joint path between the two keeps the gripper on the straight line (it
        did not swing round) and is free of collisions, `ignore`d bodies apart."""
        scene = self.scene
        with arm_motion_problem(scene.kinematics, ignore=ignore) as problem:
            return self._straight(q_approach, q_grasp, X_WA, X_WG) and problem.segment_valid(
                q_approach, q_grasp, scene.motion.verify_resolution
            )

    def _straight(self, q1: Conf, q2: Conf, X_W1: Pose, X_W2: Pose) -> bool:
        """Whether the joint path from `q1` to `q2` keeps the grasp frame within
        `_APPROACH_DEVIATION` of the line between its ends."""
        a, b = np.array(X_W1.xyz), np.array(X_W2.xyz)
        for fraction in (0.25, 0.5, 0.75):
            q = np.array(q1) + fraction * (np.array(q2) - np.array(q1))
            point = np.array(self.scene.kinematics.forward(q).xyz)
            if np.linalg.norm(point - (a + fraction * (b - a))) > _APPROACH_DEVIATION:
                return False
        return True

    def plan_free_motion(
        self, q1: Conf | str, q2: Conf | str, rng: np.random.Generator
    ) -> tuple[Trajectory] | None:
        return self._motion(q1, q2, "", None, rng)

    def plan_holding_motion(
        self, q1: Conf | str, q2: Conf | str, obj: str, grasp: Grasp, rng: np.random.Generator
    ) -> tuple[Trajectory] | None:
        return self._motion(q1, q2, obj, grasp, rng)

    def _motion(
        self,
        q1: Conf | str,
        q2: Conf | str,
        obj: str,
        grasp: Grasp | None,
        rng: np.random.Generator,
    ) -> tuple[Trajectory] | None:
        """A verified collision-free path in the world as it stands (the fluent wrapper has
        put the other objects where the plan has them); None when there is none."""
        if isinstance(q2, str):
            return None  # nothing can aim for a configuration no one knows
        if isinstance(q1, str):
            # From a learned action's unknown end: the executor replans from where it ends.
            return (Trajectory((q2,), unknown_start=True),)
        scene = self.scene
        with scene.world.preserved():
            # The fingers as the executor has them: closed on what they hold, or wide open.
            scene.world.set_gripper(MAX_FINGER_WIDTH if grasp is None else grasp.width)
            attachment = None if grasp is None else Attachment(obj, grasp.X_GO)
            clearance = None
            if attachment is not None:
                clearance = end_clearance(
                    scene.checker, attachment, np.array(q1), np.array(q2), scene.holding_clearance
                )
            with arm_motion_problem(
                scene.kinematics, attachment=attachment, clearance=clearance
            ) as problem:
                result = plan_motion(problem, q1, q2, rng, scene.motion)
        self.motions.append(result)
        return (Trajectory(result.path),) if result.solved else None

    def sample_placement(
        self, obj: str, region: Region, rng: np.random.Generator
    ) -> Iterator[tuple[Pose]]:
        for pose in sample_placements(self.scene.spec.body(obj), region, rng):
            yield (pose,)

    def _frame(self, spec: PreActionSpec, holder: str, X_WH: Pose) -> Pose:
        if spec.link == "base":
            return X_WH @ spec.X_HT
        world = self.scene.world
        X_WT = X_WH @ world.pose(holder).inverse() @ world.link_pose(spec.link, holder) @ spec.X_HT
        if spec.base_rotation is None:
            return X_WT
        return Pose(X_WT.xyz, (X_WH @ spec.base_rotation).wxyz)

    def _targets(
        self, spec: PreActionSpec, frame: Pose, rng: np.random.Generator
    ) -> Iterator[Pose]:
        for X_WT in sample_above(
            frame,
            rng,
            height=spec.height,
            radius=spec.radius,
            yaw=(-spec.yaw_noise, spec.yaw_noise),
        ):
            # The symmetric alternatives turn the object about its own vertical axis.
            yield X_WT @ Pose.from_rpy(rpy=(0, 0, spec.yaws[int(rng.integers(len(spec.yaws)))]))

    def predict_slide(self, obj: str, holder: str, X_WO: Pose) -> tuple[Pose]:
        """Where an object in a drawer ends up when the drawer opens fully."""
        body = self.scene.spec.body(holder)
        drawer = next(
            link for link in body.links if link.joint is not None and link.joint.kind == "prismatic"
        )
        assert drawer.joint is not None
        direction = self.scene.world.pose(holder).rotation() @ np.array(drawer.joint.axis)
        shift = direction / np.linalg.norm(direction) * drawer.joint.upper
        return (Pose(tuple(float(v) for v in np.array(X_WO.xyz) + shift), X_WO.wxyz).rounded(),)  # type: ignore[arg-type]

    def pre_action(self, action: str) -> Callable[..., Iterator[tuple[Conf] | None]]:
        """The binding of the stream sampling `action`'s start configurations: inputs (object,
        grasp, holder, holder pose) when holding, (holder, holder pose) otherwise."""
        spec = self.scene.pre_actions[action]
        scene = self.scene
        config = replace(scene.ik, limit_margin=scene.pre_action_margin)

        def holding(
            obj: str, grasp: Grasp, holder: str, X_WH: Pose, rng: np.random.Generator
        ) -> Iterator[tuple[Conf] | None]:
            attachment = Attachment(obj, grasp.X_GO)
            for X_WO in self._targets(spec, self._frame(spec, holder, X_WH), rng):
                result = scene.kinematics.solve(
                    X_WO @ grasp.X_GO.inverse(), rng, attachment=attachment, config=config
                )
                yield (result.q,) if result.solved else None

        def empty(
            holder: str, X_WH: Pose, rng: np.random.Generator
        ) -> Iterator[tuple[Conf] | None]:
            backed = Pose((0.0, 0.0, -spec.standoff))
            for X_WT in self._targets(spec, self._frame(spec, holder, X_WH), rng):
                X_WG = X_WT @ backed
                result = scene.kinematics.solve(X_WG, rng, ignore=(holder,), config=config)
                yield (result.q,) if result.solved else None

        return holding if spec.holding else empty

    def outcome(self, action: str) -> Callable[[str, str, Pose], tuple[Pose] | None]:
        """The binding of the stream predicting where `action` leaves its object."""
        spec = self.scene.pre_actions[action]
        if spec.outcome is None:
            raise ValueError(f"learned action {action!r} moves no object")
        X_HO = spec.outcome

        def predict(obj: str, holder: str, X_WH: Pose) -> tuple[Pose]:
            # In the frame the start is given in: the holder's, or its link's.
            X_WL = X_WH
            if spec.link != "base":
                world = self.scene.world
                X_WL = X_WH @ world.pose(holder).inverse() @ world.link_pose(spec.link, holder)
            return ((X_WL @ X_HO).rounded(),)

        return predict


def yaw_symmetries(order: int) -> tuple[float, ...]:
    """Yaws of an object with `order`-fold symmetry about the vertical (4 for a square nut)."""
    return tuple(2 * math.pi * k / order for k in range(order))
