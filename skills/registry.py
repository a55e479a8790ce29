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
from skills.skill import LearnedSkill, Policy, Recorder, SectionResult
from tamp.errors import SkillError
from tamp.execution import Handoff, LearnedHandler, RobotTaskInstance
from tamp.streams import PlanAction
from worlds.pybullet_world import PyBulletWorld


class SkillRegistry:
    def __init__(self, retreat: float = 0.05, clearance: float = 0.05) -> None:
        """`retreat`: metres the hand rises after a learned section that failed, or backs off
        after one that succeeded from a fixture it still holds or from anything within
        `clearance` metres of it (0: neither; `leave`)."""
        self.retreat = retreat
        self.clearance = clearance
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

    def handler(
        self,
        instance: RobotTaskInstance,
        rng: np.random.Generator,
        recorder: Recorder | None = None,
    ) -> LearnedHandler:
        """The learned-action handler of `tamp.execution.run_episode`: each learned action runs
        its registered policy for one section of `instance`."""
        for name in instance.definition.learned:
            self.learned(name)  # fail before the episode starts, not at its first handoff
        for name in self._learned:
            if name in instance.definition.classical:
                raise SkillError(
                    f"'{name}' is a classical action: it follows its planned trajectory"
                )

        def handle(world: PyBulletWorld, action: PlanAction, *, last: bool = True) -> Handoff:
            skill = self.learned(action.name)
            section = Section.of(instance, action, instance.section_steps)
            result = skill.run(world, section, rng, recorder)
            self.leave(world, section, result, skill.control, last=last)
            return Handoff(action.name, action.args, result.success, result.steps, result.reason)

        return handle

    def leave(
        self,
        world: PyBulletWorld,
        section: Section,
        result: SectionResult,
        control: ControlConfig,
        *,
        last: bool = True,
    ) -> None:
        """Free the hand after a section, for the motion the replan will start from here.

        After a success, the fingers let go of a fixture they still hold and, when the section
        released an object and no learned action follows (`last`), back away from anything
        within `clearance`; after a failure the hand rises, keeping what it holds."""
        if self.retreat <= 0 or section.instance.definition.success(world):
            return  # nothing follows the task's end (and backing off a hung tool unhung it)
        if not result.success:
            # A section cut short leaves the hand against something; the replan cannot
            # start a motion in collision.
            holding = any(world.pinched(body.name) for body in world.spec.objects)
            retreat(world, self.retreat, 1.0 if holding else -1.0, control)
            return
        # A handle or lid edge still in the fingers: the effects hold, but no motion can start
        # from a hand closed on a fixture (the drawer's knob). A hand left beside what it let
        # go of backs away too: the next motion, planned from there with the fingers wide
        # open, started in collision or grazed it, and knocked Tool Hang's frame out of its
        # socket (docs/experiments.md, leave-released). Not before a learned action that goes on from
        # the hand's place (Coffee's close after its insert).
        bodies = (*world.spec.objects, *world.spec.fixtures)
        if any(world.pinched(body.name) for body in world.spec.fixtures) or (
            last
            and section.releases
            and any(world.touching("robot", body.name, self.clearance) for body in bodies)
        ):
            let_go(world, self.retreat, control)
