"""The task a command is given: a built-in task's name or a task folder's path."""

from __future__ import annotations

from typing import TYPE_CHECKING

from tamp.cli._outputs import refuse
from tamp.errors import PddlError, SpecError

if TYPE_CHECKING:
    from tamp.tasks import TaskDefinition


def task_named(command: str, task: str, variant: str | None = None) -> TaskDefinition | None:
    """The task `task` names, read and checked (with its `variant`, when given); None after
    saying on stderr why there is none (no such task or variant, or the error its folder holds,
    at its file, line and column)."""
    from tamp.tasks import load_task

    try:
        definition = load_task(task)
        if variant is not None:
            definition.world_variant(variant)
    except (SpecError, PddlError) as error:
        refuse(command, str(error))
        return None
    return definition
