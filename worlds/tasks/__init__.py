"""The benchmark tasks: each a folder with world.yaml, domain.pddl, stream.pddl and task.py."""

from __future__ import annotations

from worlds.tasks._task import TaskDefinition, TaskInstance, sample_task
from worlds.tasks.coffee.task import DEFINITION as COFFEE
from worlds.tasks.coffee_preparation.task import DEFINITION as COFFEE_PREPARATION
from worlds.tasks.square.task import DEFINITION as SQUARE
from worlds.tasks.three_piece.task import DEFINITION as THREE_PIECE
from worlds.tasks.tool_hang.task import DEFINITION as TOOL_HANG

TASKS: dict[str, TaskDefinition] = {
    d.name: d for d in (SQUARE, THREE_PIECE, TOOL_HANG, COFFEE, COFFEE_PREPARATION)
}
VARIANTS = ("default", "broad")

__all__ = ["TASKS", "VARIANTS", "TaskDefinition", "TaskInstance", "sample_task"]
