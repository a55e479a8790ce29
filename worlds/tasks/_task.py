"""A robot task: a world spec, PDDL files, a goal, and success tests on the physics state.

`TaskDefinition` is the static description; `sample_task` draws an instance (initial object poses
from the spec's regions, seeded, collision-free) and `TaskInstance.stream_problem` turns it into
a `tamp.streams.StreamProblem` whose bindings run on the instance's Drake world.
"""

from __future__ import annotations

import dataclasses
import itertools
import shutil
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tamp.errors import SpecError
from tamp.kinematics import IkConfig
from tamp.kinematics._grasps import Grasp
from tamp.kinematics._placements import sample_placements
from tamp.kinematics._streams import UNKNOWN_CONF, PreActionSpec, RobotStreams, Scene
from tamp.language import Task, load_domain, load_streams, parse_problem
from tamp.motion import MotionConfig
from tamp.streams import Binding, StreamProblem, from_fn, from_gen_fn
from tamp.streams._bindings import Kind
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.robot import HAND_LINK, X_HandGrasp
from worlds.spec import Joint, WorldSpec, load_world
from worlds.tasks._success import pinched

Success = Callable[[PyBulletWorld], bool]


@dataclass(frozen=True)
class TaskDefinition:
    name: str
    folder: Path
    goal: str
    """The PDDL goal formula."""
    description: str
    learned: tuple[str, ...]
    """The learned actions, in the order a plan meets them (the handoff sections)."""
    success: Success
    """The benchmark's success test, computed from the physics state (docs/tasks.md)."""
    static_facts: tuple[str, ...] = ()
    """Task facts for the initial state, e.g. ``(Peg peg)``."""
    pre_actions: Mapping[str, PreActionSpec] = field(default_factory=dict)
    grasp_parts: Mapping[str, str] = field(default_factory=dict)
    grasp_levers: Mapping[str, float] = field(default_factory=dict)
    """Objects grasped near their centre of mass (`Scene.grasp_levers`)."""
    pick_ignores: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    achievements: Mapping[str, Success] = field(default_factory=dict)
    """Facts the learned actions achieve, each with its test on the physics state (read back by
    `TaskInstance.observe` when replanning)."""
    kept: Mapping[str, Success] = field(default_factory=dict)
    """Looser tests for some `achievements`, which `observe` uses instead: a fact a section had
    to achieve strictly (Tool Hang's frame seated in its socket) still holds for the planner
    while this does (the frame pulled up a little by a tool hanging on its arm). A section's
    success keeps the strict test."""
    fluent_joints: Mapping[str, tuple[str, float]] = field(default_factory=dict)
    """A fact of this predicate about a fixture means its joint (name) is at this position,
    e.g. ``LidOpen`` -> ``("lid_joint", 1.7)``: fluent streams see the kinematic model so, and
    a learned action's nominal outcome sets it."""
    pre_streams: Mapping[str, str] = field(default_factory=dict)
    """Stream name -> the learned action whose start configurations it samples."""
    outcome_streams: Mapping[str, str] = field(default_factory=dict)
    """Stream name -> the learned action whose nominal end pose it predicts."""
    section_steps: Mapping[str, int] = field(default_factory=lambda: {"default": 100})
    """Variant -> the step limit of a learned action (20 Hz control steps)."""
    picked: tuple[str, ...] = ()
    """Objects every plan picks where they start: `sample_task` draws again where one of them has
    no grasp the arm reaches without touching anything (Three Piece broad's seed 1021 put piece 2
    so close to the base that the fingers could not come down on it, and no plan existed)."""

    def world(self, variant: str = "default") -> WorldSpec:
        return load_world(self.folder / "world.yaml").variant(variant)

    def copy(self, folder: Path | str, **changes: Any) -> TaskDefinition:
        """This task's files (``world.yaml``, ``domain.pddl``, ``stream.pddl``) copied into
        `folder` to be edited, and a definition that reads them there, with `changes` to its
        fields (a new name, goal, static facts, ...). An existing file in `folder` is kept."""
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        for name in TASK_FILES:
            target = folder / name
            if not target.exists():
                shutil.copyfile(self.folder / name, target)
        return dataclasses.replace(self, folder=folder, **changes)


TASK_FILES = ("world.yaml", "domain.pddl", "stream.pddl")
"""The files a task folder holds besides its Python (``task.py``)."""


