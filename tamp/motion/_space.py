"""A joint space with a metric in metres, and the motion problem planners see.

The weights make joint-space distances physical: `weights[i]` bounds, in metres per radian, how
far any point of the robot (and what it holds) moves when joint i turns. Their weighted L1 norm
of a joint step (`sweep`) therefore bounds every point's displacement, which is what makes a
checking resolution mean something: checking a segment every `resolution` metres of sweep, no
point of the robot jumps further than that between two checks, so no obstacle thicker than it
can be tunnelled through.
"""

from __future__ import annotations

import collections
import functools
import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

Conf = tuple[float, ...]
Array = NDArray[np.float64]
Point = Sequence[float] | NDArray[np.floating]
"""A configuration as callers give it: a tuple or an array."""


@dataclass(frozen=True)
class JointSpace:
    lower: Conf
    upper: Conf
    weights: Conf
    """Metres per radian: a bound on any robot point's motion per unit of each joint."""

    def __post_init__(self) -> None:
        if not len(self.lower) == len(self.upper) == len(self.weights):
            raise ValueError("joint space bounds and weights differ in length")
        if any(lo > hi for lo, hi in zip(self.lower, self.upper, strict=True)):
            raise ValueError(f"joint space lower bounds {self.lower} exceed the upper ones")
        if any(w <= 0 for w in self.weights):
            raise ValueError(f"joint space weights must be positive: {self.weights}")

    @property
    def dimension(self) -> int:
        return len(self.lower)

    def sample(self, rng: np.random.Generator) -> Array:
        return rng.uniform(self.lower, self.upper)

    def within(self, q: Point) -> bool:
        return all(
            lo - 1e-9 <= v <= hi + 1e-9 for lo, v, hi in zip(self.lower, q, self.upper, strict=True)
        )

    def distance(self, a: Point, b: Point) -> float:
        """Weighted Euclidean distance: the planners' nearest-neighbour metric."""
        d = (np.asarray(a) - np.asarray(b)) * self.weights
        return float(math.sqrt(float(d @ d)))

    def sweep(self, a: Point, b: Point) -> float:
        """Weighted L1 distance: a bound on how far any robot point moves from `a` to `b`."""
        return float(np.abs((np.asarray(a) - np.asarray(b)) * self.weights).sum())

    def steps(self, a: Point, b: Point, resolution: float, *, within: float | None = None) -> Array:
        """Configurations from `a` to `b`, both included, consecutive ones at most `resolution`
        apart in sweep. With `within` (a coarser resolution) their count is a multiple of the
        count at `within`, so that the steps at `within` are among them, as the same floats:
        k / n and kd / nd round alike."""
        sweep = self.sweep(a, b)
        count = max(1, math.ceil(sweep / resolution))
        if within is not None:
            count = max(1, math.ceil(sweep / within)) * max(1, math.ceil(within / resolution))
        fractions = (np.arange(count + 1) / count)[:, None]
        start = np.asarray(a, dtype=float)
        points: Array = start + fractions * (np.asarray(b, dtype=float) - start)
        return points


@dataclass
class MotionProblem:
    """What a planner sees: the space and a validity function (True when a configuration is
    free). Each configuration is checked once (a re-validation at a finer resolution meets the
    coarser one's steps again), and every check is counted."""

    space: JointSpace
    validity: Callable[[Array], bool]
    self_free: Callable[[Array], bool] | None = None
    """Validity not counting the arm's collisions with itself, for leaving a start stuck in
    itself only (`MotionConfig.self_escape`); None: such a start is treated like any other."""
    screen: Callable[[Array], NDArray[np.bool_]] | None = None
    """A fast check of many configurations at once (rows; True when free) to plan on
    (`MotionConfig.screen`, `screened`); a path planned on it is verified with `validity`."""
    checks: int = field(default=0, init=False)
    _known: dict[bytes, bool] = field(default_factory=dict, init=False, repr=False)
    _counts: MotionProblem | None = field(default=None, init=False, repr=False)
    """The problem whose checks this one's count towards too (a screened view's parent)."""

    def _count(self, checks: int) -> None:
        self.checks += checks
        if self._counts is not None:
            self._counts._count(checks)

    def screened(self) -> MotionProblem | None:
        """The problem with `screen` as its validity, every segment checked in one call,
        uncached (a check costs less than a lookup), its checks counted here as well; None
        without a screen."""
        screen = self.screen
        if screen is None:
            return None
        view = _Screened(self.space, lambda q: bool(screen(np.atleast_2d(q))[0]), screen=screen)
        view._counts = self
        return view

    def valid(self, q: Array) -> bool:
        key = np.asarray(q, dtype=float).tobytes()
        known = self._known.get(key)
        if known is None:
            self._count(1)
            known = self._known[key] = bool(self.validity(q))
        return known

    def segment_valid(
        self, a: Point, b: Point, resolution: float, *, within: float | None = None
    ) -> bool:
        """Whether the straight segment is free, checked every `resolution` of sweep (`a`
        itself is the caller's), including the steps at `within` (`JointSpace.steps`). The
        checks go coarse to fine, the middle first: an obstacle across the segment is met
        after a few checks instead of after all those before it, and a free segment costs the
        same."""
        points = self.space.steps(a, b, resolution, within=within)
        return all(self.valid(points[i]) for i in _coarse_to_fine(len(points) - 1))

    def first_invalid_segment(
        self, path: Sequence[Point], resolution: float, *, within: float | None = None
    ) -> int | None:
        """The index of the first segment of `path` that is not free (checked from its first
        configuration on), or None when the whole path is; `within` as in `segment_valid`."""
        if not self.valid(np.asarray(path[0], dtype=float)):
            return 0
        for index in range(len(path) - 1):
            if not self.segment_valid(path[index], path[index + 1], resolution, within=within):
                return index
        return None


class _Screened(MotionProblem):
    """A problem checked by its screen alone (`MotionProblem.screened`)."""

    def valid(self, q: Array) -> bool:
        self._count(1)
        return self.validity(q)

    def segment_valid(
        self, a: Point, b: Point, resolution: float, *, within: float | None = None
    ) -> bool:
        assert self.screen is not None
        points = self.space.steps(a, b, resolution, within=within)[1:]
        self._count(len(points))
        return bool(np.all(self.screen(points)))


@functools.lru_cache(maxsize=1024)
def _coarse_to_fine(count: int) -> tuple[int, ...]:
    """1 .. count, each interval's middle before its halves' middles (breadth first)."""
    order = []
    intervals = collections.deque([(1, count)])
    while intervals:
        low, high = intervals.popleft()
        if low <= high:
            middle = (low + high) // 2
            order.append(middle)
            intervals.extend(((low, middle - 1), (middle + 1, high)))
    return tuple(order)


def path_sweep(space: JointSpace, path: Sequence[Point]) -> float:
    """The path's length in sweep (metres)."""
    return sum(space.sweep(a, b) for a, b in itertools.pairwise(path))
