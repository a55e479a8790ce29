"""Small builders shared by the tests."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from learning.datasets.hdf5 import Demo
from tamp.language import Task, load_task, parse_task

if TYPE_CHECKING:
    from learning.policy import TrainedPolicy

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples" / "pddl"

EXAMPLE_TASKS = {
    "blocksworld": ("blocksworld", "p10.pddl"),
    "gripper": ("gripper", "p04.pddl"),
    "logistics": ("logistics", "p01.pddl"),
    "logistics-costs": ("logistics-costs", "p01.pddl"),
    "briefcase": ("briefcase", "p01.pddl"),
    "circuit": ("circuit", "p01.pddl"),
    "kitchen": ("kitchen", "p01.pddl"),
}


def example(name: str) -> Task:
    folder, problem = EXAMPLE_TASKS[name]
    return load_task(EXAMPLES / folder / "domain.pddl", EXAMPLES / folder / problem)


def example_domain_text(folder: str) -> str:
    return (EXAMPLES / folder / "domain.pddl").read_text()


def task_from(domain: str, problem: str) -> Task:
    return parse_task(domain, problem)


KEYS = {"eef_pos": 3, "eef_quat": 4, "gripper": 1, "o_pos": 3, "o_quat": 4, "h_pos": 3, "h_quat": 4}
"""Square's insert observes the nut (?o) and the peg (?h)."""


def synthetic_section(rng: np.random.Generator, steps: int, image: int | None = None) -> Demo:
    """A section whose action is a fixed linear function of the observation, plus a little
    noise: learnable, so the loss must fall."""
    observations = {k: rng.normal(size=(steps + 1, n)).astype(np.float32) for k, n in KEYS.items()}
    if image is not None:
        observations["wrist_image"] = rng.integers(0, 255, (steps + 1, image, image, 3), np.uint8)
    o_pos = observations["o_pos"][:-1]
    actions = np.concatenate([-o_pos, np.zeros((steps, 3)), np.ones((steps, 1))], axis=1)
    actions = np.clip(actions * 0.3 + rng.normal(scale=0.01, size=actions.shape), -1, 1)
    return Demo(
        action="insert",
        section=0,
        task="square",
        seed=int(rng.integers(1000)),
        success=True,
        observations=observations,
        actions=actions,
        rewards=np.r_[np.zeros(steps - 1), 1.0],
        dones=np.r_[np.zeros(steps - 1, dtype=bool), True],
        states=np.zeros((steps, 4)),
    )


SQUARE_INSERT_FEATURES = 3 + 6 + 1 + 2 * 9
"""Square's insert observation, flattened (eef, gripper, nut and peg), without history."""


def untrained_square_policy(seed: int = 0) -> TrainedPolicy:
    """A small untrained BC policy for Square's insert, with non-trivial normalisation."""
    import torch

    from learning.features import Normalizer
    from learning.network import NetworkConfig
    from learning.policy import TrainedPolicy
    from skills.observation import ObservationSpec

    rng = np.random.default_rng(seed)
    torch.manual_seed(seed)
    size = SQUARE_INSERT_FEATURES
    observations = Normalizer(
        rng.normal(size=size).astype(np.float32), np.full(size, 0.5, np.float32)
    )
    actions = Normalizer(np.full(7, 0.1, np.float32), np.full(7, 0.3, np.float32))
    spec = ObservationSpec(("o", "h"))
    return TrainedPolicy.create(
        "square", "insert", spec, observations, actions, NetworkConfig(hidden=32)
    )
