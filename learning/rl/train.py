"""RL finetuning of one learned action (SPIRE), fed by the multi-worker TAMP scheduler.

    <out>/<action>.pt              the deployable policy (`TrainedPolicy`: the actor's mean, or
                                   drawn as BC under `noise = "bc"`), rewritten at each
                                   checkpoint; with `select_every`, the best validated one
    <out>/<action>/last.pt         with `select_every`: the latest, rewritten at each checkpoint
    <out>/<action>/checkpoint.pt   agent, optimisers, replay buffer, random states, counters,
                                   seconds trained
    <out>/<action>/log.csv         one row per section played
    <out>/<action>/curves.png      success rate, steps, deviation from BC, actor loss, reward

A checkpoint is written at the end of a section, so it holds no half-played one; a resumed run
continues the agent, its buffer and its random streams exactly. The TAMP workers' own state is
not restored: after a resume they start new episodes (seeded by the frame count, so not the
ones already played). A checkpoint of another run (task, variant, action or agent options) is
refused rather than resumed.
"""

from __future__ import annotations

import math
import os
import time
from collections import deque
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch
from gymnasium import spaces

from learning.bc.data import observation_spec, select_sections
from learning.curves import CsvLog, plot_curves
from learning.policy import TrainedPolicy
from learning.rl.agent import Agent
from learning.rl.config import RLConfig
from learning.rl.demos import demo_episodes, mixed_batch
from learning.rl.replay import Batch, ReplayBuffer, StoredEpisode
from learning.scheduler import SchedulerConfig, TampScheduler
from learning.seeds import VALIDATION, SeedRange, SeedRanges, spans
from skills.observation import Observation
from tamp.errors import SkillError, TampError, mismatches
from tamp.tasks import load_task

COLUMNS = (
    "frame",
    "episode",
    "success_rate",
    "reward",
    "steps",
    "deviation",
    "kl",
    "actor_loss",
    "critic_loss",
    "q",
    "std",
    "eval_success",
    "validation_success",
    "seconds",
)


@dataclass(frozen=True)
class RLResult:
    policy: TrainedPolicy
    frames: int
    resumed_from: int
    episodes: int
    """Sections played (with those before a resume)."""
    success_rate: float
    """Over the last `window` sections."""
    evaluations: list[dict[str, float]]
    seconds: float
    """Wall time trained, with that before a resume (to its checkpoint)."""
    scheduler: dict[str, Any]
    """The scheduler's counts: accepted, rejected, crashed, replaced, discarded."""
    validations: list[dict[str, Any]] = field(default_factory=list)
    """With `RLConfig.select_every`: frame, success and steps (None without a success) of each
    validation."""
    selected: int | None = None
    """With `RLConfig.select_every`: the frame whose policy `policy` is."""


@dataclass
class Selection:
    """The best validated policy so far (`RLConfig.select_every`)."""

    frame: int
    success: float
    steps: float
    """Mean steps of the successful sections (inf without one)."""
    policy: dict[str, Any]
    """`TrainedPolicy.state()`."""

    def beaten_by(self, success: float, steps: float) -> bool:
        return (success, -steps) >= (self.success, -self.steps)


