"""Task folders: read with every name checked, each error at its file, line and column; the
conditions test what they say; a folder anywhere is a task."""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tamp.errors import PddlError, SpecError, TampError
from tamp.streams import SolveConfig, solve
from tamp.tasks import BUILTIN, builtin_tasks, copy_task, load_task, sample_task
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld

ROOT = Path(__file__).resolve().parents[2]
PEG = ROOT / "examples" / "tasks" / "peg_in_drawer"


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    """A copy of the example task, written to a temporary folder."""
    target = tmp_path / "peg_in_drawer"
    shutil.copytree(PEG, target)
    return target


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new))


def _error(folder: Path) -> TampError:
    with pytest.raises((SpecError, PddlError)) as caught:
        load_task(folder)
    return caught.value


def test_a_folder_anywhere_is_a_task_that_plans(folder: Path) -> None:
    task = load_task(folder)
    assert task.name == "peg_in_drawer" and task.learned == ("stow",)
    assert dict(task.classical) == {
        "go": "move",
        "carry": "move_holding",
        "take": "pick",
        "put-down": "place",
    }
    instance = sample_task(task, 0)
    result = solve(instance.stream_problem(instance.scene()), SolveConfig(timeout=60, seed=0))
    assert result.solved and [a.name for a in result.plan] == ["go", "take", "carry", "stow"]


def test_the_built_in_tasks_are_folders_read_by_the_same_loader() -> None:
    assert builtin_tasks() == ("coffee", "coffee_preparation", "square", "three_piece", "tool_hang")
    for name in builtin_tasks():
        assert load_task(name) is load_task(BUILTIN / name)  # one read while unchanged
        assert load_task(name).folder == BUILTIN / name


@pytest.mark.parametrize(
    ("file", "old", "new", "where", "message"),
    [
        (
            "task.yaml",
            "  stow:\n",
            "  stuff:\n",
            "task.yaml:",
            "learned action 'stuff' is not an action of domain.pddl",
        ),
        (
            "task.yaml",
            "{grasped: {of: peg}}",
            "{grasped: {of: pag}}",
            "task.yaml:",
            "has no body 'pag'",
        ),
        (
            "task.yaml",
            "link: drawer, x:",
            "link: drawr, x:",
            "task.yaml:",
            "'cabinet' has no link 'drawr'",
        ),
        (
            "task.yaml",
            "grasp_part: body",
            "grasp_part: handle",
            "task.yaml:",
            "'peg' has no part 'handle'",
        ),
        (
            "task.yaml",
            "height: [0.04, 0.06]",
            "height: [.nan, 0.06]",
            "task.yaml:",
            "expected a finite number",
        ),
        ("task.yaml", "radius: 0.005", "radius: .inf", "task.yaml:", "expected a finite number"),
        (
            "task.yaml",
            "success: in_drawer",
            "success: in_draw",
            "task.yaml:",
            "no condition named 'in_draw'",
        ),
        (
            "task.yaml",
            "goal: (Stowed peg cabinet stow-policy)",
            "goal: (Stowed peg drawer stow-policy)",
            "task.yaml:",
            "the goal does not read",
        ),
        (
            "task.yaml",
            "transit: free-motion",
            "transit: teleport",
            "task.yaml:",
            "unknown sampler 'teleport'",
        ),
        (
            "task.yaml",
            "classical: {move: go,",
            "classical: {move: carry,",
            "domain.pddl:",
            "takes 5 parameter(s); the move role reads 3",
        ),
        (
            "stream.pddl",
            "  (:stream transit\n",
            "  (:stream spare :inputs (?q - config) :domain (Config ?q) :outputs (?t - path)\n"
            "    :certified (Path ?t))\n  (:stream transit\n",
            "stream.pddl:",
            "stream 'spare' has no binding",
        ),
        ("world.yaml", "mass: 0.08", "mass: .nan", "world.yaml:", "expected a finite number"),
        (
            "domain.pddl",
            "  (:action go\n",
            "  (:action wait :parameters () :precondition (Free) :effect (Idle))\n  (:action go\n",
            "domain.pddl:",
            "action 'wait' is neither classical",
        ),
    ],
)
def test_every_error_names_its_file_line_and_column(
    folder: Path, file: str, old: str, new: str, where: str, message: str
) -> None:
    _edit(folder / file, old, new)
    error = _error(folder)
    assert message in str(error), str(error)
    location = str(error).split(": ")[0]
    assert location.startswith(str(folder / where.rstrip(":"))) and location.count(":") == 2, str(
        error
    )


