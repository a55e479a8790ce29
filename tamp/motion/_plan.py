"""`plan_motion`: a verified, shortcut joint path between two configurations.

The pipeline: check the query (bounds, start and goal free; a start in collision is first left
for a free configuration nearby, if there is one), try the straight segment, else run
the configured planner; shortcut the raw path; re-validate the whole path at the fine
resolution. A path that fails re-validation is never returned: the planner is run again at the
fine resolution with the budget that is left. The budget is `MotionConfig.timeout` seconds,
or `MotionConfig.max_checks` validity checks, which end a query at the same point on every run.
"""

from __future__ import annotations

import enum
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from tamp.motion._backends import backend
from tamp.motion._budget import Budget
from tamp.motion._config import MotionConfig
from tamp.motion._smoothing import shortcut
from tamp.motion._space import Array, Conf, MotionProblem, Point, path_sweep


class MotionStatus(enum.Enum):
    SOLVED = "solved"
    NO_MOTION = "no motion"
    """No verified path: the start or goal is invalid, or none was found within the budget
    (`MotionResult.reason` says which)."""


@dataclass(frozen=True)
class MotionResult:
    status: MotionStatus
    path: tuple[Conf, ...]
    """Waypoints from start to goal, straight segments between them (empty without a path)."""
    reason: str
    """Why there is no path ("" when solved)."""
    planner: str
    seconds: float
    checks: int
    """Validity checks spent, verification included."""
    raw_length: float
    """The planner's path length before shortcutting, metres of sweep (0 without a path)."""
    length: float
    """The returned path's length, metres of sweep."""
    direct: bool = False
    """Whether the straight segment did, without the planner."""
    escaped: bool = False
    """Whether the start was in collision and the path's first segment, unchecked, leaves it
    (`MotionConfig.start_escape`)."""

    @property
    def solved(self) -> bool:
        return self.status is MotionStatus.SOLVED


_MIN_SHORTCUT_CHECKS = 500
"""Checks shortcutting may spend after a planner that took fewer (a straight-line plan)."""


def plan_motion(
    problem: MotionProblem,
    start: Point,
    goal: Point,
    rng: np.random.Generator,
    config: MotionConfig | None = None,
) -> MotionResult:
    config = config or MotionConfig()
    begin = time.perf_counter()
    budget = Budget.of(problem, config.timeout, config.max_checks)
    checks_before = problem.checks
    q_start, q_goal = np.asarray(start, dtype=float), np.asarray(goal, dtype=float)

    def result(
        status: MotionStatus,
        path: Sequence[Array] = (),
        reason: str = "",
        raw: float = 0.0,
        direct: bool = False,
    ) -> MotionResult:
        if escape is not None and path:
            path = [np.asarray(start, dtype=float), *path]
        conf_path = tuple(tuple(float(v) for v in q) for q in path)
        return MotionResult(
            status,
            conf_path,
            reason,
            config.planner,
            time.perf_counter() - begin,
            problem.checks - checks_before,
            raw,
            path_sweep(problem.space, conf_path) if conf_path else 0.0,
            direct,
            escape is not None,
        )

    escape: Array | None = None
    for name, q in (("start", q_start), ("goal", q_goal)):
        if q.shape != (problem.space.dimension,):
            raise ValueError(
                f"{name} configuration has shape {q.shape}, not ({problem.space.dimension},)"
            )
        if not problem.space.within(q):
            return result(MotionStatus.NO_MOTION, reason=f"{name} outside the joint limits")
        if not problem.valid(q):
            if name == "start":
                escape = _escape(problem, q_start, rng, config)
            if escape is None:
                return result(MotionStatus.NO_MOTION, reason=f"{name} in collision")
    if escape is not None:
        q_start = escape  # planned from the free configuration; `result` puts the start back
    if config.try_direct and problem.segment_valid(q_start, q_goal, config.verify_resolution):
        path = [q_start, q_goal]
        return result(MotionStatus.SOLVED, path, raw=path_sweep(problem.space, path), direct=True)
    plan = backend(config.planner)
    # Planned on the screen first where there is one; on the exact check if that fails, or its
    # path does not verify.
    screened = problem.screened() if config.screen else None
    passes = [(screened, config.resolution)] if screened is not None else []
    passes += [(problem, r) for r in dict.fromkeys((config.resolution, config.verify_resolution))]
    for planning, resolution in passes:
        if budget.spent():
            break
        checks = problem.checks
        raw = plan(
            planning,
            q_start,
            q_goal,
            budget=budget,
            max_step=config.range,
            resolution=resolution,
            rng=rng,
        )
        if raw is None:
            continue
        smoothing = max(
            _MIN_SHORTCUT_CHECKS, round(config.smoothing_ratio * (problem.checks - checks))
        )
        raw_length = path_sweep(problem.space, raw)
        path = shortcut(
            planning,
            raw,
            rng,
            attempts=config.shortcuts,
            resolution=resolution,
            budget=budget.at_most(smoothing),
        )
        # Nested in the planning steps: the segments checked at `resolution` on the way are
        # checked again only in between.
        if problem.first_invalid_segment(path, config.verify_resolution, within=resolution) is None:
            return result(MotionStatus.SOLVED, path, raw=raw_length)
    return result(
        MotionStatus.NO_MOTION,
        reason=f"no verified path within {_budget_text(config)} ({config.planner})",
    )