@dataclass
class TrainingState:
    """Everything a checkpoint holds: a run restored from it makes the same next update."""

    agent: Agent
    buffer: ReplayBuffer
    rng: np.random.Generator
    """Exploration noise and batch sampling."""
    generator: torch.Generator
    """The noise inside the losses."""
    frame: int = 0
    episodes: int = 0
    successes: deque[bool] = field(default_factory=deque)
    demos: ReplayBuffer | None = None
    """The demonstrations' sections (`RLConfig.demos`): read again from their files on a
    resume, not saved."""
    validations: list[dict[str, Any]] = field(default_factory=list)
    best: Selection | None = None
    setting: dict[str, Any] = field(default_factory=dict)
    """What the run is of (`_setting`): a checkpoint of another is not resumed."""
    played: set[int] = field(default_factory=set)
    """The seeds of the episodes whose sections were played (RL training seeds)."""
    started: float = field(default_factory=time.perf_counter)
    """`time.perf_counter()` when training began, moved back on a resume by the seconds the
    checkpoint had trained: the log's seconds run on across resumes."""

    @property
    def seconds(self) -> float:
        """Wall time trained, with that before a resume (up to its checkpoint)."""
        return time.perf_counter() - self.started

    @classmethod
    def fresh(cls, agent: Agent, config: RLConfig) -> TrainingState:
        return cls(
            agent,
            ReplayBuffer(config.replay_capacity),
            np.random.default_rng(config.seed),
            torch.Generator().manual_seed(config.seed),
            successes=deque(maxlen=config.window),
        )

    def save(self, path: Path) -> None:
        """Write the state to `path` atomically."""
        path.parent.mkdir(parents=True, exist_ok=True)
        partial = path.with_name(path.name + ".partial")
        torch.save(
            {
                "agent": self.agent.state_dict(),
                "replay": self.buffer.state(),
                "rng": self.rng.bit_generator.state,
                "generator": self.generator.get_state(),
                "frame": self.frame,
                "episodes": self.episodes,
                "successes": list(self.successes),
                "validations": self.validations,
                "best": None if self.best is None else vars(self.best),
                "seconds": self.seconds,
                "setting": self.setting,
                "played": [r.to_json() for r in spans(self.played)],
            },
            partial,
        )
        os.replace(partial, path)

    def restore(self, saved: dict[str, Any]) -> None:
        """Take on the state `save` wrote (read with ``torch.load(weights_only=False)``: the
        file is this run's own, and holds numpy arrays)."""
        self.agent.load_state_dict(saved["agent"])
        self.buffer = ReplayBuffer.from_state(saved["replay"])
        self.rng.bit_generator.state = saved["rng"]
        self.generator.set_state(saved["generator"])
        self.frame, self.episodes = int(saved["frame"]), int(saved["episodes"])
        self.successes.clear()
        self.successes.extend(bool(s) for s in saved["successes"])
        self.validations = list(saved.get("validations", []))
        self.best = Selection(**saved["best"]) if saved.get("best") else None
        self.started -= float(saved.get("seconds", 0.0))
        self.played = {s for r in saved.get("played", ()) for s in SeedRange.from_json(r)}

    def deployable(self, config: RLConfig) -> TrainedPolicy:
        """The agent's deployable policy, recording the seeds it has seen: its BC policy's,
        the episodes played, and the validations (`RLConfig.select_every`)."""
        policy = self.agent.deployable()
        selected: tuple[SeedRange, ...] = ()
        if config.select_every:
            selected = (VALIDATION.episodes(config.select_seed, config.select_episodes),)
        seen = SeedRanges(trained=spans(self.played), selected=selected)
        policy.seeds = policy.seeds.merged(seen)
        return policy


def train_rl(
    config: RLConfig, progress: Callable[[int, dict[str, float]], None] | None = None
) -> RLResult:
    """Train (or resume training) the RL policy of `config.action`; `progress` sees each
    section's row of the log."""
    threads = torch.get_num_threads()
    torch.set_num_threads(config.threads)
    try:
        return _train(config, progress)
    finally:
        torch.set_num_threads(threads)


def _reference(config: RLConfig, action: str) -> TrainedPolicy | None:
    if config.bc is None:
        return None
    path = config.bc / f"{action}.pt"
    if not path.is_file():
        raise SkillError(f"{config.bc}: no BC policy for '{action}' (expected {path.name})")
    return TrainedPolicy.load(path, action=action, task=load_task(config.task).name)


def _setting(config: RLConfig, action: str) -> dict[str, Any]:
    """What a checkpoint must match to be resumed: the task, its variant, the action and the
    agent's options. The frames may grow, and the workers change, between resumes."""
    return {
        "task": load_task(config.task).name,
        "variant": config.variant,
        "action": action,
        **{f"agent.{k}": v for k, v in asdict(config.agent).items()},
    }


def _load_checkpoint(path: Path) -> dict[str, Any]:
    try:
        saved = torch.load(path, weights_only=False)  # the replay buffers are numpy arrays
    except Exception as error:
        first = (str(error).strip().splitlines() or [""])[0][:200]
        raise SkillError(
            f"{path}: not a checkpoint torch can read ({first}); use another --out, or --restart"
        ) from None
    if not isinstance(saved, dict) or "frame" not in saved:
        raise SkillError(f"{path}: not an RL checkpoint; use another --out, or --restart")
    return saved


