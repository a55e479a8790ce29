"""A robot task: a world spec, PDDL files, a goal, and success tests on the physics state.

`TaskDefinition` is the static description; `sample_task` draws an instance (initial object poses
from the spec's regions, seeded, collision-free) and `TaskInstance.stream_problem` turns it into
a `tamp.streams.StreamProblem` whose bindings run on the instance's Drake world.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tamp.errors import SpecError
from tamp.kinematics import IkConfig
from tamp.kinematics._placements import sample_placements
from tamp.kinematics._streams import UNKNOWN_CONF, PreActionSpec, RobotStreams, Scene
from tamp.language import Task, load_domain, load_streams, parse_problem
from tamp.streams import Binding, StreamProblem, from_fn, from_gen_fn
from tamp.streams._bindings import Kind
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.spec import WorldSpec, load_world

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
    """The benchmark's success test, computed from the physics state (tasks.md)."""
    static_facts: tuple[str, ...] = ()
    """Task facts for the initial state, e.g. ``(Peg peg)``."""
    pre_actions: Mapping[str, PreActionSpec] = field(default_factory=dict)
    grasp_parts: Mapping[str, str] = field(default_factory=dict)
    pick_ignores: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    fluent_joints: Mapping[str, tuple[str, float]] = field(default_factory=dict)
    """For fluent streams: a fact of this predicate about a fixture puts its joint (name) at
    this position in the kinematic model, e.g. ``LidOpen`` -> ``("lid_joint", 1.7)``."""
    pre_streams: Mapping[str, str] = field(default_factory=dict)
    """Stream name -> the learned action whose start configurations it samples."""
    outcome_streams: Mapping[str, str] = field(default_factory=dict)
    """Stream name -> the learned action whose nominal end pose it predicts."""

    def world(self, variant: str = "default") -> WorldSpec:
        return load_world(self.folder / "world.yaml").variant(variant)


@dataclass
class TaskInstance:
    definition: TaskDefinition
    spec: WorldSpec
    seed: int
    poses: dict[str, Pose]
    """X_WO of every movable object at the start."""

    def problem_text(self) -> str:
        spec = self.spec
        bodies = [b.name for b in spec.bodies]
        init = [
            "(AtConf q0)",
            "(Conf q0)",
            f"(Conf {UNKNOWN_CONF})",
            "(HandEmpty)",
            "(CanMove)",
            *self.definition.static_facts,
        ]
        for name in bodies:
            init += [f"(Pose {name} p0-{name})", f"(AtPose {name} p0-{name})"]
        init += [f"(Movable {b.name})" for b in spec.objects]
        # An object on the table can go back where it was (not one that started in a drawer).
        init += [
            f"(Placement {b.name} p0-{b.name})"
            for b in spec.objects
            if b.region is None or b.region.z == 0
        ]
        return (
            f"(define (problem {spec.name}-{self.seed}) (:domain {self.definition.name})\n"
            f"  (:objects {' '.join(bodies)} - obj\n"
            f"            {' '.join(f'p0-{n}' for n in bodies)} - pose q0 - conf)\n"
            f"  (:init {' '.join(init)})\n"
            f"  (:goal {self.definition.goal}))\n"
        )

    def scene(self, ik: IkConfig | None = None) -> Scene:
        scene = Scene.build(
            self.spec,
            pre_actions=self.definition.pre_actions,
            grasp_parts=self.definition.grasp_parts,
            pick_ignores=self.definition.pick_ignores,
            ik=ik or IkConfig(),
        )
        scene.set_poses(self.poses)
        return scene

    def stream_problem(self, scene: Scene) -> StreamProblem:
        folder = self.definition.folder
        domain = load_domain(folder / "domain.pddl")
        task = Task(
            domain,
            parse_problem(self.problem_text(), domain, f"<{self.spec.name} seed {self.seed}>"),
        )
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
                    bindings[stream.name], scene, self.definition.fluent_joints
                )
        declared = {s.name for s in streams.streams}
        values: dict[str, object] = {f"p0-{b.name}": b.pose for b in self.spec.fixtures}
        values.update({f"p0-{name}": pose for name, pose in self.poses.items()})
        values["q0"] = tuple(self.spec.robot.home)
        return StreamProblem.create(
            task, streams, {k: v for k, v in bindings.items() if k in declared}, values=values
        )


def _with_fluents(
    binding: Binding, scene: Scene, joints: Mapping[str, tuple[str, float]]
) -> Binding:
    """`binding`, each call of it run with the fixture joints the fluent facts call for (a lid
    the plan opened is open), the kinematic model restored afterwards."""
    function = binding.function
    wants_rng = binding.wants_rng

    @contextmanager
    def state(fluents: list[tuple[Any, ...]]) -> Iterator[None]:
        with scene.world.preserved():
            for fact in fluents:
                if fact[0] in joints:
                    joint, value = joints[fact[0]]
                    scene.world.set_joint(fact[1], joint, value)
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
    definition: TaskDefinition, seed: int, variant: str = "default", *, attempts: int = 200
) -> TaskInstance:
    """Initial object poses drawn from the spec's regions with `seed`, none touching another
    body; `SpecError` if the regions leave no room."""
    spec = definition.world(variant)
    rng = np.random.default_rng(seed)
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
    return TaskInstance(definition, spec, seed, poses)
