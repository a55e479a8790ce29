"""A robot task as its folder defines it: the world, the PDDL files, and what ``task.yaml`` says
(the goal, the learned actions, how facts are tested, which samplers bind which streams)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from tamp.execution import Test, Vocabulary
from tamp.kinematics import PreActionSpec
from tamp.language import Domain, StreamFile
from worlds.pybullet_world import PyBulletWorld
from worlds.spec import WorldSpec

SAMPLERS = {
    "grasp": 1,
    "pick": 3,
    "free-motion": 2,
    "holding-motion": 4,
    "drawer-slide": 3,
}
"""The built-in samplers a stream can be bound to, with the inputs each takes:
``grasp (?o)`` top grasps of an object; ``pick (?o ?p ?g)`` the approach configuration and the
straight path to a grasp; ``free-motion (?q1 ?q2)`` and ``holding-motion (?q1 ?q2 ?o ?g)``
collision-free joint paths; ``drawer-slide (?o ?d ?p)`` where an object in a drawer ends up when
it opens. A learned action's start and outcome streams are bound by the action itself."""

DEFAULT_STREAMS = {
    "sample-grasp": "grasp",
    "inverse-kinematics": "pick",
    "plan-free-motion": "free-motion",
    "plan-holding-motion": "holding-motion",
    "predict-slide": "drawer-slide",
}
"""Streams of these names bind to these samplers unless the task file says otherwise."""


@dataclass(frozen=True)
class Binding:
    """What a stream is bound to: a built-in sampler, or a learned action's start or outcome."""

    kind: str
    """A `SAMPLERS` name, ``start`` or ``outcome``."""
    action: str = ""
    """For ``start`` and ``outcome``: the learned action."""


@dataclass(frozen=True)
class TaskDefinition:
    """A task, the same for every seed: what ``tamp.tasks.load_task`` reads from a folder."""

    name: str
    folder: Path
    description: str
    world: WorldSpec
    """The scene in its default variant (`world_variant` for another)."""
    domain: Domain
    streams: StreamFile
    goal: str
    """The PDDL goal formula."""
    facts: tuple[str, ...]
    """Facts of the initial state beyond those the world gives (``(Peg peg)``)."""
    learned: tuple[str, ...]
    """The learned actions, in the order a plan meets them."""
    classical: Mapping[str, str]
    """Each classical action's name -> its role (`tamp.execution.ROLES`)."""
    vocabulary: Vocabulary
    pre_actions: Mapping[str, PreActionSpec]
    achievements: Mapping[str, Test]
    """Each fact a learned action achieves -> its test on the physics state."""
    kept: Mapping[str, Test]
    """Looser tests for some achievements, used when the state is read back for a replan: a
    fact a section had to reach strictly (Tool Hang's frame seated) still holds for the planner
    while this does (the frame lifted a little by the tool hanging on it)."""
    success_test: Test
    fluent_joints: Mapping[str, tuple[str, float]]
    bindings: Mapping[str, Binding]
    """Each stream of ``stream.pddl`` -> what it is bound to."""
    section_steps: Mapping[str, int] = field(default_factory=lambda: {"default": 100})
    """Variant -> the step limit of a learned action (20 Hz control steps)."""
    grasp_parts: Mapping[str, str] = field(default_factory=dict)
    """Objects grasped by a named part only (the nut by its handle)."""
    grasp_levers: Mapping[str, float] = field(default_factory=dict)
    """Objects grasped within this many metres of their centre of mass along the part."""
    pick_ignores: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    """Fixtures the gripper may touch when picking an object (a drawer holding it)."""
    picked: tuple[str, ...] = ()
    """Objects every plan picks where they start: a start where one has no reachable grasp is
    drawn again (`sample_task`)."""

    def success(self, world: PyBulletWorld) -> bool:
        """The task's own success test, on the physics state."""
        return self.success_test(world)

    def world_variant(self, variant: str = "default") -> WorldSpec:
        """The scene with `variant`'s placement ranges."""
        return self.world.variant(variant)

    def steps(self, variant: str) -> int:
        """The control steps a learned action may take in `variant`."""
        return self.section_steps.get(variant, self.section_steps.get("default", 100))
