"""The replay buffer: whole handoff sections, sampled as n-step transitions.

Episodes come in whole (`learning.scheduler.rollout` never hands over one a failed worker cut
short), as the policy's input features, so that sampling needs no observation processing.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class StoredEpisode:
    features: NDArray[np.float32]
    """(T + 1, D): the policy's input before each step and after the last."""
    actions: NDArray[np.float32]
    """(T, 7)."""
    rewards: NDArray[np.float32]
    """(T,): sparse, 1 on the step that solved the section."""
    terminated: bool
    """Solved: nothing is bootstrapped past its last step (a step-limit end is bootstrapped)."""

    def __post_init__(self) -> None:
        T = len(self.actions)
        if T < 1 or self.features.shape[0] != T + 1 or self.rewards.shape != (T,):
            raise ValueError(
                f"an episode of {T} actions needs {T + 1} feature rows and {T} rewards, "
                f"got {self.features.shape[0]} and {self.rewards.shape[0]}"
            )


@dataclass(frozen=True)
class Batch:
    features: NDArray[np.float32]
    actions: NDArray[np.float32]
    returns: NDArray[np.float32]
    """The n-step discounted reward sums."""
    discounts: NDArray[np.float32]
    """discount ** n for a bootstrapped return, 0 where the section was solved within n."""
    next_features: NDArray[np.float32]


class ReplayBuffer:
    def __init__(self, capacity: int = 1_000_000) -> None:
        """`capacity`: transitions kept; the oldest whole episodes go first."""
        if capacity < 1:
            raise ValueError(f"capacity {capacity}: at least 1")
        self.capacity = capacity
        self._episodes: deque[StoredEpisode] = deque()
        self._size = 0

    def __len__(self) -> int:
        """Transitions stored."""
        return self._size

    @property
    def episodes(self) -> int:
        return len(self._episodes)

    def add(self, episode: StoredEpisode) -> None:
        self._episodes.append(episode)
        self._size += len(episode.actions)
        while self._size > self.capacity and len(self._episodes) > 1:
            self._size -= len(self._episodes.popleft().actions)

    def sample(self, size: int, nstep: int, discount: float, rng: np.random.Generator) -> Batch:
        """`size` transitions drawn uniformly (with replacement) with their n-step returns."""
        if self._size == 0:
            raise ValueError("the replay buffer is empty")
        lengths = np.array([len(e.actions) for e in self._episodes])
        ends = np.cumsum(lengths)
        picks = rng.integers(0, self._size, size)
        which = np.searchsorted(ends, picks, side="right")
        features, actions, returns, discounts, following = [], [], [], [], []
        for index, pick in zip(which, picks, strict=True):
            episode = self._episodes[index]
            t = int(pick - (ends[index] - lengths[index]))
            k = min(nstep, len(episode.actions) - t)
            rewards = episode.rewards[t : t + k]
            returns.append(float(np.sum(rewards * discount ** np.arange(k))))
            solved = episode.terminated and t + k == len(episode.actions)
            discounts.append(0.0 if solved else discount**k)
            features.append(episode.features[t])
            actions.append(episode.actions[t])
            following.append(episode.features[t + k])
        return Batch(
            np.stack(features),
            np.stack(actions),
            np.asarray(returns, dtype=np.float32),
            np.asarray(discounts, dtype=np.float32),
            np.stack(following),
        )

    def state(self) -> dict[str, Any]:
        """The whole buffer as arrays (for a checkpoint)."""
        episodes = list(self._episodes)
        empty = not episodes
        return {
            "capacity": self.capacity,
            "lengths": np.array([len(e.actions) for e in episodes], dtype=np.int64),
            "terminated": np.array([e.terminated for e in episodes], dtype=bool),
            "features": np.zeros((0, 0), np.float32)
            if empty
            else np.concatenate([e.features for e in episodes]),
            "actions": np.zeros((0, 7), np.float32)
            if empty
            else np.concatenate([e.actions for e in episodes]),
            "rewards": np.zeros(0, np.float32)
            if empty
            else np.concatenate([e.rewards for e in episodes]),
        }

    @classmethod
    def from_state(cls, state: dict[str, Any]) -> ReplayBuffer:
        buffer = cls(int(state["capacity"]))
        row = step = 0
        for length, terminated in zip(state["lengths"], state["terminated"], strict=True):
            length = int(length)
            buffer.add(
                StoredEpisode(
                    state["features"][row : row + length + 1],
                    state["actions"][step : step + length],
                    state["rewards"][step : step + length],
                    bool(terminated),
                )
            )
            row, step = row + length + 1, step + length
        return buffer
