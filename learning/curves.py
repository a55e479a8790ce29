"""What a training run logs: one CSV row per logged step, and a PNG of its curves.

The CSV survives a resume: rows past the step a run resumes from are dropped, so the log never
holds steps twice.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping, Sequence
from pathlib import Path


class CsvLog:
    def __init__(self, path: Path, columns: Sequence[str], resume_step: int | None = None) -> None:
        """A log at `path` with `columns` (the first is the step). With `resume_step`, the rows
        already there up to that step are kept; otherwise the file starts afresh."""
        self.path, self.columns = path, list(columns)
        kept: list[dict[str, str]] = []
        if resume_step is not None and path.is_file():
            with path.open(newline="") as f:
                kept = [
                    r for r in csv.DictReader(f) if int(float(r[self.columns[0]])) <= resume_step
                ]
        path.parent.mkdir(parents=True, exist_ok=True)
        with path.open("w", newline="") as f:
            writer = csv.DictWriter(f, self.columns)
            writer.writeheader()
            writer.writerows(kept)

    def write(self, row: Mapping[str, float | int | str]) -> None:
        with self.path.open("a", newline="") as f:
            csv.DictWriter(f, self.columns).writerow({k: row.get(k, "") for k in self.columns})

    def rows(self) -> list[dict[str, float]]:
        with self.path.open(newline="") as f:
            return [
                {k: float(v) for k, v in r.items() if v not in ("", None)}
                for r in csv.DictReader(f)
            ]


def plot_curves(log: CsvLog, out: Path, title: str, columns: Sequence[str] | None = None) -> None:
    """One panel per logged column (those of `columns`, if given) against the step column;
    columns never logged (or only as NaN) get no panel."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = log.rows()
    step, *logged = log.columns
    panels = plotted(rows, columns or logged)
    if not panels:
        return
    width = min(3, len(panels))
    height = math.ceil(len(panels) / width)
    figure, axes = plt.subplots(height, width, figsize=(4 * width, 3 * height), squeeze=False)
    for axis, column in zip(axes.flat, panels, strict=False):
        points = [(r[step], r[column]) for r in rows if column in r]
        axis.plot(*zip(*points, strict=True), marker="." if len(points) < 30 else None)
        axis.set_xlabel(step)
        axis.set_title(column)
        axis.grid(alpha=0.3)
    for axis in list(axes.flat)[len(panels) :]:
        axis.axis("off")
    figure.suptitle(title)
    figure.tight_layout()
    figure.savefig(out, dpi=80)
    plt.close(figure)


def plotted(rows: Sequence[dict[str, float]], columns: Sequence[str]) -> list[str]:
    """The columns that get a panel: those with a number in some row. A column logged only as
    NaN (RL from scratch's deviation from BC) would be an empty panel."""
    return [c for c in columns if any(not math.isnan(r.get(c, math.nan)) for r in rows)]
