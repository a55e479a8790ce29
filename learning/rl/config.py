"""The options of one RL finetuning run (`learning.rl.train_rl`), each with its reason."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from learning.rl.agent import AgentConfig
from learning.scheduler import BACKENDS, STRATEGIES
from learning.seeds import VALIDATION, require_seeds
from tamp.errors import require


@dataclass(frozen=True)
class RLConfig:
    task: str = "square"
    """A built-in task's name or a task folder's path (`tamp.tasks.load_task`)."""
    action: str = ""
    """The learned action; empty: the task's first."""
    variant: str = "default"
    """The task's placement ranges (its world's variants): the section starts, the
    validations and the evaluations are all drawn from it."""
    bc: Path | None = None
    """The folder of BC policies (``<action>.pt``) to start from and stay near; None with
    ``agent.mode = "scratch"``."""
    out: Path = Path("policies/rl")
    """The folder of the finetuned policies: ``<action>.pt`` and the run's ``<action>/``."""
    agent: AgentConfig = field(default_factory=AgentConfig)
    frames: int = 20_000
    """Environment steps (learner-side frames) in all, those before a resume included."""
    seed_frames: int = 4000
    """Frames collected before the first update (the paper's 4000). From scratch they are
    uniformly random actions; warm started, the BC-anchored actor's."""
    update_every: int = 2
    """Frames per update (DrQ-v2's update_every_steps)."""
    workers: int = 2
    """TAMP workers feeding the learner (`learning.scheduler`)."""
    demos: tuple[Path, ...] = ()
    """Demonstration files whose successful sections of the action make `demo_fraction` of
    every batch (RLPD-style; the paper's SPIRE has none): the critics see successes from the
    first update. Empty: the learner's play only."""
    max_demos: int | None = None
    """The first this many sections of `demos` (those the BC policy was trained on)."""
    demo_fraction: float = 0.5
    """Of each batch, with `demos`: the share drawn from the demonstrations."""
    repeats: int = 1
    """Plays of each section start TAMP delivers (`SchedulerConfig.repeats`): with short
    sections planning dominates, and each repeat is a section at the price of its steps."""
    counted: bool = False
    """The TAMP workers count their planning budgets in work (`RunConfig.counted`): with one
    worker, a run then delivers the same section starts however loaded the machine is."""
    backend: str = "local"
    """Where the TAMP workers run: ``local`` processes or ``ray``."""
    strategy: str = "permissive"
    """Which sections the learner accepts (`SchedulerConfig.strategy`)."""
    fill: str = ""
    """What runs the task's other learned actions: empty for the BC folder's policies (with
    scripted experts for any missing), ``scripted``, or another folder."""
    step_limit: int = 0
    """Steps per section; 0: the task's."""
    replay_capacity: int = 1_000_000
    history: int = 4
    """From scratch: the observation changes the actor sees (warm started: the BC policy's)."""
    checkpoint_every: int = 2000
    """Frames between checkpoints (each written at the end of a section)."""
    eval_every: int = 0
    """Frames between whole-task evaluations of the policy (0: only at the end, if
    `eval_episodes`)."""
    eval_episodes: int = 0
    """Whole-task episodes per evaluation (0: none)."""
    eval_seed: int = VALIDATION.first
    """The first seed of the evaluations while training: validation seeds, since a curve
    looked at while training is a choice made on it (`learning.seeds`)."""
    select_every: int = 0
    """Frames between validations of the deployable policy on `select_episodes` whole-task
    rollouts, the starting policy's (BC's, warm started) among them. The one whose section
    succeeds most often is deployed, on a tie the one whose successes take fewer steps, not
    the last: the last is whatever the last update left (one Coffee close run's training
    success ended at 90 % and its deployed policy scored 72 %). Validating leaves the
    training bit-identical. 0: the last is deployed."""
    select_episodes: int = 20
    """Whole-task rollouts per validation."""
    select_seed: int = VALIDATION.first
    """The validation rollouts' first seed: apart from evaluation's (1000..), so that the
    rollouts that choose the policy are not the ones that then measure it."""
    window: int = 20
    """Sections the logged success rate is taken over."""
    seed: int = 0
    """The training seed: the agent's initialisation, exploration and batches."""
    threads: int = 1
    """Torch threads of the learner (the workers have the other cores)."""
    restart: bool = False
    """Start over in `out`, discarding a checkpoint there; without it, a run whose checkpoint
    was made under other settings is refused, naming them."""

    def __post_init__(self) -> None:
        require(
            self.agent.mode == "scratch" or self.bc is not None,
            self,
            "bc",
            f"a BC policy folder, which mode {self.agent.mode!r} starts from",
        )
        positive = ("frames", "update_every", "checkpoint_every", "window", "workers", "repeats")
        for option in positive:
            require(getattr(self, option) >= 1, self, option, "at least 1")
        require(self.backend in BACKENDS, self, "backend", f"one of {', '.join(BACKENDS)}")
        require(self.strategy in STRATEGIES, self, "strategy", f"one of {', '.join(STRATEGIES)}")
        require(0.0 <= self.demo_fraction < 1.0, self, "demo_fraction", "in [0, 1)")
        nonnegative = ("step_limit", "seed_frames", "eval_every", "eval_episodes", "history")
        for option in (*nonnegative, "select_every"):
            require(getattr(self, option) >= 0, self, option, "not negative")
        require(
            not self.select_every or self.select_episodes >= 1,
            self,
            "select_episodes",
            "at least 1 when select_every is set",
        )
        require_seeds(self, "select_seed", self.select_episodes, VALIDATION)
        require_seeds(self, "eval_seed", self.eval_episodes, VALIDATION)
