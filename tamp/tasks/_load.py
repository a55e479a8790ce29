"""Finding a task: a folder given by its path, or a built-in one by its name."""

from __future__ import annotations

import functools
import shutil
from pathlib import Path

import worlds
from tamp.errors import SpecError
from tamp.tasks._definition import TaskDefinition
from tamp.tasks._file import FILES, read_task

BUILTIN = Path(worlds.__file__).resolve().parent / "tasks"
"""The built-in tasks' folders, one per task."""

VARIANTS = ("default", "broad")
"""The placement ranges every built-in task has: its world's, and `broad`'s wider ones."""


def builtin_tasks() -> tuple[str, ...]:
    """The built-in tasks' names (their folders'), in alphabetical order."""
    return tuple(sorted(p.parent.name for p in BUILTIN.glob("*/task.yaml")))


def folder_of(task: str | Path) -> Path:
    """The folder of `task`: a path to a task folder, or a built-in task's name."""
    text = str(task)
    if isinstance(task, Path) or "/" in text or text.startswith("."):
        return Path(task).resolve()
    if text in builtin_tasks():
        return BUILTIN / text
    if Path(text).is_dir():
        return Path(text).resolve()
    raise SpecError(
        f"no task {text!r}: not a task folder, nor a built-in task ({', '.join(builtin_tasks())})"
    )


def load_task(task: str | Path) -> TaskDefinition:
    """The task `task` names (a folder's path or a built-in name), read and checked; the same
    object again while its files are unchanged."""
    folder = folder_of(task)
    stamps = tuple(
        (name, (folder / name).stat().st_mtime_ns if (folder / name).exists() else 0)
        for name in (*FILES, "hooks.py")
    )
    return _read(folder, stamps)


@functools.lru_cache(maxsize=64)
def _read(folder: Path, stamps: tuple[tuple[str, int], ...]) -> TaskDefinition:
    return read_task(folder)


def copy_task(task: str | Path, folder: str | Path) -> Path:
    """A copy of `task`'s folder at `folder` (which must not exist), to edit into a new task."""
    target = Path(folder)
    if target.exists():
        raise SpecError(f"{target}: exists already; copy a task into a new folder")
    shutil.copytree(folder_of(task), target, ignore=shutil.ignore_patterns("__pycache__"))
    return target
