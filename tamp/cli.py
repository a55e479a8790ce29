"""The `tamp` command line.

    tamp plan DOMAIN PROBLEM [--planner python|fd] [--search NAME] [--timeout S]
                             [--plan-file F] [--json] [--strict]
    tamp solve TASKDIR [--algorithm adaptive|focused|incremental] [--timeout S] [--seed N]
                       [--json] [--strict]
    tamp tasks
    tamp show TASK [--variant default|broad] [--seed N] [--out scene.png]
    tamp run TASK [--seed N] [--variant V] [--skills scripted|DIR] [--gif F] [--counted] [--json]
    tamp collect TASK --episodes N --out FILE.hdf5 [--source scripted|keyboard] [--counted]
    tamp train bc TASK --data F.hdf5 [F2 ...] --action NAME --out DIR [--steps N] [--eval-episodes E]
    tamp train rl TASK --action NAME --bc DIR --out DIR [--residual] [--kl-alpha A] [--workers K] [--variant V]
                  [--frames N] [--scratch] [--eval-episodes E]
    tamp eval TASK --skills scripted|DIR [--episodes N] [--workers K] [--fill-scripted]
                   [--timed] [--json]
    tamp bench motion [--queries N] [--planners A,B] [--tasks T,U] [--json] [--out F]
    tamp bench execution [--seeds N] [--variant V] [--workers W] [--tasks T,U] [--json] [--out F]
    tamp bench scheduler [--workers 1,2,4] [--tasks square] [--sections N] [--backend local|ray]
                         [--slow-delay S] [--json] [--out F]

Exit status: 0 solved, 1 no plan (unsolvable or timed out, with the reason), 2 bad input.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tamp.errors import (
    BackendUnavailableError,
    ConfigError,
    DatasetError,
    PddlError,
    PlannerError,
)
from tamp.language import load_task
from tamp.search import HEURISTICS, PlannerConfig, format_cost, plan
from tamp.streams import ALGORITHMS, SolveConfig, jsonable, load_task_directory, solve

if TYPE_CHECKING:
    from tamp.execution import RunConfig

EXIT_SOLVED = 0
EXIT_NO_PLAN = 1
EXIT_BAD_INPUT = 2


_COUNTED_HELP = (
    "count planning budgets in work, not seconds: an episode plays the same under any load"
)


def _seed(text: str) -> int:
    """A `--seed`: a whole number, 0 or more (what numpy's generators take)."""
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        raise argparse.ArgumentTypeError(f"{text!r}: a whole number, 0 or more")
    return value


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="tamp", description="Task and motion planning.")
    commands = parser.add_subparsers(dest="command", required=True)

    plan_parser = commands.add_parser("plan", help="solve a PDDL domain and problem")
    plan_parser.add_argument("domain", type=Path)
    plan_parser.add_argument("problem", type=Path)
    plan_parser.add_argument("--planner", choices=("python", "fd"), default="python")
    plan_parser.add_argument(
        "--search",
        default="lazy-gbfs",
        help="python: lazy-gbfs (default), gbfs, astar, wastar; fd: an alias or search string",
    )
    plan_parser.add_argument("--heuristic", choices=HEURISTICS, default=None)
    plan_parser.add_argument("--weight", type=float, default=5.0, help="weighted A* weight")
    plan_parser.add_argument(
        "--cost-type",
        choices=("auto", "unit", "action"),
        default="auto",
        help="search on action costs or plan length (auto: costs when the problem has a metric)",
    )
    plan_parser.add_argument("--timeout", type=float, default=None, help="seconds")
    plan_parser.add_argument(
        "--plan-file", type=Path, default=None, help="also write the plan here"
    )
    plan_parser.add_argument("--json", action="store_true", help="print one JSON object")
    plan_parser.add_argument(
        "--strict", action="store_true", help="undeclared requirements and type clashes are errors"
    )
    solve_parser = commands.add_parser(
        "solve", help="solve a task folder (domain.pddl, stream.pddl, problem.pddl, streams.py)"
    )
    solve_parser.add_argument("task", type=Path)
    solve_parser.add_argument("--algorithm", choices=ALGORITHMS, default="adaptive")
    solve_parser.add_argument("--timeout", type=float, default=60.0, help="seconds (default 60)")
    solve_parser.add_argument("--seed", type=_seed, default=0, help="seeds the samplers' rng")
    solve_parser.add_argument("--problem", default="problem.pddl", help="problem file in TASKDIR")
    solve_parser.add_argument("--unit-costs", action="store_true", help="minimise plan length")
    solve_parser.add_argument(
        "--json", action="store_true", help="print one JSON object, with the trace"
    )
    solve_parser.add_argument("--strict", action="store_true")
    commands.add_parser("tasks", help="list the robot tasks")
    show = commands.add_parser("show", help="render a task's sampled initial scene to a PNG")
    show.add_argument("task")
    show.add_argument("--variant", default="default", help="default or broad")
    show.add_argument("--seed", type=_seed, default=0)
    show.add_argument("--out", type=Path, default=Path("scene.png"))
    show.add_argument("--width", type=int, default=640)
    show.add_argument("--height", type=int, default=480)
    run = commands.add_parser(
        "run", help="run a task end to end in PyBullet: TAMP plus skills (Algorithm 1)"
    )
    run.add_argument("task")
    run.add_argument("--seed", type=_seed, default=0)
    run.add_argument("--variant", choices=("default", "broad"), default="default")
    run.add_argument("--skills", default="scripted", help="scripted, or a folder of policies")
    run.add_argument("--gif", type=Path, default=None, help="write an animation of the rollout")
    run.add_argument("--max-plans", type=int, default=10, help="the first plan and the replans")
    run.add_argument("--max-seconds", type=float, default=600.0, help="wall-clock limit")
    run.add_argument(
        "--counted",
        action="store_true",
        help=_COUNTED_HELP,
    )
    run.add_argument("--json", action="store_true")

    collect = commands.add_parser(
        "collect", help="record TAMP-gated demonstrations of the learned actions (HDF5)"
    )
    collect.add_argument("task")
    collect.add_argument("--episodes", type=int, required=True)
    collect.add_argument("--out", type=Path, required=True, help="FILE.hdf5 (appended to)")
    collect.add_argument("--source", choices=("scripted", "keyboard"), default="scripted")
    collect.add_argument("--variant", choices=("default", "broad"), default="default")
    collect.add_argument("--seed", type=_seed, default=0, help="the first episode's seed")
    collect.add_argument(
        "--max-seconds", type=float, default=600.0, help="wall-clock limit of each episode"
    )
    collect.add_argument(
        "--counted",
        action="store_true",
        help=_COUNTED_HELP,
    )

    train = commands.add_parser("train", help="train the skill of one learned action")
    methods = train.add_subparsers(dest="method", required=True)
    bc = methods.add_parser("bc", help="behaviour cloning on TAMP-gated demonstrations")
    bc.add_argument("task")
    bc.add_argument("--data", type=Path, nargs="+", required=True, help="demo files (HDF5)")
    bc.add_argument("--action", required=True, help="the learned action, e.g. insert")
    bc.add_argument("--out", type=Path, required=True, help="folder of the task's policies")
    bc.add_argument("--steps", type=int, default=10000, help="gradient steps")
    bc.add_argument("--batch-size", type=int, default=256)
    bc.add_argument("--lr", type=float, default=1e-3)
    bc.add_argument("--lr-schedule", default="cosine", help="cosine (falls to zero) or constant")
    bc.add_argument("--hidden", type=int, default=256, help="units per hidden layer")
    bc.add_argument("--max-demos", type=int, default=None, help="use the first N sections")
    bc.add_argument("--history", type=int, default=4, help="past observation changes seen")
    bc.add_argument(
        "--no-relative",
        dest="relative",
        action="store_false",
        help="do not observe the held object in the other objects' frames",
    )
    bc.add_argument("--eval-every", type=int, default=0, help="steps between evaluations")
    bc.add_argument("--eval-episodes", type=int, default=0, help="episodes per evaluation")
    bc.add_argument("--seed", type=_seed, default=0)
    bc.add_argument(
        "--candidates",
        type=int,
        default=1,
        help="policies trained from seeds SEED.., the best on validation rollouts deployed",
    )
    bc.add_argument(
        "--select-episodes", type=int, default=50, help="validation rollouts per candidate"
    )
    bc.add_argument("--json", action="store_true", help="print the summary as JSON")
    rl = methods.add_parser("rl", help="RL finetuning anchored to a BC policy (SPIRE)")
    rl.add_argument("task")
    rl.add_argument("--action", required=True, help="the learned action, e.g. insert")
    rl.add_argument("--bc", type=Path, default=None, help="folder of the task's BC policies")
    rl.add_argument("--out", type=Path, required=True, help="folder of the finetuned policies")
    rl.add_argument("--residual", action="store_true", help="train a residual on the fixed BC mean")
    rl.add_argument("--scratch", action="store_true", help="RL from scratch (no BC; the baseline)")
    rl.add_argument("--kl-alpha", type=float, default=None, help="weight of KL(pi || pi_BC)")
    rl.add_argument("--frames", type=int, default=20000, help="environment steps in all")
    rl.add_argument("--seed-frames", type=int, default=4000, help="frames before updates")
    rl.add_argument(
        "--critic-warmup", type=int, default=None, help="critic-only updates before the actor's"
    )
    rl.add_argument(
        "--noise",
        choices=("schedule", "bc"),
        default="schedule",
        help="explore with the scheduled deviation and deploy the mean, or act as BC does",
    )
    rl.add_argument("--workers", type=int, default=2, help="TAMP workers")
    rl.add_argument("--repeats", type=int, default=1, help="plays of each section start")
    rl.add_argument(
        "--counted",
        action="store_true",
        help="the TAMP workers count planning budgets in work: one worker repeats under any load",
    )
    rl.add_argument(
        "--demos", type=Path, nargs="*", default=(), help="demo files mixed into every batch"
    )
    rl.add_argument("--max-demos", type=int, default=None, help="the first N sections of --demos")
    rl.add_argument("--demo-fraction", type=float, default=0.5, help="of each batch, with --demos")
    rl.add_argument("--backend", choices=("local", "ray"), default="local")
    rl.add_argument("--strategy", choices=("permissive", "sequential"), default="permissive")
    rl.add_argument("--variant", choices=("default", "broad"), default="default")
    rl.add_argument("--step-limit", type=int, default=0, help="steps per section (0: the task's)")
    rl.add_argument("--lr", type=float, default=1e-4)
    rl.add_argument("--batch-size", type=int, default=256)
    rl.add_argument("--checkpoint-every", type=int, default=2000, help="frames")
    rl.add_argument("--eval-every", type=int, default=0, help="frames between evaluations")
    rl.add_argument("--eval-episodes", type=int, default=0, help="episodes per evaluation")
    rl.add_argument(
        "--select-every",
        type=int,
        default=0,
        help="frames between validations on seeds 2000..; the best is deployed (0: the last)",
    )
    rl.add_argument("--select-episodes", type=int, default=20, help="rollouts per validation")
    rl.add_argument("--seed", type=_seed, default=0)
    rl.add_argument("--json", action="store_true", help="print the summary as JSON")

    evaluation = commands.add_parser(
        "eval", help="success rate and mean steps of skills on whole-task episodes"
    )
    evaluation.add_argument("task")
    evaluation.add_argument("--skills", default="scripted", help="scripted, or a policy folder")
    evaluation.add_argument("--episodes", type=int, default=50)
    evaluation.add_argument("--workers", type=int, default=1)
    evaluation.add_argument("--seed", type=_seed, default=1000, help="the first episode's seed")
    evaluation.add_argument("--variant", choices=("default", "broad"), default="default")
    evaluation.add_argument(
        "--fill-scripted",
        action="store_true",
        help="learned actions without a trained policy run their scripted expert",
    )
    evaluation.add_argument(
        "--timed",
        action="store_true",
        help="planning budgets in seconds, as tamp run's (default: counted in work, repeatable)",
    )
    evaluation.add_argument("--json", action="store_true", help="print every episode as JSON")
    evaluation.add_argument("--out", type=Path, default=None, help="also write the JSON here")

    bench = commands.add_parser("bench", help="run a benchmark that ships with the package")
    bench.add_argument("name", choices=("motion", "execution", "scheduler"))
    bench.add_argument(
        "--queries", type=int, default=50, help="motion: queries of each kind (free, holding)"
    )
    bench.add_argument(
        "--planners",
        default="rrt-connect,plain-rrt-connect",
        help="motion: comma-separated planner names, run side by side on the same queries",
    )
    bench.add_argument("--time-limit", type=float, default=5.0, help="motion: seconds per query")
    bench.add_argument("--seeds", type=int, default=20, help="execution: episodes per task")
    bench.add_argument("--variant", choices=("default", "broad"), default="default")
    bench.add_argument(
        "--workers",
        default="",
        help="execution: processes (default 2); scheduler: comma-separated worker counts"
        " (default 1,2,4)",
    )
    bench.add_argument(
        "--tasks",
        default="",
        help="comma-separated task names (default: all; scheduler: one task, default square)",
    )
    bench.add_argument(
        "--sections", type=int, default=24, help="scheduler: sections per worker count"
    )
    bench.add_argument("--backend", choices=("local", "ray"), default="local")
    bench.add_argument(
        "--slow-delay",
        type=float,
        default=5.0,
        help="scheduler: seconds each plan is held back in the slow-planner run (0: skip it)",
    )
    bench.add_argument("--seed", type=_seed, default=0, help="motion: the query sampler's seed")
    bench.add_argument("--json", action="store_true", help="print the whole result as JSON")
    bench.add_argument("--out", type=Path, default=None, help="also write the JSON here")
    return parser


