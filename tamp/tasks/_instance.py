"""A task instance: one seeded scene of a task, read into the planner's facts and made into its
planning problem, the streams bound to the scene's samplers.

`sample_task` draws an instance (initial object poses from the world's regions, seeded,
collision-free, every object a plan must pick within reach).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

import numpy as np

from tamp.errors import SpecError
from tamp.execution import SymbolicState
from tamp.kinematics import (
    Grasp,
    IkConfig,
    RobotStreams,
    Scene,
    sample_placements,
)
from tamp.language import Task, parse_problem
from tamp.motion import MotionConfig
from tamp.streams import Binding, Kind, StreamProblem, from_fn, from_gen_fn
from tamp.tasks._definition import TaskDefinition
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.robot import HAND_LINK, X_HandGrasp
from worlds.spec import Joint, WorldSpec


@dataclass
class TaskInstance:
    definition: TaskDefinition
    spec: WorldSpec
    seed: int
    poses: dict[str, Pose]
    """X_WO of every movable object at the start."""
    variant: str = "default"

    @property
    def section_steps(self) -> int:
        """The control steps a learned action may take in this variant."""
        return self.definition.steps(self.variant)

    def initial_state(self) -> SymbolicState:
        return SymbolicState(tuple(self.spec.robot.home), dict(self.poses))

    def observe(self, world: PyBulletWorld) -> SymbolicState:
        """The symbolic state of the physics state: the true facts, read from PyBullet."""
        held = None
        poses = {}
        X_WG = world.link_pose(HAND_LINK) @ X_HandGrasp
        for body in self.spec.objects:
            X_WO = world.pose(body.name)
            if held is None and world.pinched(body.name):
                grasp = Grasp((X_WG.inverse() @ X_WO).rounded(), world.gripper_width(), "observed")
                held = (body.name, grasp)
            else:
                poses[body.name] = X_WO.rounded()
        kept = self.definition.kept
        achieved = tuple(
            fact
            for fact, test in self.definition.achievements.items()
            if kept.get(fact, test)(world)
        )
        # Bullet lets a joint pushed against its stop pass it by a hair (the arm's joint 7 at
        # 2.96711 against a limit of 2.9671 after a failed insertion, a drawer pulled to its
        # end): the planner, which starts every motion and IK problem from this state, would
        # find none. Both are clamped into their limits.
        joints = {
            (body.name, f"{link.name}_joint"): _clamp(
                world.joint(body.name, f"{link.name}_joint"), link.joint
            )
            for body in self.spec.fixtures
            for link in body.links[1:]
            if link.joint is not None
        }
        lower, upper = world.arm_limits()
        conf = tuple(float(q) for q in np.clip(world.arm_positions(), lower, upper))
        return SymbolicState(conf, poses, held, achieved, joints)

    def problem_text(self, state: SymbolicState | None = None) -> str:
        """The planning problem of `state` (the initial state by default), in PDDL: the objects
        are the world's bodies, the initial facts the task's and those of the state, in the
        task's vocabulary."""
        state = state or self.initial_state()
        spec, words = self.spec, self.definition.vocabulary
        bodies = [b.name for b in spec.bodies]
        init = [
            f"({words.at_conf} q0)",
            f"({words.conf} q0)",
            f"({words.conf} {words.unknown_conf})",
            f"({words.can_move})",
            *self.definition.facts,
            *state.achieved,
        ]
        objects = [
            f"{' '.join(bodies)} - {words.object_type}",
            f"q0 - {words.conf_type}",
            f"{' '.join(f'p0-{n}' for n in bodies)} - {words.pose_type}",
        ]
        init += [f"({words.pose} {name} p0-{name})" for name in bodies]
        placed = [b.name for b in spec.fixtures] + list(state.poses)
        init += [f"({words.at_pose} {name} p0-{name})" for name in placed]
        if state.held is None:
            init.append(f"({words.hand_empty})")
        else:
            held_name = state.held[0]
            init += [f"({words.grasp} {held_name} g0)", f"({words.at_grasp} {held_name} g0)"]
            objects.append(f"g0 - {words.grasp_type}")
        init += [f"({words.movable} {b.name})" for b in spec.objects]
        # An object on the table can go back where it is (not one that started in a drawer);
        # a held one where the episode started it (`p0` is that pose then), so that a grasp
        # gone wrong (a frame turned in the hand) can be put down and taken again.
        held = state.held[0] if state.held is not None else None
        init += [
            f"({words.placement} {b.name} p0-{b.name})"
            for b in spec.objects
            if (b.name in state.poses or b.name == held) and (b.region is None or b.region.z == 0)
        ]
        return (
            f"(define (problem {spec.name}-{self.seed}) (:domain {self.definition.domain.name})\n"
            f"  (:objects {' '.join(objects)})\n"
            f"  (:init {' '.join(init)})\n"
            f"  (:goal {self.definition.goal}))\n"
        )

    def scene(self, ik: IkConfig | None = None, motion: MotionConfig | None = None) -> Scene:
        """The kinematic scene its streams plan in; `motion` None for `Scene.motion`'s default."""
        options: dict[str, object] = {} if motion is None else {"motion": motion}
        scene = Scene.build(
            self.spec,
            pre_actions=self.definition.pre_actions,
            grasp_parts=self.definition.grasp_parts,
            grasp_levers=self.definition.grasp_levers,
            pick_ignores=self.definition.pick_ignores,
            ik=ik or IkConfig(),
            **options,
        )
        scene.set_poses(self.poses)
        return scene

    def stream_problem(self, scene: Scene, state: SymbolicState | None = None) -> StreamProblem:
        """The planning problem from `state` (the initial state by default), its streams bound to
        `scene`, whose Drake model is put in that state."""
        state = state or self.initial_state()
        scene.set_poses(state.poses)
        scene.world.set_arm(state.conf)
        for (body, joint), value in state.joints.items():
            scene.world.set_joint(body, joint, value)
        definition = self.definition
        domain = definition.domain
        name = f"<{self.spec.name} seed {self.seed}>"
        task = Task(domain, parse_problem(self.problem_text(state), domain, name))
        robot = RobotStreams(scene)
        samplers: dict[str, Binding] = {
            "grasp": from_gen_fn(robot.sample_grasp),
            "pick": from_fn(robot.inverse_kinematics),
            "free-motion": from_fn(robot.plan_free_motion),
            "holding-motion": from_fn(robot.plan_holding_motion),
            "drawer-slide": from_fn(robot.predict_slide),
        }
        bindings: dict[str, Binding] = {}
        for stream, bound in definition.bindings.items():
            if bound.kind == "start":
                bindings[stream] = from_gen_fn(robot.pre_action(bound.action))
            elif bound.kind == "outcome":
                bindings[stream] = from_fn(robot.outcome(bound.action))
            else:
                bindings[stream] = samplers[bound.kind]
        at_pose = definition.vocabulary.at_pose.lower()
        for declared in definition.streams.streams:  # fluent ones see the plan's fixtures
            if declared.fluents and declared.name in bindings:
                bindings[declared.name] = _with_fluents(
                    bindings[declared.name],
                    scene,
                    definition.fluent_joints,
                    state.achieved,
                    at_pose,
                )
        values: dict[str, object] = {f"p0-{b.name}": b.pose for b in self.spec.fixtures}
        values.update({f"p0-{name}": pose for name, pose in self.poses.items()})
        values.update({f"p0-{name}": pose for name, pose in state.poses.items()})
        values["q0"] = tuple(state.conf)
        if state.held is not None:
            values["g0"] = state.held[1]
        return StreamProblem.create(task, definition.streams, bindings, values=values)


