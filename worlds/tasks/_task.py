"""A robot task: a world spec, PDDL files, a goal, and success tests on the physics state.

`TaskDefinition` is the static description; `sample_task` draws an instance (initial object poses
from the spec's regions, seeded, collision-free) and `TaskInstance.stream_problem` turns it into
a `tamp.streams.StreamProblem` whose bindings run on the instance's Drake world.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tamp.errors import SpecError
from tamp.kinematics import IkConfig
from tamp.kinematics._placements import sample_placements
from tamp.kinematics._streams import UNKNOWN_CONF, PreActionSpec, RobotStreams, Scene
from tamp.language import Task, load_domain, load_streams, parse_problem
from tamp.streams import StreamProblem, from_fn, from_gen_fn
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
    bindings: Mapping[str, str] = field(default_factory=dict)
    """Stream name -> the learned action whose start states it samples."""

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
        movable = [b.name for b in spec.objects]
        fixtures = [b.name for b in spec.fixtures]
        init = [
            "(AtConf q0)",
            "(Conf q0)",
            f"(Conf {UNKNOWN_CONF})",
            "(HandEmpty)",
            "(CanMove)",
            *self.definition.static_facts,
        ]
        for name in movable:
            init += [f"(Movable {name})", f"(Pose {name} p0-{name})", f"(AtPose {name} p0-{name})"]
        return (
            f"(define (problem {spec.name}-{self.seed}) (:domain {self.definition.name})\n"
            f"  (:objects {' '.join(movable)} - obj {' '.join(fixtures)} - fixture\n"
            f"            {' '.join(f'p0-{n}' for n in movable)} - pose q0 - conf)\n"
            f"  (:init {' '.join(init)})\n"
            f"  (:goal {self.definition.goal}))\n"
        )

    def scene(self, ik: IkConfig | None = None) -> Scene:
        scene = Scene.build(
            self.spec,
            pre_actions=self.definition.pre_actions,
            grasp_parts=self.definition.grasp_parts,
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
        bindings: dict[str, object] = {
            "sample-grasp": from_gen_fn(robot.sample_grasp),
            "inverse-kinematics": from_fn(robot.inverse_kinematics),
            "plan-free-motion": from_fn(robot.plan_free_motion),
            "plan-holding-motion": from_fn(robot.plan_holding_motion),
        }
        for stream, action in self.definition.bindings.items():
            bindings[stream] = from_gen_fn(robot.pre_action(action))  # type: ignore[arg-type]
        declared = {s.name for s in streams.streams}
        values: dict[str, object] = {f"p0-{name}": pose for name, pose in self.poses.items()}
        values["q0"] = tuple(self.spec.robot.home)
        return StreamProblem.create(
            task, streams, {k: v for k, v in bindings.items() if k in declared}, values=values
        )


def sample_task(
    definition: TaskDefinition, seed: int, variant: str = "default", *, attempts: int = 200
) -> TaskInstance:
    """Initial object poses drawn from the spec's regions with `seed`, none touching another
    body; `SpecError` if the regions leave no room."""
    spec = definition.world(variant)
    rng = np.random.default_rng(seed)
    poses: dict[str, Pose] = {}
    with PyBulletWorld(spec) as world:
        for body in spec.objects:
            assert body.region is not None
            for pose in sample_placements(body, body.region, rng):
                world.set_pose(body.name, pose)
                if not set(world.body_collisions(body.name, padding=0.005)) - {"table"}:
                    poses[body.name] = pose
                    break
                attempts -= 1
                if attempts <= 0:
                    raise SpecError(
                        f"no collision-free initial pose for '{body.name}' in its region",
                        key=body.name,
                    )
    return TaskInstance(definition, spec, seed, poses)
