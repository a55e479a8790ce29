"""``tamp collect TASK``: TAMP-gated demonstrations of the learned actions, recorded in
robomimic's HDF5 layout."""

from __future__ import annotations

import argparse
import json

from tamp.cli._flags import ConfigFlags, given, refusal
from tamp.cli._outputs import BAD_INPUT, refuse
from tamp.cli._progress import episode_lines
from tamp.cli._tasks import task_named
from tamp.cli.run import COUNTED_HELP, budgets

FIELDS = ("episodes", "out", "source", "variant", "seed")
SOURCES = ("scripted", "keyboard")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from learning.datasets.collect import CollectConfig
    from tamp.execution import RunConfig

    parser.add_argument("task", help="the task's name (tamp tasks lists them)")
    flags = ConfigFlags(parser)
    choices = {"source": SOURCES}
    flags.add(CollectConfig, *FIELDS, choices=choices, required=("out",))
    flags.add(RunConfig, "max_seconds")
    parser.add_argument("--counted", action="store_true", help=COUNTED_HELP)
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from learning.datasets.collect import CollectConfig, collect
    from tamp.errors import DatasetError
    from tamp.execution import RunConfig

    if task_named("collect", args.task, given(args, "variant").get("variant", "default")) is None:
        return BAD_INPUT
    try:
        limits = budgets(RunConfig(**given(args, "max_seconds")), args)
        config = CollectConfig(task=args.task, run=limits, **given(args, *FIELDS))
        summary = collect(config, progress=episode_lines(quiet=False))
    except (ValueError, DatasetError) as error:  # a file of another setting, or not a demo file
        return refuse("collect", refusal(error, args))
    print(json.dumps(summary, indent=2))
    return 0