def _with_fluents(
    binding: Binding,
    scene: Scene,
    joints: Mapping[str, tuple[str, float]],
    observed: tuple[str, ...],
    at_pose: str,
) -> Binding:
    """`binding`, each call of it run with the objects where the fluent ``AtPose`` facts put
    them and the fixture joints the others call for (a lid the plan opened is open), the
    kinematic model restored afterwards. A joint fact among the `observed` ones keeps the
    joint where it was observed: a lid a skill left open at 67 degrees, modelled at its
    nominal 97, swung into the hand that had just let go of it, and no motion could start."""
    function = binding.function
    wants_rng = binding.wants_rng

    movable = {body.name for body in scene.spec.objects}
    held = {fact.lower() for fact in observed}

    @contextmanager
    def state(fluents: list[tuple[Any, ...]]) -> Iterator[None]:
        with scene.world.preserved():
            for fact in fluents:
                if fact[0] in joints and f"({' '.join(map(str, fact))})".lower() not in held:
                    joint, value = joints[fact[0]]
                    scene.world.set_joint(fact[1], joint, value)
                elif fact[0] == at_pose and fact[1] in movable:
                    scene.world.set_pose(fact[1], fact[2])
            yield

    def keywords(rng: np.random.Generator) -> dict[str, Any]:
        return {"rng": rng} if wants_rng else {}

    if binding.kind is Kind.GENERATOR:

        def generate(
            *args: Any, fluents: list[tuple[Any, ...]], rng: np.random.Generator
        ) -> Iterator[Any]:
            iterator = function(*args, **keywords(rng))
            while True:
                with state(fluents):
                    item = next(iterator, _DONE)
                if item is _DONE:
                    return
                yield item

        return Binding(generate, binding.kind, binding.eager)

    def call(*args: Any, fluents: list[tuple[Any, ...]], rng: np.random.Generator) -> Any:
        with state(fluents):
            return function(*args, **keywords(rng))

    return Binding(call, binding.kind, binding.eager)