def _budget_text(config: MotionConfig) -> str:
    if config.max_checks is not None:
        return f"{config.max_checks} checks"
    return f"{config.timeout:g} s"


def _escape(
    problem: MotionProblem, q: Array, rng: np.random.Generator, config: MotionConfig
) -> Array | None:
    """A free configuration near `q` (in collision), on three rings out to
    `MotionConfig.start_escape`, the nearest first; then, for a start that collides with the
    arm itself only, one further out along a segment free of everything else
    (`MotionConfig.self_escape`); None if there is none. Each ring tries every single joint
    both ways before random directions: a wrist folded onto the forearm comes free by one
    joint, which random directions spread over seven joints rarely move far enough."""
    attempts = config.escape_attempts
    found = _nearest_free(problem, q, rng, config.start_escape, (0.25, 0.5, 1.0), attempts)
    self_free = problem.self_free
    if found is not None or self_free is None or config.self_escape <= 0 or not self_free(q):
        return found

    def segment_free(candidate: Array) -> bool:
        steps = problem.space.steps(q, candidate, config.verify_resolution)[1:-1]
        return all(self_free(p) for p in steps)

    # Finer rings, 2 cm of sweep apart: the way out of a fold can be a narrow window (a little
    # further along, the fingers meet the table).
    count = max(10, math.ceil(config.self_escape / 0.02))
    rings = tuple(k / count for k in range(1, count + 1))
    return _nearest_free(problem, q, rng, config.self_escape, rings, attempts, segment_free)


def _nearest_free(
    problem: MotionProblem,
    q: Array,
    rng: np.random.Generator,
    reach: float,
    rings: Sequence[float],
    attempts: int,
    segment_free: Callable[[Array], bool] | None = None,
) -> Array | None:
    """The first free configuration on the rings at these fractions of `reach` (sweep), in
    order: each single joint both ways, then `attempts` random directions."""
    space = problem.space
    weights = np.asarray(space.weights)
    axes = np.concatenate([np.eye(space.dimension), -np.eye(space.dimension)])
    for fraction in rings:
        randoms = rng.standard_normal((attempts, space.dimension))
        for direction in np.concatenate([axes, randoms]):
            step = direction * (fraction * reach / np.abs(direction * weights).sum())
            candidate: Array = q + step
            if (
                space.within(candidate)
                and problem.valid(candidate)
                and (segment_free is None or segment_free(candidate))
            ):
                return candidate
    return None
