"""The `tamp` command line: one module per command, each with its flags made from the config
dataclass it fills (`tamp.cli._flags`).

    tamp plan DOMAIN PROBLEM     solve a PDDL domain and problem
    tamp solve TASKDIR           stream planning on a task folder
    tamp tasks                   list the robot tasks
    tamp show TASK               render a task's sampled initial scene
    tamp run TASK                one episode end to end in PyBullet (Algorithm 1)
    tamp collect TASK            TAMP-gated demonstrations (HDF5)
    tamp train bc|rl TASK        train one learned action's skill
    tamp eval TASK               success rate and mean steps of skills
    tamp bench motion|execution|scheduler

`tamp COMMAND --help` lists a command's flags. Only the command asked for is imported, so the
planning commands (plan, solve) run on an install without the robot and learning extras.
Exit status: 0 done (solved, succeeded), 1 no plan or a failed episode, 2 bad input, 130
interrupted.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence
from typing import NoReturn

COMMANDS = {
    "plan": "solve a PDDL domain and problem",
    "solve": "solve a task folder (domain.pddl, stream.pddl, problem.pddl, streams.py)",
    "tasks": "list the robot tasks",
    "show": "render a task's sampled initial scene to a PNG",
    "run": "run a task end to end in PyBullet: TAMP plus skills (Algorithm 1)",
    "collect": "record TAMP-gated demonstrations of the learned actions (HDF5)",
    "train": "train the skill of one learned action (bc or rl)",
    "eval": "success rate and mean steps of skills on whole-task episodes",
    "bench": "run a benchmark that ships with the package (motion, execution, scheduler)",
}
"""Command -> its line in ``tamp --help``; the command's module is ``tamp.cli.<command>``
(``evaluation`` for eval)."""

EXTRAS = {
    **dict.fromkeys(("pydrake", "pybullet", "pybullet_data", "ompl", "trimesh", "yaml"), "robot"),
    **dict.fromkeys(("imageio", "PIL", "matplotlib", "fcl"), "robot"),
    **dict.fromkeys(("torch", "h5py", "gymnasium", "tqdm"), "learn"),
    "ray": "ray",
}
"""A package the command needs -> the extra that installs it."""


def _module(command: str) -> str:
    return f"tamp.cli.{'evaluation' if command == 'eval' else command}"


class _Parser(argparse.ArgumentParser):
    """A parser whose errors read as every refusal does, ``tamp run: MESSAGE`` (after the
    usage), and whose unrecognised arguments are the command's."""

    def error(self, message: str) -> NoReturn:
        self.print_usage(sys.stderr)
        self.exit(2, f"{self.prog}: {message}\n")

    def parse_args(  # type: ignore[override]
        self, args: Sequence[str] | None = None, namespace: None = None
    ) -> argparse.Namespace:
        parsed, extra = self.parse_known_args(args, namespace)
        if extra:
            # The top parser would name itself; the command the arguments were given to is the
            # one the message is about.
            command = self.commands.get(getattr(parsed, "command", ""), self)
            command.error(f"unrecognized arguments: {' '.join(extra)}")
        return parsed

    commands: dict[str, argparse.ArgumentParser]


def parser(argv: Sequence[str] = ()) -> argparse.ArgumentParser:
    """The parser, with the flags of the command `argv` names: building a command's flags
    imports its configs, and with them its extra's packages, so the others are left empty."""
    top = _Parser(prog="tamp", description="Task and motion planning.")
    top.commands = {}
    commands = top.add_subparsers(dest="command", required=True, metavar="COMMAND")
    named = [a for a in argv if a in COMMANDS][:1]
    for command, help_text in COMMANDS.items():
        sub = commands.add_parser(command, help=help_text, description=help_text)
        sub.commands = {}
        top.commands[command] = sub
        if command in named:
            importlib.import_module(_module(command)).add_arguments(sub)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        args = parser(argv).parse_args(argv)
    except ModuleNotFoundError as error:
        return _missing(argv, error)
    try:
        code: int = args.run(args)
    except ModuleNotFoundError as error:
        return _missing(argv, error)
    except KeyboardInterrupt:
        print(f"tamp {args.command}: interrupted; every file written is complete", file=sys.stderr)
        return 130
    return code


def _missing(argv: Sequence[str], error: ModuleNotFoundError) -> int:
    """A command whose extra is not installed: which one to install."""
    name = (error.name or "").split(".")[0]
    extra = EXTRAS.get(name)
    if extra is None:
        raise error
    command = next((a for a in argv if a in COMMANDS), "")
    print(
        f"tamp {command}: needs the '{extra}' extra ({name} is not installed): "
        f"pip install 'spire-tamp[{extra}]'",
        file=sys.stderr,
    )
    return 2
