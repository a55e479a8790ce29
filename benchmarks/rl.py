"""RL finetuning against BC and RL from scratch, the paper's main comparison, on this machine
(issue 8):

    python benchmarks/rl.py [--tasks square] [--bc bc-all] [--frames 20000] [--modes init,scratch]
                            [--kl-alphas ""] [--episodes 50] [--workers 2] [--actions place-on]
                            [--repeats 4] [--with-demos] [--std 0.2,0.05] [--critic-warmup U]
                            [--agent kl_std_floor=0.3,discount=0.95]
                            [--select-every 4000] [--select-episodes 20] [--counted]
                            [--variant broad]

Per task and mode: `tamp train rl` for each learned action, from the BC policies of
benchmarks/data/TASK/<--bc> (made by benchmarks/bc.py), then `tamp eval` of the whole task on
seeds 1000.. (each section one attempt), beside the BC policies' own evaluation (kept in
the BC folder's evaluations.json and read back while the packages and the policies are the same).
`--kl-alphas` adds runs of the default mode with other KL weights (the paper's ablation: 0).
`--actions` finetunes only those learned actions, the others keep their BC policies;
`--repeats` plays each section start that many times (`SchedulerConfig.repeats`);
`--with-demos` mixes the demos the BC policy was trained on into every batch of the warm-started
modes (`RLConfig.demos`; RL from scratch stays without); `--std` and `--critic-warmup` set their
exploration deviation and critic warm-up, and `--agent` any other numeric `AgentConfig` field of
theirs (and `noise`). `--select-every` validates each action's policy every that many frames
(and at the start) on seeds 2000.. and deploys the best (`RLConfig.select_every`).
`--counted` has the TAMP workers count their planning budgets (`RLConfig.counted`; the
evaluations count theirs always, as `tamp eval` does). Each
variant, named after every setting that changes its training, trains in its own folder,
benchmarks/data/TASK/rl-<bc>-<variant> (a run resumes from a checkpoint it finds).
`--variant broad` trains and evaluates on the tasks' broad variants, from the BC policies
`benchmarks/bc.py --variant broad` made under benchmarks/data/TASK-broad. `--modes scratch`
alone runs without BC policies too, its BC row then left empty.
Results: benchmarks/results/rl.json and a Markdown table beside it. This is the tool for
comparisons and ablations of one training seed; the table itself is measured under the seed
protocol by benchmarks/protocol.py, with several training seeds and one recipe for every row.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import shutil
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

from bc import key
from provenance import code_version, package_version

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "benchmarks" / "data"
PAPER = {
    "square": (92.4, 100.0),
    "coffee": (96.8, 100.0),
    "three_piece": (63.6, 96.0),
    "tool_hang": (9.2, 94.0),
    "square-broad": (96.4, 96.4),
    "coffee-broad": (41.6, 84.4),
    "three_piece-broad": (25.2, 78.4),
}
"""The paper's BC and SPIRE success (%), keyed as the results are: BC the mean over its 5
seeds (docs/tasks.md); SPIRE the best of its 5 for the default variants (docs/tasks.md gives Tool Hang's
94 %, the paper's text Coffee's 100 %) and their mean for the broad ones."""


def evaluate(task: str, skills: Path, args: Any) -> dict[str, Any]:
    from learning.eval import EvalConfig, evaluate

    result = evaluate(
        EvalConfig(
            task=task,
            variant=args.variant,
            skills=str(skills),
            episodes=args.episodes,
            workers=args.workers,
            fill_scripted=True,
        )
    )
    payload = result.to_json()
    del payload["runs"]
    return {**payload, "failures": result.failures()}


def bc_evaluation(task: str, bc: Path, args: Any) -> dict[str, Any]:
    """The BC policies' evaluation, read back from `bc`/evaluations.json when one was made of
    the same policy files by the same packages (`package_version`) on the same episodes, so
    that resuming or extending a run does not evaluate BC again."""
    version = package_version()
    digest = hashlib.sha256()
    for policy in sorted(bc.glob("*.pt")):
        digest.update(policy.name.encode() + policy.read_bytes())
    entry = f"{args.variant}-{args.episodes}-{digest.hexdigest()[:16]}-{version}"
    store = bc / "evaluations.json"
    kept = json.loads(store.read_text()) if store.is_file() else {}
    if version is not None and entry in kept:
        print(f"BC's evaluation read from {store} ({entry})", file=sys.stderr)
        return {**kept[entry], "read_from": f"{store} {entry}"}
    payload = evaluate(task, bc, args)
    if version is not None:  # uncommitted package changes: nothing to key the result by
        kept[entry] = payload
        store.write_text(json.dumps(kept, indent=2) + "\n")
    return payload


def finetune(
    task: str, bc: Path, out: Path, mode: str, alpha: float | None, args: Any
) -> tuple[float, dict[str, Any]]:
    """Train every learned action of `task` in `mode`; the training seconds, and per action
    its validations and the frame of the policy deployed (with `--select-every`)."""
    from learning.rl import AgentConfig, RLConfig, train_rl
    from tamp.tasks import load_task

    agent = AgentConfig(mode=mode, kl_alpha=0.0) if mode == "scratch" else AgentConfig(mode=mode)
    if mode == "scratch":
        agent = replace(agent, std_start=1.0, std_end=0.1)
    if alpha is not None:
        agent = replace(agent, kl_alpha=alpha)
    if args.std is not None and mode != "scratch":  # exploration around BC: start,end
        start, end = (float(v) for v in args.std.split(","))
        agent = replace(agent, std_start=start, std_end=end)
    if args.critic_warmup is not None and mode != "scratch":
        agent = replace(agent, critic_warmup=args.critic_warmup)
    if mode != "scratch":
        try:
            agent = replace(agent, **overrides(args.agent))
        except ValueError as error:
            raise SystemExit(f"--agent {args.agent!r}: {error}") from None
    with_demos = args.with_demos and mode != "scratch"
    start = time.perf_counter()
    selections: dict[str, Any] = {}
    for action in load_task(task).learned:
        if args.actions and action not in args.actions.split(","):
            out.mkdir(parents=True, exist_ok=True)  # evaluated on the whole task: it keeps BC
            shutil.copy(bc / f"{action}.pt", out / f"{action}.pt")
            continue
        config = RLConfig(
            task=task,
            action=action,
            variant=args.variant,
            bc=None if mode == "scratch" else bc,
            out=out,
            agent=agent,
            frames=args.frames,
            workers=args.workers,
            repeats=args.repeats,
            demos=demo_files(bc.parent) if with_demos else (),
            max_demos=demos_of(bc) if with_demos else None,
            fill="scripted" if mode == "scratch" else str(bc),
            select_every=args.select_every,
            select_episodes=args.select_episodes,
            counted=args.counted,
        )
        result = train_rl(config)
        if args.select_every:
            selections[action] = {"validations": result.validations, "selected": result.selected}
    return time.perf_counter() - start, selections


def demo_files(folder: Path) -> tuple[Path, ...]:
    """benchmarks/bc.py's demo files in a task's `folder`, in the order its BC training read
    them."""
    return tuple(sorted(folder.glob("demos-*.hdf5"), key=lambda p: int(p.stem[6:])))


def demos_of(bc: Path) -> int | None:
    """The sections per action benchmarks/bc.py trained the policies of `bc` on, from its
    folder name (bc-10, bc-50; bc-all: every one)."""
    count = bc.name.removeprefix("bc-")
    if count == "all":
        return None
    if not count.isdigit():
        raise SystemExit(f"--with-demos: {bc.name} is not a benchmarks/bc.py folder (bc-N, bc-all)")
    return int(count)


def overrides(text: str) -> dict[str, Any]:
    """`--agent`'s ``field=value,...`` as `AgentConfig` keyword arguments (numeric fields, and
    ``noise``)."""
    from dataclasses import fields

    from learning.rl import AgentConfig

    known = {f.name: f.type for f in fields(AgentConfig)}
    values: dict[str, Any] = {}
    for item in (i for i in text.split(",") if i):
        name, _, value = item.partition("=")
        if name == "noise":
            values[name] = value
            continue
        if name not in known or known[name] not in ("int", "float"):
            raise SystemExit(f"--agent {item!r}: not a numeric AgentConfig field (nor noise)")
        try:
            values[name] = int(value) if known[name] == "int" else float(value)
        except ValueError:
            raise SystemExit(f"--agent {item!r}: {value!r} is not of type {known[name]}") from None
    return values


def variant(mode: str, alpha: float | None, args: Any) -> str:
    """The run's name, naming every setting that changes its training: a run resumes from the
    checkpoints in its folder, so two settings must never share one (and `--actions` copies BC
    policies over the actions it leaves out)."""
    name = mode if alpha is None else f"{mode}-kl{alpha:g}"
    if mode != "scratch":
        if args.with_demos:
            name += "-demos"
        if args.std is not None:
            name += f"-std{args.std.replace(',', '-')}"
        if args.critic_warmup is not None:
            name += f"-warmup{args.critic_warmup}"
        if args.agent:
            name += "-" + args.agent.replace("=", "").replace(",", "-")
    if args.repeats != 1:
        name += f"-repeats{args.repeats}"
    if args.select_every:
        name += f"-select{args.select_every}x{args.select_episodes}"
    if args.counted:
        name += "-counted"
    if args.actions:
        name += "-" + args.actions.replace(",", "+")
    return name


def write(out: Path, results: dict[str, Any]) -> None:
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(results, indent=2) + "\n")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tasks", default="square")
    parser.add_argument("--bc", default="bc-all", help="the BC folder under benchmarks/data/TASK")
    parser.add_argument("--frames", type=int, default=20000)
    parser.add_argument("--modes", default="init,scratch")
    parser.add_argument("--kl-alphas", default="", help="ablation: comma-separated weights")
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument(
        "--actions", default="", help="learned actions to finetune (empty: all; others keep BC)"
    )
    parser.add_argument("--std", default=None, help="warm started: exploration START,END")
    parser.add_argument("--critic-warmup", type=int, default=None, help="warm started modes")
    parser.add_argument("--agent", default="", help="warm started: FIELD=VALUE,... (AgentConfig)")
    parser.add_argument(
        "--with-demos", action="store_true", help="the BC policy's demos in every batch"
    )
    parser.add_argument("--repeats", type=int, default=1, help="plays of each section start")
    parser.add_argument(
        "--select-every",
        type=int,
        default=0,
        help="frames between validations (0: deploy the last)",
    )
    parser.add_argument("--select-episodes", type=int, default=20, help="rollouts per validation")
    parser.add_argument(
        "--counted", action="store_true", help="the TAMP workers count their planning budgets"
    )
    parser.add_argument("--variant", default="default", choices=("default", "broad"))
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "rl.json")
    args = parser.parse_args()
    results: dict[str, Any] = {
        "code": code_version(),
        "frames": args.frames,
        "bc": args.bc,
        "repeats": args.repeats,
        "critic_warmup": args.critic_warmup,
        "with_demos": args.with_demos,
        "std": args.std,
        "agent": args.agent,
        "actions": args.actions or "all",
        "select_every": args.select_every,
        "select_episodes": args.select_episodes,
        "counted": args.counted,
        "variant": args.variant,
        "tasks": {},
    }
    if not args.out.exists():  # an --out that cannot be written fails now, not after a run
        write(args.out, results)
    for task in (t for t in args.tasks.split(",") if t):
        name = key(task, args.variant)
        bc = DATA / name / args.bc
        runs: list[tuple[str, float | None]] = [(m, None) for m in args.modes.split(",") if m]
        runs += [("init", float(a)) for a in args.kl_alphas.split(",") if a]
        rows: dict[str, Any] = {}
        if bc.is_dir():
            rows["bc"] = bc_evaluation(task, bc, args)
        elif not args.actions and all(mode == "scratch" for mode, _ in runs):
            # RL from scratch learns every action without BC: only BC's own row is missing
            print(f"no BC policies in {bc}: BC is not evaluated", file=sys.stderr)
            rows["bc"] = None
        else:
            flag = "" if args.variant == "default" else f" --variant {args.variant}"
            print(f"no BC policies in {bc}: run benchmarks/bc.py{flag} first", file=sys.stderr)
            return 2
        results["tasks"][name] = rows
        rows["paper"] = {"bc": PAPER[name][0], "spire": PAPER[name][1]} if name in PAPER else None
        for mode, alpha in runs:
            run = variant(mode, alpha, args)
            out = bc.parent / f"rl-{args.bc}-{run}"
            seconds, selections = finetune(task, bc, out, mode, alpha, args)
            rows[run] = evaluate(task, out, args)
            rows[run]["training_seconds"] = round(seconds, 1)
            if selections:
                rows[run]["selection"] = selections
            write(args.out, results)  # after every run: a long benchmark stopped keeps the rest
        write(args.out, results)
    lines = ["| task | method | success | mean steps |", "|---|---|---|---|"]
    for task, rows in results["tasks"].items():
        for name, row in rows.items():
            if name == "paper" or row is None:
                continue
            steps = row.get("mean_steps")
            lines.append(
                f"| {task} | {name} | {row['success_rate']:.0%} | "
                f"{'-' if steps is None else f'{steps:.1f}'} |"
            )
    args.out.with_suffix(".md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
