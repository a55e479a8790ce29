"""Bindings of the 2-D kitchen's streams, and a generator of its problems.

Blocks are unit squares on a 20 x 10 table, seen from above; a pose is the (x, y) of a block's
centre; the hand moves above the blocks, so a configuration is the (x, y) it hovers at and a
motion is the straight segment between two configurations.
"""

from __future__ import annotations

import math

import numpy as np

from tamp.streams import from_fn, from_sampler, from_test

BLOCK = 1.0
"""Side of every block."""

REGIONS = {
    "table": ((-10.0, -5.0), (10.0, 5.0)),
    "stove": ((4.0, -1.5), (7.0, 1.5)),
}
"""Each region as its (lower corner, upper corner)."""

HOME = (0.0, 7.0)
"""Where the hand starts, off the table."""


def _box(name: str) -> tuple[tuple[float, float], tuple[float, float]]:
    return REGIONS[name]


def sample_pose(block: str, region: str, rng: np.random.Generator) -> tuple[tuple[float, float]]:
    (x0, y0), (x1, y1) = _box(region)
    half = BLOCK / 2
    return ((float(rng.uniform(x0 + half, x1 - half)), float(rng.uniform(y0 + half, y1 - half))),)


def inverse_kinematics(block: str, pose: tuple[float, float]) -> tuple[tuple[float, float]]:
    return (pose,)  # a top grasp: the hand hovers right above the block's centre


def plan_motion(
    q1: tuple[float, float], q2: tuple[float, float]
) -> tuple[tuple[tuple[float, float], ...]]:
    return ((q1, q2),)


def contained(block: str, pose: tuple[float, float], region: str) -> bool:
    (x0, y0), (x1, y1) = _box(region)
    half = BLOCK / 2
    x, y = pose
    return x0 + half <= x <= x1 - half and y0 + half <= y <= y1 - half


def collision_free(
    block1: str, pose1: tuple[float, float], block2: str, pose2: tuple[float, float]
) -> bool:
    if block1 == block2:
        return True
    return abs(pose1[0] - pose2[0]) >= BLOCK or abs(pose1[1] - pose2[1]) >= BLOCK


def distance(q1: tuple[float, float], q2: tuple[float, float]) -> float:
    return math.dist(q1, q2)


STREAMS = {
    "sample-pose": from_sampler(sample_pose),
    "inverse-kinematics": from_fn(inverse_kinematics),
    "plan-motion": from_fn(plan_motion),
    # Cheap tests run as soon as their inputs are real, so the planner knows what collides.
    "test-region": from_test(contained, eager=True),
    "test-cfree": from_test(collision_free, eager=True),
}
FUNCTIONS = {"distance": distance}


def generate(blocks: int, seed: int) -> tuple[str, dict[str, object]]:
    """A problem with `blocks` blocks: cook half of them (at least one), starting off the stove;
    of the others, the first two are on the stove when the seed says so, in the way. Returns the
    problem text and its VALUES."""
    rng = np.random.default_rng(seed)
    names = [f"b{i}" for i in range(blocks)]
    targets = names[: max(1, blocks // 2)]
    poses: dict[str, tuple[float, float]] = {}
    for index, name in enumerate(names):
        on_stove = len(targets) <= index < len(targets) + 2 and rng.random() < 0.5
        region = "stove" if on_stove else "table"
        for _ in range(1000):
            (pose,) = sample_pose(name, region, rng)
            if not on_stove and contained(name, pose, "stove"):
                continue  # the goal blocks start off the stove, as do the other distractors
            if all(collision_free(name, pose, other, p) for other, p in poses.items()):
                poses[name] = (round(pose[0], 3), round(pose[1], 3))
                break
        else:
            raise RuntimeError(f"cannot place {name} without collisions")
    objects = (
        " ".join(names)
        + " - block\n    "
        + " ".join(f"p-{n}" for n in names)
        + " - pose\n    q0 - conf"
    )
    init = ["(AtConf q0)", "(Conf q0)", "(HandEmpty)", "(CanMove)", "(Stove stove)"]
    for name in names:
        init += [
            f"(Placeable {name} table)",
            f"(Placeable {name} stove)",
            f"(Pose {name} p-{name})",
            f"(AtPose {name} p-{name})",
        ]
    goal = " ".join(f"(Cooked {t})" for t in targets)
    text = (
        f"(define (problem kitchen-2d-{blocks}-{seed}) (:domain kitchen-2d)\n"
        f"  (:objects\n    {objects}\n    table stove - region)\n"
        f"  (:init\n    {' '.join(init)}\n    (= (total-cost) 0))\n"
        f"  (:goal (and {goal}))\n"
        f"  (:metric minimize (total-cost)))\n"
    )
    values: dict[str, object] = {f"p-{name}": pose for name, pose in poses.items()}
    values["q0"] = HOME
    return text, values


# problem.pddl is generate(3, 0); its values:
VALUES = generate(3, 0)[1]
