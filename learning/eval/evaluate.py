"""Evaluating skills on whole tasks: the paper's two metrics, success rate and the mean steps of
the successful rollouts, per task and per section, over seeded episodes run in parallel.

An episode's result depends only on its seed, so the numbers do not depend on how many worker
processes share the episodes.
"""

from __future__ import annotations

import multiprocessing
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from learning.episode import EpisodeConfig, report_json, run_task
from learning.seeds import EVALUATION, SeedRange, SeedRanges, check_disjoint
from tamp.errors import require
from tamp.execution import RunConfig
from tamp.tasks import load_task


@dataclass(frozen=True)
class EvalConfig:
    task: str = "square"
    skills: str = "scripted"
    """``scripted`` experts or a folder of trained policies (``<action>.pt``)."""
    episodes: int = 50
    """Episodes, from `seed` on."""
    workers: int = 1
    """Processes the episodes are shared among."""
    seed: int = EVALUATION.first
    """Episode k runs seed + k. Seeds a policy was trained or selected on are refused
    (`learning.seeds`)."""
    variant: str = "default"
    """The task's placement ranges: ``default``, or ``broad``'s wider ones."""
    fill_scripted: bool = False
    """Learned actions without a trained policy run their scripted expert (else an error)."""
    run: RunConfig = field(default_factory=lambda: RunConfig(retry_learned=False))
    """Episode limits; by default a failed section ends its episode (the paper scores one
    attempt per section)."""
    counted: bool = True
    """Planning budgets counted in work, not seconds (`RunConfig.counted`): an episode plays the
    same however loaded the machine is, so two evaluations of one policy on the same seeds
    agree, whatever else runs beside them. False to keep `run`'s budgets as they are."""

    def __post_init__(self) -> None:
        for option in ("episodes", "workers"):
            require(getattr(self, option) >= 1, self, option, "at least 1")

    @property
    def seeds(self) -> SeedRange:
        """The episodes' seeds."""
        return SeedRange(self.seed, self.seed + self.episodes - 1, "evaluated")


@dataclass(frozen=True)
class SectionStats:
    attempts: int
    successes: int
    mean_steps: float | None
    """Mean control steps of the successful attempts (None without any)."""

    @property
    def success_rate(self) -> float:
        return self.successes / self.attempts if self.attempts else 0.0


@dataclass(frozen=True)
class EvalResult:
    task: str
    skills: str
    episodes: int
    successes: int
    mean_steps: float | None
    """Mean learned-action steps of the successful episodes (the paper's steps metric)."""
    sections: dict[str, SectionStats]
    runs: list[dict[str, Any]]
    """Each episode's `report_json`, in seed order."""
    seconds: float
    seeds: dict[str, Any] = field(default_factory=dict)
    """The seed ranges: those evaluated, and per policy file those it was trained and selected
    on (`learning.seeds`)."""

    @property
    def success_rate(self) -> float:
        return self.successes / self.episodes

    def failures(self) -> list[dict[str, Any]]:
        """Seed, outcome and reason of each failed episode, in seed order."""
        return [
            {"seed": r["seed"], "outcome": r["outcome"], "reason": r["reason"]}
            for r in self.runs
            if not r["success"]
        ]

    def to_json(self) -> dict[str, Any]:
        return {
            "task": self.task,
            "skills": self.skills,
            "episodes": self.episodes,
            "successes": self.successes,
            "success_rate": self.success_rate,
            "mean_steps": self.mean_steps,
            "sections": {
                name: {
                    "attempts": s.attempts,
                    "successes": s.successes,
                    "success_rate": s.success_rate,
                    "mean_steps": s.mean_steps,
                }
                for name, s in self.sections.items()
            },
            "seconds": round(self.seconds, 1),
            "seeds": self.seeds,
            "runs": self.runs,
        }

    @classmethod
    def from_json(cls, payload: dict[str, Any]) -> EvalResult:
        sections = {
            name: SectionStats(s["attempts"], s["successes"], s["mean_steps"])
            for name, s in payload["sections"].items()
        }
        return cls(
            payload["task"],
            payload["skills"],
            payload["episodes"],
            payload["successes"],
            payload["mean_steps"],
            sections,
            payload.get("runs", []),
            payload["seconds"],
            payload.get("seeds", {}),
        )