def _refusal(error: Exception, args: argparse.Namespace) -> str:
    """A config's refusal in the words the user typed: the flag and its value, when the refused
    option is a flag of the command (the config's name for it otherwise)."""
    if not isinstance(error, ConfigError) or error.option not in vars(args):
        return str(error)
    flag = "--" + error.option.replace("_", "-")
    given = flag if error.value is None else f"{flag} {error.value}"
    return f"{given}: {error.requirement}"


def _bench(args: argparse.Namespace) -> int:
    from worlds.tasks import TASKS

    tasks = tuple(t for t in args.tasks.split(",") if t)
    unknown = [t for t in tasks if t not in TASKS]
    problem = f"no task {unknown[0]!r}" if unknown else ""
    try:
        args.workers = tuple(int(w) for w in args.workers.split(",") if w)
    except ValueError:
        print(
            f"tamp bench: --workers {args.workers!r}: comma-separated whole numbers",
            file=sys.stderr,
        )
        return EXIT_BAD_INPUT
    for option in ("queries", "seeds", "sections"):
        if getattr(args, option) < 1:
            problem = f"--{option} must be at least 1"
    if any(w < 1 for w in args.workers):
        problem = "--workers must be at least 1"
    if args.time_limit <= 0:
        problem = "--time-limit must be positive"
    if args.slow_delay < 0:
        problem = "--slow-delay must be 0 or more"
    if args.name != "scheduler" and len(args.workers) > 1:
        problem = f"--workers: one process count for {args.name}"
    if args.name == "scheduler" and len(tasks) > 1:
        problem = "--tasks: the scheduler benchmark runs one task"
    if problem:
        print(f"tamp bench: {problem}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if not _can_write("bench", args.out):
        return EXIT_BAD_INPUT
    benchmark = {
        "motion": _bench_motion,
        "execution": _bench_execution,
        "scheduler": _bench_scheduler,
    }[args.name]
    try:
        result, lines = benchmark(args, tasks)
    except ValueError as error:
        print(f"tamp bench: {_refusal(error, args)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    text = json.dumps(result, indent=2)
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(text + "\n")
    print(text if args.json else "\n".join(lines))
    return EXIT_SOLVED


def _bench_motion(args: argparse.Namespace, tasks: tuple[str, ...]) -> tuple[Any, list[str]]:
    from tamp.bench import MotionBenchConfig, motion_benchmark
    from tamp.motion import MotionConfig

    planners = tuple(p for p in args.planners.split(",") if p)
    for planner in planners:
        MotionConfig(planner=planner)  # raises ValueError on a name no backend has
    default = MotionBenchConfig()
    config = replace(
        default,
        queries=args.queries,
        planners=planners,
        tasks=tasks,
        seed=args.seed,
        motion=replace(default.motion, time_limit=args.time_limit),
    )
    result = motion_benchmark(config)
    lines = [f"{args.queries} free and {args.queries} holding queries, {args.time_limit:g} s each"]
    for planner, kinds in result["planners"].items():
        for kind, row in kinds.items():
            lines.append(
                f"{planner:18s} {kind:8s} solved {row['solved']}/{row['queries']}"
                f"  median {row['median_seconds']:.3f} s  max {row['max_seconds']:.3f} s"
                f"  length {row['median_raw_length']:.2f} -> {row['median_length']:.2f} m"
                f"  {row['checks_per_second']} checks/s  in collision {row['in_collision']}"
            )
    return result, lines


def _bench_execution(args: argparse.Namespace, tasks: tuple[str, ...]) -> tuple[Any, list[str]]:
    from tamp.bench import ExecutionBenchConfig, execution_benchmark

    config = ExecutionBenchConfig(
        seeds=args.seeds, tasks=tasks, variant=args.variant, workers=(*args.workers, 2)[0]
    )
    result = execution_benchmark(config)
    lines = [f"{args.seeds} seeds per task, learned actions skipped (nominal outcomes)"]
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


def _bench_scheduler(args: argparse.Namespace, tasks: tuple[str, ...]) -> tuple[Any, list[str]]:
    from learning.scheduler.bench import SchedulerBenchConfig, scheduler_benchmark, summary_lines

    config = SchedulerBenchConfig(
        task=(*tasks, "square")[0],
        workers=args.workers or (1, 2, 4),
        sections=args.sections,
        backend=args.backend,
        slow_delay=args.slow_delay,
        seed=args.seed,
    )
    result = scheduler_benchmark(config)
    return result, summary_lines(result)


def _can_write(command: str, path: Path | None, *, folder: bool = False) -> bool:
    """Whether the output file `path` (with `folder`, the folder to write files in; None: no
    output asked for) can be written, tried before any work so that a long run does not end on
    a path it cannot write; if not, says so on stderr."""
    if path is None:
        return True
    probe = path / ".probe" if folder else path.with_name(path.name + ".probe")
    try:
        if folder and path.exists() and not path.is_dir():
            raise NotADirectoryError(0, "a file, not a folder")
        if not folder and path.is_dir():
            raise IsADirectoryError(0, "a folder, not a file")
        probe.parent.mkdir(parents=True, exist_ok=True)
        probe.touch()
        probe.unlink()
    except OSError as error:
        reason = error.strerror or str(error)
        print(f"tamp {command}: {path}: cannot be written: {reason}", file=sys.stderr)
        return False
    return True


def _known_task(command: str, name: str) -> bool:
    """Whether task `name` exists; if not, says so (with the tasks there are) on stderr."""
    from worlds.tasks import TASKS

    if name in TASKS:
        return True
    print(f"tamp {command}: no task {name!r} (tasks: {', '.join(TASKS)})", file=sys.stderr)
    return False


def _run(args: argparse.Namespace) -> int:
    from skills.episode import EpisodeConfig, report_json, run_task
    from tamp.errors import SkillError
    from tamp.execution import RunConfig

    if not _known_task("run", args.task) or not _can_write("run", args.gif):
        return EXIT_BAD_INPUT
    if args.max_plans < 1 or args.max_seconds <= 0:
        print("tamp run: --max-plans must be at least 1, --max-seconds positive", file=sys.stderr)
        return EXIT_BAD_INPUT
    config = EpisodeConfig(
        task=args.task,
        seed=args.seed,
        variant=args.variant,
        skills=args.skills,
        gif=args.gif,
        run=_budgets(RunConfig(max_plans=args.max_plans, max_seconds=args.max_seconds), args),
    )
    try:
        instance, report = run_task(config)
    except SkillError as error:
        print(f"tamp run: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    result = report_json(instance, report)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(
            f"{args.task} ({args.variant}, seed {args.seed}): {result['outcome']}"
            + (f" ({result['reason']})" if result["reason"] else "")
        )
        handoffs = list(result["handoffs"])
        position = 0
        for index, (names, seconds) in enumerate(
            zip(result["plans"], result["planning_seconds"], strict=False)
        ):
            print(f"plan {index + 1} ({seconds:.2f} s): {' '.join(names)}")
            # A plan runs up to the end of its first learned section, then the loop replans.
            for name in _first_section(names):
                if position == len(handoffs) or handoffs[position]["action"] != name:
                    break
                handoff = handoffs[position]
                position += 1
                outcome = "done" if handoff["success"] else f"failed: {handoff['reason']}"
                print(
                    f"    {name} {' '.join(handoff['args'])}: {outcome} in {handoff['steps']} steps"
                )
                if not handoff["success"]:
                    break
        print(
            f"{len(result['plans'])} plans ({result['replans']} replans), "
            f"{result['total_planning_seconds']:.2f} s planning, {result['seconds']:.1f} s in all"
        )
        if args.gif is not None:
            print(f"animation: {args.gif}")
    return EXIT_SOLVED if result["success"] else EXIT_NO_PLAN


def _budgets(config: RunConfig, args: argparse.Namespace) -> RunConfig:
    """`config` with its planning budgets counted (`RunConfig.counted`) if `--counted` is given."""
    return config.counted() if args.counted else config


def _first_section(names: Sequence[str]) -> list[str]:
    """The learned actions in a row from a plan's first one (what the plan hands off)."""
    from tamp.execution import CLASSICAL

    learned = [i for i, name in enumerate(names) if name not in CLASSICAL]
    if not learned:
        return []
    end = next((i for i in range(learned[0], len(names)) if names[i] in CLASSICAL), len(names))
    return list(names[learned[0] : end])


def _collect(args: argparse.Namespace) -> int:
    from learning.datasets.collect import CollectConfig, collect
    from tamp.execution import RunConfig

    if not _known_task("collect", args.task):
        return EXIT_BAD_INPUT
    if args.episodes < 1 or args.max_seconds <= 0:
        print(
            "tamp collect: --episodes must be at least 1, --max-seconds positive", file=sys.stderr
        )
        return EXIT_BAD_INPUT
    config = CollectConfig(
        task=args.task,
        episodes=args.episodes,
        out=args.out,
        source=args.source,
        variant=args.variant,
        seed=args.seed,
        run=_budgets(RunConfig(max_seconds=args.max_seconds), args),
    )
    try:
        summary = collect(config, progress=lambda line: print(line, file=sys.stderr))
    except DatasetError as error:  # a file of another setting, or not a demo file
        print(f"tamp collect: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(json.dumps(summary, indent=2))
    return EXIT_SOLVED


def _train(args: argparse.Namespace) -> int:
    if not _known_task("train", args.task):
        return EXIT_BAD_INPUT
    from worlds.tasks import TASKS

    if args.action not in TASKS[args.task].learned:
        learned = ", ".join(TASKS[args.task].learned)
        print(
            f"tamp train: {args.task} has no learned action '{args.action}' (learned: {learned})",
            file=sys.stderr,
        )
        return EXIT_BAD_INPUT
    if not _can_write("train", args.out, folder=True):
        return EXIT_BAD_INPUT
    return _train_rl(args) if args.method == "rl" else _train_bc(args)


def _with_progress(
    total: int,
    description: str,
    unit: str,
    fields: dict[str, tuple[str, str]],
    run: Callable[[Callable[[int, dict[str, float]], None]], Any],
) -> Any:
    """`run(progress)` under a progress bar on stderr that shows each logged row's `fields`
    (row key -> label and format spec) as they come."""
    from tqdm import tqdm

    bar: tqdm[Any] | None = None  # opened at the first row: an error before it prints no bar
    shown: dict[str, str] = {}

    def progress(count: int, row: dict[str, float]) -> None:
        nonlocal bar
        if bar is None:
            bar = tqdm(total=total, desc=description, unit=unit, file=sys.stderr, mininterval=1.0)
        for key, (label, spec) in fields.items():
            if key in row:
                shown[label] = format(row[key], spec)
        bar.set_postfix(shown, refresh=False)
        bar.update(count - bar.n)

    try:
        return run(progress)
    finally:
        if bar is not None:
            bar.close()


def _train_rl(args: argparse.Namespace) -> int:
    from learning.rl import AgentConfig, RLConfig, train_rl
    from learning.rl.train import result_summary
    from tamp.errors import SchedulerError, SkillError

    if args.residual and args.scratch:
        print("tamp train: --residual and --scratch exclude each other", file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.scratch and args.bc is not None:
        print("tamp train: --scratch learns without BC: drop --bc", file=sys.stderr)
        return EXIT_BAD_INPUT
    mode = "scratch" if args.scratch else "residual" if args.residual else "init"
    options: dict[str, Any] = {"mode": mode, "lr": args.lr, "batch_size": args.batch_size}
    if args.scratch:  # DrQ-v2's schedule: there is no BC to explore around
        options |= {"kl_alpha": 0.0, "std_start": 1.0, "std_end": 0.1}
    if args.kl_alpha is not None:
        options["kl_alpha"] = args.kl_alpha
    if args.critic_warmup is not None:
        options["critic_warmup"] = args.critic_warmup
    options["noise"] = args.noise
    try:
        config = RLConfig(
            task=args.task,
            action=args.action,
            variant=args.variant,
            bc=args.bc,
            out=args.out,
            agent=AgentConfig(**options),
            frames=args.frames,
            seed_frames=args.seed_frames,
            workers=args.workers,
            repeats=args.repeats,
            counted=args.counted,
            demos=tuple(args.demos),
            max_demos=args.max_demos,
            demo_fraction=args.demo_fraction,
            backend=args.backend,
            strategy=args.strategy,
            step_limit=args.step_limit,
            checkpoint_every=args.checkpoint_every,
            eval_every=args.eval_every,
            eval_episodes=args.eval_episodes,
            select_every=args.select_every,
            select_episodes=args.select_episodes,
            seed=args.seed,
        )
    except ValueError as error:
        print(f"tamp train: {_refusal(error, args)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    fields = {"success_rate": ("success", ".0%"), "deviation": ("deviation", ".3f")}
    fields["eval_success"] = ("eval", ".0%")
    try:
        result = _with_progress(
            config.frames, f"rl {args.action}", "frame", fields, lambda p: train_rl(config, p)
        )
    except (SkillError, SchedulerError, DatasetError) as error:
        print(f"tamp train: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    summary = result_summary(result)
    line = (
        f"{args.action} ({mode}): {summary['frames']} frames, {summary['episodes']} sections, "
        f"success {summary['success_rate']:.0%} over the last sections"
    )
    return _trained(args, summary, line)


def _train_bc(args: argparse.Namespace) -> int:
    from learning.bc import BCConfig, NetworkConfig, train_bc
    from learning.bc.train import result_summary
    from tamp.errors import SkillError

    try:
        config = BCConfig(
            task=args.task,
            action=args.action,
            data=tuple(args.data),
            out=args.out,
            max_demos=args.max_demos,
            steps=args.steps,
            batch_size=args.batch_size,
            lr=args.lr,
            lr_schedule=args.lr_schedule,
            network=NetworkConfig(hidden=args.hidden),
            history=args.history,
            relative=args.relative,
            eval_every=args.eval_every,
            eval_episodes=args.eval_episodes,
            seed=args.seed,
            candidates=args.candidates,
            select_episodes=args.select_episodes,
        )
    except ValueError as error:
        print(f"tamp train: {_refusal(error, args)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    fields = {"loss": ("loss", ".3f"), "eval_success": ("success", ".0%")}
    try:
        result = _with_progress(
            config.steps, f"bc {args.action}", "step", fields, lambda p: train_bc(config, p)
        )
    except (DatasetError, SkillError) as error:
        print(f"tamp train: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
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
    return EXIT_SOLVED


def _eval(args: argparse.Namespace) -> int:
    from learning.eval import EvalConfig, evaluate, markdown_table
    from tamp.errors import SeedError, SkillError

    if not _known_task("eval", args.task) or not _can_write("eval", args.out):
        return EXIT_BAD_INPUT
    try:
        config = EvalConfig(
            task=args.task,
            skills=args.skills,
            episodes=args.episodes,
            workers=args.workers,
            seed=args.seed,
            variant=args.variant,
            fill_scripted=args.fill_scripted,
            counted=not args.timed,
        )
        result = evaluate(
            config,
            progress=lambda run: print(
                f"seed {run['seed']}: {run['outcome']}", file=sys.stderr, flush=True
            ),
        )
    except (ValueError, SkillError, SeedError) as error:
        print(f"tamp eval: {_refusal(error, args)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    payload = result.to_json()
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(payload, indent=2) + "\n")
    if args.json:
        print(json.dumps(payload, indent=2))
    else:
        print(markdown_table([result]), end="")
        for failure in result.failures():  # what to look into first
            print(f"seed {failure['seed']}: {failure['outcome']}: {failure['reason']}")
    return EXIT_SOLVED


def _tasks(_: argparse.Namespace) -> int:
    from worlds.tasks import TASKS

    width = max(len(name) for name in TASKS)
    for name, definition in TASKS.items():
        sections = ", ".join(definition.learned)
        print(
            f"{name:{width}s}  {definition.description} (learned: {sections}; variants: default, broad)"
        )
    return EXIT_SOLVED


def _show(args: argparse.Namespace) -> int:
    import imageio.v3 as iio

    from tamp.errors import SpecError
    from worlds.pybullet_world import Camera, PyBulletWorld
    from worlds.tasks import TASKS, sample_task

    definition = TASKS.get(args.task)
    if definition is None:
        print(f"error: no task '{args.task}'; tasks: {', '.join(TASKS)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for option in ("width", "height"):
        if getattr(args, option) < 1:  # pybullet aborts the process on a negative size
            print(f"tamp show: --{option} {getattr(args, option)}: at least 1", file=sys.stderr)
            return EXIT_BAD_INPUT
    if not _can_write("show", args.out):
        return EXIT_BAD_INPUT
    try:
        instance = sample_task(definition, args.seed, args.variant)
    except SpecError as error:
        print(f"error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    with PyBulletWorld(instance.spec) as world:
        for name, pose in instance.poses.items():
            world.set_pose(name, pose)
        image = world.render(Camera(width=args.width, height=args.height))
    iio.imwrite(args.out, image)
    print(f"{args.out}: {instance.spec.name}, seed {args.seed}")
    return EXIT_SOLVED


def _solve(args: argparse.Namespace) -> int:
    try:
        config = SolveConfig(
            algorithm=args.algorithm,
            max_time=args.timeout,
            seed=args.seed,
            unit_costs=args.unit_costs,
        )
    except ValueError as error:
        print(f"tamp solve: {_refusal(error, args)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        problem = load_task_directory(args.task, strict=args.strict, problem=args.problem)
    except PddlError as error:
        print(f"error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for warning in (*problem.task.warnings, *problem.streams.warnings):
        print(warning, file=sys.stderr)
    try:
        result = solve(problem, config)
    except PlannerError as error:
        print(f"error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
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
        return EXIT_NO_PLAN
    return EXIT_SOLVED


def _plan(args: argparse.Namespace) -> int:
    start = time.perf_counter()
    try:
        config = PlannerConfig(
            planner=args.planner,
            search=args.search,
            heuristic=args.heuristic,
            weight=args.weight,
            cost_type=args.cost_type,
            timeout=args.timeout,
        )
    except ValueError as error:
        print(f"tamp plan: {_refusal(error, args)}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if not _can_write("plan", args.plan_file):
        return EXIT_BAD_INPUT
    try:
        task = load_task(args.domain, args.problem, strict=args.strict)
    except PddlError as error:
        print(f"error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    parse_seconds = time.perf_counter() - start
    for warning in task.warnings:
        print(warning, file=sys.stderr)
    try:
        result = plan(task, config)
    except BackendUnavailableError as error:
        print(f"error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except PddlError as error:
        print(f"error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except PlannerError as error:
        print(f"error: {error}", file=sys.stderr)
        return EXIT_NO_PLAN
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
        return EXIT_NO_PLAN
    return EXIT_SOLVED


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    commands: dict[str, Callable[[argparse.Namespace], int]] = {
        "plan": _plan,
        "solve": _solve,
        "tasks": _tasks,
        "show": _show,
        "bench": _bench,
        "run": _run,
        "collect": _collect,
        "train": _train,
        "eval": _eval,
    }
    return commands[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
