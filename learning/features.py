"""What a policy's network sees: each observation standardised by the demonstrations'
statistics, followed by its changes over the last steps."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class Normalizer:
    """x -> (x - mean) / std per feature; features that never vary keep std 1."""

    mean: NDArray[np.float32]
    std: NDArray[np.float32]

    @classmethod
    def fit(cls, x: NDArray[Any]) -> Normalizer:
        std = x.std(axis=0)
        return cls(
            x.mean(axis=0).astype(np.float32), np.where(std < 1e-6, 1.0, std).astype(np.float32)
        )

    def apply(self, x: NDArray[Any]) -> NDArray[np.float32]:
        return ((x - self.mean) / self.std).astype(np.float32)

    def invert(self, y: NDArray[Any]) -> NDArray[np.float32]:
        return (y * self.std + self.mean).astype(np.float32)

    def to_dict(self) -> dict[str, list[float]]:
        return {"mean": self.mean.tolist(), "std": self.std.tolist()}

    @classmethod
    def from_dict(cls, values: Mapping[str, Sequence[float]]) -> Normalizer:
        return cls(
            np.asarray(values["mean"], dtype=np.float32),
            np.asarray(values["std"], dtype=np.float32),
        )


def stack_history(frames: NDArray[np.float32], history: int) -> NDArray[np.float32]:
    """(T, D) observations of one section -> (T, D * (1 + history)): each followed by the
    changes over its last `history` steps, newest first (zero before the section starts).

    The changes let a policy see what one observation cannot: that the object has stopped
    moving (a scripted expert lets go after a few steps stuck).
    """
    if history == 0:
        return frames
    padded = np.concatenate([np.repeat(frames[:1], history, axis=0), frames])
    T = len(frames)
    deltas = [
        padded[history - k + 1 : history - k + 1 + T] - padded[history - k : history - k + T]
        for k in range(1, history + 1)
    ]
    return np.concatenate([frames, *deltas], axis=1).astype(np.float32)
