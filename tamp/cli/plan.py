"""``tamp plan DOMAIN PROBLEM``: a classical PDDL plan, printed in the IPC format (or as JSON)."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from tamp.cli._flags import ConfigFlags, given, refusal
from tamp.cli._outputs import BAD_INPUT, refuse, writable
from tamp.errors import BackendUnavailableError, PddlError, PlannerError
from tamp.search import COST_TYPES, HEURISTICS, PLANNERS, PlannerConfig

SOLVED, NO_PLAN = 0, 1
FIELDS = ("planner", "search", "heuristic", "weight", "cost_type", "timeout")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("domain", type=Path, help="the PDDL domain file")
    parser.add_argument("problem", type=Path, help="the PDDL problem file")
    flags = ConfigFlags(parser)
    choices = {"planner": PLANNERS, "heuristic": HEURISTICS, "cost_type": COST_TYPES}
    flags.add(PlannerConfig, *FIELDS, choices=choices)
    parser.add_argument("--plan-file", type=Path, help="also write the plan to this file")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument(
        "--strict", action="store_true", help="undeclared requirements and type clashes are errors"
    )
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from tamp.language import load_task
    from tamp.search import plan

    start = time.perf_counter()
    try:
        config = PlannerConfig(**given(args, *FIELDS))
    except ValueError as error:
        return refuse("plan", refusal(error, args))
    if not writable("plan", args.plan_file):
        return BAD_INPUT
    try:
        task = load_task(args.domain, args.problem, strict=args.strict)
    except PddlError as error:
        return refuse("plan", str(error))
    parse_seconds = time.perf_counter() - start
    for warning in task.warnings:
        print(warning, file=sys.stderr)
    try:
        result = plan(task, config)
    except (BackendUnavailableError, PddlError) as error:
        return refuse("plan", str(error))
    except PlannerError as error:
        print(f"tamp plan: {error}", file=sys.stderr)
        return NO_PLAN
    if result.solved and args.plan_file is not None:
        args.plan_file.write_text(result.ipc())
    if args.json:
        payload = result.to_json()
        payload["statistics"]["seconds"]["parse"] = round(parse_seconds, 6)
        print(json.dumps(payload, indent=2))
    elif result.solved:
        sys.stdout.write(result.ipc())
    if not result.solved:
        print(f"no plan ({result.status.value}): {result.reason}", file=sys.stderr)
        return NO_PLAN
    return SOLVED