def _train(config: RLConfig, progress: Callable[[int, dict[str, float]], None] | None) -> RLResult:
    start = time.perf_counter()  # the scheduler's start-up counts as training time
    try:
        definition = load_task(config.task)
        definition.world_variant(config.variant)
    except TampError as error:
        raise SkillError(str(error)) from None
    action = config.action or definition.learned[0]
    if action not in definition.learned:
        raise SkillError(
            f"{config.task} has no learned action {action!r} "
            f"(learned: {', '.join(definition.learned)})"
        )
    reference = _reference(config, action)
    folder = config.out / action
    checkpoint = folder / "checkpoint.pt"
    if config.restart:
        checkpoint.unlink(missing_ok=True)
    saved = _load_checkpoint(checkpoint) if checkpoint.is_file() else None
    setting = _setting(config, action)
    # A key the checkpoint does not hold (written before it was recorded) stays unchecked.
    shown = mismatches(saved.get("setting", {}), setting) if saved is not None else ""
    if shown:
        raise SkillError(
            f"{checkpoint}: a checkpoint of another run ({shown}); use another --out, or --restart"
        )
    frame = int(saved["frame"]) if saved else 0
    demos = (
        select_sections(config.demos, action, max_demos=config.max_demos) if config.demos else []
    )
    fill = config.fill or (str(config.bc) if config.bc is not None else "scripted")
    scheduler = SchedulerConfig(
        task=config.task,
        action=action,
        variant=config.variant,
        workers=config.workers,
        backend=config.backend,
        strategy=config.strategy,
        fill=fill,
        first_episode=frame,
        step_limit=config.step_limit,
        repeats=config.repeats,
    )
    if config.counted:
        scheduler = replace(scheduler, run=scheduler.run.counted())
    with TampScheduler(scheduler) as env:
        state = TrainingState.fresh(_agent(config, reference, action, env), config)
        state.started, state.setting = start, setting
        if demos:
            state.demos = ReplayBuffer()
            for demo in demo_episodes(demos, state.agent.policy):
                state.demos.add(demo)
        if saved is not None:
            state.restore(saved)
        buffer, successes = state.buffer, state.successes
        resumed_from = frame
        log = CsvLog(folder / "log.csv", COLUMNS, resume_step=frame if saved else None)
        deployed = config.out / f"{action}.pt"
        latest = folder / "last.pt" if config.select_every else deployed
        next_checkpoint = frame + config.checkpoint_every
        next_eval = frame + config.eval_every if config.eval_every else config.frames
        next_validation = frame + config.select_every
        evaluations: list[dict[str, float]] = []
        metrics: dict[str, float] = {}
        if config.select_every and saved is None:  # the starting policy is a candidate
            success = _validate(config, action, fill, state, deployed)
            log.write({"frame": 0, "episode": 0, "validation_success": success})
            state.save(checkpoint)
        while frame < config.frames:
            episode, frame, metrics = _play_section(env, state, config, frame, metrics)
            if episode is None:
                continue  # a failed worker's section: nothing of it is kept
            buffer.add(episode)
            state.episodes += 1
            successes.append(episode.terminated)
            state.frame = frame
            row: dict[str, float] = {
                "frame": frame,
                "episode": state.episodes,
                "success_rate": sum(successes) / len(successes),
                "reward": float(episode.rewards.sum()),
                "steps": len(episode.actions),
                **{k: v for k, v in metrics.items() if k in COLUMNS},
            }
            last = frame >= config.frames
            validate = config.select_every > 0 and (frame >= next_validation or last)
            if validate:
                next_validation = frame + config.select_every
                row["validation_success"] = _validate(config, action, fill, state, deployed)
            if frame >= next_checkpoint or last or validate:  # the best is saved with it
                next_checkpoint = frame + config.checkpoint_every
                state.deployable(config).save(latest)
                state.save(checkpoint)
            if config.eval_episodes and (frame >= next_eval or last):
                next_eval = frame + config.eval_every if config.eval_every else config.frames
                row["eval_success"] = _evaluate(config, action, fill, state.deployable(config))[0]
                evaluations.append(dict(row))
            row["seconds"] = round(state.seconds, 2)
            log.write(row)
            if progress is not None:
                progress(frame, row)
        counts = {
            "accepted": sum(env.stats.accepted.values()),
            "rejected": sum(env.stats.rejected.values()),
            "crashed": env.stats.crashed,
            "hung": env.stats.hung,
            "replaced": env.stats.replaced,
            "discarded": env.stats.discarded,
        }
    plot_curves(
        log,
        folder / "curves.png",
        f"RL {config.agent.mode} {config.task}"
        + ("" if config.variant == "default" else f" ({config.variant})")
        + f" {action}",
        (
            "success_rate",
            "steps",
            "deviation",
            "actor_loss",
            "reward",
            "eval_success",
            "validation_success",
        ),
    )
    best = state.best
    return RLResult(
        state.deployable(config) if best is None else TrainedPolicy.from_state(best.policy),
        frame,
        resumed_from,
        state.episodes,
        sum(successes) / len(successes) if successes else 0.0,
        evaluations,
        state.seconds,
        counts,
        state.validations,
        None if best is None else best.frame,
    )


