"""Bindings of the line world: blocks are intervals of width 1 on a line."""

from __future__ import annotations

import numpy as np

from tamp.streams import from_sampler, from_test

WIDTH = 1.0
REGIONS = {"floor": (0.0, 20.0), "goal": (10.0, 13.5)}


def sample_pose(block: str, region: str, rng: np.random.Generator) -> tuple[float]:
    low, high = REGIONS[region]
    return (round(float(rng.uniform(low + WIDTH / 2, high - WIDTH / 2)), 4),)


def contained(block: str, pose: float, region: str) -> bool:
    low, high = REGIONS[region]
    return low + WIDTH / 2 <= pose <= high - WIDTH / 2


def collision_free(block1: str, pose1: float, block2: str, pose2: float) -> bool:
    return block1 == block2 or abs(pose1 - pose2) >= WIDTH


STREAMS = {
    "sample-pose": from_sampler(sample_pose),
    "test-region": from_test(contained),
    "test-cfree": from_test(collision_free),
}
VALUES = {"pa": 2.0, "pb": 5.0, "pc": 11.75, "a": "a", "b": "b", "c": "c"}
