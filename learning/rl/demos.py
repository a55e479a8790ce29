"""Demonstrations as replay: the BC policy's own sections, as the learner's input features, so
that a batch can be half demonstrations and half the learner's play (RLPD's symmetric
sampling, Ball et al. 2023).

    demos = select_sections(files, "place-on", max_demos=10)  # learning.bc.data
    episodes = demo_episodes(demos, agent.policy)
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from learning.datasets.hdf5 import Demo
from learning.policy import TrainedPolicy
from learning.rl.replay import Batch, ReplayBuffer, StoredEpisode


def demo_episodes(demos: Sequence[Demo], policy: TrainedPolicy) -> list[StoredEpisode]:
    """`demos` as replay episodes, each observation turned into `policy`'s input features."""
    episodes = []
    for demo in demos:
        steps = len(demo.actions)
        observations = [{k: v[t] for k, v in demo.observations.items()} for t in range(steps + 1)]
        features = np.stack(
            [policy.inputs(observations[: t + 1])[0][0].numpy() for t in range(steps + 1)]
        )
        actions, rewards = demo.actions.astype(np.float32), demo.rewards.astype(np.float32)
        episodes.append(StoredEpisode(features, actions, rewards, terminated=demo.success))
    return episodes


def mixed_batch(
    play: ReplayBuffer,
    demos: ReplayBuffer,
    size: int,
    fraction: float,
    nstep: int,
    discount: float,
    rng: np.random.Generator,
) -> Batch:
    """`size` transitions, `fraction` of them (rounded) from `demos`, the rest from `play`."""
    from_demos = round(size * fraction)
    parts = [
        buffer.sample(count, nstep, discount, rng)
        for buffer, count in ((play, size - from_demos), (demos, from_demos))
        if count > 0
    ]
    return Batch(
        *(np.concatenate([getattr(p, name) for p in parts]) for name in Batch.__dataclass_fields__)
    )
