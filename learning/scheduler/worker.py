"""A TAMP worker: owns a world, runs TAMP (the paper's Algorithm 1) until the plan hands the
trained action a section, reports it to the scheduler and waits; then either starts over or
runs the section with the learner's actions, one message per step (`repeats` times from the
same start, the world restored in between). A solved section lets the episode go on to its
next section; an unsolved one ends the episode.

The section runs through the same `LearnedSkill` loop a deployed policy does, with the learner
behind the policy's `act`, so what the learner trains on is what it will be deployed in.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import itertools
import signal
import time
import traceback
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from learning.episode import EpisodeConfig, load_registry
from learning.scheduler.backend import LinkBroken, WorkerEnd
from learning.scheduler.config import SchedulerConfig
from learning.scheduler.messages import (
    Abandon,
    Accept,
    Act,
    SectionReady,
    Transition,
    WorkerError,
)
from learning.seeds import rl_worker_seed
from skills.observation import Observation, ObservationSpec, observe
from skills.section import Section
from skills.skill import SectionResult, Step
from tamp.execution import Handoff, run_episode
from tamp.streams import PlanAction
from tamp.tasks import TaskInstance, load_task, sample_task
from worlds.pybullet_world import PyBulletWorld


class _EndEpisode(BaseException):
    """The section was rejected or abandoned: the episode stops here. A BaseException, so that
    the skill loop's guard against policy bugs lets it through."""


class PhysicsBlowUp(BaseException):
    """The simulation produced a non-finite state: the worker cannot be trusted any more."""


def run_worker(number: int, config: SchedulerConfig, link: WorkerEnd) -> None:
    """The worker process: episodes until it is killed or the scheduler goes away; an error is
    reported, then raised."""
    # Ctrl-C reaches the whole process group: the scheduler's to handle (it stops the workers),
    # not a traceback from each worker.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        _Worker(number, config, link).serve()
    except LinkBroken:
        return  # the scheduler is gone: nobody to work for
    except BaseException:
        link.send(WorkerError(number, traceback.format_exc()))
        raise


class _Worker:
    def __init__(self, number: int, config: SchedulerConfig, link: WorkerEnd) -> None:
        self.number, self.config, self.link = number, config, link
        self.definition = load_task(config.task)
        self.action = config.action or self.definition.learned[0]
        if config.fill != "scripted":
            import torch  # a trained fill policy: one thread, the other cores are other workers'

            torch.set_num_threads(1)
        episode = EpisodeConfig(
            task=config.task,
            variant=config.variant,
            skills=config.fill,
            fill_scripted=config.fill != "scripted",
            run=config.run,
            experts=config.experts,
        )
        self.registry = load_registry(episode)
        self.skill = self.registry.learned(self.action)
        self.since = time.perf_counter()

    def serve(self) -> None:
        for k in itertools.count():
            seed = rl_worker_seed(self.number, self.config.first_episode + k)
            instance = sample_task(self.definition, seed, self.config.variant)
            with contextlib.suppress(_EndEpisode):
                self._episode(instance, k)

    def _episode(self, instance: TaskInstance, k: int) -> None:
        rng = np.random.default_rng(instance.seed)
        with PyBulletWorld(instance.spec) as world:
            for name, pose in instance.poses.items():
                world.set_pose(name, pose)
            fill = self.registry.handler(instance, rng)
            handoffs = itertools.count()

            def handle(world: PyBulletWorld, action: PlanAction, *, last: bool = True) -> Handoff:
                index = next(handoffs)
                if action.name != self.action:
                    handoff = fill(world, action, last=last)
                else:
                    handoff = self._section(world, instance, action, index, k, rng, last)
                if handoff.success:  # the replan that follows is slow too
                    time.sleep(self.config.planning_delay)
                return handoff

            time.sleep(self.config.planning_delay)
            run_episode(world, instance, handle, self.config.run)

    def _section(
        self,
        world: PyBulletWorld,
        instance: TaskInstance,
        action: PlanAction,
        index: int,
        k: int,
        rng: np.random.Generator,
        last: bool,
    ) -> Handoff:
        steps = self.config.step_limit or instance.section_steps
        section = Section.of(instance, action, steps)
        spec = self.skill.observation_for(section)
        ready = functools.partial(SectionReady, self.number, index, k, instance.seed)
        with world.snapshot() as restore:
            for play in range(self.config.repeats):
                if play:
                    restore()
                result = self._play(world, section, spec, ready, play, rng)
        self.registry.leave(world, section, result, self.skill.control, last=last)
        return Handoff(action.name, action.args, result.success, result.steps, result.reason)

    def _play(
        self,
        world: PyBulletWorld,
        section: Section,
        spec: ObservationSpec,
        ready: Callable[..., SectionReady],
        play: int,
        rng: np.random.Generator,
    ) -> SectionResult:
        """Offer the section from the world's current state (`ready` makes the message of it
        from the observation, the planning time, the time and `play`); if accepted, the learner
        plays it."""
        observation = observe(world, spec, section.bound)
        _check_finite(observation)
        planning = time.perf_counter() - self.since
        self.link.send(ready(observation, planning, time.time(), play))
        command = self.link.recv()
        self.since = time.perf_counter()
        if not isinstance(command, Accept):
            raise _EndEpisode  # Reject, or an Abandon that overtook the Accept
        link = LearnerLink(self.number, self.link)
        skill = dataclasses.replace(self.skill, policy=lambda section: link)
        try:
            return skill.run(world, section, rng, link)
        finally:
            self.since = time.perf_counter()


def _check_finite(observation: Observation) -> None:
    for key, value in observation.items():
        if not np.all(np.isfinite(value)):
            raise PhysicsBlowUp(f"observation {key!r} is not finite: {value}")


class LearnerLink:
    """The policy and recorder of a section run by the learner: `act` answers the previous step
    and waits for the next action; `end` answers the last."""

    def __init__(self, number: int, link: WorkerEnd) -> None:
        self.number, self.link = number, link
        self.steps = 0

    def reset(self, section: Section, rng: np.random.Generator) -> None:
        pass

    def act(self, observation: Observation, world: PyBulletWorld) -> NDArray[np.float64]:
        _check_finite(observation)
        if self.steps > 0:  # the first observation went out with SectionReady
            self.link.send(Transition(self.number, observation, 0.0, False, False))
        self.steps += 1
        command = self.link.recv()
        if isinstance(command, Act):
            return np.asarray(command.action, dtype=np.float64)
        if isinstance(command, Abandon):
            raise _EndEpisode
        raise RuntimeError(f"worker {self.number}: {command!r} in the middle of a section")

    def step(self, section: Section, step: Step) -> None:
        pass

    def end(self, section: Section, observation: Observation, result: SectionResult) -> None:
        _check_finite(observation)
        solved = result.success
        self.link.send(
            Transition(self.number, observation, float(solved), solved, not solved, result.reason)
        )
