"""Skills: what runs a plan's action in the world.

A classical skill follows the action's planned trajectory (`tamp.execution`). A learned skill is a
closed-loop policy, observation in, 7-D action out at 20 Hz (`skills.control`), run until the
action's effects hold or its step limit; a recorder, when given, sees every step (demonstration
collection, RL).
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from skills.control import ACTION_DIM, ControlConfig, apply_action
from skills.observation import Observation, ObservationSpec, observe
from skills.section import Section
from worlds.pybullet_world import PyBulletWorld


class Policy(Protocol):
    """A closed-loop controller for one learned action."""

    def reset(self, section: Section, rng: np.random.Generator) -> None:
        """Called once at the start of each section."""

    def act(self, observation: Observation, world: PyBulletWorld) -> NDArray[np.float64]:
        """The next 7-D action. `world` is there for scripted experts, which read the object
        state from it (privileged information); a learned policy reads `observation` only."""
        ...


class SectionStatus(enum.Enum):
    SUCCESS = "success"
    """The action's effects hold."""
    STEP_LIMIT = "step limit"
    POLICY_ERROR = "policy error"
    """The policy raised or returned something that is not a 7-D finite action."""


@dataclass(frozen=True)
class SectionResult:
    status: SectionStatus
    steps: int
    reason: str = ""

    @property
    def success(self) -> bool:
        return self.status is SectionStatus.SUCCESS


@dataclass(frozen=True)
class Step:
    """One control step as a recorder sees it."""

    observation: Observation
    """Before the action."""
    state: NDArray[np.float64]
    """The world's configuration before the action (`PyBulletWorld.state`)."""
    action: NDArray[np.float64]
    reward: float
    """1.0 when the action's effects hold after this step, else 0.0 (sparse)."""
    done: bool


class Recorder(Protocol):
    """Sees a section's every step, then its end (demonstration collection, RL)."""

    def step(self, section: Section, step: Step) -> None: ...

    def end(self, section: Section, observation: Observation, result: SectionResult) -> None:
        """`observation`: the one after the last step."""


@dataclass(frozen=True)
class LearnedSkill:
    action: str
    """The PDDL action it runs."""
    policy: Callable[[Section], Policy]
    """Makes the policy for a section (a scripted expert reads the section's targets)."""
    observation: ObservationSpec | None = None
    """None: the action's object parameters, in order."""
    control: ControlConfig = field(default_factory=ControlConfig)

    def observation_for(self, section: Section) -> ObservationSpec:
        return self.observation or ObservationSpec(tuple(section.bound))

    def run(
        self,
        world: PyBulletWorld,
        section: Section,
        rng: np.random.Generator,
        recorder: Recorder | None = None,
    ) -> SectionResult:
        """Run the policy from the world's current state until the section's effects hold or
        its step limit."""
        policy = self.policy(section)
        spec = self.observation_for(section)
        result = self._run(world, section, policy, spec, rng, recorder)
        if recorder is not None:
            recorder.end(section, observe(world, spec, section.bound), result)
        return result

    def _run(
        self,
        world: PyBulletWorld,
        section: Section,
        policy: Policy,
        spec: ObservationSpec,
        rng: np.random.Generator,
        recorder: Recorder | None,
    ) -> SectionResult:
        try:
            policy.reset(section, rng)
        except Exception as error:  # a policy bug must not take the episode down with it
            return SectionResult(SectionStatus.POLICY_ERROR, 0, f"{type(error).__name__}: {error}")
        for step in range(section.step_limit):
            observation = observe(world, spec, section.bound)
            state = world.state() if recorder is not None else np.zeros(0)
            try:
                action = np.asarray(policy.act(observation, world), dtype=np.float64)
            except Exception as error:
                reason = f"{type(error).__name__}: {error}"
                return SectionResult(SectionStatus.POLICY_ERROR, step, reason)
            if action.shape != (ACTION_DIM,) or not np.all(np.isfinite(action)):
                reason = f"the policy returned an action of shape {action.shape}, not finite 7-D"
                return SectionResult(SectionStatus.POLICY_ERROR, step, reason)
            apply_action(world, action, self.control)
            done = section.succeeded(world)
            if recorder is not None:
                recorder.step(section, Step(observation, state, action, float(done), done))
            if done:
                return SectionResult(SectionStatus.SUCCESS, step + 1)
        return SectionResult(
            SectionStatus.STEP_LIMIT,
            section.step_limit,
            f"the step limit of {section.step_limit} was reached",
        )
