"""The execution benchmark: every task's full TAMP plan run open loop in PyBullet, the learned
actions skipped by setting their nominal outcomes, over many seeds.

An episode is Algorithm 1 with `nominal_outcomes` as the learned handler: plan, run the moves
and picks with the joint-trajectory controller, teleport each learned section's effects, replan.
It succeeds when the task's own physical success test holds, so a classical action that ends
in the wrong place shows up even when it reported success. Episodes run in worker processes:
planning holds the GIL, and each process has its own PyBullet client.
"""

from __future__ import annotations

import functools
import multiprocessing
import signal
import statistics
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from typing import Any

from tamp.errors import require
from tamp.execution import RunConfig


@dataclass(frozen=True)
class ExecutionBenchConfig:
    seeds: int = 20
    """Episodes per task: seeds 0 to seeds - 1 of the task's initial-state sampler."""
    tasks: tuple[str, ...] = ()
    """Task names (all when empty)."""
    variant: str = "default"
    """The tasks' variant (default or broad)."""
    workers: int = 2
    """Processes running episodes side by side."""
    run: RunConfig = field(default_factory=lambda: RunConfig(replan_after_failure=False))
    """Each episode's options: open loop, a failed classical action ends the episode."""

    def __post_init__(self) -> None:
        for option in ("seeds", "workers"):
            require(getattr(self, option) >= 1, self, option, "at least 1")


def run_one(task: str, seed: int, variant: str, run: RunConfig) -> dict[str, Any]:
    """One episode in a fresh PyBullet world, as a JSON-ready row."""
    from tamp.execution import nominal_outcomes, run_episode
    from tamp.tasks import load_task, sample_task
    from worlds.pybullet_world import PyBulletWorld

    instance = sample_task(load_task(task), seed, variant)
    with PyBulletWorld(instance.spec) as world:
        for name, pose in instance.poses.items():
            world.set_pose(name, pose)
        report = run_episode(world, instance, nominal_outcomes(instance, run.execution), run)
    tracking = [t for step in report.steps for t in step.tracking]
    return {
        "task": task,
        "seed": seed,
        "outcome": report.outcome.value,
        "reason": report.reason,
        "plans": [list(p) for p in report.plans],
        "classical_steps": len(report.steps),
        "handoffs": len(report.handoffs),
        "failures": [str(f) for f in report.failures],
        "planning_seconds": [round(s, 3) for s in report.planning_seconds],
        "seconds": round(report.seconds, 2),
        "trajectories": len(tracking),
        "max_joint_error": max((t.max_joint_error for t in tracking), default=None),
        "max_final_joint_error": max((t.final_joint_error for t in tracking), default=None),
        "max_position_error": max((t.max_position_error for t in tracking), default=None),
    }


def _summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    successes = [r for r in rows if r["outcome"] == "success"]
    first_plans = [r["planning_seconds"][0] for r in rows if r["planning_seconds"]]
    joint = [r["max_joint_error"] for r in rows if r["max_joint_error"] is not None]
    position = [r["max_position_error"] for r in rows if r["max_position_error"] is not None]
    return {
        "episodes": len(rows),
        "success": len(successes),
        "success_rate": len(successes) / len(rows) if rows else None,
        "failures": [
            {"seed": r["seed"], "outcome": r["outcome"], "reason": r["reason"]}
            for r in rows
            if r["outcome"] != "success"
        ],
        "median_first_plan_seconds": statistics.median(first_plans) if first_plans else None,
        "max_first_plan_seconds": max(first_plans) if first_plans else None,
        "median_episode_seconds": statistics.median(r["seconds"] for r in rows) if rows else None,
        "median_max_joint_error": statistics.median(joint) if joint else None,
        "max_joint_error": max(joint) if joint else None,
        "median_max_position_error": statistics.median(position) if position else None,
        "max_position_error": max(position) if position else None,
    }


def execution_benchmark(config: ExecutionBenchConfig | None = None) -> dict[str, Any]:
    """Per task: episodes, successes, the failures with their reasons, planning times and
    tracking errors (radians per joint, metres of the grasp frame)."""
    from tamp.tasks import builtin_tasks

    config = config or ExecutionBenchConfig()
    names = config.tasks or builtin_tasks()
    jobs = [(task, seed) for task in names for seed in range(config.seeds)]
    start = time.perf_counter()
    if config.workers > 1:
        spawn = multiprocessing.get_context("spawn")  # no forked copies of Drake's threads
        # Ctrl-C is this process's: the workers ignore it rather than each print a traceback.
        ignore = functools.partial(signal.signal, signal.SIGINT, signal.SIG_IGN)
        with ProcessPoolExecutor(config.workers, mp_context=spawn, initializer=ignore) as pool:
            futures = [
                pool.submit(run_one, task, seed, config.variant, config.run) for task, seed in jobs
            ]
            rows = [future.result() for future in futures]
    else:
        rows = [run_one(task, seed, config.variant, config.run) for task, seed in jobs]
    return {
        "benchmark": "execution",
        "variant": config.variant,
        "seeds": config.seeds,
        "workers": config.workers,
        "seconds": round(time.perf_counter() - start, 1),
        "tasks": {name: _summary([r for r in rows if r["task"] == name]) for name in names},
        "runs": rows,
    }
