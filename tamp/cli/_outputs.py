"""What a command will write, checked before it works: a long run must not end on a path it
cannot write, nor in a format it cannot write in."""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path

BAD_INPUT = 2
"""The exit status of a command refused on its input."""


def refuse(command: str, message: str) -> int:
    """Say why `command` refuses its input, on stderr, in the one form every command uses."""
    print(f"tamp {command}: {message}", file=sys.stderr)
    return BAD_INPUT


def writable(
    command: str, path: Path | None, *, folder: bool = False, suffixes: Sequence[str] = ()
) -> bool:
    """Whether the output `path` (with `folder`, the folder to write files in; None: no output
    asked for) can be written, in one of `suffixes` when given; if not, says so on stderr."""
    if path is None:
        return True
    probe = path / ".probe" if folder else path.with_name(path.name + ".probe")
    # Folders made for the probe are removed again: a command refused later leaves nothing.
    made = [p for p in (probe.parent, *probe.parent.parents) if not p.exists()]
    try:
        if folder and path.exists() and not path.is_dir():
            raise NotADirectoryError(0, "a file, not a folder")
        if not folder and path.is_dir():
            raise IsADirectoryError(0, "a folder, not a file")
        probe.parent.mkdir(parents=True, exist_ok=True)
        probe.touch()
        probe.unlink()
    except OSError as error:
        refuse(command, f"{path}: cannot be written: {error.strerror or error}")
        return False
    finally:
        for folder_made in made:  # deepest first
            try:
                folder_made.rmdir()
            except OSError:
                break
    if suffixes and path.suffix.lower() not in suffixes:
        kinds = " or ".join(suffixes)
        refuse(command, f"{path}: cannot be written: the name must end in {kinds}")
        return False
    return True


def write_text(path: Path, text: str) -> None:
    """Write `path` whole or not at all: a reader, or a run stopped mid-write, never sees half."""
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.name + ".partial")
    partial.write_text(text)
    partial.replace(path)
