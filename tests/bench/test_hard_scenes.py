"""The hard motion suite's scenes: every one loads, its queries' ends put the grasp frame in
their targets free of collisions, and a malformed scene is refused where it is wrong."""

from __future__ import annotations

import shutil
from itertools import islice
from pathlib import Path

import numpy as np
import pytest

from tamp.bench import MotionBenchConfig, motion_benchmark
from tamp.bench.hard_scenes import SCENES, build, draw, load_scene, scene_names
from tamp.cli import main
from tamp.errors import SpecError
from tamp.kinematics import arm_motion_problem


def test_the_five_scenes_ship() -> None:
    assert scene_names() == ("bookshelf", "boxes", "cage", "slots", "under_table")


@pytest.mark.parametrize("name", scene_names())
def test_query_ends_reach_their_targets_free_of_collisions(name: str) -> None:
    scene = load_scene(name)
    kinematic = build(scene)
    targets = {t.name: t for t in scene.targets}
    rng = np.random.default_rng(0)
    for kind in ("free", "holding"):
        for query in islice(draw(scene, kinematic, kind, rng), 2):
            assert query.ends[0] != query.ends[1]
            with arm_motion_problem(kinematic.kinematics, attachment=query.attachment) as problem:
                assert problem.valid(np.array(query.start))
                assert problem.valid(np.array(query.goal))
            for q, end in zip((query.start, query.goal), query.ends, strict=True):
                X_WG = kinematic.kinematics.forward(q)
                target = targets[end]
                assert np.all(np.array(X_WG.xyz) >= np.array(target.low) - 1e-3)
                assert np.all(np.array(X_WG.xyz) <= np.array(target.high) + 1e-3)


def _copy(tmp_path: Path) -> Path:
    folder = tmp_path / "mine"
    shutil.copytree(SCENES / "boxes", folder)
    return folder


def test_a_scene_folder_of_ones_own_loads(tmp_path: Path) -> None:
    assert load_scene(_copy(tmp_path)).name == "mine"


@pytest.mark.parametrize(
    ("text", "where", "message"),
    [
        (
            "targets:\n  a: {x: [0, 1], y: [0, 1], z: [0, 1], rpy: [0, 0, 0]}\n",
            "2:3",
            "two targets",
        ),
        ("targets:\n  a: {x: [1, 0], y: [0, 1], z: [0, 1], rpy: [0, 0, 0]}\n", "2:10", "empty"),
        ("targets:\n  a: {x: [0, 1], y: [0, 1], z: [0, .nan], rpy: [0, 0, 0]}\n", "2:36", "finite"),
        ("targets:\n  a: {x: [0, 1], y: [0, 1], z: [0, 1], rpy: [0, 0]}\n", "2:45", "3 numbers"),
        (
            "targets:\n  a: {x: [0, 1], y: [0, 1], z: [0, 1], rpy: [0, 0, 0], yaw: 1}\n",
            "2:61",
            "yaw",
        ),
    ],
)
def test_a_malformed_targets_file_is_refused_where_it_is_wrong(
    tmp_path: Path, text: str, where: str, message: str
) -> None:
    folder = _copy(tmp_path)
    (folder / "targets.yaml").write_text(text)
    with pytest.raises(SpecError, match=message) as error:
        load_scene(folder)
    assert str(error.value.location).endswith(f"targets.yaml:{where}")


def test_an_unknown_scene_is_refused_before_any_work(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "motion", "--suite", "hard", "--scenes", "attic"]) == 2
    assert "no hard motion scene 'attic'" in capsys.readouterr().err


def test_the_hard_suite_reports_each_scene() -> None:
    config = MotionBenchConfig(
        suite="hard", scenes=("boxes",), queries=1, planners=("rrt-connect",)
    )
    result = motion_benchmark(config)
    scene = result["scenes"]["boxes"]
    assert set(scene["straight_free"]) == {"free", "holding"}
    summary = scene["planners"]["rrt-connect"]["all"]
    assert summary["queries"] == 2
    assert summary["in_collision"] == 0
    assert [run["ends"][0] != run["ends"][1] for run in result["runs"]["rrt-connect"]] == [
        True,
        True,
    ]
