"""``tamp train bc|rl TASK --action NAME``: the skill of one learned action, by behaviour cloning
on demonstrations or by RL finetuning anchored to a BC policy (SPIRE)."""

from __future__ import annotations

import argparse
import json
from typing import Any

from tamp.cli._flags import ConfigFlags, given, refusal
from tamp.cli._outputs import BAD_INPUT, refuse, writable
from tamp.cli._progress import with_progress
from tamp.cli._tasks import task_named

BC = (
    "data",
    "action",
    "out",
    "steps",
    "batch_size",
    "lr",
    "lr_schedule",
    "max_demos",
    "history",
    "relative",
    "eval_every",
    "eval_episodes",
    "seed",
    "candidates",
    "select_episodes",
    "restart",
)
RL = (
    "action",
    "bc",
    "out",
    "variant",
    "frames",
    "seed_frames",
    "workers",
    "repeats",
    "counted",
    "demos",
    "max_demos",
    "demo_fraction",
    "backend",
    "strategy",
    "step_limit",
    "checkpoint_every",
    "eval_every",
    "eval_episodes",
    "select_every",
    "select_episodes",
    "seed",
    "restart",
)
AGENT = ("kl_alpha", "critic_warmup", "noise", "lr", "batch_size")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    methods = parser.add_subparsers(dest="method", required=True, metavar="METHOD")
    _add_bc(methods.add_parser("bc", help="behaviour cloning on TAMP-gated demonstrations"))
    _add_rl(methods.add_parser("rl", help="RL finetuning anchored to a BC policy (SPIRE)"))


def _add_bc(parser: argparse.ArgumentParser) -> None:
    from learning.bc import BCConfig, NetworkConfig
    from learning.bc.train import LR_SCHEDULES

    parser.add_argument("task", help="the task's name (tamp tasks lists them)")
    flags = ConfigFlags(parser)
    required = ("data", "action", "out")
    flags.add(BCConfig, *BC, choices={"lr_schedule": LR_SCHEDULES}, required=required)
    flags.add(NetworkConfig, "hidden")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.set_defaults(run=run)


def _add_rl(parser: argparse.ArgumentParser) -> None:
    from learning.rl import AgentConfig, RLConfig
    from learning.rl.agent import NOISES
    from learning.scheduler import BACKENDS, STRATEGIES

    parser.add_argument("task", help="the task's name (tamp tasks lists them)")
    flags = ConfigFlags(parser)
    choices = {"backend": BACKENDS, "strategy": STRATEGIES}
    flags.add(RLConfig, *RL, choices=choices, required=("action", "out"))
    flags.add(AgentConfig, *AGENT, choices={"noise": NOISES})
    parser.add_argument(
        "--residual", action="store_true", help="train a residual on the fixed BC mean"
    )
    parser.add_argument(
        "--scratch", action="store_true", help="RL from scratch, without BC (the baseline)"
    )
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    definition = task_named("train", args.task, given(args, "variant").get("variant", "default"))
    if definition is None:
        return BAD_INPUT
    if args.action not in definition.learned:
        learned = ", ".join(definition.learned)
        return refuse(
            "train", f"{args.task} has no learned action '{args.action}' (learned: {learned})"
        )
    if not writable("train", args.out, folder=True):
        return BAD_INPUT
    return _rl(args) if args.method == "rl" else _bc(args)


def _rl(args: argparse.Namespace) -> int:
    from learning.rl import AgentConfig, RLConfig, train_rl
    from learning.rl.train import result_summary
    from tamp.errors import DatasetError, SchedulerError, SkillError

    if args.residual and args.scratch:
        return refuse("train", "--residual and --scratch exclude each other")
    if args.scratch and "bc" in args:
        return refuse("train", "--scratch learns without BC: drop --bc")
    mode = "scratch" if args.scratch else "residual" if args.residual else "init"
    agent: dict[str, Any] = {"mode": mode}
    if args.scratch:  # DrQ-v2's schedule and no anchor: there is no BC to explore around
        agent |= {"kl_alpha": 0.0, "std_start": 1.0, "std_end": 0.1}
    try:
        options = AgentConfig(**(agent | given(args, *AGENT)))
        config = RLConfig(task=args.task, agent=options, **given(args, *RL))
    except ValueError as error:
        return refuse("train", refusal(error, args))
    fields = {"success_rate": ("success", ".0%"), "deviation": ("deviation", ".3f")}
    fields["eval_success"] = ("eval", ".0%")
    try:
        result = with_progress(
            config.frames,
            f"rl {args.action}",
            "frame",
            fields,
            lambda progress: train_rl(config, progress),
            quiet=args.json,
        )
    except (SkillError, SchedulerError, DatasetError) as error:
        return refuse("train", str(error))
    summary = result_summary(result)
    line = (
        f"{args.action} ({mode}): {summary['frames']} frames, {summary['episodes']} sections, "
        f"success {summary['success_rate']:.0%} over the last sections"
    )
    return _trained(args, summary, line)


def _bc(args: argparse.Namespace) -> int:
    from learning.bc import BCConfig, NetworkConfig, train_bc
    from learning.bc.train import result_summary
    from tamp.errors import DatasetError, SkillError

    try:
        network = NetworkConfig(**given(args, "hidden"))
        config = BCConfig(task=args.task, network=network, **given(args, *BC))
    except ValueError as error:
        return refuse("train", refusal(error, args))
    fields = {"loss": ("loss", ".3f"), "eval_success": ("success", ".0%")}
    try:
        result = with_progress(
            config.steps,
            f"bc {args.action}",
            "step",
            fields,
            lambda progress: train_bc(config, progress),
            quiet=args.json,
        )
    except (DatasetError, SkillError) as error:
        return refuse("train", str(error))
    summary = result_summary(result)
    line = (
        f"{args.action}: {summary['steps']} steps on {summary['demos']} sections "
        f"({summary['samples']} samples), final loss {summary['final_loss']}"
    )
    return _trained(args, summary, line)


def _trained(args: argparse.Namespace, summary: dict[str, Any], line: str) -> int:
    """Print a finished training's summary: as JSON, or `line` with its time and policy file."""
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"{line}, {summary['seconds']} s; policy {args.out / (args.action + '.pt')}")
    return 0
