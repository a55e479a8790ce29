"""The scheduler benchmark: learner-side frames per second with 1, 2, 4... TAMP workers, against
the paper's efficiency remark.

The learner moves the arm at random with the gripper kept closed, so no section is solved,
every section runs its step limit H and every episode needs a fresh plan: planning dominates.
With one worker the learner waits T (planning, classical execution) for each section of t H
seconds, H / (T + t H) frames per second; with enough workers it never waits, 1 / t: a
speed-up of k + 1 where k = T / (t H). With n workers that plan on their own cores the bound
is min(n, k + 1); on c cores, min(n, k + 1, c).

Two measurements. `real`: the planner as it is; on a 2-core machine the workers' planning shares
the cores, so the speed-up is bounded by them. `slow`: each plan held back by a sleep
(`SchedulerConfig.planning_delay`), which costs no CPU, and long sections, so the speed-up of
enough workers is the formula's k + 1 and not the cores'.
"""

from __future__ import annotations

import os
import statistics
import time
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from learning.scheduler.backend import BACKENDS
from learning.scheduler.config import SchedulerConfig
from learning.scheduler.rollout import run_frames
from learning.scheduler.scheduler import TampScheduler
from tamp.errors import require

POLICY = "random arm motions, the gripper kept closed: every section runs its H steps unsolved"


@dataclass(frozen=True)
class SchedulerBenchConfig:
    task: str = "square"
    """The task whose first learned action the workers plan to."""
    workers: tuple[int, ...] = (1, 2, 4)
    """Worker counts, measured one after another."""
    sections: int = 24
    """Sections measured per worker count (after a warm-up of one section per worker)."""
    step_limit: int = 100
    """H of the `real` measurement."""
    slow_delay: float = 5.0
    """Seconds of sleep per plan in the `slow` measurement (0: skip it): with `slow_step_limit`
    it makes k about 2, so that 4 workers are more than the k + 1 the formula needs."""
    slow_step_limit: int = 2000
    """H of the `slow` measurement: sections long enough that the real planning's CPU (about
    1.2 s a plan on Square) fits beside the stepping on two cores."""
    slow_workers: tuple[int, ...] = (1, 4)
    """Worker counts of the `slow` measurement."""
    slow_sections: int = 8
    """Sections measured per worker count in the `slow` measurement."""
    backend: str = "local"
    """``local`` processes or ``ray``."""
    seed: int = 0
    """Seeds the random actions (the episodes are RL training seeds, `SchedulerConfig`)."""

    def __post_init__(self) -> None:
        ok = bool(self.workers) and all(w >= 1 for w in self.workers)
        require(ok, self, "workers", "whole numbers, each at least 1")
        for option in ("sections", "step_limit", "slow_step_limit", "slow_sections"):
            require(getattr(self, option) >= 1, self, option, "at least 1")
        require(self.slow_delay >= 0, self, "slow_delay", "0 or more")
        require(self.backend in BACKENDS, self, "backend", f"one of {', '.join(BACKENDS)}")


def measure(config: SchedulerConfig, sections: int, seed: int = 0) -> dict[str, Any]:
    """Learner-side FPS of `sections` random-action sections through a scheduler made from
    `config`, after a warm-up of one section per worker (their first plans overlap the start)."""
    rng = np.random.default_rng(seed)

    def policy(observation: Any) -> np.ndarray[Any, Any]:
        action = rng.uniform(-1.0, 1.0, 7)
        action[6] = 1.0  # the hand never lets go, so no section is solved by chance
        return action

    start = time.perf_counter()
    with TampScheduler(config) as env:
        startup = time.perf_counter() - start
        steps = config.step_limit
        run_frames(env, policy, frames=config.workers * steps)
        stats = run_frames(env, policy, frames=sections * steps)
        scheduler = env.stats
    planning = scheduler.planning_seconds[config.workers :]
    return {
        "workers": config.workers,
        "frames": stats.frames,
        "seconds": round(stats.seconds, 2),
        "fps": round(stats.fps, 1),
        "sections": stats.episodes,
        "mean_planning_seconds": round(statistics.mean(planning), 3),
        "mean_section_seconds": round(statistics.mean(stats.section_seconds), 3),
        "median_planning_seconds": round(statistics.median(planning), 3),
        "median_section_seconds": round(statistics.median(stats.section_seconds), 3),
        "median_wait_seconds": round(statistics.median(stats.wait_seconds), 3),
        "startup_seconds": round(startup, 1),
        "crashed": scheduler.crashed,
        "hung": scheduler.hung,
    }


def _series(
    base: SchedulerConfig, counts: tuple[int, ...], sections: int, cores: int | None
) -> dict[str, Any]:
    """`cores`: the planning uses the CPU, so no more than that many workers plan at once
    (None: it sleeps)."""
    rows = [measure(replace(base, workers=n), sections) for n in counts]
    single = next((r for r in rows if r["workers"] == 1), None)
    result: dict[str, Any] = {"runs": rows}
    if single is None:
        return result
    T, tH = single["mean_planning_seconds"], single["mean_section_seconds"]
    k = T / tH
    result |= {
        "single_worker_planning_seconds": T,
        "single_worker_section_seconds": tH,
        "k": round(k, 2),
        "formula_speedup": round(k + 1, 2),
    }
    for row in rows:
        row["speedup"] = round(row["fps"] / single["fps"], 2)
        row["predicted_speedup"] = round(min(row["workers"], k + 1, cores or row["workers"]), 2)
        row["error_vs_prediction"] = round(row["speedup"] / row["predicted_speedup"] - 1, 3)
    return result


def scheduler_benchmark(config: SchedulerBenchConfig | None = None) -> dict[str, Any]:
    config = config or SchedulerBenchConfig()
    base = SchedulerConfig(task=config.task, backend=config.backend, step_limit=config.step_limit)
    start = time.perf_counter()
    result: dict[str, Any] = {
        "benchmark": "scheduler",
        "task": config.task,
        "backend": config.backend,
        "policy": POLICY,
        "cores": os.cpu_count(),
        "real": {"step_limit": config.step_limit}
        | _series(base, config.workers, config.sections, os.cpu_count()),
    }
    if config.slow_delay > 0:
        slow = replace(base, planning_delay=config.slow_delay, step_limit=config.slow_step_limit)
        result["slow"] = {
            "planning_delay": config.slow_delay,
            "step_limit": config.slow_step_limit,
        } | _series(slow, config.slow_workers, config.slow_sections, None)
    result["seconds"] = round(time.perf_counter() - start, 1)
    return result


def summary_lines(result: dict[str, Any]) -> list[str]:
    lines = [f"{result['task']}, {result['backend']} backend, {result['policy']}"]
    for name in ("real", "slow"):
        series = result.get(name)
        if series is None:
            continue
        head = f"{name}: H = {series['step_limit']}"
        if "planning_delay" in series:
            head += f", each plan delayed {series['planning_delay']:g} s"
        if "k" in series:
            head += (
                f"; one worker: T = {series['single_worker_planning_seconds']:.2f} s,"
                f" t H = {series['single_worker_section_seconds']:.2f} s, k = {series['k']},"
                f" formula k + 1 = {series['formula_speedup']}"
            )
        lines.append(head)
        for row in series["runs"]:
            line = f"  {row['workers']} workers: {row['fps']:7.1f} FPS"
            if "speedup" in row:
                line += (
                    f"  speed-up {row['speedup']:.2f} (predicted {row['predicted_speedup']:.2f},"
                    f" {row['error_vs_prediction']:+.0%})"
                )
            lines.append(line)
    return lines
