"""benchmarks/rl_summary.py: the committed summary is current, and its sources are what it says."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def rl_summary() -> ModuleType:
    spec = importlib.util.spec_from_file_location(
        "rl_summary", ROOT / "benchmarks" / "rl_summary.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_committed_summary_is_what_the_script_writes(rl_summary: ModuleType) -> None:
    # A run kept in history but not in the summary, or a summary edited by hand, fails here.
    assert rl_summary.render() == rl_summary.SUMMARY.read_text()


def test_every_main_table_cell_is_50_rollouts(rl_summary: ModuleType) -> None:
    for task, method in rl_summary.CELLS:
        assert rl_summary.cell(task, method)["episodes"] == 50, (task, method)


def _runs(rl_summary: ModuleType, name: str) -> list[dict[str, Any]]:
    runs: list[dict[str, Any]] = json.loads((rl_summary.HISTORY / name).read_text())["runs"]
    return runs


def test_held_out_pairs_play_the_same_new_seeds_of_their_task(rl_summary: ModuleType) -> None:
    for key, seeds, bc, spire in rl_summary.HELD_OUT:
        task, _, variant = key.partition("-")
        first, last = (int(s) for s in seeds.split("-"))
        assert first >= 1050, key  # after the main table's 1000-1049
        for name in (bc, spire):
            runs = _runs(rl_summary, name)
            assert [r["seed"] for r in runs] == list(range(first, last + 1)), name
            assert {(r["task"], r["variant"]) for r in runs} == {(task, variant or "default")}, name