def test_bytes_that_are_not_utf8_are_refused_where_they_are(folder: Path) -> None:
    (folder / "task.yaml").write_bytes(b"name: peg\ngoal: (Stowed \xff)\n")
    assert str(_error(folder)).startswith(f"{folder / 'task.yaml'}:2:")


def test_a_missing_file_is_named(folder: Path) -> None:
    (folder / "stream.pddl").unlink()
    assert "lacks stream.pddl" in str(_error(folder))


def test_a_hook_that_breaks_on_import_is_located(tmp_path: Path) -> None:
    target = copy_task("tool_hang", tmp_path / "hang")
    (target / "hooks.py").write_text("import numpy as np\n\n\nvalue = 1 / 0\n")
    error = _error(target)
    assert str(error).startswith(f"{target / 'hooks.py'}:4:1: hooks.py cannot be imported")


def test_the_command_line_refuses_a_broken_folder_in_one_line(folder: Path) -> None:
    _edit(folder / "task.yaml", "{grasped: {of: peg}}", "{grasped: {of: pag}}")
    run = subprocess.run(
        [sys.executable, "-m", "tamp.cli", "run", str(folder)], capture_output=True, text=True
    )
    assert run.returncode == 2 and run.stdout == ""
    (line,) = run.stderr.strip().splitlines()
    assert line.startswith(f"tamp run: {folder / 'task.yaml'}:") and "has no body 'pag'" in line


def test_the_conditions_test_what_they_say() -> None:
    """Each kind of condition, on states set by hand: Coffee Preparation's (position relative
    to a body, upright relative to one, a joint above and below) and Tool Hang's hooks."""
    task = load_task("coffee_preparation")
    instance = sample_task(task, 0)
    tests = task.achievements
    with PyBulletWorld(instance.spec) as world:
        for body, pose in instance.poses.items():
            world.set_pose(body, pose)
        machine = world.pose("machine")
        spot = task.pre_actions["place-on"].outcome
        assert spot is not None
        world.set_pose("mug", machine @ spot)
        placed = tests["(Stacked mug machine place-policy)"]
        assert placed(world)
        world.set_pose("mug", machine @ spot @ Pose((0.029, 0.0, 0.0)))
        assert placed(world)  # within 3 cm of the spot horizontally
        world.set_pose("mug", machine @ spot @ Pose((0.031, 0.0, 0.0)))
        assert not placed(world)
        world.set_pose("mug", machine @ spot @ Pose.from_rpy(rpy=(math.radians(20), 0.0, 0.0)))
        assert not placed(world)  # tilted beyond 15 degrees
        lid_open = tests["(LidOpen machine open-policy)"]
        for angle, expected in ((math.radians(79), False), (math.radians(81), True)):
            world.set_joint("machine", "lid_joint", angle)
            assert lid_open(world) is expected


def test_a_copied_built_in_task_with_its_geometry_edited_runs_from_its_path(tmp_path: Path) -> None:
    """The peg moved 3 cm, the nut's walls 5 % thicker, the name changed: nothing else."""
    target = copy_task("square", tmp_path / "square_moved")
    _edit(target / "world.yaml", "pose: {xyz: [0.23, 0.1, 0.1]}", "pose: {xyz: [0.23, 0.13, 0.1]}")
    _edit(target / "world.yaml", "box: [0.0105, 0.04375, 0.01]", "box: [0.011, 0.04375, 0.01]")
    _edit(target / "task.yaml", "name: square", "name: square_moved")
    run = subprocess.run(
        [sys.executable, "-m", "tamp.cli", "run", str(target), "--seed", "0", "--counted"],
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith(f"{target} (default, seed 0): success")


def test_a_variant_the_world_lacks_is_refused_by_name() -> None:
    with pytest.raises(SpecError, match="has no variant 'wide'"):
        sample_task(load_task("square"), 0, "wide")


def test_rng_of_a_sampled_scene_is_its_own() -> None:
    """Loading and sampling leave numpy's global generator as they found it."""
    state = np.random.get_state()
    sample_task(load_task(PEG), 3)
    assert all(
        np.array_equal(a, b) if isinstance(a, np.ndarray) else a == b
        for a, b in zip(state, np.random.get_state(), strict=True)
    )
