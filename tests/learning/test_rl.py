"""RL finetuning: the replay buffer's n-step returns, the warm starts (the residual starts at the
BC action), the KL anchor, exact resumption, the sparse reward, and `train_rl` over real
TAMP workers."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch

from learning.bc.data import load_sections, select_sections
from learning.datasets import DemoWriter
from learning.features import Normalizer
from learning.policy import TrainedPolicy
from learning.rl import (
    Agent,
    AgentConfig,
    ReplayBuffer,
    RLConfig,
    StoredEpisode,
    TrainingState,
    train_rl,
)
from learning.rl.demos import demo_episodes, mixed_batch
from learning.scheduler.messages import Act, Transition
from learning.scheduler.worker import LearnerLink
from learning.seeds import RL_TRAINING, SeedRange, SeedRanges
from skills.experts.scripted import scripted_skills
from skills.observation import ObservationSpec
from skills.section import Section
from tamp.errors import DatasetError, SkillError
from tamp.execution import nominal_outcomes
from tamp.streams import PlanAction
from tamp.tasks import TaskInstance, load_task
from tests.helpers import SQUARE_INSERT_FEATURES, synthetic_section, untrained_square_policy
from worlds.pybullet_world import PyBulletWorld

SPEC = ObservationSpec(("o", "h"))
FEATURES = SQUARE_INSERT_FEATURES


def _bc(seed: int = 0) -> TrainedPolicy:
    return untrained_square_policy(seed)


def _agent(mode: str, kl_alpha: float = 0.05, seed: int = 0, **changes: Any) -> Agent:
    config = AgentConfig(mode=mode, kl_alpha=kl_alpha, critic_hidden=32, batch_size=32, **changes)
    reference = None if mode == "scratch" else _bc()
    return Agent(config, reference, SPEC, FEATURES, "square", "insert", 0, seed)


def _buffer(episodes: int = 20, seed: int = 0) -> ReplayBuffer:
    """Sections of 10 steps; those whose first action pushes +x are solved (reward 1)."""
    rng = np.random.default_rng(seed)
    buffer = ReplayBuffer()
    for _ in range(episodes):
        actions = rng.uniform(-1, 1, (10, 7)).astype(np.float32)
        solved = bool(actions[0, 0] > 0)
        rewards = np.zeros(10, np.float32)
        rewards[-1] = float(solved)
        features = rng.normal(size=(11, FEATURES)).astype(np.float32)
        buffer.add(StoredEpisode(features, actions, rewards, solved))
    return buffer


# --- demonstrations as replay ------------------------------------------------------------------


def _demo_file(path: Path) -> Path:
    writer = DemoWriter(path, {"env_name": "square"})
    rng = np.random.default_rng(4)
    for steps in (6, 9, 4):
        writer.add(synthetic_section(rng, steps))
    writer.add(dataclasses.replace(synthetic_section(rng, 5), success=False))
    return path


def test_demo_sections_enter_the_replay_as_the_features_bc_trained_on(tmp_path: Path) -> None:
    file = _demo_file(tmp_path / "demos.hdf5")
    size = 2 * FEATURES  # the observation and its last change
    policy = dataclasses.replace(
        _bc(),
        observations=Normalizer(np.full(size, 0.2, np.float32), np.full(size, 2.0, np.float32)),
        history=1,
    )
    episodes = demo_episodes(select_sections([file], "insert", max_demos=2), policy)
    assert [len(e.actions) for e in episodes] == [6, 9]  # the first two; the failed one never
    data = load_sections([file], "insert", max_demos=2, history=1, relative=False)
    features = np.concatenate([e.features[:-1] for e in episodes])
    np.testing.assert_allclose(features, policy.observations.apply(data.low_dim), atol=1e-6)
    np.testing.assert_allclose(np.concatenate([e.actions for e in episodes]), data.actions)
    for episode in episodes:
        assert episode.terminated and episode.rewards.tolist() == [0.0] * (
            len(episode.actions) - 1
        ) + [1.0]
    with pytest.raises(DatasetError, match="no successful sections of learned action 'hang'"):
        select_sections([file], "hang")


def test_a_mixed_batch_takes_its_fraction_from_the_demos() -> None:
    play, demos = _buffer(seed=1), ReplayBuffer()
    for _ in range(5):  # marked by their actions
        features = np.zeros((11, FEATURES), np.float32)
        demos.add(
            StoredEpisode(
                features, np.full((10, 7), 7.0, np.float32), np.ones(10, np.float32), True
            )
        )
    batch = mixed_batch(play, demos, 64, 0.25, 3, 0.99, np.random.default_rng(0))
    from_demos = (batch.actions == 7.0).all(axis=1)
    assert len(batch.actions) == 64 and from_demos.sum() == 16 and from_demos[-16:].all()
    with pytest.raises(ValueError, match=r"RLConfig\.demo_fraction = 1\.0: in \[0, 1\)"):
        RLConfig(bc=Path("bc"), demo_fraction=1.0)


# --- the replay buffer --------------------------------------------------------------------------


def test_n_step_returns_stop_at_a_solved_section_and_bootstrap_past_a_step_limit() -> None:
    buffer = ReplayBuffer()
    t = np.arange(5, dtype=np.float32)[:, None]
    buffer.add(StoredEpisode(t, np.zeros((4, 7), np.float32), np.array([0, 0, 0, 1.0]), True))
    buffer.add(StoredEpisode(t + 100, np.zeros((4, 7), np.float32), np.zeros(4), False))
    batch = buffer.sample(400, nstep=3, discount=0.5, rng=np.random.default_rng(0))
    for x, R, d, following in zip(
        batch.features[:, 0], batch.returns, batch.discounts, batch.next_features[:, 0], strict=True
    ):
        if x < 100:  # solved at step 3
            k = min(3, 4 - int(x))
            assert following == x + k
            expected = 0.5 ** (3 - x) if x + k == 4 else 0.0
            assert expected == pytest.approx(R)
            assert d == (0.0 if x + k == 4 else 0.5**3)
        else:  # the step limit: bootstrapped from wherever the section stopped
            k = min(3, 104 - int(x))
            assert following == x + k and R == 0.0 and d == pytest.approx(0.5**k)
    with pytest.raises(ValueError, match="needs 5 feature rows"):
        StoredEpisode(t[:4], np.zeros((4, 7), np.float32), np.zeros(4), False)


def test_the_buffer_drops_whole_old_episodes_and_round_trips() -> None:
    buffer = _buffer(5)
    small = ReplayBuffer(capacity=25)
    for episode in buffer._episodes:
        small.add(episode)
    assert len(small) == 20 and small.episodes == 2
    again = ReplayBuffer.from_state(small.state())
    assert len(again) == 20
    a = small.sample(8, 3, 0.99, np.random.default_rng(1))
    b = again.sample(8, 3, 0.99, np.random.default_rng(1))
    assert np.array_equal(a.features, b.features) and np.array_equal(a.returns, b.returns)


# --- warm starts and the anchor -----------------------------------------------------------------


def _observation() -> dict[str, np.ndarray]:
    return {
        "eef_pos": np.zeros(3, np.float32),
        "eef_quat": np.array([0, 1, 0, 0], np.float32),
        "gripper": np.array([0.02], np.float32),
        "o_pos": np.array([0, 0, 0.05], np.float32),
        "o_quat": np.array([1, 0, 0, 0], np.float32),
        "h_pos": np.array([0.1, 0, -0.1], np.float32),
        "h_quat": np.array([1, 0, 0, 0], np.float32),
    }


@pytest.mark.parametrize("mode", ["residual", "init"])
def test_the_warm_started_policy_starts_at_the_bc_action(mode: str) -> None:
    agent = _agent(mode)
    x = torch.from_numpy(np.random.default_rng(2).normal(size=(16, FEATURES)).astype(np.float32))
    bc_mean, _ = agent.reference_gaussian(x)
    with torch.no_grad():
        assert torch.equal(agent.mean(x), bc_mean)
    if mode == "residual":
        assert torch.count_nonzero(agent.actor(x)[0]) == 0  # the residual is exactly zero
    observation = _observation()
    deployed = agent.deployable()
    assert np.allclose(deployed.act([observation]), _bc().act([observation]), atol=1e-6)
    assert deployed.action_std == 0.0
    rng = np.random.default_rng(0)
    assert np.array_equal(deployed.act([observation], rng), deployed.act([observation], rng))


@pytest.mark.parametrize("mode", ["residual", "init"])
def test_with_bc_noise_the_policy_starts_drawing_as_bc_draws(mode: str) -> None:
    agent = _agent(mode, noise="bc")
    x = torch.from_numpy(np.random.default_rng(2).normal(size=(16, FEATURES)).astype(np.float32))
    std = agent.exploration_std(x, frame=0)
    assert isinstance(std, torch.Tensor)
    assert torch.equal(std, agent.reference_gaussian(x)[1]) and std.shape == (16, 7)
    deployed, bc = agent.deployable(), _bc()
    assert deployed.action_std is None  # drawn from the Gaussian, as BC is deployed
    observation = _observation()
    drawn = deployed.act([observation], np.random.default_rng(5))
    assert np.allclose(drawn, bc.act([observation], np.random.default_rng(5)), atol=1e-6)
    assert not np.allclose(drawn, bc.act([observation]), atol=1e-3)  # a draw, not the mean
    with pytest.raises(ValueError, match="no BC deviation"):
        AgentConfig(mode="scratch", kl_alpha=0.0, noise="bc")
    with pytest.raises(ValueError, match=r"AgentConfig\.noise = 'loud': one of"):
        AgentConfig(noise="loud")


def test_the_residual_policy_saves_and_reloads_with_its_residual(tmp_path: Path) -> None:
    agent = _agent("residual")
    with torch.no_grad():
        agent.actor.mean.bias.fill_(0.05)  # as if trained
    path = tmp_path / "insert.pt"
    agent.deployable().save(path)
    loaded = TrainedPolicy.load(path, action="insert", task="square")
    assert loaded.residual is not None and loaded.action_std == 0.0
    x = np.random.default_rng(3).normal(size=FEATURES).astype(np.float32)
    with torch.no_grad():
        z = (
            loaded.network(torch.from_numpy(x)[None])[0]
            + loaded.residual(torch.from_numpy(x)[None])[0]
        )
        expected = agent.mean(torch.from_numpy(x)[None])
    assert torch.allclose(z * agent.action_scale + agent.action_mean, expected, atol=1e-6)


def _deviation_after(agent: Agent, buffer: ReplayBuffer, updates: int) -> float:
    rng, generator = np.random.default_rng(0), torch.Generator().manual_seed(0)
    for _ in range(updates):
        metrics = agent.update(buffer.sample(32, 3, 0.99, rng), 0, generator)
    return float(metrics["deviation"])


@pytest.mark.integration
def test_a_large_kl_alpha_keeps_the_finetuned_policy_near_bc() -> None:
    buffer = _buffer()
    free = _deviation_after(_agent("init", kl_alpha=0.0, lr=1e-3), buffer, 60)
    anchored = _deviation_after(_agent("init", kl_alpha=100.0, lr=1e-3), buffer, 60)
    assert anchored < 0.02 < free < 2 * 7**0.5  # the free mean moves, within the box
    assert anchored < free / 5


def test_the_actor_waits_for_the_critic_warmup() -> None:
    agent = _agent("init", kl_alpha=0.0, lr=1e-3, critic_warmup=5)
    actor = [p.detach().clone() for p in agent.actor.parameters()]
    critic = [p.detach().clone() for p in agent.critic.parameters()]

    def moved(before: list[torch.Tensor], module: torch.nn.Module) -> bool:
        return any(not torch.equal(b, p) for b, p in zip(before, module.parameters(), strict=True))

    assert _deviation_after(agent, _buffer(), 5) == 0.0
    assert moved(critic, agent.critic) and not moved(actor, agent.actor)
    assert _deviation_after(agent, _buffer(), 2) > 0.0 and moved(actor, agent.actor)
    with pytest.raises(ValueError, match=r"AgentConfig\.critic_warmup = -1: not negative"):
        AgentConfig(critic_warmup=-1)


@pytest.mark.parametrize(
    ("option", "value", "requirement"),
    [
        ("lr", 0.0, "positive"),
        ("kl_std_floor", 0.0, "positive"),
        ("std_start", -0.1, "not negative"),
        ("std_clip", -0.1, "not negative"),
        ("tau", 1.5, r"in \(0, 1\]"),
        ("discount", 0.0, r"in \(0, 1\]"),
    ],
)
def test_an_agent_option_out_of_range_is_refused_by_name(
    option: str, value: float, requirement: str
) -> None:
    with pytest.raises(ValueError, match=rf"AgentConfig\.{option} = {value}: {requirement}"):
        AgentConfig(**{option: value})


@pytest.mark.parametrize("bounded", [True, False])
def test_targets_bootstrap_within_the_range_of_a_sparse_return(bounded: bool) -> None:
    agent = _agent("init", bounded_values=bounded)
    batch = _buffer().sample(64, 3, 0.99, np.random.default_rng(0))
    with torch.no_grad():
        for head in (agent.critic_target.q1, agent.critic_target.q2):
            head[-1].bias.fill_(-5.0)
            head[-1].weight.zero_()
    target = agent.target(batch, 0.05, torch.Generator().manual_seed(0)).numpy()
    following = np.clip(-5.0, 0.0, 1.0) if bounded else -5.0
    np.testing.assert_allclose(target, batch.returns + batch.discounts * following, rtol=1e-6)


def test_the_kl_takes_bc_as_at_least_its_floor_deviation() -> None:
    agent = _agent("init")  # the untrained BC policy's deviation is about 0.3 (action units)
    x = torch.from_numpy(np.random.default_rng(5).normal(size=(8, FEATURES)).astype(np.float32))
    reference, _ = agent.reference_gaussian(x)
    mean = reference + 0.1
    with torch.no_grad():
        agent.base.log_std.bias.fill_(-20.0)  # type: ignore[union-attr]  # nearly deterministic
    kl = agent.kl(x, mean, std=0.05)
    floor = agent.config.kl_std_floor
    expected = 7 * (np.log(floor / 0.05) + (0.05**2 + 0.1**2) / (2 * floor**2) - 0.5)
    assert torch.allclose(kl, torch.full((8,), float(expected)), rtol=1e-4)


def test_scratch_needs_no_bc_and_refuses_an_anchor() -> None:
    agent = _agent("scratch", kl_alpha=0.0)
    metrics = agent.update(
        _buffer().sample(32, 3, 0.99, np.random.default_rng(0)), 0, torch.Generator()
    )
    assert np.isnan(metrics["deviation"]) and metrics["kl"] == 0.0
    with pytest.raises(ValueError, match="no BC policy to stay near"):
        AgentConfig(mode="scratch", kl_alpha=0.1)
    with pytest.raises(ValueError, match="needs a BC policy"):
        Agent(AgentConfig(mode="init"), None, SPEC, FEATURES, "square", "insert", 0)


def test_a_checkpoint_resumes_to_the_same_next_update(tmp_path: Path) -> None:
    config = RLConfig(bc=tmp_path, seed=4)
    state = TrainingState.fresh(_agent("residual"), config)
    for episode in _buffer(6)._episodes:
        state.buffer.add(episode)

    def update(state: TrainingState) -> None:
        batch = state.buffer.sample(32, 3, 0.99, state.rng)
        state.agent.update(batch, 100, state.generator)

    for _ in range(3):
        update(state)
    state.frame, state.episodes = 60, 6
    state.save(tmp_path / "checkpoint.pt")
    update(state)  # the uninterrupted run's next update

    restored = TrainingState.fresh(_agent("residual", seed=9), dataclasses.replace(config, seed=9))
    restored.restore(torch.load(tmp_path / "checkpoint.pt", weights_only=False))
    assert restored.frame == 60 and len(restored.buffer) == 60 and restored.agent.updates == 3
    update(restored)
    for a, b in zip(state.agent.actor.parameters(), restored.agent.actor.parameters(), strict=True):
        assert torch.equal(a, b)
    for a, b in zip(
        state.agent.critic.parameters(), restored.agent.critic.parameters(), strict=True
    ):
        assert torch.equal(a, b)


# --- the reward -----------------------------------------------------------------------------------


@pytest.mark.integration
def test_the_reward_is_one_exactly_when_the_effects_hold(
    world: PyBulletWorld, square: TaskInstance, insert: PlanAction
) -> None:
    """A learner's section as a worker runs it: the effects are made to hold during the third
    step (the nut set on the peg, the hand opened), and only that step is rewarded."""

    class Link:
        def __init__(self) -> None:
            self.sent: list[Any] = []
            self.commands = 0

        def send(self, message: Any) -> None:
            self.sent.append(message)

        def recv(self) -> Any:
            self.commands += 1
            if self.commands == 3:
                nominal_outcomes(square)(world, insert)
            return Act(np.zeros(7))

    link = Link()
    learner = LearnerLink(0, link)
    skill = scripted_skills(load_task("square")).learned("insert")
    skill = dataclasses.replace(skill, policy=lambda section: learner)
    section = Section.of(square, insert, 10)
    assert not section.succeeded(world)
    result = skill.run(world, section, np.random.default_rng(0), learner)
    assert result.success and result.steps == 3
    transitions = [m for m in link.sent if isinstance(m, Transition)]
    assert [t.reward for t in transitions] == [0.0, 0.0, 1.0]
    assert [t.terminated for t in transitions] == [False, False, True]
    assert not any(t.truncated for t in transitions)


# --- the whole loop over TAMP workers ------------------------------------------------------------


def _square_insert(tmp_path: Path, **changes: Any) -> RLConfig:
    """24 frames of Square's insert from an untrained BC policy, one worker, 8-step sections."""
    _bc().save(tmp_path / "bc" / "insert.pt")
    defaults: dict[str, Any] = {"frames": 24, "workers": 1, "step_limit": 8, "fill": "scripted"}
    return RLConfig(
        task="square",
        action="insert",
        bc=tmp_path / "bc",
        out=tmp_path / "rl",
        **(defaults | changes),
    )