def _play_section(
    env: TampScheduler,
    state: TrainingState,
    config: RLConfig,
    frame: int,
    metrics: dict[str, float],
) -> tuple[StoredEpisode | None, int, dict[str, float]]:
    """One section, acting and updating as it goes: the episode (None if its worker failed),
    the frame count after it, and the last update's metrics."""
    agent, rng = state.agent, state.rng
    observation, info = env.reset()
    state.played.add(int(info["seed"]))
    recent = [observation]
    features = [_features(agent, recent)]
    actions: list[np.ndarray[Any, Any]] = []
    rewards: list[float] = []
    while True:
        if agent.config.mode == "scratch" and frame < config.seed_frames:
            a = rng.uniform(-1.0, 1.0, 7).astype(np.float32)
        else:
            a = agent.act(features[-1], frame, rng)
        observation, reward, terminated, truncated, info = env.step(a)
        frame += 1
        if info.get("discarded"):
            return None, frame, metrics
        recent = [*recent[-agent.policy.history :], observation]
        features.append(_features(agent, recent))
        actions.append(a)
        rewards.append(float(reward))
        if frame > config.seed_frames and frame % config.update_every == 0 and len(state.buffer):
            batch = _batch(state, config, rng)
            metrics = agent.update(batch, frame, state.generator)
        if terminated or truncated:
            episode = StoredEpisode(
                np.stack(features),
                np.stack(actions),
                np.asarray(rewards, dtype=np.float32),
                bool(terminated),
            )
            return episode, frame, metrics


def _batch(state: TrainingState, config: RLConfig, rng: np.random.Generator) -> Batch:
    agent = state.agent.config
    if state.demos is None:
        return state.buffer.sample(agent.batch_size, agent.nstep, agent.discount, rng)
    return mixed_batch(
        state.buffer,
        state.demos,
        agent.batch_size,
        config.demo_fraction,
        agent.nstep,
        agent.discount,
        rng,
    )


def _agent(
    config: RLConfig, reference: TrainedPolicy | None, action: str, env: TampScheduler
) -> Agent:
    if reference is not None:
        spec, history = reference.spec, reference.history
        size = len(reference.observations.mean)
    else:
        space = env.observation_space
        assert isinstance(space, spaces.Dict)
        definition = load_task(config.task)
        spec, history = observation_spec(definition, action, list(space.spaces)), config.history
        sample = {key: entry.sample() for key, entry in space.spaces.items()}
        size = len(spec.flatten(sample)) * (1 + history)
    name = load_task(config.task).name
    return Agent(config.agent, reference, spec, size, name, action, history, config.seed)


def _features(agent: Agent, recent: list[Observation]) -> np.ndarray[Any, Any]:
    return agent.policy.inputs(recent)[0][0].numpy()


def _evaluate(
    config: RLConfig,
    action: str,
    fill: str,
    policy: TrainedPolicy,
    episodes: int | None = None,
    seed: int | None = None,
) -> tuple[float, float]:
    """Success rate and mean steps of `policy`'s section over whole-task episodes (by default
    `eval_episodes` from `eval_seed`), the other actions run as in training (their BC
    policies, or scripted); the steps are inf without a success."""
    import shutil
    import tempfile

    from learning.eval import EvalConfig, evaluate

    with tempfile.TemporaryDirectory() as folder:
        if fill not in ("", "scripted"):
            for other in load_task(config.task).learned:
                if other != action and (Path(fill) / f"{other}.pt").is_file():
                    shutil.copy(Path(fill) / f"{other}.pt", folder)
        policy.save(Path(folder) / f"{action}.pt")
        result = evaluate(
            EvalConfig(
                task=config.task,
                variant=config.variant,
                skills=folder,
                episodes=config.eval_episodes if episodes is None else episodes,
                seed=config.eval_seed if seed is None else seed,
                fill_scripted=True,
            )
        )
    section = result.sections.get(action)
    if section is None or section.mean_steps is None:
        return 0.0, math.inf
    return section.success_rate, section.mean_steps


def _validate(
    config: RLConfig, action: str, fill: str, state: TrainingState, deployed: Path
) -> float:
    """Validate the agent's deployable policy (`RLConfig.select_every`) and deploy it to
    `deployed` if it is the best so far; its success rate."""
    policy = state.deployable(config)
    success, steps = _evaluate(
        config, action, fill, policy, config.select_episodes, config.select_seed
    )
    state.validations.append(
        {"frame": state.frame, "success": success, "steps": None if math.isinf(steps) else steps}
    )
    if state.best is None or state.best.beaten_by(success, steps):
        state.best = Selection(state.frame, success, steps, policy.state())
        policy.save(deployed)
    return success


def result_summary(result: RLResult) -> dict[str, Any]:
    return {
        "task": result.policy.task,
        "action": result.policy.action,
        "frames": result.frames,
        "resumed_from": result.resumed_from,
        "episodes": result.episodes,
        "success_rate": round(result.success_rate, 3),
        "evaluations": result.evaluations,
        "validations": result.validations,
        "selected": result.selected,
        "scheduler": result.scheduler,
        "seconds": round(result.seconds, 1),
    }
