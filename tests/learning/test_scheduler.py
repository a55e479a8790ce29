"""The multi-worker TAMP scheduler: strategies, the Gymnasium interface over real TAMP workers
(Square, short sections), faults (a killed worker, a hung one, one that cannot start), and the
Ray backend."""

from __future__ import annotations

import os
import signal
from typing import Any

import numpy as np
import pytest

from learning.scheduler import (
    Episode,
    LocalBackend,
    Permissive,
    SchedulerConfig,
    Sequential,
    TampScheduler,
    make_strategy,
    run_frames,
)
from learning.scheduler.messages import WorkerError
from learning.seeds import RL_TRAINING, WORKER_SPAN
from tamp.errors import SchedulerError

pytestmark = pytest.mark.integration  # workers, or whole notebooks: the full run only

STEPS = 8
"""Section step limit in these tests: short sections, planning dominates."""


def _config(**changes: Any) -> SchedulerConfig:
    return SchedulerConfig(**({"task": "square", "workers": 2, "step_limit": STEPS} | changes))


def _random(seed: int = 0) -> Any:
    rng = np.random.default_rng(seed)
    return lambda observation: rng.uniform(-1.0, 1.0, 7)


class _Store:
    def __init__(self) -> None:
        self.episodes: list[Episode] = []

    def add(self, episode: Episode) -> None:
        self.episodes.append(episode)


def _assert_complete(episode: Episode) -> None:
    assert episode.terminated or episode.truncated
    assert 1 <= len(episode) <= STEPS
    assert len(episode.observations) == len(episode) + 1
    assert len(episode.rewards) == len(episode)
    assert episode.rewards[-1] == float(episode.terminated)
    assert all(r == 0.0 for r in episode.rewards[:-1])
    if episode.truncated:
        assert len(episode) == STEPS


# --- strategies ------------------------------------------------------------------------------


def test_sequential_rejects_later_sections_until_the_earlier_reach_the_threshold() -> None:
    strategy = Sequential(threshold=0.75, window=4)
    assert strategy.accepts(0) and strategy.accepts(1)  # nothing played yet holds it back
    for success in (True, False, True):
        strategy.record(0, success)
    assert strategy.accepts(0)
    assert not strategy.accepts(1) and not strategy.accepts(2)  # 3 of 4 episodes: too few
    strategy.record(0, False)
    assert not strategy.accepts(1)  # 2 of 4: below 0.75
    strategy.record(0, True)
    strategy.record(0, True)  # the window holds the last 4: T, F, T, T
    assert strategy.accepts(1) and strategy.accepts(2)
    strategy.record(1, False)
    assert strategy.accepts(1) and not strategy.accepts(2)  # section 1 not mastered yet


def test_strategies_by_name_and_bad_names() -> None:
    assert isinstance(make_strategy("permissive"), Permissive)
    assert isinstance(make_strategy("sequential", 0.5, 3), Sequential)
    with pytest.raises(ValueError, match="strategy 'curious'"):
        make_strategy("curious")
    with pytest.raises(ValueError, match="threshold"):
        Sequential(threshold=1.5)


def test_bad_configs_are_refused_before_any_worker_starts(tmp_path: Any) -> None:
    with pytest.raises(SchedulerError, match="no task 'squar'"):
        TampScheduler(_config(task="squar"))
    with pytest.raises(SchedulerError, match=r"no learned action 'hang'.*learned: insert"):
        TampScheduler(_config(action="hang"))
    with pytest.raises(SchedulerError, match="neither 'scripted' nor a folder"):
        TampScheduler(_config(fill=str(tmp_path / "missing")))
    with pytest.raises(ValueError, match=r"SchedulerConfig\.workers = 0: at least 1"):
        SchedulerConfig(workers=0)
    # Names are checked when the config is made, not when the first worker starts.
    with pytest.raises(ValueError, match=r"SchedulerConfig\.backend = 'slurm': one of local, ray"):
        SchedulerConfig(backend="slurm")
    with pytest.raises(ValueError, match=r"SchedulerConfig\.strategy = 'curious': one of"):
        SchedulerConfig(strategy="curious")
    with pytest.raises(ValueError, match=r"SchedulerConfig\.step_timeout = 0\.0: positive"):
        SchedulerConfig(step_timeout=0.0)


# --- the environment over real workers ---------------------------------------------------------


class _RejectFirst:
    """Rejects the first `count` sections offered, then accepts all."""

    def __init__(self, count: int) -> None:
        self.left = count
        self.recorded: list[tuple[int, bool]] = []

    def accepts(self, section: int) -> bool:
        self.left -= 1
        return self.left < 0

    def record(self, section: int, success: bool) -> None:
        self.recorded.append((section, success))


def test_sections_from_two_workers_through_the_gymnasium_interface() -> None:
    strategy = _RejectFirst(2)
    store = _Store()
    with TampScheduler(_config(), strategy=strategy) as env:
        assert set(env.observation_space.spaces) >= {"eef_pos", "gripper", "o_pos", "h_pos"}
        assert env.action_space.shape == (7,)
        stats = run_frames(env, _random(), frames=4 * STEPS, store=store)
        observation, _ = env.reset()
        assert env.observation_space.contains(observation)
        env.reset()  # abandons the section in progress; the next one comes from a worker
        scheduler = env.stats
    assert scheduler.rejected[0] == 2 and scheduler.accepted[0] == stats.episodes + 2
    assert len(store.episodes) == stats.episodes >= 4 and stats.discarded == 0
    assert len(strategy.recorded) == stats.episodes
    workers = {episode.info["worker"] for episode in store.episodes}
    assert workers <= {0, 1}
    seeds = [episode.info["seed"] for episode in store.episodes]
    assert len(set(seeds)) == len(seeds)  # a rejected or played episode is never replayed
    for episode in store.episodes:  # RL training seeds, each worker in its own range
        worker, seed = episode.info["worker"], episode.info["seed"]
        assert seed in RL_TRAINING and (seed - RL_TRAINING.first) // WORKER_SPAN == worker
    for episode in store.episodes:
        _assert_complete(episode)
        assert episode.info["planning_seconds"] > 0
    assert scheduler.crashed == scheduler.hung == 0