@pytest.mark.integration
def test_train_rl_over_tamp_workers_writes_its_policy_log_and_curves_and_resumes(
    tmp_path: Path,
) -> None:
    config = _square_insert(
        tmp_path,
        agent=AgentConfig(mode="residual", critic_hidden=32, batch_size=16),
        seed_frames=8,
        checkpoint_every=8,
        demos=(_demo_file(tmp_path / "demos.hdf5"),),  # half of each batch
        max_demos=2,
    )
    bc = _bc()  # trained, as far as the seeds go, on demonstrations 0-9
    bc.seeds = SeedRanges(trained=(SeedRange(0, 9, "demonstrations"),))
    bc.save(tmp_path / "bc" / "insert.pt")
    result = train_rl(config)
    assert result.frames >= 24 and result.resumed_from == 0 and result.episodes >= 3
    assert result.scheduler["crashed"] == 0 and result.scheduler["discarded"] == 0
    folder = tmp_path / "rl" / "insert"
    assert (folder / "checkpoint.pt").is_file() and (folder / "curves.png").is_file()
    rows = (folder / "log.csv").read_text().splitlines()
    assert rows[0].startswith("frame,episode,success_rate") and len(rows) == result.episodes + 1
    policy = TrainedPolicy.load(tmp_path / "rl" / "insert.pt", action="insert", task="square")
    assert policy.residual is not None and policy.action_std == 0.0
    # It records the seeds it has seen: its BC policy's demonstrations and its RL episodes.
    uses = {seeds.use for seeds in policy.seeds.trained}
    assert uses == {"demonstrations", "RL training"} and not policy.seeds.selected
    played = [s for seeds in policy.seeds.trained if seeds.use == "RL training" for s in seeds]
    assert len(played) == result.episodes and all(s in RL_TRAINING for s in played)

    longer = train_rl(dataclasses.replace(config, frames=40))
    assert longer.resumed_from == result.frames and longer.frames >= 40
    assert longer.episodes > result.episodes
    rows = (folder / "log.csv").read_text().splitlines()
    assert len(rows) == longer.episodes + 1
    seconds = [float(row.rsplit(",", 1)[1]) for row in rows[1:]]
    assert seconds == sorted(seconds) and longer.seconds > result.seconds  # a clock run on

    # Another setting in the same folder is refused, before any worker starts, the run kept.
    before = (folder / "checkpoint.pt").read_bytes()
    other = dataclasses.replace(config.agent, kl_alpha=0.5)
    with pytest.raises(SkillError, match=r"another run \(agent\.kl_alpha 0\.05, not 0\.5\)"):
        train_rl(dataclasses.replace(config, agent=other, frames=60))
    assert (folder / "checkpoint.pt").read_bytes() == before


