"""``tamp tasks``: the robot tasks, with their learned actions and variants."""

from __future__ import annotations

import argparse


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from tamp.tasks import builtin_tasks, load_task

    names = builtin_tasks()
    width = max(len(name) for name in names)
    for name in names:
        definition = load_task(name)
        learned = ", ".join(definition.learned)
        variants = ", ".join(["default", *definition.world.variants])
        print(
            f"{name:{width}s}  {definition.description} (learned: {learned}; variants: {variants})"
        )
    return 0
