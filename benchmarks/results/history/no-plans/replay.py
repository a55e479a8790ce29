"""Replay an episode with the scripted experts and keep the state its last plan started from
(shared by the scripts in this folder)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig, RunReport
from tamp.kinematics._streams import Scene
from tamp.streams import SolveConfig, StreamProblem
from worlds.tasks._task import SymbolicState, TaskInstance


def last_plan_state(
    task: str, seed: int, plan_seconds: float | None = None
) -> tuple[TaskInstance, RunReport, SymbolicState]:
    """The episode's instance, its report and the observed state of its last plan; each plan
    gets `plan_seconds` (the episode's default, 120 s, if None)."""
    states: list[SymbolicState] = []
    original = TaskInstance.stream_problem

    def recorded(self: TaskInstance, scene: Any, state: Any = None) -> StreamProblem:
        states.append(state)
        return original(self, scene, state)

    config = EpisodeConfig(task=task, seed=seed)
    if plan_seconds is not None:
        config = replace(config, run=RunConfig(solve=SolveConfig(max_time=plan_seconds)))
    TaskInstance.stream_problem = recorded  # type: ignore[method-assign]
    try:
        instance, report = run_task(config)
    finally:
        TaskInstance.stream_problem = original  # type: ignore[method-assign]
    return instance, report, states[-1]


def scene_at(instance: TaskInstance, state: SymbolicState) -> Scene:
    """The planner's Drake scene with the objects and fixture joints where `state` has them."""
    scene = instance.scene()
    scene.set_poses(state.poses)
    for (body, joint), value in state.joints.items():
        scene.world.set_joint(body, joint, value)
    return scene
