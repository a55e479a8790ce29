"""Which scripted expert runs which learned action: a `SkillRegistry` with one for each."""

from __future__ import annotations

from skills.experts.articulate import ArticulateExpert
from skills.experts.servo import ExpertConfig, ServoExpert
from skills.registry import SkillRegistry
from skills.section import Section
from skills.skill import Policy
from tamp.errors import SkillError
from tamp.execution import RobotTask


def scripted_skills(definition: RobotTask, config: ExpertConfig | None = None) -> SkillRegistry:
    """A registry whose learned actions are `definition`'s, each run by its scripted expert:
    the servo expert when the action carries the held object somewhere (insert, hang, place-on),
    the articulation expert when it moves a fixture's joint with the hand empty (open, close)."""
    config = config or ExpertConfig()
    registry = SkillRegistry()
    for name in definition.learned:
        spec = definition.pre_actions.get(name)
        if spec is None:
            raise SkillError(
                f"task {definition.name!r} gives learned action '{name}' no pre-action spec"
            )

        def make(section: Section, spec=spec) -> Policy:  # type: ignore[no-untyped-def]
            if spec.holding:
                return ServoExpert(spec, config)
            return ArticulateExpert(spec, section.instance.definition.fluent_joints, config)

        registry.register(name, make)
    return registry
