"""Planner backends: each turns a `MotionProblem` and two configurations into a raw path.

A backend sees only the problem's functions (sampling the space, the metric, validity), so
OMPL's planners and the plain RRT-Connect here are interchangeable behind `Backend`.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

import numpy as np

from tamp.motion._budget import Budget
from tamp.motion._space import Array, MotionProblem


class Backend(Protocol):
    def __call__(
        self,
        problem: MotionProblem,
        start: Array,
        goal: Array,
        *,
        budget: Budget,
        max_step: float | None,
        resolution: float,
        rng: np.random.Generator,
    ) -> list[Array] | None:
        """A path from `start` to `goal` whose segments are free at `resolution`, or None
        when none was found before `budget` was spent."""
        ...


def backend(planner: str) -> Backend:
    if planner == "plain-rrt-connect":
        from tamp.motion._rrt_connect import rrt_connect

        return rrt_connect
    from tamp.motion._ompl import ompl_backend

    return ompl_backend(planner)


Factory = Callable[[str], Backend]