@dataclass(frozen=True)
class SymbolicState:
    """The state of a task as the planner sees it: the arm's configuration, where the objects
    are, what the hand holds, and which of the learned actions' facts hold."""

    conf: tuple[float, ...]
    poses: Mapping[str, Pose]
    """X_WO of every movable object not held."""
    held: tuple[str, Grasp] | None = None
    achieved: tuple[str, ...] = ()
    joints: Mapping[tuple[str, str], float] = field(default_factory=dict)
    """(fixture, joint) -> position, as observed (empty: the spec's initial positions). A
    section that fails leaves a lid half shut; planning with it where the spec starts it put
    the arm, still beside the real lid, inside the model's."""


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
        steps = self.definition.section_steps
        return steps.get(self.variant, steps.get("default", 100))

    def initial_state(self) -> SymbolicState:
        return SymbolicState(tuple(self.spec.robot.home), dict(self.poses))

    def observe(self, world: PyBulletWorld) -> SymbolicState:
        """The symbolic state of the physics state: the true facts, read from PyBullet."""
        held = None
        poses = {}
        X_WG = world.link_pose(HAND_LINK) @ X_HandGrasp
        for body in self.spec.objects:
            X_WO = world.pose(body.name)
            if held is None and pinched(world, body.name):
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
        state = state or self.initial_state()
        spec = self.spec
        bodies = [b.name for b in spec.bodies]
        init = [
            "(AtConf q0)",
            "(Conf q0)",
            f"(Conf {UNKNOWN_CONF})",
            "(CanMove)",
            *self.definition.static_facts,
            *state.achieved,
        ]
        objects = [
            f"{' '.join(bodies)} - obj",
            "q0 - conf",
            f"{' '.join(f'p0-{n}' for n in bodies)} - pose",
        ]
        init += [f"(Pose {name} p0-{name})" for name in bodies]
        placed = [b.name for b in spec.fixtures] + list(state.poses)
        init += [f"(AtPose {name} p0-{name})" for name in placed]
        if state.held is None:
            init.append("(HandEmpty)")
        else:
            init += [f"(Grasp {state.held[0]} g0)", f"(AtGrasp {state.held[0]} g0)"]
            objects.append("g0 - grasp")
        init += [f"(Movable {b.name})" for b in spec.objects]
        # An object on the table can go back where it is (not one that started in a drawer);
        # a held one where the episode started it (`p0` is that pose then), so that a grasp
        # gone wrong (a frame turned in the hand) can be put down and taken again.
        held = state.held[0] if state.held is not None else None
        init += [
            f"(Placement {b.name} p0-{b.name})"
            for b in spec.objects
            if (b.name in state.poses or b.name == held) and (b.region is None or b.region.z == 0)
        ]
        return (
            f"(define (problem {spec.name}-{self.seed}) (:domain {self.definition.name})\n"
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
        folder = self.definition.folder
        domain = load_domain(folder / "domain.pddl")
        name = f"<{self.spec.name} seed {self.seed}>"
        task = Task(domain, parse_problem(self.problem_text(state), domain, name))
        streams = load_streams(str(folder / "stream.pddl"), domain)
        robot = RobotStreams(scene)
        bindings: dict[str, Binding] = {
            "sample-grasp": from_gen_fn(robot.sample_grasp),
            "inverse-kinematics": from_fn(robot.inverse_kinematics),
            "plan-free-motion": from_fn(robot.plan_free_motion),
            "plan-holding-motion": from_fn(robot.plan_holding_motion),
            "predict-slide": from_fn(robot.predict_slide),
        }
        for name, action in self.definition.pre_streams.items():
            bindings[name] = from_gen_fn(robot.pre_action(action))
        for name, action in self.definition.outcome_streams.items():
            bindings[name] = from_fn(robot.outcome(action))
        for stream in streams.streams:  # fluent streams see the fixtures as the plan left them
            if stream.fluents and stream.name in bindings:
                bindings[stream.name] = _with_fluents(
                    bindings[stream.name], scene, self.definition.fluent_joints, state.achieved
                )
        declared = {s.name for s in streams.streams}
        values: dict[str, object] = {f"p0-{b.name}": b.pose for b in self.spec.fixtures}
        values.update({f"p0-{name}": pose for name, pose in self.poses.items()})
        values.update({f"p0-{name}": pose for name, pose in state.poses.items()})
        values["q0"] = tuple(state.conf)
        if state.held is not None:
            values["g0"] = state.held[1]
        return StreamProblem.create(
            task, streams, {k: v for k, v in bindings.items() if k in declared}, values=values
        )


def _with_fluents(
    binding: Binding,
    scene: Scene,
    joints: Mapping[str, tuple[str, float]],
    observed: tuple[str, ...] = (),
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
                elif fact[0] == "atpose" and fact[1] in movable:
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
    spec = definition.world(variant)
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
