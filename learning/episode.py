"""The main job: one task run end to end in PyBullet, TAMP planning the classical actions and
the registered skills running the learned ones (the paper's Algorithm 1), optionally animated.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from skills.animation import FrameRecorder
from skills.experts import ExpertConfig
from skills.experts.scripted import scripted_skills
from skills.registry import SkillRegistry
from skills.skill import Recorder
from tamp.execution import RunConfig, RunReport, run_episode
from tamp.tasks import TaskInstance, load_task, sample_task
from worlds.pybullet_world import PyBulletWorld


@dataclass(frozen=True)
class EpisodeConfig:
    task: str = "tool_hang"
    """A built-in task's name or a task folder's path (`tamp.tasks.load_task`)."""
    seed: int = 0
    """Seeds the initial state and the skills' noise."""
    variant: str = "default"
    """The task's placement ranges: ``default``, or ``broad``'s wider ones."""
    skills: str = "scripted"
    """``scripted`` experts, ``keyboard`` teleoperation, or a folder of trained policies
    (``<action>.pt``, from ``tamp train bc``)."""
    fill_scripted: bool = False
    """With a folder of policies: a learned action without one is run by its scripted expert
    (else that is an error)."""
    gif: Path | None = None
    """Write an animation of the rollout here."""
    run: RunConfig = field(default_factory=RunConfig)
    experts: ExpertConfig = field(default_factory=ExpertConfig)


def load_registry(config: EpisodeConfig) -> SkillRegistry:
    definition = load_task(config.task)
    if config.skills == "scripted":
        return scripted_skills(definition, config.experts)
    if config.skills == "keyboard":
        from skills.teleop import KeyboardPolicy

        registry = SkillRegistry()
        for name in definition.learned:
            registry.register(name, lambda section: KeyboardPolicy())
        return registry
    from learning.policy import load_skills  # torch is imported only when policies are used

    fill = scripted_skills(definition, config.experts) if config.fill_scripted else None
    return load_skills(Path(config.skills), definition, fill)


def run_task(
    config: EpisodeConfig, recorder: Recorder | None = None
) -> tuple[TaskInstance, RunReport]:
    """Sample the task's initial state, run it to success, failure or a limit."""
    registry = load_registry(config)
    instance = sample_task(load_task(config.task), config.seed, config.variant)
    rng = np.random.default_rng(config.seed)
    with PyBulletWorld(instance.spec) as world:
        for name, pose in instance.poses.items():
            world.set_pose(name, pose)
        handler = registry.handler(instance, rng, recorder)
        if config.gif is None:
            report = run_episode(world, instance, handler, config.run)
        else:
            with FrameRecorder(world) as frames:
                report = run_episode(world, instance, handler, config.run)
            frames.save(config.gif)
    return instance, report


def report_json(instance: TaskInstance, report: RunReport) -> dict[str, Any]:
    """The episode as JSON: outcome, plans, handoffs, failures, planning times."""
    return {
        "task": instance.definition.name,
        "variant": instance.variant,
        "seed": instance.seed,
        "outcome": report.outcome.value,
        "success": report.outcome.value == "success",
        "reason": report.reason,
        "plans": [list(p) for p in report.plans],
        "replans": report.replans,
        "planning_seconds": [round(s, 3) for s in report.planning_seconds],
        "total_planning_seconds": round(sum(report.planning_seconds), 3),
        "handoffs": [
            {
                "action": h.action,
                "args": list(h.args),
                "success": h.success,
                "steps": h.steps,
                "reason": h.reason,
            }
            for h in report.handoffs
        ],
        "failures": [str(f) for f in report.failures],
        "seconds": round(report.seconds, 2),
    }
