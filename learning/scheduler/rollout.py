"""Playing sections through the scheduler with a policy, and handing the replay buffer whole
episodes only: an episode cut short by a failed worker never reaches it.

    stats = run_frames(env, policy, frames=10_000, store=buffer)   # buffer.add(episode)
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from skills.observation import Observation


@dataclass
class Episode:
    """One handoff section as the learner played it."""

    observations: list[Observation] = field(default_factory=list)
    """One more than the actions: the last is the one after the last step."""
    actions: list[NDArray[np.float32]] = field(default_factory=list)
    rewards: list[float] = field(default_factory=list)
    terminated: bool = False
    """Solved (the action's effects hold)."""
    truncated: bool = False
    info: dict[str, Any] = field(default_factory=dict)
    """The scheduler's info at the start (worker, section, seed, planning seconds)."""

    def __len__(self) -> int:
        return len(self.actions)


class EpisodeStore(Protocol):
    def add(self, episode: Episode) -> None: ...


@dataclass
class RolloutStats:
    frames: int = 0
    """Steps taken, those of discarded episodes included."""
    episodes: int = 0
    """Complete episodes handed to the store."""
    solved: int = 0
    discarded: int = 0
    seconds: float = 0.0
    """Wall time from the first reset to the last step."""
    section_seconds: list[float] = field(default_factory=list)
    """Each complete episode's wall time from its first step to its last (t H)."""
    wait_seconds: list[float] = field(default_factory=list)
    """Each reset's wall time: the learner waiting for a worker to reach a section."""

    @property
    def fps(self) -> float:
        return self.frames / self.seconds if self.seconds > 0 else 0.0


Policy = Callable[[Observation], NDArray[Any]]


def run_frames(
    env: Any,
    policy: Policy,
    frames: int,
    store: EpisodeStore | None = None,
    on_episode: Callable[[Episode], None] | None = None,
) -> RolloutStats:
    """Step `env` (a `TampScheduler`, or any Gymnasium env) with `policy` for at least `frames`
    steps, finishing the episode in progress; complete episodes go to `store`."""
    stats = RolloutStats()
    start = time.perf_counter()
    while stats.frames < frames:
        waiting = time.perf_counter()
        observation, info = env.reset()
        began = time.perf_counter()
        stats.wait_seconds.append(began - waiting)
        episode = Episode(observations=[observation], info=dict(info))
        while True:
            action = np.asarray(policy(observation), dtype=np.float32)
            observation, reward, terminated, truncated, step_info = env.step(action)
            stats.frames += 1
            if step_info.get("discarded"):
                stats.discarded += 1
                break
            episode.observations.append(observation)
            episode.actions.append(action)
            episode.rewards.append(float(reward))
            if terminated or truncated:
                episode.terminated, episode.truncated = bool(terminated), bool(truncated)
                stats.episodes += 1
                stats.solved += bool(terminated)
                stats.section_seconds.append(time.perf_counter() - began)
                if store is not None:
                    store.add(episode)
                if on_episode is not None:
                    on_episode(episode)
                break
    stats.seconds = time.perf_counter() - start
    return stats
