"""RL finetuning of a learned action (SPIRE): a DrQ-v2-style actor-critic warm started from the
BC policy (its weights, or a residual on its mean) and kept near it by a KL penalty, on sparse
rewards from the action's PDDL effects, fed by the multi-worker TAMP scheduler."""

from learning.rl.agent import Agent, AgentConfig
from learning.rl.config import RLConfig
from learning.rl.replay import Batch, ReplayBuffer, StoredEpisode
from learning.rl.train import RLResult, TrainingState, train_rl

__all__ = [
    "Agent",
    "AgentConfig",
    "Batch",
    "RLConfig",
    "RLResult",
    "ReplayBuffer",
    "StoredEpisode",
    "TrainingState",
    "train_rl",
]