def test_a_repeated_section_replays_its_start_exactly() -> None:
    """With `repeats`, one plan serves several sections: each play after the first starts from
    the world TAMP delivered, velocities included, so the same actions replay the same steps."""
    store = _Store()
    step = {"k": 0}
    actions = np.random.default_rng(3).uniform(-1.0, 1.0, (STEPS, 7))

    def scripted(observation: Any) -> Any:  # the same action sequence in every section
        step["k"] += 1
        return actions[step["k"] - 1]

    def restart(episode: Episode) -> None:
        step["k"] = 0

    with TampScheduler(_config(workers=1, repeats=3)) as env:
        run_frames(env, scripted, frames=4 * STEPS, store=store, on_episode=restart)
    plays = [(e.info["seed"], e.info["play"]) for e in store.episodes[:4]]
    seed = plays[0][0]
    assert plays[:3] == [(seed, 0), (seed, 1), (seed, 2)] and plays[3][0] != seed
    first, *again = store.episodes[:3]
    for episode in again:
        assert len(episode) == len(first)
        for seen, replayed in zip(first.observations, episode.observations, strict=True):
            for key in seen:
                np.testing.assert_allclose(replayed[key], seen[key], atol=1e-9, err_msg=key)
    with pytest.raises(ValueError, match=r"SchedulerConfig\.repeats = 0: at least 1"):
        SchedulerConfig(repeats=0)


def test_a_worker_killed_mid_section_is_replaced_and_no_partial_episode_is_stored() -> None:
    store = _Store()
    calls = {"steps": 0}
    random = _random(1)

    def killer(observation: Any) -> Any:
        calls["steps"] += 1
        if calls["steps"] == 3:  # mid-way through the first section
            current = env.current
            assert current is not None
            env.workers[current.worker].kill()
        return random(observation)

    with TampScheduler(_config()) as env:
        stats = run_frames(env, killer, frames=3 * STEPS, store=store)
        scheduler = env.stats
        assert len(env.workers) == 2
    assert stats.discarded == 1 and scheduler.discarded == 1
    assert scheduler.crashed == 1 and scheduler.replaced == 1
    assert store.episodes and len(store.episodes) == stats.episodes
    for episode in store.episodes:
        _assert_complete(episode)
    assert 2 in {episode.info["worker"] for episode in store.episodes} or stats.episodes >= 2


def test_a_hung_worker_is_killed_after_its_step_timeout_and_replaced() -> None:
    with TampScheduler(_config(workers=1, step_timeout=2.0)) as env:
        env.reset()
        env.step(np.zeros(7))
        current = env.current
        assert current is not None
        handle = env.workers[current.worker]
        os.kill(handle.pid, signal.SIGSTOP)  # type: ignore[attr-defined]
        _, reward, terminated, truncated, info = env.step(np.zeros(7))
        assert truncated and not terminated and info["discarded"] and reward == 0.0
        assert env.stats.hung == 1 and env.stats.replaced == 1
        assert "stopped answering" in env.stats.errors[0]
        env.reset()  # the replacement plans its way to a section
        assert env.current is not None and env.current.worker == 1


def test_a_worker_that_cannot_start_is_reported_with_its_traceback(tmp_path: Any) -> None:
    (tmp_path / "policies").mkdir()
    (tmp_path / "policies" / "insert.pt").write_bytes(b"not a policy")
    config = _config(workers=1, fill=str(tmp_path / "policies"), max_restarts=1)
    with pytest.raises(SchedulerError, match=r"(?s)1 workers replaced.*SkillError"):
        TampScheduler(config)


def test_the_ray_backend_runs_the_same_job() -> None:
    from learning.scheduler import RayBackend

    store = _Store()
    backend = RayBackend(num_cpus=2)
    with TampScheduler(_config(), backend=backend) as env:
        stats = run_frames(env, _random(), frames=2 * STEPS, store=store)
        scheduler = env.stats
    assert stats.episodes == len(store.episodes) >= 2 and stats.discarded == 0
    for episode in store.episodes:
        _assert_complete(episode)
    assert scheduler.crashed == scheduler.hung == 0
    assert isinstance(LocalBackend().name, str) and backend.name == "ray"


def test_a_physics_blow_up_is_reported_and_ends_the_worker(monkeypatch: pytest.MonkeyPatch) -> None:
    """In-process: the world's state turns non-finite at the handoff; the worker sends its
    traceback and stops (the scheduler then replaces it, as in the tests above)."""
    from learning.scheduler import worker

    def exploded(world: Any, spec: Any, bound: Any) -> dict[str, np.ndarray]:
        return {"eef_pos": np.array([np.nan, 0.0, 0.0], np.float32)}

    class Link:
        def __init__(self) -> None:
            self.sent: list[Any] = []

        def send(self, message: Any) -> None:
            self.sent.append(message)

        def recv(self) -> Any:
            raise AssertionError("a blown-up worker asks for nothing")

    monkeypatch.setattr(worker, "observe", exploded)
    link = Link()
    with pytest.raises(worker.PhysicsBlowUp, match="'eef_pos' is not finite"):
        worker.run_worker(0, _config(workers=1), link)
    (message,) = link.sent
    assert isinstance(message, WorkerError) and message.worker == 0
    assert "PhysicsBlowUp" in message.error
