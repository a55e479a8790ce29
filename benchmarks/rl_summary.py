"""The paper's main table from the runs of the seed protocol (issue 46):

    python benchmarks/rl_summary.py [--results benchmarks/results/protocol]

It trains and evaluates nothing. benchmarks/protocol.yaml is its manifest: the rows, the
recipe they were trained with, the paper's figures and those the table had before the
protocol. Each cell is read from ``<results>/<row>/<method>-seed<k>.json`` (benchmarks/protocol.py
writes them), and given as the mean and standard deviation over the training seeds that have
a result, as the paper gives its 5 seeds'. It writes benchmarks/results/rl-summary.md.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parent.parent
MANIFEST = ROOT / "benchmarks" / "protocol.yaml"
RESULTS = ROOT / "benchmarks" / "results" / "protocol"
SUMMARY = ROOT / "benchmarks" / "results" / "rl-summary.md"
METHODS = ("bc", "scratch", "spire")
"""In the manifest's order of figures: BC, RL from scratch, SPIRE."""


def cells(results: Path, row: str, method: str) -> list[dict[str, Any]]:
    """The results of `method` on `row`, one per training seed, in seed order."""
    files = sorted(
        (results / row).glob(f"{method}-seed*.json"), key=lambda p: int(p.stem[len(method) + 5 :])
    )
    return [json.loads(f.read_text()) for f in files]


def spread(values: Sequence[float]) -> tuple[float, float]:
    """Mean and sample standard deviation (0 for a single value)."""
    return statistics.fmean(values), statistics.stdev(values) if len(values) > 1 else 0.0


def success_of(runs: Sequence[dict[str, Any]]) -> list[float]:
    return [100 * r["evaluation"]["success_rate"] for r in runs]


def steps_of(runs: Sequence[dict[str, Any]]) -> list[float]:
    return [
        r["evaluation"]["mean_steps"] for r in runs if r["evaluation"]["mean_steps"] is not None
    ]


def shown(runs: Sequence[dict[str, Any]], paper: float | None, before: float | None) -> str:
    """A success cell: ours (mean ± std over n seeds), then the paper's and the earlier one."""
    if not runs:
        text = "not run"
    else:
        mean, std = spread(success_of(runs))
        text = f"{mean:.1f} ± {std:.1f} (n={len(runs)})"
    return f"{text} [{_number(paper, ' %')}; {_number(before, ' %')}]"


def steps_shown(runs: Sequence[dict[str, Any]], paper: float | None, before: float | None) -> str:
    steps = steps_of(runs)
    text = "-" if not steps else f"{statistics.fmean(steps):.1f}"
    return f"{text} [{_number(paper)}; {_number(before)}]"


def _number(value: float | None, unit: str = "") -> str:
    return "-" if value is None else f"{value:g}{unit}"


def above(spire: Sequence[dict[str, Any]], bc: Sequence[dict[str, Any]]) -> str:
    """Whether SPIRE's mean success is above BC's by more than the combined standard error
    (both need two seeds or more), and its mean steps below BC's."""
    if len(spire) < 2 or len(bc) < 2:
        return "too few seeds"
    a, b = success_of(spire), success_of(bc)
    error = math.sqrt(statistics.variance(a) / len(a) + statistics.variance(b) / len(b))
    difference = statistics.fmean(a) - statistics.fmean(b)
    fewer = bool(steps_of(spire)) and bool(steps_of(bc))
    fewer = fewer and statistics.fmean(steps_of(spire)) < statistics.fmean(steps_of(bc))
    verdict = "above" if difference > error else "tie"
    return f"{verdict} ({difference:+.1f} against ±{error:.1f}){', fewer steps' if fewer else ''}"


def render(manifest: Path = MANIFEST, results: Path = RESULTS) -> str:
    spec = yaml.safe_load(manifest.read_text())
    recipe = spec["recipe"]
    lines = [
        "# The learned skills under the seed protocol (ours, [the paper's; before the protocol])",
        "",
        f"Written by `python benchmarks/rl_summary.py` from `{results.relative_to(ROOT)}`, as"
        " benchmarks/protocol.py leaves it; every row's recipe is benchmarks/protocol.yaml's,"
        " written down before its evaluations ran.",
        "",
        "- **Ours:** "
        f"{recipe['observation']} observations (object poses relative to the gripper, exact, from"
        f" the simulator); {recipe['demos']} demonstration episodes (seeds 0-"
        f"{recipe['demos'] - 1}); BC {recipe['bc_steps']} steps; RL {recipe['rl_frames']} frames"
        f" per learned action with {recipe['rl_workers']} TAMP workers (RL training seeds from"
        f" 1,000,000); {recipe['eval_episodes']} evaluation episodes per training seed (seeds"
        f" 1000-{999 + recipe['eval_episodes']}), one attempt per section. Success is the mean ±"
        " standard deviation over the training seeds with a result (n); steps the mean of the"
        " seeds' mean steps of their successful rollouts. 2 CPU cores.",
        f"- **The paper's:** {spec['paper']['setting']}; {spec['paper']['source']}.",
        f"- **Before the protocol:** {spec['before']['setting']} ({spec['before']['source']}).",
        "- **SPIRE above BC** when its mean success exceeds BC's by more than the combined standard"
        " error, sqrt(s_SPIRE^2 / n_SPIRE + s_BC^2 / n_BC); otherwise a tie.",
        "",
        "| row | BC success | RL success | SPIRE success | BC steps | RL steps | SPIRE steps | SPIRE against BC | wall time |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for row, entry in spec["rows"].items():
        runs = {m: cells(results, row, m) for m in METHODS}
        paper, before = entry["paper"], entry["before"]
        successes = [
            shown(runs[m], paper["success"][i], before["success"][i]) for i, m in enumerate(METHODS)
        ]
        steps = [
            steps_shown(runs[m], paper["steps"][i], before["steps"][i])
            for i, m in enumerate(METHODS)
        ]
        seconds = sum(r["training_seconds"] for m in ("scratch", "spire") for r in runs[m])
        seconds += sum(r["training_seconds"] for r in runs["bc"]) if not runs["spire"] else 0
        hours = f"{seconds / 3600:.1f} h" if seconds else "-"
        lines.append(
            f"| {row} | {' | '.join(successes)} | {' | '.join(steps)} | "
            f"{above(runs['spire'], runs['bc'])} | {hours} |"
        )
    lines += [
        "",
        "Wall time: the training seconds of the row's SPIRE runs (BC's included) and RL-from-scratch"
        " runs, summed over their seeds, as each result file records them (`training_seconds`).",
    ]
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", type=Path, default=RESULTS)
    args = parser.parse_args()
    SUMMARY.write_text(render(results=args.results.resolve()))
    print(SUMMARY.read_text())


if __name__ == "__main__":
    main()
