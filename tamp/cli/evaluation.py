"""``tamp eval TASK``: the paper's two metrics, success rate and the mean steps of the successful
rollouts, per task and per section, over seeded whole-task episodes."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from tamp.cli._flags import ConfigFlags, given, refusal
from tamp.cli._outputs import BAD_INPUT, refuse, writable, write_text
from tamp.cli._progress import episode_lines
from tamp.cli._tasks import task_named

FIELDS = ("skills", "episodes", "workers", "seed", "variant", "fill_scripted", "counted")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from learning.eval import EvalConfig

    parser.add_argument("task", help="the task's name (tamp tasks lists them)")
    flags = ConfigFlags(parser)
    flags.add(
        EvalConfig,
        *FIELDS,
        rename={"counted": "--timed"},
        helps={"counted": "planning budgets in seconds, as tamp run's (default: counted in work)"},
    )
    parser.add_argument("--json", action="store_true", help="print every episode as JSON")
    parser.add_argument("--out", type=Path, help="also write the JSON to this file")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from learning.eval import EvalConfig, evaluate, markdown_table
    from tamp.errors import SeedError, SkillError

    variant = given(args, "variant").get("variant", "default")
    if task_named("eval", args.task, variant) is None or not writable("eval", args.out):
        return BAD_INPUT
    lines = episode_lines(quiet=args.json)
    try:
        config = EvalConfig(task=args.task, **given(args, *FIELDS))
        result = evaluate(config, progress=lambda r: lines(f"seed {r['seed']}: {r['outcome']}"))
    except (ValueError, SkillError, SeedError) as error:
        return refuse("eval", refusal(error, args))
    payload = result.to_json()
    if args.out is not None:
        write_text(args.out, json.dumps(payload, indent=2) + "\n")
    if args.json:
        print(json.dumps(payload, indent=2))
    else:
        print(markdown_table([result]), end="")
        for failure in result.failures():  # what to look into first
            print(f"seed {failure['seed']}: {failure['outcome']}: {failure['reason']}")
    return 0