_DONE = object()


def sample_task(
    definition: TaskDefinition,
    seed: int,
    variant: str = "default",
    *,
    attempts: int = 200,
    draws: int = 20,
) -> TaskInstance:
    """Initial object poses drawn from the spec's regions with `seed`, none touching another
    body, each of the definition's `picked` objects with a grasp the arm reaches: a draw where
    one has none is followed by another from the same generator, so a draw that passes is the
    instance it always was. `SpecError` if the regions leave no room (`attempts` poses of one
    object in one draw) or `draws` draws in a row leave an object out of reach."""
    if draws < 1:
        raise ValueError(f"draws {draws}: at least 1")
    spec = definition.world_variant(variant)
    objects = {body.name for body in spec.objects}
    for name in definition.picked:
        if name not in objects:
            raise SpecError(
                f"picked object '{name}' is not a movable object of the world", key=name
            )
    rng = np.random.default_rng(seed)
    for draw in range(draws):
        instance = TaskInstance(definition, spec, seed, _draw_poses(spec, rng, attempts), variant)
        check = np.random.default_rng(np.random.SeedSequence((seed, draw)))  # not `rng`'s stream
        unreachable = _unreachable(instance, definition.picked, check)
        if not unreachable:
            return instance
    raise SpecError(
        f"seed {seed} left {unreachable[0]} with no reachable grasp in each of {draws} draws",
        key=unreachable[0],
    )


def _draw_poses(spec: WorldSpec, rng: np.random.Generator, attempts: int) -> dict[str, Pose]:
    poses: dict[str, Pose] = {}
    with PyBulletWorld(spec) as world:
        for index, body in enumerate(spec.objects):  # out of the way until their turn
            world.set_pose(body.name, Pose((0.0, 0.0, -10.0 - index)))
        for body in spec.objects:
            assert body.region is not None
            for pose in sample_placements(body, body.region, rng):
                world.set_pose(body.name, pose)
                # Resting on a fixture is fine (it floats a hair above; Bullet's margins read up
                # to -1 mm); overlapping a fixture, or nearing an object, is not.
                distances = world.body_distances(body.name, 0.005)
                movable = {b.name for b in spec.objects}
                if all(
                    d > -0.002 if other not in movable else d > 0.005
                    for other, d in distances.items()
                    if other != "table"
                ):
                    poses[body.name] = pose
                    break
                attempts -= 1
                if attempts <= 0:
                    raise SpecError(
                        f"no collision-free initial pose for '{body.name}' in its region",
                        key=body.name,
                    )
    return poses


REACH_GRASPS = 100
"""Grasps `sample_task` tries on a `picked` object before it calls the object out of reach. Of
200 grasps, none reached Three Piece broad's piece 2 on seed 1021, while 14 reached Square
broad's nut by the robot's base on seed 1124: at 24 grasps the check rejected that draw too; at
100 it passes (docs/experiments.md, reachable-starts)."""


def _unreachable(
    instance: TaskInstance, names: tuple[str, ...], rng: np.random.Generator
) -> list[str]:
    """The objects of `names` that no grasp of can be picked where `instance` starts them: none
    of `REACH_GRASPS` grasps has a collision-free pick (the IK of the grasp and of its approach,
    as the planner's `inverse-kinematics` stream finds them)."""
    if not names:
        return []
    robot = RobotStreams(instance.scene())

    def reachable(name: str) -> bool:
        grasps = itertools.islice(robot.sample_grasp(name, rng), REACH_GRASPS)
        X_WO = instance.poses[name]
        return any(robot.inverse_kinematics(name, X_WO, g, rng) is not None for (g,) in grasps)

    return [name for name in names if not reachable(name)]


def _clamp(position: float, joint: Joint) -> float:
    return min(max(position, joint.lower), joint.upper)
