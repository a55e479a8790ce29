"""Progress on a terminal: a bar on stderr while a long command works, nothing when stderr is
not a terminal or the command prints JSON."""

from __future__ import annotations

import sys
from collections.abc import Callable, Mapping
from typing import Any

Progress = Callable[[int, dict[str, float]], None]


def with_progress(
    total: int,
    description: str,
    unit: str,
    fields: Mapping[str, tuple[str, str]],
    run: Callable[[Progress], Any],
    *,
    quiet: bool = False,
) -> Any:
    """`run(progress)` under a progress bar that shows each logged row's `fields` (row key ->
    label and format spec) as they come; the bar opens at the first row, so input refused
    before any work prints none."""
    if quiet or not sys.stderr.isatty():
        return run(lambda count, row: None)
    from tqdm import tqdm

    bar: tqdm[Any] | None = None
    shown: dict[str, str] = {}

    def progress(count: int, row: dict[str, float]) -> None:
        nonlocal bar
        if bar is None:
            bar = tqdm(total=total, desc=description, unit=unit, file=sys.stderr, mininterval=1.0)
        for key, (label, spec) in fields.items():
            if key in row:
                shown[label] = format(row[key], spec)
        bar.set_postfix(shown, refresh=False)
        bar.update(count - bar.n)

    try:
        return run(progress)
    finally:
        if bar is not None:
            bar.close()


def episode_lines(quiet: bool) -> Callable[[str], None]:
    """Where a command's line per finished episode goes: stderr, unless `quiet`."""
    if quiet:
        return lambda line: None
    return lambda line: print(line, file=sys.stderr, flush=True)
