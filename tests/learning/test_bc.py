"""Behaviour cloning: the dataset of one action's sections, training, the saved policy, resume."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import torch

from learning.bc import BCConfig, NetworkConfig, load_sections, train_bc
from learning.datasets import DemoWriter
from learning.features import Normalizer
from learning.policy import TrainedPolicy, load_skills
from learning.seeds import SeedRange, SeedRanges, spans
from skills.observation import ObservationSpec
from skills.registry import SkillRegistry
from tamp.errors import DatasetError, SkillError
from tamp.tasks import load_task
from tests.helpers import KEYS, synthetic_section


@pytest.fixture
def demos(tmp_path: Path) -> Path:
    path = tmp_path / "demos.hdf5"
    writer = DemoWriter(path, {"env_name": "square"})
    rng = np.random.default_rng(0)
    for _ in range(6):
        writer.add(synthetic_section(rng, 20))
    failed = synthetic_section(rng, 5)
    writer.add(dataclasses.replace(failed, success=False))
    return path


def _config(tmp_path: Path, data: Path, **changes: object) -> BCConfig:
    options: dict[str, object] = {
        "task": "square",
        "action": "insert",
        "data": (data,),
        "out": tmp_path / "policies",
        "steps": 200,
        "batch_size": 64,
        "checkpoint_every": 100,
        "network": NetworkConfig(hidden=32),
    }
    options.update(changes)
    return BCConfig(**options)  # type: ignore[arg-type]


def test_the_dataset_is_the_successful_sections_in_the_skills_layout(demos: Path) -> None:
    data = load_sections([demos], "insert")
    assert data.demos == 6 and data.size == 120
    assert data.spec == ObservationSpec(("o", "h"), relative=True)
    assert data.low_dim.shape == (120, 28 + 9) and data.actions.shape == (120, 7)
    assert load_sections([demos], "insert", successful_only=False).demos == 7
    assert load_sections([demos], "insert", max_demos=2).size == 40


def test_bad_data_names_the_file(demos: Path, tmp_path: Path) -> None:
    with pytest.raises(DatasetError, match="no successful sections of learned action 'hang'"):
        load_sections([demos], "hang")
    with pytest.raises(DatasetError, match=r"missing\.hdf5: no such demo file"):
        load_sections([tmp_path / "missing.hdf5"], "insert")
    junk = tmp_path / "junk.hdf5"
    junk.write_text("not hdf5")
    with pytest.raises(DatasetError, match=r"junk\.hdf5: cannot be read as HDF5"):
        load_sections([junk], "insert")


@pytest.mark.integration
def test_training_reduces_the_loss_and_writes_its_log(demos: Path, tmp_path: Path) -> None:
    config = _config(tmp_path, demos)
    data = load_sections([demos], "insert", history=config.history)
    torch.manual_seed(0)
    untrained = TrainedPolicy.create(
        "square", "insert", data.spec, *(_norms(data)), config.network, config.history
    )
    before = _nll(untrained, data)
    result = train_bc(config)
    after = _nll(result.policy, data)
    assert after < before - 1.0, (before, after)
    folder = config.out / "insert"
    assert (config.out / "insert.pt").is_file() and (folder / "checkpoint.pt").is_file()
    assert (folder / "curves.png").stat().st_size > 1000
    rows = (folder / "log.csv").read_text().splitlines()
    assert rows[0].startswith("step,loss") and len(rows) == 1 + 200 // 50
    # The policy file records the seeds it was trained on: its sections' episodes.
    deployed = TrainedPolicy.load(config.out / "insert.pt")
    assert deployed.seeds == SeedRanges(trained=spans(data.seeds)) and data.seeds


def _norms(data):  # type: ignore[no-untyped-def]
    from learning.features import Normalizer

    return Normalizer.fit(data.low_dim), Normalizer.fit(data.actions)


def _nll(policy: TrainedPolicy, data) -> float:  # type: ignore[no-untyped-def]
    with torch.no_grad():
        low_dim = torch.from_numpy(policy.observations.apply(data.low_dim))
        actions = torch.from_numpy(policy.actions.apply(data.actions))
        return float(policy.network.nll(low_dim, actions))


def test_a_saved_policy_reloads_and_acts_identically(demos: Path, tmp_path: Path) -> None:
    result = train_bc(_config(tmp_path, demos, steps=50))
    again = TrainedPolicy.load(tmp_path / "policies" / "insert.pt", action="insert")
    data = load_sections([demos], "insert")
    rng = np.random.default_rng(1)
    for _ in range(5):
        observation = {k: rng.normal(size=n).astype(np.float32) for k, n in KEYS.items()}
        first, second = result.policy.act([observation]), again.act([observation])
        assert first.shape == (7,) and np.all(np.abs(first) <= 1.0)
        assert np.array_equal(first, second)
        drawn = [p.act([observation], np.random.default_rng(3)) for p in (result.policy, again)]
        assert np.array_equal(*drawn) and not np.array_equal(drawn[0], first)
    assert again.spec == data.spec and again.spec.relative
    state = again.state()
    del state["spec"]["relative"]  # as policies saved before the option was written
    assert not TrainedPolicy.from_state(state).spec.relative


def test_a_policy_refuses_to_load_for_another_action_or_task(demos: Path, tmp_path: Path) -> None:
    train_bc(_config(tmp_path, demos, steps=10))
    path = tmp_path / "policies" / "insert.pt"
    with pytest.raises(
        SkillError,
        match=r"insert.pt: this policy was trained for learned action 'insert' of task 'square', not for 'hang'",
    ):
        TrainedPolicy.load(path, action="hang")
    with pytest.raises(SkillError, match="trained on task 'square', not 'tool_hang'"):
        TrainedPolicy.load(path, action="insert", task="tool_hang")
    junk = tmp_path / "junk.pt"
    torch.save({"weights": 1}, junk)
    with pytest.raises(SkillError, match=r"junk\.pt: not a policy file of this stack"):
        TrainedPolicy.load(junk)


class _Interrupted(Exception):
    pass


def _interrupt_at(at: int) -> Callable[[int, dict[str, float]], None]:
    def progress(step: int, row: dict[str, float]) -> None:
        if step == at:
            raise _Interrupted

    return progress


def test_training_leaves_the_callers_torch_rng_as_it_found_it(demos: Path, tmp_path: Path) -> None:
    torch.manual_seed(123)
    before = torch.get_rng_state()
    train_bc(_config(tmp_path, demos, steps=10))
    assert torch.equal(torch.get_rng_state(), before)


@pytest.mark.integration
@pytest.mark.parametrize("schedule", ["constant", "cosine"])
def test_a_resumed_run_ends_where_an_uninterrupted_one_does(
    demos: Path, tmp_path: Path, schedule: str
) -> None:
    straight = train_bc(_config(tmp_path / "a", demos, lr_schedule=schedule))
    with pytest.raises(_Interrupted):  # killed between checkpoints: steps 101-130 are lost
        train_bc(_config(tmp_path / "b", demos, lr_schedule=schedule), _interrupt_at(130))
    resumed = train_bc(_config(tmp_path / "b", demos, lr_schedule=schedule))
    assert resumed.resumed_from == 100 and resumed.steps == 200
    for a, b in zip(
        straight.policy.network.state_dict().values(),
        resumed.policy.network.state_dict().values(),
        strict=True,
    ):
        assert torch.equal(a, b)
    rows = (tmp_path / "b" / "policies" / "insert" / "log.csv").read_text().splitlines()
    assert [r.split(",")[0] for r in rows[1:]] == ["50", "100", "150", "200"]
    seconds = [float(r.rsplit(",", 1)[1]) for r in rows[1:]]
    assert seconds == sorted(seconds)  # the clock runs on from the checkpoint's


def test_an_unknown_schedule_is_refused_with_the_known_ones(demos: Path, tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="constant, cosine"):
        _config(tmp_path, demos, lr_schedule="linear")


@pytest.mark.parametrize(("option", "value"), [("lr", 0.0), ("lr", -1.0), ("weight_decay", -0.1)])
def test_a_rate_out_of_range_is_refused_by_name(
    demos: Path, tmp_path: Path, option: str, value: float
) -> None:
    with pytest.raises(ValueError, match=rf"BCConfig\.{option} = {value}: "):
        _config(tmp_path, demos, **{option: value})


def test_a_checkpoint_of_another_action_is_not_resumed(demos: Path, tmp_path: Path) -> None:
    train_bc(_config(tmp_path, demos, steps=10))
    checkpoint = tmp_path / "policies" / "insert" / "checkpoint.pt"
    state = torch.load(checkpoint, weights_only=True)
    state["action"] = "hang"
    torch.save(state, checkpoint)
    with pytest.raises(SkillError, match="a checkpoint of square hang"):
        train_bc(_config(tmp_path, demos, steps=20))


def test_an_image_policy_trains_through_the_drq_encoder(tmp_path: Path) -> None:
    path = tmp_path / "images.hdf5"
    writer = DemoWriter(path, {"env_name": "square"})
    rng = np.random.default_rng(2)
    for _ in range(3):
        writer.add(synthetic_section(rng, 8, image=16))
    result = train_bc(_config(tmp_path, path, steps=20, batch_size=8))
    assert result.policy.spec.camera == "wrist" and result.policy.spec.image_size == 16
    assert result.policy.network.encoder is not None
    observation = {k: np.zeros(n, np.float32) for k, n in KEYS.items()}
    observation["wrist_image"] = np.zeros((16, 16, 3), np.uint8)
    assert result.policy.act([observation]).shape == (7,)


def test_a_policy_folder_registers_its_actions_or_names_the_missing_ones(
    demos: Path, tmp_path: Path
) -> None:
    train_bc(_config(tmp_path, demos, steps=10))
    registry = load_skills(tmp_path / "policies", load_task("square"))
    assert registry.learned_actions == ("insert",)
    assert registry.learned("insert").observation == ObservationSpec(("o", "h"), relative=True)
    (tmp_path / "empty").mkdir()
    with pytest.raises(
        SkillError,
        match=r"no trained policy for learned action\(s\) insert, hang of task 'tool_hang'",
    ):
        load_skills(tmp_path / "empty", load_task("tool_hang"))
    fill = SkillRegistry()
    fill.register("insert", lambda section: None)  # type: ignore[arg-type,return-value]
    fill.register("hang", lambda section: None)  # type: ignore[arg-type,return-value]
    filled = load_skills(tmp_path / "empty", load_task("tool_hang"), fill)
    assert filled.learned_actions == ("insert", "hang")
    with pytest.raises(SkillError, match="no such folder of trained policies"):
        load_skills(tmp_path / "nowhere", load_task("square"))


def test_inputs_far_off_the_demos_are_clipped_at_ten_deviations() -> None:
    from tests.helpers import untrained_square_policy

    policy = untrained_square_policy()
    observation = {
        "eef_pos": np.zeros(3, np.float32),
        "eef_quat": np.array([0, 1, 0, 0], np.float32),
        "gripper": np.array([0.02], np.float32),
        "o_pos": np.zeros(3, np.float32),
        "o_quat": np.array([1, 0, 0, 0], np.float32),
        "h_pos": np.zeros(3, np.float32),
        "h_quat": np.array([1, 0, 0, 0], np.float32),
    }
    far = dict(observation, gripper=np.array([1e6], np.float32))
    edge = dict(observation, gripper=np.array([10.0], np.float32))  # well past 10 deviations
    low_dim, _ = policy.inputs([far])
    assert float(low_dim.abs().max()) == 10.0
    assert np.array_equal(policy.act([far]), policy.act([edge]))


@pytest.mark.integration
def test_the_candidate_that_validates_best_is_deployed_and_not_validated_again(
    demos: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import learning.bc.train as training

    validated: list[tuple[Path, int, int]] = []

    def validate(config: BCConfig) -> dict[str, float]:
        validated.append((config.out, config.eval_episodes, config.eval_seed))
        # beside the policy it will be deployed with
        assert (config.out / "place.pt").read_bytes() == sibling.read_bytes()
        return {"eval_success": {0: 0.5, 1: 0.9, 2: 0.9}[config.seed], "eval_steps": 30.0}

    monkeypatch.setattr(training, "_evaluate", validate)
    config = _config(tmp_path, demos, steps=20, candidates=3, select_episodes=7)
    sibling = config.out / "place.pt"  # another learned action's policy (its bytes only matter)
    sibling.parent.mkdir(parents=True)
    sibling.write_bytes(b"first")
    result = train_bc(config)
    folder = config.out / "insert"
    assert validated == [(folder / f"seed-{k}", 7, 2000) for k in range(3)]
    assert [row["success"] for row in result.selection] == [0.5, 0.9, 0.9]
    assert result.policy.seeds.selected == (SeedRange(2000, 2006, "validation"),)
    chosen = TrainedPolicy.load(folder / "seed-1" / "insert.pt")  # the first of the tie
    deployed = TrainedPolicy.load(config.out / "insert.pt")
    for a, b in zip(
        chosen.network.state_dict().values(), deployed.network.state_dict().values(), strict=True
    ):
        assert torch.equal(a, b)
    validated.clear()  # run again: trained and validated already, nothing is redone
    again = train_bc(config)
    assert validated == [] and again.selection == result.selection
    # Other validation settings validate again, and so does another policy beside it.
    train_bc(dataclasses.replace(config, select_seed=2100))
    assert [seed for _, _, seed in validated] == [2100] * 3
    sibling.write_bytes(b"second")
    train_bc(dataclasses.replace(config, select_seed=2100))
    assert len(validated) == 6


@pytest.mark.integration
def test_a_candidate_is_validated_on_whole_task_rollouts(demos: Path, tmp_path: Path) -> None:
    """The real validation: Square with this (poorly trained) insert and the scripted others."""
    config = _config(tmp_path, demos, steps=20, candidates=2, select_episodes=1)
    result = train_bc(config)
    assert [row["seed"] for row in result.selection] == [0, 1]
    assert all(row["success"] in (0.0, 1.0) for row in result.selection)  # one rollout each
    assert (config.out / "insert.pt").is_file()


# -- issue 47: what a run is given, and what it saves --


def test_a_diverging_loss_stops_the_run_and_saves_nothing_non_finite(
    demos: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from learning.network import GaussianPolicyNet

    calls = {"n": 0}
    nll = GaussianPolicyNet.nll

    def diverging(self: GaussianPolicyNet, *args: object) -> torch.Tensor:
        calls["n"] += 1
        loss = nll(self, *args)  # type: ignore[arg-type]
        return loss * float("nan") if calls["n"] > 120 else loss

    monkeypatch.setattr(GaussianPolicyNet, "nll", diverging)
    config = _config(tmp_path, demos)
    with pytest.raises(SkillError, match=r"the loss is nan at step 121; .* after step 100"):
        train_bc(config)
    policy = TrainedPolicy.load(config.out / "insert.pt")  # the checkpoint of step 100, finite
    assert not policy.nonfinite()


def test_a_policy_with_non_finite_weights_is_never_saved_or_loaded(tmp_path: Path) -> None:
    spec = ObservationSpec(("o", "h"))
    policy = TrainedPolicy.create(
        "square",
        "insert",
        spec,
        Normalizer(np.zeros(28, np.float32), np.ones(28, np.float32)),
        Normalizer(np.zeros(7, np.float32), np.ones(7, np.float32)),
        NetworkConfig(hidden=8),
        0,
    )
    good = tmp_path / "good.pt"
    policy.save(good)
    with torch.no_grad():
        next(policy.network.parameters()).fill_(float("inf"))
    with pytest.raises(SkillError, match=r"bad\.pt: not saved: its network's .* is not finite"):
        policy.save(tmp_path / "bad.pt")
    assert not (tmp_path / "bad.pt").exists()
    state = torch.load(good, weights_only=True)
    state["actions"]["std"][0] = float("nan")
    torch.save(state, tmp_path / "nan.pt")
    with pytest.raises(SkillError, match="its actions normalisation is not finite"):
        TrainedPolicy.load(tmp_path / "nan.pt")
    del state["weights"]
    torch.save(state, tmp_path / "damaged.pt")
    with pytest.raises(SkillError, match=r"damaged\.pt: a damaged policy file \(KeyError"):
        TrainedPolicy.load(tmp_path / "damaged.pt")


def test_a_random_file_is_not_a_policy_and_says_so_in_a_line(tmp_path: Path) -> None:
    path = tmp_path / "insert.pt"
    path.write_bytes(np.random.default_rng(0).bytes(4096))
    with pytest.raises(SkillError) as caught:
        TrainedPolicy.load(path)
    message = str(caught.value)
    assert message.startswith(f"{path}: not a policy file (torch cannot read it")
    assert "weights_only" not in message and "\n" not in message


@pytest.mark.integration
def test_a_resume_under_other_settings_is_refused_by_name(demos: Path, tmp_path: Path) -> None:
    config = _config(tmp_path, demos, steps=100)
    train_bc(config)
    for change, named in (
        ({"lr": 3e-4}, "lr 0.001, not 0.0003"),
        ({"network": NetworkConfig(hidden=64)}, "network.hidden 32, not 64"),
        ({"max_demos": 3}, "max_demos None, not 3"),
    ):
        other = dataclasses.replace(config, steps=150, **change)  # type: ignore[arg-type]
        with pytest.raises(SkillError, match=rf"another run \(.*{named}.*\); .* or --restart"):
            train_bc(other)
    restarted = train_bc(dataclasses.replace(config, lr=3e-4, steps=120, restart=True))
    assert restarted.resumed_from == 0 and restarted.steps == 120
    resumed = train_bc(dataclasses.replace(config, lr=3e-4, steps=150))  # same settings: resumes
    assert resumed.resumed_from == 120
