"""Post-processing of a raw path: dropping waypoints that a straight segment can skip, random
shortcuts, and dropping waypoints again. Each only ever replaces a piece of path by segments
that were checked."""

from __future__ import annotations

import itertools

import numpy as np

from tamp.motion._budget import Budget
from tamp.motion._space import Array, MotionProblem


def shortcut(
    problem: MotionProblem,
    path: list[Array],
    rng: np.random.Generator,
    *,
    attempts: int,
    resolution: float,
    budget: Budget,
) -> list[Array]:
    """Random shortcuts: join two random points of the path (anywhere on its segments) by a
    straight segment when it is free; until `budget` is spent."""
    space = problem.space
    # Skipping waypoints first: a nearly straight raw path collapses at once.
    path = drop_waypoints(
        problem,
        [np.asarray(q, dtype=float) for q in path],
        resolution=resolution,
        budget=budget,
    )
    for _ in range(attempts):
        if len(path) < 3 or budget.spent():
            break
        lengths = np.array([space.sweep(a, b) for a, b in itertools.pairwise(path)])
        total = float(lengths.sum())
        if total <= 0:
            break
        cumulative = np.concatenate([[0.0], np.cumsum(lengths)])
        u, v = np.sort(rng.uniform(0.0, total, 2))
        i = int(np.searchsorted(cumulative, u, side="right")) - 1
        j = int(np.searchsorted(cumulative, v, side="right")) - 1
        i, j = min(i, len(lengths) - 1), min(j, len(lengths) - 1)
        if i == j:
            continue  # on one segment: already straight
        a = _point(path, cumulative, lengths, i, u)
        b = _point(path, cumulative, lengths, j, v)
        # The pieces left of the two cut segments are checked anew: their checks fall elsewhere.
        pieces = ((a, b), (path[i], a), (b, path[j + 1]))  # the one likeliest to fail first
        if all(problem.segment_valid(p, q, resolution) for p, q in pieces):
            path = [*path[: i + 1], a, b, *path[j + 1 :]]
    return drop_waypoints(problem, path, resolution=resolution, budget=budget)


def _point(path: list[Array], cumulative: Array, lengths: Array, index: int, at: float) -> Array:
    fraction = (at - cumulative[index]) / lengths[index] if lengths[index] > 0 else 0.0
    return path[index] + fraction * (path[index + 1] - path[index])


def drop_waypoints(
    problem: MotionProblem,
    path: list[Array],
    *,
    resolution: float,
    budget: Budget,
) -> list[Array]:
    """From each kept waypoint, skip to the furthest later one a free segment reaches."""
    path = [q for k, q in enumerate(path) if k == 0 or not np.allclose(q, path[k - 1])]
    if len(path) < 3:
        return path
    kept = [path[0]]
    index = 0
    while index < len(path) - 1:
        following = index + 1
        if not budget.spent():
            for candidate in range(len(path) - 1, index + 1, -1):
                if problem.segment_valid(path[index], path[candidate], resolution):
                    following = candidate
                    break
        kept.append(path[following])
        index = following
    return kept
