"""The task a command is given, by name."""

from __future__ import annotations

from typing import TYPE_CHECKING

from tamp.cli._outputs import refuse

if TYPE_CHECKING:
    from worlds.tasks import TaskDefinition


def task_named(command: str, name: str) -> TaskDefinition | None:
    """The task `name`; None after saying, on stderr, that there is none (and which there are)."""
    from worlds.tasks import TASKS

    definition = TASKS.get(name)
    if definition is None:
        refuse(command, f"no task {name!r} (tasks: {', '.join(TASKS)})")
    return definition
