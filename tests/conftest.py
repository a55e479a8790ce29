from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

import pytest

if TYPE_CHECKING:
    from tamp.streams import PlanAction
    from tamp.tasks import TaskInstance
    from worlds.pybullet_world import PyBulletWorld

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples" / "pddl"


@pytest.fixture
def examples() -> Path:
    return EXAMPLES


@pytest.fixture(scope="module")
def square() -> TaskInstance:
    """Square, seed 0: the robot task the execution and skill tests run."""
    from tamp.tasks import load_task, sample_task

    return sample_task(load_task("square"), 0)


@pytest.fixture(scope="module")
def insert(square: TaskInstance) -> PlanAction:
    """The insert action of a plan for `square`."""
    from tamp.streams import SolveConfig, solve

    result = solve(square.stream_problem(square.scene()), SolveConfig(timeout=60, seed=0))
    assert result.solved, result.reason
    return next(a for a in result.plan if a.name == "insert")


@pytest.fixture
def world(square: TaskInstance) -> Iterator[PyBulletWorld]:
    """A fresh PyBullet world of `square` in its initial state."""
    from worlds.pybullet_world import PyBulletWorld

    with PyBulletWorld(square.spec) as world:
        for name, pose in square.poses.items():
            world.set_pose(name, pose)
        yield world
