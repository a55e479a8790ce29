"""The suite's task folders (examples/pddlstream: PDDLStream's examples in this project's format)
load, and their problems solve at small sizes, or are found to have no plan."""

from __future__ import annotations

from typing import Any

import pytest

from tamp.streams import SolveConfig, SolveStatus, load_task_directory, problem_names, solve
from tests.helpers import ROOT

FOLDERS = ROOT / "examples" / "pddlstream"

CASES: list[tuple[str, str, dict[str, Any], dict[str, Any]]] = [
    ("continuous_tamp", "tight", {"blocks": 2}, {}),
    ("continuous_tamp", "mirror", {"blocks": 1}, {}),
    ("continuous_tamp", "blocked", {"blocks": 3}, {}),
    ("continuous_tamp", "blocked_cost", {"blocks": 2}, {}),
    ("continuous_tamp", "dual", {"blocks": 2}, {}),
    ("continuous_tamp", "cook", {"blocks": 2, "seed": 3}, {}),
    ("continuous_tamp", "two_routes", {"blocks": 3}, {}),
    ("continuous_tamp", "unreliable", {"blocks": 1}, {}),
    ("discrete_tamp", "shift_one", {"blocks": 2}, {}),
    ("discrete_tamp", "shift_all", {"blocks": 2}, {}),
    ("blocksworld", "tower", {"blocks": 4}, {}),
    ("blocksworld_derived", "tower", {"blocks": 4}, {}),
    ("kitchen", "coffee", {}, {}),
    ("motion", "reach", {}, {"algorithm": "incremental", "success_cost": 1.25}),
    ("defer", "into_region", {}, {"deferred_streams": {"motion"}, "replan_after": {"pick"}}),
    ("fluent", "clean_and_cook", {}, {}),
    ("adl", "imply", {}, {}),
    ("counting", "large", {"n": 3}, {}),
    ("wild", "locations", {"count": 2}, {}),
]


@pytest.mark.parametrize(
    ("folder", "name", "arguments", "options"),
    CASES,
    ids=[f"{c[0]}/{c[1]}" for c in CASES],
)
def test_a_suite_problem_solves(
    folder: str, name: str, arguments: dict[str, Any], options: dict[str, Any]
) -> None:
    problem = load_task_directory(FOLDERS / folder, problem=name, arguments=arguments)
    config = SolveConfig(timeout=30, seed=0, **options)
    result = solve(problem, config)
    assert result.solved, result.reason
    if "deferred_streams" not in options:  # a deferred plan is checked after its replan
        assert all(not str(v).startswith("deferred") for a in result.plan for v in a.values)


@pytest.mark.parametrize(
    ("folder", "name"), [("continuous_tamp", "unsolvable"), ("discrete_tamp", "crowded")]
)
def test_an_unsolvable_suite_problem_is_found_infeasible(folder: str, name: str) -> None:
    problem = load_task_directory(FOLDERS / folder, problem=name)
    result = solve(problem, SolveConfig(timeout=30))
    assert result.status is SolveStatus.INFEASIBLE, result.reason
    assert result.trace.seconds["total"] < 5


def test_every_folder_has_a_problem_file_and_its_generators() -> None:
    folders = sorted(p for p in FOLDERS.iterdir() if p.is_dir())
    assert len(folders) == 11
    for folder in folders:
        files, generators = problem_names(folder)
        assert files == ["problem.pddl"] and generators, folder.name
        assert load_task_directory(folder).task.problem.goal is not None
        assert {c[1] for c in CASES if c[0] == folder.name} <= set(generators) | {
            "unsolvable",
            "crowded",
        }
