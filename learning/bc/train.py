"""Behaviour cloning of one learned action (the paper's TAMP-gated BC): a Gaussian policy fitted
by negative log-likelihood to the action's successful handoff sections.

A run writes into its output folder:

    <out>/<action>.pt              the deployable policy (`TrainedPolicy`), rewritten at each
                                   checkpoint, so `--skills <out>` always finds the latest
    <out>/<action>/checkpoint.pt   network, optimiser, sampler state and step: a run started
                                   again with the same output resumes from it, losing nothing
    <out>/<action>/log.csv         loss, and evaluation success and steps when evaluated
    <out>/<action>/curves.png      the curves of log.csv

With several candidates (`BCConfig.candidates`), each is such a run in its own folder,
``<out>/<action>/seed-<k>/``, and ``<out>/<action>/selection.json`` holds their validation
figures; ``<out>/<action>.pt`` is the selected candidate's policy.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch

from learning.bc.data import load_sections
from learning.curves import CsvLog, plot_curves
from learning.features import Normalizer
from learning.network import NetworkConfig
from learning.policy import INPUT_CLIP, TrainedPolicy
from learning.seeds import VALIDATION, SeedRanges, require_seeds, spans
from tamp.errors import SkillError, mismatches, require

LR_SCHEDULES = ("constant", "cosine")
COLUMNS = ("step", "loss", "eval_success", "eval_steps", "seconds")


@dataclass(frozen=True)
class BCConfig:
    task: str = "square"
    """A built-in task's name or a task folder's path (`tamp.tasks.load_task`)."""
    action: str = "insert"
    """The learned action to train (its sections are the dataset)."""
    data: tuple[Path, ...] = ()
    """Demo files (robomimic layout, from `tamp collect`)."""
    out: Path = Path("runs/bc")
    """The folder of the task's policies: ``<action>.pt`` and the run's ``<action>/``."""
    max_demos: int | None = None
    """Train on the first this many successful sections only (demo-efficiency sweeps)."""
    steps: int = 10000
    """Gradient steps (Square's insert: 40 % success after 3000, 90 % after 10000)."""
    batch_size: int = 256
    """Samples per gradient step."""
    lr: float = 1e-3
    """Adam's learning rate (the schedule's first)."""
    lr_schedule: str = "cosine"
    """``cosine``: the rate falls from `lr` to zero over `steps` along a half cosine, so the
    last steps settle instead of jumping between minibatches' optima; or ``constant``. On
    Coffee's close, over two training seeds and 100 rollouts each, cosine gave 95 and 84 %
    against constant's 93 and 77 % (docs/experiments.md, bc-coffee-schedule)."""
    weight_decay: float = 0.0
    network: NetworkConfig = field(default_factory=NetworkConfig)
    history: int = 4
    """Past observation changes the policy sees (frame stacking): four let it see that the
    object has been stuck as long as the scripted experts wait before letting go."""
    relative: bool = True
    """The policy also observes the held object in the frame of each other object it acts on
    (`ObservationSpec.relative`)."""
    checkpoint_every: int = 500
    """Steps between checkpoints (and rewrites of the deployable policy)."""
    eval_every: int = 0
    """Steps between evaluations on whole-task episodes (0: only at the end, if
    `eval_episodes` > 0)."""
    eval_episodes: int = 0
    """Episodes per evaluation (0: no evaluation); the task's other learned actions run their
    scripted experts."""
    eval_seed: int = VALIDATION.first
    """The first seed of the evaluations while training: validation seeds, since a curve
    looked at while training is a choice made on it (`learning.seeds`)."""
    eval_workers: int = 1
    seed: int = 0
    """Seeds the network's initialisation and the batch sampler."""
    threads: int = 1
    """Torch threads while training: one is fastest for these small networks (10 ms a step
    against 42 ms with two, measured on this 2-core machine beside two other processes)."""
    candidates: int = 1
    """Policies trained, from seeds `seed`, `seed` + 1, ...; with more than one, each is
    validated on `select_episodes` whole-task rollouts and the one whose section succeeds most
    often is deployed, the first on a tie. The task's other learned actions run the policies
    beside it in `out` (``<out>/<other>.pt``, those it will be deployed with), else their
    scripted experts: on the same 50 seeds one Coffee close policy succeeded 94 % of the time
    after the scripted insert and 86 % after the BC insert
    (docs/experiments.md, bc-coffee-400). One recipe on one dataset gives policies far
    apart: Coffee's close scored 96 and 84 % from training seeds 0 and 1
    (docs/experiments.md, bc-coffee-noise)."""
    select_episodes: int = 50
    """Validation rollouts per candidate."""
    select_seed: int = VALIDATION.first
    """The validation rollouts' first seed: apart from evaluation's (1000..), so that the
    rollouts that choose the policy are not the ones that then measure it."""
    restart: bool = False
    """Start over in `out`, discarding a checkpoint there; without it, a run whose checkpoint
    was made under other settings (data, network, rate, ...) is refused, naming them."""

    def __post_init__(self) -> None:
        positive = ("steps", "batch_size", "checkpoint_every", "threads", "candidates")
        for option in (*positive, "select_episodes"):
            require(getattr(self, option) >= 1, self, option, "at least 1")
        for option in ("eval_every", "eval_episodes", "history", "weight_decay"):
            require(getattr(self, option) >= 0, self, option, "not negative")
        require(self.lr > 0, self, "lr", "positive")
        require(bool(self.data), self, "data", "at least one demo file")
        require_seeds(self, "select_seed", self.select_episodes, VALIDATION)
        require_seeds(self, "eval_seed", self.eval_episodes, VALIDATION)
        require(
            self.lr_schedule in LR_SCHEDULES,
            self,
            "lr_schedule",
            f"one of {', '.join(LR_SCHEDULES)}",
        )


@dataclass(frozen=True)
class BCResult:
    policy: TrainedPolicy
    steps: int
    """Gradient steps taken in all (with those before a resume)."""
    resumed_from: int
    """The step the run resumed from (0 for a fresh run)."""
    final_loss: float
    demos: int
    samples: int
    evaluations: list[dict[str, float]]
    seconds: float
    """Wall time trained, with that before a resume (to its checkpoint)."""
    selection: tuple[dict[str, float], ...] = ()
    """Each candidate's seed and validation figures (`success`, `steps`), when there were
    several; this result is the selected one's."""


def _paths(config: BCConfig) -> tuple[Path, Path]:
    folder = config.out / config.action
    return config.out / f"{config.action}.pt", folder


def train_bc(
    config: BCConfig, progress: Callable[[int, dict[str, float]], None] | None = None
) -> BCResult:
    """Train (or resume training) the policy of `config.action`; `progress` sees each step's
    metrics."""
    threads = torch.get_num_threads()
    torch.set_num_threads(config.threads)
    try:
        with torch.random.fork_rng():  # seeded inside, the caller's RNG left as it was
            return _train(config, progress) if config.candidates == 1 else _select(config, progress)
    finally:
        torch.set_num_threads(threads)  # the process's setting, as it was


def _select(config: BCConfig, progress: Callable[[int, dict[str, float]], None] | None) -> BCResult:
    """Train every candidate (each resumes from its own checkpoint), validate each, and deploy
    the best. Validations already in selection.json for the same settings are not run again."""
    start = time.perf_counter()
    policy_path, folder = _paths(config)
    record = folder / "selection.json"
    others = sorted(p for p in config.out.glob("*.pt") if p != policy_path)
    settings = {
        "steps": config.steps,
        "episodes": config.select_episodes,
        "first_seed": config.select_seed,
        "others": {p.stem: hashlib.sha256(p.read_bytes()).hexdigest()[:16] for p in others},
    }
    known: dict[int, dict[str, float]] = {}
    if record.is_file():
        saved = json.loads(record.read_text())
        if saved.get("settings") == settings:
            known = {int(row["seed"]): row for row in saved["candidates"]}
    results, rows = [], []
    for seed in range(config.seed, config.seed + config.candidates):
        candidate = replace(config, out=folder / f"seed-{seed}", seed=seed, candidates=1)
        results.append(_train(candidate, progress))
        row = known.get(seed)
        if row is None:
            for other in others:  # validated beside the policies it will be deployed with
                shutil.copyfile(other, candidate.out / other.name)
            validation = _evaluate(
                replace(
                    candidate, eval_episodes=config.select_episodes, eval_seed=config.select_seed
                )
            )
            row = {
                "seed": seed,
                "success": validation["eval_success"],
                "steps": validation["eval_steps"],
            }
        rows.append(row)
        _write_atomically(record, json.dumps({"settings": settings, "candidates": rows}, indent=2))
    best = max(range(len(rows)), key=lambda k: (rows[k]["success"], -k))
    chosen = results[best].policy
    validated = VALIDATION.episodes(config.select_seed, config.select_episodes)
    chosen.seeds = chosen.seeds.merged(SeedRanges(selected=(validated,)))
    chosen.save(policy_path)
    return replace(
        results[best], policy=chosen, seconds=time.perf_counter() - start, selection=tuple(rows)
    )


def _write_atomically(path: Path, text: str) -> None:
    partial = path.with_name(path.name + ".partial")
    partial.write_text(text + "\n")
    os.replace(partial, path)


def _train(config: BCConfig, progress: Callable[[int, dict[str, float]], None] | None) -> BCResult:
    start = time.perf_counter()
    data = load_sections(
        config.data,
        config.action,
        max_demos=config.max_demos,
        history=config.history,
        relative=config.relative,
        task=config.task,
    )
    torch.manual_seed(config.seed)
    policy = TrainedPolicy.create(
        data.task,
        data.action,
        data.spec,
        Normalizer.fit(data.low_dim),
        Normalizer.fit(data.actions),
        config.network,
        config.history,
    )
    policy.seeds = SeedRanges(trained=spans(data.seeds))
    network = policy.network
    optimiser = torch.optim.Adam(network.parameters(), config.lr, weight_decay=config.weight_decay)
    sampler = torch.Generator().manual_seed(config.seed)
    policy_path, folder = _paths(config)
    checkpoint = folder / "checkpoint.pt"
    setting = _setting(config, data)
    if config.restart:
        for stale in (checkpoint, folder / "log.csv"):
            stale.unlink(missing_ok=True)
    step = 0
    if checkpoint.is_file():
        step, trained = _restore(checkpoint, config, setting, policy, optimiser, sampler)
        start -= trained  # the log's seconds run on across resumes
    log = CsvLog(folder / "log.csv", COLUMNS, resume_step=step)
    resumed_from = step
    normalised = policy.observations.apply(data.low_dim)
    low_dim = torch.from_numpy(np.clip(normalised, -INPUT_CLIP, INPUT_CLIP))
    actions = torch.from_numpy(policy.actions.apply(data.actions))
    images = torch.from_numpy(data.images) if data.images is not None else None
    evaluations: list[dict[str, float]] = []
    loss_value = float("nan")
    network.train()
    while step < config.steps:
        for group in optimiser.param_groups:
            group["lr"] = _rate(config, step)
        batch = torch.randint(0, data.size, (config.batch_size,), generator=sampler)
        loss = network.nll(
            low_dim[batch], actions[batch], None if images is None else images[batch]
        )
        optimiser.zero_grad()
        loss.backward()  # type: ignore[no-untyped-call]
        optimiser.step()
        step += 1
        loss_value = loss.item()
        if not math.isfinite(loss_value):
            last_saved = (step - 1) // config.checkpoint_every * config.checkpoint_every
            raise SkillError(
                f"BC of {config.action}: the loss is {loss_value} at step {step}; stopped with "
                f"nothing saved from this run after step {last_saved} (try a lower --lr)"
            )
        row: dict[str, float] = {"step": step, "loss": loss_value}
        last = step == config.steps
        checkpoint_now = step % config.checkpoint_every == 0 or last
        evaluate_now = config.eval_episodes > 0 and (
            last or (config.eval_every > 0 and step % config.eval_every == 0)
        )
        if checkpoint_now:
            _checkpoint(
                checkpoint,
                config,
                setting,
                policy,
                optimiser,
                sampler,
                step,
                time.perf_counter() - start,
            )
        if checkpoint_now or evaluate_now:  # the evaluation loads the policy from its file
            policy.save(policy_path)
        if evaluate_now:
            row.update(_evaluate(config))
            evaluations.append(dict(row))
        row["seconds"] = round(time.perf_counter() - start, 2)
        if step % 50 == 0 or last or evaluate_now:
            log.write(row)
        if progress is not None:
            progress(step, row)
    network.eval()
    plot_curves(log, folder / "curves.png", f"BC {config.task} {config.action}", COLUMNS[1:-1])
    return BCResult(
        policy,
        step,
        resumed_from,
        loss_value,
        data.demos,
        data.size,
        evaluations,
        time.perf_counter() - start,
    )


def _rate(config: BCConfig, step: int) -> float:
    """The learning rate of the step after `step` (a function of the step alone, so a resumed
    run goes on along the same schedule)."""
    if config.lr_schedule == "cosine":
        return config.lr * 0.5 * (1.0 + math.cos(math.pi * step / config.steps))
    return config.lr


def _evaluate(config: BCConfig) -> dict[str, float]:
    from learning.eval import EvalConfig, evaluate

    result = evaluate(
        EvalConfig(
            task=config.task,
            skills=str(config.out),
            episodes=config.eval_episodes,
            workers=config.eval_workers,
            seed=config.eval_seed,
            fill_scripted=True,
        )
    )
    section = result.sections.get(config.action)
    return {
        "eval_success": section.success_rate if section else 0.0,
        "eval_steps": (section.mean_steps or float("nan")) if section else float("nan"),
    }


def _setting(config: BCConfig, data: Any) -> dict[str, Any]:
    """What a resumed run must share with the run it resumes: the data (its actions' digest),
    the network and the optimisation. The steps may grow between resumes."""
    digest = hashlib.sha256(np.ascontiguousarray(data.actions).tobytes())
    digest.update(repr(data.seeds).encode())
    return {
        "data": digest.hexdigest()[:16],
        "max_demos": config.max_demos,
        "history": config.history,
        "relative": config.relative,
        "lr": config.lr,
        "lr_schedule": config.lr_schedule,
        "batch_size": config.batch_size,
        "weight_decay": config.weight_decay,
        "seed": config.seed,
        **{f"network.{k}": v for k, v in config.network.to_dict().items()},
    }


def _checkpoint(
    path: Path,
    config: BCConfig,
    setting: dict[str, Any],
    policy: TrainedPolicy,
    optimiser: torch.optim.Optimizer,
    sampler: torch.Generator,
    step: int,
    seconds: float,
) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.name + ".partial")
    torch.save(
        {
            "step": step,
            "task": config.task,
            "action": config.action,
            "setting": setting,
            "policy": policy.state(),
            "optimiser": optimiser.state_dict(),
            "sampler": sampler.get_state(),
            "torch_rng": torch.get_rng_state(),
            "seconds": seconds,
        },
        partial,
    )
    os.replace(partial, path)  # a kill mid-write leaves the previous checkpoint


