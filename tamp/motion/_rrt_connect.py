"""A plain RRT-Connect (Kuffner & LaValle, 2000) over a `MotionProblem`, in NumPy.

The comparison baseline for OMPL's planners, and deterministic given the caller's generator.
Nearest neighbours are a brute-force weighted distance over the tree's array.
"""

from __future__ import annotations

import numpy as np

from tamp.motion._budget import Budget
from tamp.motion._space import Array, MotionProblem


class _Tree:
    def __init__(self, root: Array) -> None:
        self.nodes = np.empty((64, root.size))
        self.nodes[0] = root
        self.parents = [-1]
        self.size = 1

    def add(self, q: Array, parent: int) -> int:
        if self.size == len(self.nodes):
            self.nodes = np.concatenate([self.nodes, np.empty_like(self.nodes)])
        self.nodes[self.size] = q
        self.parents.append(parent)
        self.size += 1
        return self.size - 1

    def nearest(self, q: Array, weights: Array) -> int:
        d = (self.nodes[: self.size] - q) * weights
        return int(np.argmin(np.einsum("ij,ij->i", d, d)))

    def branch(self, index: int) -> list[Array]:
        """Root to node `index`."""
        path = []
        while index >= 0:
            path.append(self.nodes[index].copy())
            index = self.parents[index]
        return path[::-1]


def _extend(
    problem: MotionProblem,
    tree: _Tree,
    target: Array,
    max_step: float,
    resolution: float,
    weights: Array,
) -> tuple[int, bool]:
    """One step from the nearest node towards `target`: (the new node or -1, reached)."""
    near = tree.nearest(target, weights)
    source = tree.nodes[near]
    distance = problem.space.distance(source, target)
    reached = distance <= max_step
    step = target if reached else source + (target - source) * (max_step / distance)
    if not problem.segment_valid(source, step, resolution):
        return -1, False
    return tree.add(step, near), reached


def rrt_connect(
    problem: MotionProblem,
    start: Array,
    goal: Array,
    *,
    budget: Budget,
    max_step: float | None,
    resolution: float,
    rng: np.random.Generator,
) -> list[Array] | None:
    weights = np.array(problem.space.weights)
    step = max_step if max_step is not None else 0.5
    trees = (_Tree(start), _Tree(goal))
    start_tree = trees[0]
    while not budget.spent():
        grow, other = trees
        sample = problem.space.sample(rng)
        new, _ = _extend(problem, grow, sample, step, resolution, weights)
        if new >= 0:
            target = grow.nodes[new]
            while True:  # connect: extend the other tree towards the new node until blocked
                index, reached = _extend(problem, other, target, step, resolution, weights)
                if index < 0:
                    break
                if reached:
                    a, b = grow.branch(new), other.branch(index)
                    path = a + b[::-1][1:]
                    return path if grow is start_tree else path[::-1]
        trees = (other, grow)
    return None