def _episode(config: EpisodeConfig) -> dict[str, Any]:
    instance, report = run_task(config)
    return report_json(instance, report)


def _single_threaded() -> None:
    # Two workers on two cores: each must not spread its tensor maths over both. Ctrl-C is the
    # parent's (leaving the pool terminates them), not a traceback from each worker.
    import signal

    import torch

    signal.signal(signal.SIGINT, signal.SIG_IGN)

    torch.set_num_threads(1)


def evaluate(
    config: EvalConfig, progress: Callable[[dict[str, Any]], None] | None = None
) -> EvalResult:
    """Run `config.episodes` seeded episodes; `progress` sees each episode's result as it ends."""
    start = time.perf_counter()
    episodes = [
        EpisodeConfig(
            task=config.task,
            seed=config.seed + k,
            variant=config.variant,
            skills=config.skills,
            fill_scripted=config.fill_scripted,
            run=config.run.counted() if config.counted else config.run,
        )
        for k in range(config.episodes)
    ]
    from learning.episode import load_registry

    seen = policy_seeds(config)  # refused before any episode: a training score is no figure
    load_registry(episodes[0])  # bad skills fail here, once, not in every worker
    runs: list[dict[str, Any]] = []
    if config.workers == 1:
        for episode in episodes:
            runs.append(_episode(episode))
            if progress is not None:
                progress(runs[-1])
    else:
        context = multiprocessing.get_context("spawn")
        with context.Pool(min(config.workers, len(episodes)), _single_threaded) as pool:
            for run in pool.imap(_episode, episodes):
                runs.append(run)
                if progress is not None:
                    progress(run)
    result = summarize(
        load_task(config.task).name, config.skills, runs, time.perf_counter() - start
    )
    ranges = {name: seeds.to_json() for name, seeds in seen.items()}
    return replace(result, seeds={"evaluated": config.seeds.to_json(), "policies": ranges})


def policy_seeds(config: EvalConfig) -> dict[str, SeedRanges]:
    """The seeds each policy file of `config.skills` was trained and selected on; `SeedError`
    if the evaluation's seeds overlap any of them."""
    if config.skills == "scripted" or not Path(config.skills).is_dir():
        return {}
    from learning.policy import TrainedPolicy

    seen = {}
    for path in sorted(Path(config.skills).glob("*.pt")):
        seeds = TrainedPolicy.load(path, task=load_task(config.task).name).seeds
        check_disjoint(config.seeds, seeds, str(path))
        seen[path.stem] = seeds
    return seen


def summarize(
    task: str, skills: str, runs: Sequence[dict[str, Any]], seconds: float = 0.0
) -> EvalResult:
    """The metrics of episode results (`report_json`s)."""
    successful = [r for r in runs if r["success"]]
    steps = [sum(h["steps"] for h in r["handoffs"]) for r in successful]
    sections: dict[str, SectionStats] = {}
    names = dict.fromkeys(h["action"] for r in runs for h in r["handoffs"])
    for name in names:
        handoffs = [h for r in runs for h in r["handoffs"] if h["action"] == name]
        done = [h["steps"] for h in handoffs if h["success"]]
        sections[name] = SectionStats(
            len(handoffs), len(done), float(np.mean(done)) if done else None
        )
    return EvalResult(
        task,
        skills,
        len(runs),
        len(successful),
        float(np.mean(steps)) if steps else None,
        sections,
        list(runs),
        seconds,
    )


def markdown_table(results: Sequence[EvalResult], labels: Sequence[str] | None = None) -> str:
    """The paper's layout: one row per task and method, success rate and mean steps, then one
    row per section."""
    labels = labels or [r.skills for r in results]
    lines = [
        "| task | skills | success | steps | sections (success, steps) |",
        "|---|---|---|---|---|",
    ]
    for result, label in zip(results, labels, strict=True):
        steps = f"{result.mean_steps:.1f}" if result.mean_steps is not None else "-"
        sections = "; ".join(
            f"{name} {s.success_rate:.0%} ({s.successes}/{s.attempts}), "
            + (f"{s.mean_steps:.1f}" if s.mean_steps is not None else "-")
            for name, s in result.sections.items()
        )
        lines.append(
            f"| {result.task} | {label} | {result.success_rate:.1%} "
            f"({result.successes}/{result.episodes}) | {steps} | {sections} |"
        )
    return "\n".join(lines) + "\n"
