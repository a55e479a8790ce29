"""``tamp bench motion|execution|scheduler``: the benchmarks that ship with the package, printed
as lines or as JSON (``--json``), and written to ``--out``."""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

from tamp.cli._flags import ConfigFlags, given, refusal
from tamp.cli._outputs import BAD_INPUT, refuse, writable, write_text
from tamp.cli._tasks import task_named
from tamp.errors import SpecError

MOTION = ("suite", "queries", "planners", "tasks", "scenes", "seed")
EXECUTION = ("seeds", "tasks", "variant", "workers")
SCHEDULER = ("task", "workers", "sections", "backend", "slow_delay", "seed")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    names = parser.add_subparsers(dest="benchmark", required=True, metavar="BENCHMARK")
    helps = {
        "motion": "OMPL against the plain RRT-Connect on the same free and holding queries",
        "execution": "every task's plans run open loop in PyBullet, learned actions skipped",
        "scheduler": "learner-side frames per second with 1, 2, 4... TAMP workers",
    }
    for name, help_text in helps.items():
        sub = names.add_parser(name, help=help_text, description=help_text)
        {"motion": _motion_flags, "execution": _execution_flags, "scheduler": _scheduler_flags}[
            name
        ](ConfigFlags(sub))
        sub.add_argument("--json", action="store_true", help="print the whole result as JSON")
        sub.add_argument("--out", type=Path, help="also write the JSON to this file")
        sub.set_defaults(run=run)


def _motion_flags(flags: ConfigFlags) -> None:
    from tamp.bench import MotionBenchConfig
    from tamp.bench.motion import SUITES
    from tamp.motion import MotionConfig

    flags.add(MotionBenchConfig, *MOTION, choices={"suite": SUITES})
    flags.add(MotionConfig, "timeout")


def _execution_flags(flags: ConfigFlags) -> None:
    from tamp.bench import ExecutionBenchConfig

    flags.add(ExecutionBenchConfig, *EXECUTION)


def _scheduler_flags(flags: ConfigFlags) -> None:
    from learning.scheduler import BACKENDS
    from learning.scheduler.bench import SchedulerBenchConfig

    flags.add(SchedulerBenchConfig, *SCHEDULER, choices={"backend": BACKENDS})


def run(args: argparse.Namespace) -> int:
    tasks = getattr(args, "tasks", ()) + ((args.task,) if "task" in args else ())
    variant = given(args, "variant").get("variant", "default")
    if any(task_named("bench", task, variant) is None for task in tasks):
        return BAD_INPUT
    if getattr(args, "scenes", ()):
        from tamp.bench.hard_scenes import load_scene

        try:
            for scene in args.scenes:
                load_scene(scene)
        except SpecError as error:
            return refuse("bench", str(error))
    if not writable("bench", args.out):
        return BAD_INPUT
    benchmark: Callable[[argparse.Namespace], tuple[dict[str, Any], list[str]]] = {
        "motion": _motion,
        "execution": _execution,
        "scheduler": _scheduler,
    }[args.benchmark]
    try:
        result, lines = benchmark(args)
    except ValueError as error:
        return refuse("bench", refusal(error, args))
    text = json.dumps(result, indent=2)
    if args.out is not None:
        write_text(args.out, text + "\n")
    print(text if args.json else "\n".join(lines))
    return 0


def _motion(args: argparse.Namespace) -> tuple[dict[str, Any], list[str]]:
    from dataclasses import replace

    from tamp.bench import MotionBenchConfig, motion_benchmark

    config = MotionBenchConfig(**given(args, *MOTION))
    config = replace(config, motion=replace(config.motion, **given(args, "timeout")))
    result = motion_benchmark(config)
    seconds = config.motion.timeout
    each = " per scene" if config.suite == "hard" else ""
    lines = [
        f"{config.queries} free and {config.queries} holding queries{each}, {seconds:g} s each"
    ]
    groups = result["scenes"].items() if config.suite == "hard" else [("", result)]
    for scene, group in groups:
        if scene:
            lines.append(f"{scene}: straight segment free {group['straight_free_fraction']:.0%}")
        for planner, kinds in group["planners"].items():
            for kind, row in kinds.items():
                lines.append(
                    f"  {planner:18s} {kind:8s} solved {row['solved']}/{row['queries']}"
                    f"  median {row['median_seconds']:.3f} s  max {row['max_seconds']:.3f} s"
                    f"  length {_metres(row['median_raw_length'])} -> "
                    f"{_metres(row['median_length'])} m"
                    f"  {row['checks_per_second']} checks/s  in collision {row['in_collision']}"
                )
    return result, lines


def _metres(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def _execution(args: argparse.Namespace) -> tuple[dict[str, Any], list[str]]:
    from tamp.bench import ExecutionBenchConfig, execution_benchmark

    config = ExecutionBenchConfig(**given(args, *EXECUTION))
    result = execution_benchmark(config)
    lines = [f"{config.seeds} seeds per task, learned actions skipped (nominal outcomes)"]
    for task, row in result["tasks"].items():
        lines.append(
            f"{task:20s} success {row['success']}/{row['episodes']}"
            f"  first plan median {row['median_first_plan_seconds']:.2f} s"
            f"  max joint error {row['max_joint_error']:.4f} rad"
            f"  max grasp-frame error {row['max_position_error'] * 1000:.1f} mm"
        )
        for failure in row["failures"]:
            lines.append(f"    seed {failure['seed']}: {failure['outcome']}: {failure['reason']}")
    return result, lines


def _scheduler(args: argparse.Namespace) -> tuple[dict[str, Any], list[str]]:
    from learning.scheduler.bench import SchedulerBenchConfig, scheduler_benchmark, summary_lines

    result = scheduler_benchmark(SchedulerBenchConfig(**given(args, *SCHEDULER)))
    return result, summary_lines(result)
