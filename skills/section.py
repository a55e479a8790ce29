"""A handoff section: one learned action of a plan, bound to a task instance.

It says what the action acts on (its object parameters and the bodies they name), when it has
succeeded (the facts it adds that the task can test on the physics state, and an empty hand
when it adds ``HandEmpty``), and how many control steps it may take.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

from tamp.execution import GroundEffect, ground_effects
from tamp.language import Domain, load_domain
from tamp.streams import PlanAction
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks import TaskDefinition, TaskInstance
from worlds.tasks._success import grasped


@cache
def _domain(path: Path) -> Domain:
    return load_domain(path)


def task_domain(instance: TaskInstance) -> Domain:
    """The task's PDDL domain (read once per process)."""
    return definition_domain(instance.definition)


def definition_domain(definition: TaskDefinition) -> Domain:
    """The PDDL domain of task `definition` (read once per process)."""
    return _domain(definition.folder / "domain.pddl")


@dataclass(frozen=True)
class Section:
    instance: TaskInstance = field(repr=False)
    action: PlanAction
    bound: Mapping[str, str]
    """Each object parameter of the action (without ``?``) -> the body it names."""
    facts: tuple[str, ...]
    """The added facts the task tests on the physics state (its `achievements`)."""
    releases: bool
    """The action adds ``HandEmpty``: it ends with nothing in the hand."""
    step_limit: int
    effects: tuple[GroundEffect, ...] = field(repr=False, default=())

    @classmethod
    def of(cls, instance: TaskInstance, action: PlanAction, step_limit: int) -> Section:
        domain = task_domain(instance)
        schema = next((a for a in domain.actions if a.name == action.name), None)
        if schema is None:
            raise ValueError(f"task {instance.definition.name!r} has no action {action.name!r}")
        bodies = {b.name for b in instance.spec.bodies}
        bound = {
            p.name.lstrip("?"): name
            for p, name in zip(schema.parameters, action.args, strict=True)
            if name in bodies
        }
        effects = ground_effects(domain, action)
        tests = {fact.lower(): fact for fact in instance.definition.achievements}
        facts = tuple(tests[e.fact] for e in effects if e.added and e.fact in tests)
        releases = any(e.added and e.predicate == "handempty" for e in effects)
        return cls(instance, action, bound, facts, releases, step_limit, effects)

    @property
    def name(self) -> str:
        return self.action.name

    def succeeded(self, world: PyBulletWorld) -> bool:
        """Whether the action's effects hold in `world`."""
        achievements = self.instance.definition.achievements
        if not all(achievements[fact](world) for fact in self.facts):
            return False
        return not (self.releases and any(grasped(world, b.name) for b in world.spec.objects))
