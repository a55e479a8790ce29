"""The multi-worker TAMP scheduler (the paper's multi-worker scheduling framework): TAMP workers
plan in parallel processes, local or on Ray, and queue up at handoff sections; the scheduler lets
its sampling strategy pick which sections the learner plays, through one Gymnasium environment.
"""

from learning.scheduler.backend import BACKENDS, Backend, LocalBackend, RayBackend, make_backend
from learning.scheduler.config import SchedulerConfig
from learning.scheduler.rollout import Episode, EpisodeStore, RolloutStats, run_frames
from learning.scheduler.scheduler import SchedulerStats, TampScheduler
from learning.scheduler.strategy import (
    STRATEGIES,
    Permissive,
    SamplingStrategy,
    Sequential,
    make_strategy,
)

__all__ = [
    "BACKENDS",
    "STRATEGIES",
    "Backend",
    "Episode",
    "EpisodeStore",
    "LocalBackend",
    "Permissive",
    "RayBackend",
    "RolloutStats",
    "SamplingStrategy",
    "SchedulerConfig",
    "SchedulerStats",
    "Sequential",
    "TampScheduler",
    "make_backend",
    "make_strategy",
    "run_frames",
]
