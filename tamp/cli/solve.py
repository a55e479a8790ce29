"""``tamp solve TASKDIR``: stream planning on a task folder (domain.pddl, stream.pddl,
problem.pddl and the Python bindings in streams.py)."""

from __future__ import annotations

import argparse
import ast
import json
import sys
from pathlib import Path

from tamp.cli._flags import ConfigFlags, given, refusal
from tamp.cli._outputs import refuse
from tamp.errors import PddlError, PlannerError
from tamp.streams import ALGORITHMS, SolveConfig

SOLVED, NO_PLAN = 0, 1
FIELDS = ("algorithm", "timeout", "seed", "unit_costs")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("task", type=Path, help="the task folder")
    flags = ConfigFlags(parser)
    flags.add(SolveConfig, *FIELDS, choices={"algorithm": ALGORITHMS})
    parser.add_argument(
        "--problem",
        default="problem.pddl",
        help="a problem file of the task folder, or a generator of its streams.py's PROBLEMS",
    )
    parser.add_argument(
        "--problem-args",
        type=keywords,
        default={},
        metavar="KEY=VALUE,...",
        help="the generator's arguments, e.g. blocks=4,seed=2",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object, with the trace")
    parser.add_argument(
        "--strict", action="store_true", help="undeclared requirements and type clashes are errors"
    )
    parser.set_defaults(run=run)


def keywords(text: str) -> dict[str, object]:
    """``blocks=4,name=red`` as keyword arguments; a value is a Python literal or else text."""
    result: dict[str, object] = {}
    for part in filter(None, text.split(",")):
        key, equals, value = part.partition("=")
        if not equals or not key.strip().isidentifier():
            raise argparse.ArgumentTypeError(f"{part!r}: expected KEY=VALUE")
        try:
            result[key.strip()] = ast.literal_eval(value.strip())
        except (ValueError, SyntaxError):
            result[key.strip()] = value.strip()
    return result


def run(args: argparse.Namespace) -> int:
    from tamp.search import format_cost
    from tamp.streams import jsonable, load_task_directory, solve

    try:
        config = SolveConfig(**given(args, *FIELDS))
    except ValueError as error:
        return refuse("solve", refusal(error, args))
    try:
        problem = load_task_directory(
            args.task, strict=args.strict, problem=args.problem, arguments=args.problem_args
        )
    except PddlError as error:
        return refuse("solve", str(error))
    for warning in (*problem.task.warnings, *problem.streams.warnings):
        print(warning, file=sys.stderr)
    try:
        result = solve(problem, config)
    except (PlannerError, PddlError) as error:  # a binding that breaks its declaration
        return refuse("solve", str(error))
    if args.json:
        print(json.dumps(result.to_json(), indent=2))
    elif result.solved:
        for action in result.plan:
            print(action)
        if result.cost is not None:
            print(f"; cost = {format_cost(round(result.cost, 6))}")
        for name, value in result.values.items():
            print(f"; {name} = {jsonable(value)}")
    if not result.solved:
        print(f"no plan ({result.status.value}): {result.reason}", file=sys.stderr)
        return NO_PLAN
    return SOLVED
