"""Evaluation: the paper's metrics over seeded episodes, the same however many workers."""

from __future__ import annotations

import importlib

import pytest

from learning.episode import EpisodeConfig
from learning.eval import EvalConfig, evaluate, markdown_table
from learning.eval.evaluate import summarize
from tamp.execution import RunConfig


@pytest.mark.integration
def test_two_workers_give_the_numbers_one_gives() -> None:
    config = EvalConfig(task="square", episodes=2, seed=1000)
    alone = evaluate(config)
    shared = evaluate(EvalConfig(task="square", episodes=2, seed=1000, workers=2))
    assert alone.successes == 2 and alone.sections["insert"].attempts == 2
    assert alone.to_json()["sections"] == shared.to_json()["sections"]
    strip = ("seconds", "planning_seconds", "total_planning_seconds")
    for a, b in zip(alone.runs, shared.runs, strict=True):
        assert {k: v for k, v in a.items() if k not in strip} == {
            k: v for k, v in b.items() if k not in strip
        }


def test_evaluation_counts_planning_budgets_unless_told_to_time_them(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    module = importlib.import_module("learning.eval.evaluate")  # the name `evaluate` is shadowed
    seen: list[RunConfig] = []

    def episode(config: EpisodeConfig) -> dict[str, object]:
        seen.append(config.run)
        return _run(config.seed, True, [("insert", True, 10)])

    monkeypatch.setattr(module, "_episode", episode)
    evaluate(EvalConfig(task="square", episodes=1))
    evaluate(EvalConfig(task="square", episodes=1, counted=False))
    timed = RunConfig(retry_learned=False)
    assert seen == [timed.counted(), timed]


def _run(seed: int, success: bool, steps: list[tuple[str, bool, int]]) -> dict[str, object]:
    return {
        "seed": seed,
        "success": success,
        "outcome": "success" if success else "action failed",
        "reason": "" if success else f"{steps[-1][0]}: the step limit was reached",
        "handoffs": [{"action": a, "success": s, "steps": n} for a, s, n in steps],
    }


def test_steps_count_the_successful_rollouts_and_sections() -> None:
    runs = [
        _run(0, True, [("insert", True, 10), ("hang", True, 30)]),
        _run(1, False, [("insert", True, 20), ("hang", False, 100)]),
        _run(2, False, [("insert", False, 100)]),
    ]
    result = summarize("tool_hang", "bc", runs)  # type: ignore[arg-type]
    assert result.success_rate == 1 / 3 and result.mean_steps == 40.0
    assert result.sections["insert"].success_rate == 2 / 3
    assert result.sections["insert"].mean_steps == 15.0
    assert result.sections["hang"].mean_steps == 30.0
    table = markdown_table([result])
    assert "| tool_hang | bc | 33.3% (1/3) | 40.0 |" in table
    assert "insert 67% (2/3), 15.0; hang 50% (1/2), 30.0" in table
    assert result.failures() == [
        {"seed": 1, "outcome": "action failed", "reason": "hang: the step limit was reached"},
        {"seed": 2, "outcome": "action failed", "reason": "insert: the step limit was reached"},
    ]
