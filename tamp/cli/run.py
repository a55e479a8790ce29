"""``tamp run TASK``: one episode end to end in PyBullet, TAMP planning the classical actions
and the skills running the learned ones (the paper's Algorithm 1), optionally animated."""

from __future__ import annotations

import argparse
import json
from collections.abc import Collection, Sequence
from typing import TYPE_CHECKING, Any

from tamp.cli._flags import ConfigFlags, given, refusal
from tamp.cli._outputs import BAD_INPUT, refuse, writable
from tamp.cli._tasks import task_named

if TYPE_CHECKING:
    from tamp.execution import RunConfig

COUNTED_HELP = (
    "count planning budgets in work, not seconds: an episode plays the same under any load"
)
EPISODE = ("seed", "variant", "skills", "gif")
LIMITS = ("max_plans", "max_seconds")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from learning.episode import EpisodeConfig
    from tamp.execution import RunConfig

    parser.add_argument("task", help="the task's name (tamp tasks lists them)")
    flags = ConfigFlags(parser)
    flags.add(EpisodeConfig, *EPISODE)
    flags.add(RunConfig, *LIMITS)
    parser.add_argument("--counted", action="store_true", help=COUNTED_HELP)
    parser.add_argument("--json", action="store_true", help="print the episode as JSON")
    parser.set_defaults(run=run)


def budgets(config: RunConfig, args: argparse.Namespace) -> RunConfig:
    """`config` with its planning budgets counted (`RunConfig.counted`) if `--counted` is given."""
    return config.counted() if args.counted else config


def run(args: argparse.Namespace) -> int:
    from learning.episode import EpisodeConfig, report_json, run_task
    from tamp.errors import SkillError
    from tamp.execution import RunConfig

    gif = given(args, "gif").get("gif")
    variant = given(args, "variant").get("variant", "default")
    if task_named("run", args.task, variant) is None or not writable(
        "run", gif, suffixes=(".gif",)
    ):
        return BAD_INPUT
    try:
        limits = budgets(RunConfig(**given(args, *LIMITS)), args)
        config = EpisodeConfig(task=args.task, run=limits, **given(args, *EPISODE))
        instance, report = run_task(config)
    except (ValueError, SkillError) as error:
        return refuse("run", refusal(error, args))
    result = report_json(instance, report)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        _print(config, result, instance.definition.classical)
    return 0 if result["success"] else 1


def _print(config: Any, result: dict[str, Any], classical: Collection[str]) -> None:
    """The episode: its outcome, each plan with the handoffs it led to, the time it took."""
    print(
        f"{config.task} ({config.variant}, seed {config.seed}): {result['outcome']}"
        + (f" ({result['reason']})" if result["reason"] else "")
    )
    handoffs = list(result["handoffs"])
    position = 0
    for index, (names, seconds) in enumerate(
        zip(result["plans"], result["planning_seconds"], strict=False)
    ):
        print(f"plan {index + 1} ({seconds:.2f} s): {' '.join(names)}")
        # A plan runs up to the end of its first learned section, then the loop replans.
        for name in first_section(names, classical):
            if position == len(handoffs) or handoffs[position]["action"] != name:
                break
            handoff = handoffs[position]
            position += 1
            outcome = "done" if handoff["success"] else f"failed: {handoff['reason']}"
            print(f"    {name} {' '.join(handoff['args'])}: {outcome} in {handoff['steps']} steps")
            if not handoff["success"]:
                break
    print(
        f"{len(result['plans'])} plans ({result['replans']} replans), "
        f"{result['total_planning_seconds']:.2f} s planning, {result['seconds']:.1f} s in all"
    )
    if config.gif is not None:
        print(f"animation: {config.gif}")


def first_section(names: Sequence[str], classical: Collection[str]) -> list[str]:
    """The learned actions in a row from a plan's first one (what the plan hands off), the
    `classical` actions apart."""
    learned = [i for i, name in enumerate(names) if name not in classical]
    if not learned:
        return []
    end = next((i for i in range(learned[0], len(names)) if names[i] in classical), len(names))
    return list(names[learned[0] : end])
