"""The registry that binds a task's PDDL actions to skills.

    registry = SkillRegistry()
    registry.register("insert", my_policy_factory)       # a learned action: one call
    report = run_episode(world, instance, registry.handler(instance, rng))

Classical actions (move, move_holding, pick, place) have their skills from the start; a learned
action needs a policy: a scripted expert (`scripted_skills`) or a trained one.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from skills.control import ControlConfig, let_go, retreat
from skills.observation import ObservationSpec
from skills.section import Section
from skills.skill import ClassicalSkill, LearnedSkill, Policy, Recorder
from tamp.errors import SkillError
from tamp.execution import CLASSICAL, ExecutionConfig, Handoff, LearnedHandler
from tamp.streams import PlanAction
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks import TaskInstance
from worlds.tasks._success import pinched


class SkillRegistry:
    def __init__(self, execution: ExecutionConfig | None = None, retreat: float = 0.05) -> None:
        """`retreat`: metres the hand rises after a learned section that failed, or backs off
        from a fixture it still holds after one that succeeded (0: neither)."""
        config = execution or ExecutionConfig()
        self.retreat = retreat
        self._classical = {name: ClassicalSkill(name, config) for name in CLASSICAL}
        self._learned: dict[str, LearnedSkill] = {}

    def register(
        self,
        action: str,
        policy: Callable[[Section], Policy],
        observation: ObservationSpec | None = None,
        control: ControlConfig | None = None,
    ) -> LearnedSkill:
        """Bind learned action `action` to a policy (made per section). The observation
        defaults to the action's object parameters relative to the gripper."""
        if action in self._classical:
            raise SkillError(f"'{action}' is a classical action: it follows its planned trajectory")
        skill = LearnedSkill(action, policy, observation, control or ControlConfig())
        self._learned[action] = skill
        return skill

    @property
    def learned_actions(self) -> tuple[str, ...]:
        return tuple(self._learned)

    def learned(self, action: str) -> LearnedSkill:
        skill = self._learned.get(action)
        if skill is None:
            known = ", ".join(self._learned) or "none"
            raise SkillError(
                f"no skill is registered for learned action '{action}' (registered: {known})"
            )
        return skill

    def classical(self, action: str) -> ClassicalSkill:
        return self._classical[action]

    def handler(
        self,
        instance: TaskInstance,
        rng: np.random.Generator,
        recorder: Recorder | None = None,
    ) -> LearnedHandler:
        """The learned-action handler of `tamp.execution.run_episode`: each learned action runs
        its registered policy for one section of `instance`."""
        for name in instance.definition.learned:
            self.learned(name)  # fail before the episode starts, not at its first handoff

        def handle(world: PyBulletWorld, action: PlanAction) -> Handoff:
            skill = self.learned(action.name)
            section = Section.of(instance, action, instance.section_steps)
            result = skill.run(world, section, rng, recorder)
            if self.retreat > 0 and result.success:
                # A handle or lid edge still in the fingers: the effects hold, but no motion
                # can start from a hand closed on a fixture (the drawer's knob).
                if any(pinched(world, body.name) for body in world.spec.fixtures):
                    let_go(world, self.retreat, skill.control)
            elif self.retreat > 0:
                # A section cut short leaves the hand against something; the replan cannot
                # start a motion in collision. What the hand holds, it keeps.
                holding = any(pinched(world, body.name) for body in world.spec.objects)
                retreat(world, self.retreat, 1.0 if holding else -1.0, skill.control)
            return Handoff(action.name, action.args, result.success, result.steps, result.reason)

        return handle
