"""The options of one scheduler run (workers, what they plan, how faults are handled)."""

from __future__ import annotations

from dataclasses import dataclass, field

from learning.scheduler.backend import BACKENDS
from learning.scheduler.strategy import STRATEGIES
from skills.experts import ExpertConfig
from tamp.errors import require
from tamp.execution import RunConfig


@dataclass(frozen=True)
class SchedulerConfig:
    task: str = "square"
    action: str = ""
    """The learned action the learner controls; empty: the task's first learned action."""
    workers: int = 2
    """TAMP workers planning side by side."""
    backend: str = "local"
    """``local`` processes or ``ray`` (pip install '.[ray]'), when no backend object is given."""
    strategy: str = "permissive"
    """``permissive`` (accept every section) or ``sequential`` (accept a section once every
    earlier one succeeds at `threshold`), when no strategy object is given."""
    threshold: float = 0.8
    """`sequential`: the success rate each earlier section must reach."""
    window: int = 20
    """`sequential`: a section's success rate is over its last `window` episodes."""
    fill: str = "scripted"
    """What runs the other learned actions' sections: ``scripted`` experts or a folder of
    trained policies (``tamp train bc``), the scripted expert standing in for a missing one."""
    variant: str = "default"
    first_episode: int = 0
    """Worker w's episode k runs seed `learning.seeds.rl_worker_seed(w, first_episode + k)`:
    RL training seeds, each worker in its own range, none an evaluation's or a validation's."""
    step_limit: int = 0
    """Control steps per section; 0: the task's (100, or 200 for Tool Hang broad)."""
    repeats: int = 1
    """Times each handoff section of the trained action is played from the same start: the
    world is put back to the state TAMP delivered (velocities and contacts too) before each
    play after the first, so one plan pays for `repeats` sections. The episode goes on from
    the last play."""
    planning_delay: float = 0.0
    """Seconds each plan is held back: a deliberately slow planner, to measure how the workers
    hide planning time (it sleeps, so it costs no CPU)."""
    run: RunConfig = field(default_factory=lambda: RunConfig(retry_learned=False))
    """Each worker episode's limits; a failed section ends its episode."""
    experts: ExpertConfig = field(default_factory=ExpertConfig)
    step_timeout: float = 60.0
    """Seconds a worker may take to answer one step before it is declared hung and replaced."""
    section_timeout: float = 900.0
    """Seconds a worker may plan without reaching a section before it is declared hung."""
    max_restarts: int = 20
    """Replacement workers started before the scheduler gives up (`SchedulerError`)."""

    def __post_init__(self) -> None:
        require(self.backend in BACKENDS, self, "backend", f"one of {', '.join(BACKENDS)}")
        require(self.strategy in STRATEGIES, self, "strategy", f"one of {', '.join(STRATEGIES)}")
        for option in ("workers", "repeats", "window"):
            require(getattr(self, option) >= 1, self, option, "at least 1")
        require(0.0 <= self.threshold <= 1.0, self, "threshold", "a success rate in [0, 1]")
        for option in ("step_limit", "planning_delay", "max_restarts", "first_episode"):
            require(getattr(self, option) >= 0, self, option, "not negative")
        for option in ("step_timeout", "section_timeout"):
            require(getattr(self, option) > 0, self, option, "positive")
