"""The seed protocol: every use has its own range, and nothing is measured on what trained it."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest

from learning.eval import EvalConfig, evaluate
from learning.features import Normalizer
from learning.network import NetworkConfig
from learning.policy import TrainedPolicy
from learning.seeds import (
    DEMONSTRATIONS,
    EVALUATION,
    RANGES,
    RL_TRAINING,
    VALIDATION,
    WORKER_SPAN,
    SeedRange,
    SeedRanges,
    check_disjoint,
    rl_worker_seed,
    spans,
    use_of,
)
from skills.observation import ObservationSpec
from tamp.cli import main
from tamp.errors import ConfigError, SeedError


def test_the_ranges_are_disjoint_and_cover_every_seed() -> None:
    for a, b in itertools.combinations(RANGES, 2):
        assert not a.overlaps(b), (a, b)
    ordered = sorted(RANGES)
    assert ordered[0].first == 0
    assert all(a.last + 1 == b.first for a, b in itertools.pairwise(ordered))
    assert (DEMONSTRATIONS.first, EVALUATION.first, VALIDATION.first) == (0, 1000, 2000)
    assert RL_TRAINING.first == 1_000_000


def test_each_rl_worker_plays_its_own_training_seeds() -> None:
    seeds = {w: [rl_worker_seed(w, k) for k in (0, 1, WORKER_SPAN - 1)] for w in range(4)}
    for worker, played in seeds.items():
        assert all(use_of(s) is RL_TRAINING for s in played)
        assert {(s - RL_TRAINING.first) // WORKER_SPAN for s in played} == {worker}
    with pytest.raises(ValueError):
        rl_worker_seed(0, WORKER_SPAN)


def test_spans_group_consecutive_seeds_of_one_use() -> None:
    got = spans([5, 3, 4, 999, 1000, 1001, 7])
    assert [(r.first, r.last, r.use) for r in got] == [
        (3, 5, "demonstrations"),
        (7, 7, "demonstrations"),
        (999, 999, "demonstrations"),
        (1000, 1001, "evaluation"),
    ]


def test_an_overlap_names_both_ranges() -> None:
    seen = SeedRanges(
        trained=(SeedRange(0, 199, "demonstrations"),),
        selected=(SeedRange(2000, 2019, "validation"),),
    )
    check_disjoint(SeedRange(1000, 1049), seen, "insert.pt")
    with pytest.raises(SeedError, match=r"2010-2059 overlap the validation 2000-2019 seeds "):
        check_disjoint(SeedRange(2010, 2059), seen, "insert.pt")
    assert SeedRanges.from_json(seen.to_json()) == seen


def test_a_collection_keeps_to_the_demonstration_seeds() -> None:
    from learning.datasets.collect import CollectConfig

    CollectConfig(seed=990, episodes=10)
    with pytest.raises(ConfigError, match=r"990-1000\) among the demonstrations 0-999"):
        CollectConfig(seed=990, episodes=11)


def _policy(folder: Path, seen: SeedRanges) -> Path:
    spec = ObservationSpec(("o", "h"), relative=True)
    size = 3 + 6 + 1 + 2 * 9 + 9
    zeros, ones = np.zeros(size, np.float32), np.ones(size, np.float32)
    policy = TrainedPolicy.create(
        "square",
        "insert",
        spec,
        Normalizer(zeros, ones),
        Normalizer(np.zeros(7, np.float32), np.ones(7, np.float32)),
        NetworkConfig(hidden=8),
    )
    policy.seeds = seen
    path = folder / "insert.pt"
    policy.save(path)
    return path


def test_an_evaluation_on_seeds_a_policy_has_seen_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Refused before any episode, exit 2, naming both ranges; the recorded ranges round-trip."""
    seen = SeedRanges(trained=(SeedRange(1000, 1149, "evaluation"),))
    path = _policy(tmp_path, seen)
    assert TrainedPolicy.load(path).seeds == seen
    code = main(["eval", "square", "--skills", str(tmp_path), "--episodes", "3"])
    error = capsys.readouterr().err
    assert code == 2 and error.startswith("tamp eval: ")
    assert "evaluation seeds 1000-1002 overlap the evaluation 1000-1149 seeds" in error
    assert str(path) in error and "trained on" in error


@pytest.mark.integration
def test_an_evaluation_records_the_ranges_it_used(tmp_path: Path) -> None:
    seen = SeedRanges(trained=(SeedRange(0, 9, "demonstrations"),))
    _policy(tmp_path, seen)
    result = evaluate(EvalConfig(task="square", skills=str(tmp_path), episodes=1, seed=1000))
    seeds = result.to_json()["seeds"]
    assert seeds["evaluated"] == {"use": "evaluated", "first": 1000, "last": 1000}
    assert SeedRanges.from_json(seeds["policies"]["insert"]) == seen
