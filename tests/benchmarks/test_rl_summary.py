"""benchmarks/rl_summary.py: the committed summary is current, and every result behind it keeps
to the protocol."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path
from types import ModuleType

import pytest

from learning.seeds import EVALUATION, SeedRange, SeedRanges

ROOT = Path(__file__).resolve().parents[2]


def _module(name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(name, ROOT / "benchmarks" / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def rl_summary() -> ModuleType:
    return _module("rl_summary")


def test_the_committed_summary_is_what_the_script_writes(rl_summary: ModuleType) -> None:
    # A result file added without the summary, or a summary edited by hand, fails here.
    assert rl_summary.render() == rl_summary.SUMMARY.read_text()


def test_every_result_keeps_to_the_protocol(rl_summary: ModuleType) -> None:
    """Its recipe is the manifest's, it evaluated seeds 1000.. for the recipe's episodes, and
    none of them is a seed its policies were trained or selected on."""
    import sys

    sys.path.insert(0, str(ROOT / "benchmarks"))
    protocol = _module("protocol")
    recipe, rows = protocol.load_manifest()
    for path in sorted(rl_summary.RESULTS.glob("*/*.json")):
        result = json.loads(path.read_text())
        row, method = result["row"], result["method"]
        assert result["recipe"] == protocol.cell_recipe(recipe, rows[row], method), path
        evaluation = result["evaluation"]
        assert evaluation["episodes"] == recipe["eval_episodes"], path
        seeds = evaluation["seeds"]
        evaluated = SeedRange.from_json(seeds["evaluated"])
        assert evaluated.first == EVALUATION.first and len(evaluated) == recipe["eval_episodes"]
        for policy in seeds["policies"].values():
            assert not any(evaluated.overlaps(s) for s in SeedRanges.from_json(policy).all), path
