"""Sampling strategies: which handoff sections the scheduler lets through to the learner, a
curriculum over the sections of an episode (the paper's `permissive` and `sequential`).

A strategy is two methods; a new one needs nothing else:

    class OnlyFirst:
        def accepts(self, section: int) -> bool:
            return section == 0
        def record(self, section: int, success: bool) -> None:
            pass
"""

from __future__ import annotations

from collections import deque
from typing import Protocol


class SamplingStrategy(Protocol):
    def accepts(self, section: int) -> bool:
        """Whether the learner gets this section (else the worker starts a new episode)."""
        ...

    def record(self, section: int, success: bool) -> None:
        """A section the learner played to its end, and whether it solved it."""


class Permissive:
    """Every section goes through: later sections appear as the earlier ones get solved."""

    def accepts(self, section: int) -> bool:
        return True

    def record(self, section: int, success: bool) -> None:
        pass


class Sequential:
    """A section goes through only once every earlier section the learner has played succeeds
    at `threshold` or more over its last `window` episodes (and has had `window` of them), so
    the learner masters the sections in order. Sections the learner never plays (another
    action's) do not hold it back."""

    def __init__(self, threshold: float = 0.8, window: int = 20) -> None:
        if not 0.0 <= threshold <= 1.0 or window < 1:
            raise ValueError(f"threshold {threshold} in [0, 1] and window {window} >= 1")
        self.threshold, self.window = threshold, window
        self._results: dict[int, deque[bool]] = {}

    def accepts(self, section: int) -> bool:
        return all(self.mastered(earlier) for earlier in self._results if earlier < section)

    def mastered(self, section: int) -> bool:
        results = self._results.get(section, ())
        return len(results) >= self.window and sum(results) >= self.threshold * len(results)

    def success_rate(self, section: int) -> float | None:
        results = self._results.get(section)
        return sum(results) / len(results) if results else None

    def record(self, section: int, success: bool) -> None:
        self._results.setdefault(section, deque(maxlen=self.window)).append(success)


STRATEGIES = ("permissive", "sequential")


def make_strategy(name: str, threshold: float = 0.8, window: int = 20) -> SamplingStrategy:
    if name == "permissive":
        return Permissive()
    if name == "sequential":
        return Sequential(threshold, window)
    raise ValueError(f"strategy {name!r}: expected one of {', '.join(STRATEGIES)}")
