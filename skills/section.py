"""A handoff section: one learned action of a plan, bound to a task instance.

It says what the action acts on (its object parameters and the bodies they name: the object in
the hand, if it carries one, and what it acts on), when it has succeeded (the facts it adds that
the task can test on the physics state, and an empty hand when it adds the task's hand-empty
fact), and how many control steps it may take.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from tamp.execution import GroundEffect, RobotTaskInstance, ground_effects
from tamp.streams import PlanAction
from worlds.pybullet_world import PyBulletWorld


@dataclass(frozen=True)
class Section:
    instance: RobotTaskInstance = field(repr=False)
    action: PlanAction
    bound: Mapping[str, str]
    """Each object parameter of the action (without ``?``) -> the body it names."""
    facts: tuple[str, ...]
    """The added facts the task tests on the physics state (its `achievements`)."""
    releases: bool
    """The action adds the hand-empty fact: it ends with nothing in the hand."""
    step_limit: int
    effects: tuple[GroundEffect, ...] = field(repr=False, default=())
    held: str | None = None
    """The object the action carries, when its start has the hand carry one (the first
    parameter that names a movable object)."""
    holder: str = ""
    """What the action acts on: the first body other than `held` in the facts it achieves (the
    peg, the lid's machine, the drawer's cabinet), else the last parameter naming a body."""

    @classmethod
    def of(cls, instance: RobotTaskInstance, action: PlanAction, step_limit: int) -> Section:
        definition = instance.definition
        domain = definition.domain
        schema = next((a for a in domain.actions if a.name == action.name), None)
        if schema is None:
            raise ValueError(f"task {definition.name!r} has no action {action.name!r}")
        bodies = {b.name for b in instance.spec.bodies}
        bound = {
            p.name.lstrip("?"): name
            for p, name in zip(schema.parameters, action.args, strict=True)
            if name in bodies
        }
        effects = ground_effects(domain, action)
        tests = {fact.lower(): fact for fact in definition.achievements}
        facts = tuple(tests[e.fact] for e in effects if e.added and e.fact in tests)
        empty = definition.vocabulary.hand_empty.lower()
        releases = any(e.added and e.predicate == empty for e in effects)
        spec = definition.pre_actions.get(action.name)
        movable = {b.name for b in instance.spec.objects}
        held = None
        if spec is None or spec.holding:
            held = next((b for b in bound.values() if b in movable), None)
        # What it acts on: the first body other than the held one in the facts it achieves
        # (DrawerOpen's cabinet, not the pod that the drawer carries along), else the last
        # body parameter.
        achieved = [
            a for e in effects if e.added and e.fact in tests for a in e.args if a in bodies
        ]
        others = [b for b in (*achieved, *bound.values()) if b != held]
        holder = others[0] if set(achieved) - {held} else (others[-1] if others else "")
        return cls(instance, action, bound, facts, releases, step_limit, effects, held, holder)

    @property
    def name(self) -> str:
        return self.action.name

    def succeeded(self, world: PyBulletWorld) -> bool:
        """Whether the action's effects hold in `world`."""
        achievements = self.instance.definition.achievements
        if not all(achievements[fact](world) for fact in self.facts):
            return False
        return not (self.releases and any(world.grasped(b.name) for b in world.spec.objects))