@pytest.mark.integration
def test_a_counted_run_repeats_frame_by_frame(tmp_path: Path) -> None:
    logs = []
    for run in ("first", "again"):
        config = _square_insert(
            tmp_path / run,
            agent=AgentConfig(mode="init", critic_hidden=32, batch_size=16),
            seed_frames=4,
            counted=True,
        )
        train_rl(config)
        rows = (tmp_path / run / "rl" / "insert" / "log.csv").read_text().splitlines()
        logs.append([row.rsplit(",", 1)[0] for row in rows])  # all but the seconds
    assert len(logs[0]) > 3 and logs[0] == logs[1]


@pytest.mark.integration
def test_select_every_deploys_the_best_validated_policy_and_keeps_it_on_resume(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # Validation scores scripted by call; the validated policies are the agent's own.
    scores = iter([(0.5, 10.0), (1.0, 30.0), (1.0, 20.0), (0.0, np.inf), (0.8, 5.0), (0.9, 5.0)])
    seen: list[TrainedPolicy] = []

    def validate(
        config: RLConfig, action: str, fill: str, policy: TrainedPolicy, *rest: Any
    ) -> tuple[float, float]:
        assert rest == (3, 2000)  # select_episodes, select_seed: not the test seeds
        seen.append(policy)
        return next(scores)

    monkeypatch.setattr("learning.rl.train._evaluate", validate)
    config = _square_insert(
        tmp_path,
        agent=AgentConfig(mode="init", critic_hidden=32, batch_size=16),
        seed_frames=4,
        checkpoint_every=100,
        select_every=8,
        select_episodes=3,
    )
    result = train_rl(config)
    frames = [v["frame"] for v in result.validations]
    assert frames[0] == 0 and len(frames) == 4 and frames[-1] == result.frames
    assert [v["steps"] for v in result.validations] == [10.0, 30.0, 20.0, None]
    assert result.selected == frames[2]  # success ties go to the fewer steps
    deployed = TrainedPolicy.load(tmp_path / "rl" / "insert.pt")
    for chosen in (deployed, result.policy):
        for a, b in zip(
            chosen.network.state_dict().values(),
            seen[2].network.state_dict().values(),
            strict=True,
        ):
            assert torch.equal(a, b)
    last = TrainedPolicy.load(tmp_path / "rl" / "insert" / "last.pt")
    assert not torch.equal(last.network.mean.weight, deployed.network.mean.weight)

    longer = train_rl(dataclasses.replace(config, frames=40))  # validated twice more, worse
    assert len(longer.validations) == 6 and longer.selected == frames[2]
    again = TrainedPolicy.load(tmp_path / "rl" / "insert.pt")
    assert torch.equal(again.network.mean.weight, deployed.network.mean.weight)


def test_select_every_needs_validation_episodes() -> None:
    with pytest.raises(
        ValueError, match=r"RLConfig\.select_episodes = 0: at least 1 when select_every"
    ):
        RLConfig(bc=Path("bc"), select_every=100, select_episodes=0)


@pytest.mark.integration
def test_the_variant_reaches_the_workers_and_the_validations(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import learning.eval
    import learning.rl.train

    seen: dict[str, str] = {}

    class Stop(Exception):
        pass

    def scheduler(config: Any) -> None:
        seen["workers"] = config.variant
        raise Stop

    def evaluate(config: Any) -> None:
        seen["validation"] = config.variant
        raise Stop

    monkeypatch.setattr(learning.rl.train, "TampScheduler", scheduler)
    monkeypatch.setattr(learning.eval, "evaluate", evaluate)
    config = _square_insert(tmp_path, variant="broad")
    with pytest.raises(Stop):
        train_rl(config)
    with pytest.raises(Stop):
        learning.rl.train._evaluate(config, "insert", "scripted", _bc(), episodes=1)
    assert seen == {"workers": "broad", "validation": "broad"}
    # A task's variants are its world's: one it lacks is refused when the task is loaded.
    with pytest.raises(SkillError, match="has no variant 'wide'"):
        train_rl(_square_insert(tmp_path, variant="wide"))
    with pytest.raises(ValueError, match=r"RLConfig\.strategy = 'curious': one of permissive"):
        RLConfig(bc=Path("bc"), strategy="curious")
