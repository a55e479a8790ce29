"""The benchmark tasks: each a folder with world.yaml, domain.pddl, stream.pddl and task.py."""

from __future__ import annotations

from worlds.tasks._task import TaskDefinition, TaskInstance, sample_task
from worlds.tasks.square.task import DEFINITION as SQUARE

TASKS: dict[str, TaskDefinition] = {d.name: d for d in (SQUARE,)}
VARIANTS = ("default", "broad")

__all__ = ["TASKS", "VARIANTS", "TaskDefinition", "TaskInstance", "sample_task"]