def _restore(
    path: Path,
    config: BCConfig,
    setting: dict[str, Any],
    policy: TrainedPolicy,
    optimiser: torch.optim.Optimizer,
    sampler: torch.Generator,
) -> tuple[int, float]:
    """Take on the checkpoint's state: the step it ended and the seconds trained to it."""
    try:
        state: dict[str, Any] = torch.load(path, weights_only=True)
    except Exception as error:
        first = (str(error).strip().splitlines() or [""])[0][:200]
        raise SkillError(
            f"{path}: not a checkpoint torch can read ({first}); use another --out, or --restart"
        ) from None
    if not isinstance(state, dict) or "step" not in state:
        raise SkillError(f"{path}: not a BC checkpoint; use another --out, or --restart")
    if (state.get("task"), state.get("action")) != (config.task, config.action):
        raise SkillError(
            f"{path}: a checkpoint of {state.get('task')} {state.get('action')}, not of "
            f"{config.task} {config.action}; use another --out"
        )
    # A key the checkpoint does not hold (written before it was recorded) stays unchecked.
    shown = mismatches(state.get("setting", {}), setting)
    if shown:
        raise SkillError(
            f"{path}: a checkpoint of another run ({shown}); use another --out, or --restart"
        )
    saved = state["policy"]
    # The normalisation is the checkpoint's: the data may have grown since.
    policy.observations = Normalizer.from_dict(saved["observations"])
    policy.actions = Normalizer.from_dict(saved["actions"])
    policy.network.load_state_dict(saved["weights"])
    optimiser.load_state_dict(state["optimiser"])
    sampler.set_state(state["sampler"])
    torch.set_rng_state(state["torch_rng"])
    return int(state["step"]), float(state.get("seconds", 0.0))


def result_summary(result: BCResult) -> dict[str, Any]:
    return {
        "task": result.policy.task,
        "action": result.policy.action,
        "steps": result.steps,
        "resumed_from": result.resumed_from,
        "final_loss": round(result.final_loss, 4),
        "demos": result.demos,
        "samples": result.samples,
        "evaluations": result.evaluations,
        "selection": list(result.selection),
        "seconds": round(result.seconds, 1),
    }
