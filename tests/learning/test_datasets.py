"""Demonstration files: robomimic's layout, read back intact, one setting per file, atomic
under a kill; counted collection repeats itself."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import pytest

from learning.datasets import DemoWriter, read_demos
from learning.datasets.collect import CollectConfig, collect
from learning.datasets.hdf5 import Demo, recorded_env_args, recorded_seeds
from tamp.errors import DatasetError
from tamp.execution import RunConfig

ROOT = Path(__file__).resolve().parents[2]


def _demo(steps: int, action: str = "insert", success: bool = True) -> Demo:
    rng = np.random.default_rng(steps)
    return Demo(
        action=action,
        section=0,
        task="square",
        seed=steps,
        success=success,
        observations={
            "eef_pos": rng.normal(size=(steps + 1, 3)).astype(np.float32),
            "wrist_image": rng.integers(0, 255, (steps + 1, 8, 8, 3), dtype=np.uint8),
        },
        actions=rng.uniform(-1, 1, (steps, 7)),
        rewards=np.r_[np.zeros(steps - 1), 1.0],
        dones=np.r_[np.zeros(steps - 1, dtype=bool), True],
        states=rng.normal(size=(steps, 16)),
    )


def test_demos_round_trip_in_robomimics_layout(tmp_path: Path) -> None:
    path = tmp_path / "demos.hdf5"
    writer = DemoWriter(path, {"env_name": "square"})
    first, second = _demo(5), _demo(3, action="close", success=False)
    assert writer.add(first) == "demo_0" and writer.add(second) == "demo_1"
    with h5py.File(path, "r") as f:
        assert f["data"].attrs["total"] == 8
        assert f["data/demo_0/obs/eef_pos"].shape == (5, 3)
        assert f["data/demo_0/next_obs/eef_pos"].shape == (5, 3)
        assert f["data/demo_0/actions"].shape == (5, 7)
        assert [n.decode() for n in f["mask/insert"][()]] == ["demo_0"]
        assert [n.decode() for n in f["mask/success"][()]] == ["demo_0"]
    again = read_demos(path)
    assert [d.action for d in again] == ["insert", "close"]
    for a, b in zip(again, [first, second], strict=True):
        assert np.array_equal(a.actions, b.actions) and np.array_equal(a.states, b.states)
        for key in b.observations:
            assert np.array_equal(a.observations[key], b.observations[key])
    assert DemoWriter(path, {"env_name": "square"}).count == 2  # reopened, appended to
    assert recorded_seeds(path) == {5, 3}  # where an interrupted collection goes on from


def test_appending_under_another_setting_is_refused_and_the_file_kept(tmp_path: Path) -> None:
    path = tmp_path / "demos.hdf5"
    DemoWriter(path, {"env_name": "square", "planning": "timed"}).add(_demo(3))
    before = path.read_bytes()
    with pytest.raises(DatasetError, match=r"demos\.hdf5: .*planning 'timed', not 'counted'"):
        DemoWriter(path, {"env_name": "square", "planning": "counted"})
    assert path.read_bytes() == before
    # A file from before a key was recorded does not learn it from a later append.
    old = tmp_path / "old.hdf5"
    DemoWriter(old, {"env_name": "square"}).add(_demo(3))
    DemoWriter(old, {"env_name": "square", "planning": "counted"}).add(_demo(4))
    assert recorded_env_args(old) == {"env_name": "square"}


def test_a_file_that_cannot_be_created_is_refused_by_name(tmp_path: Path) -> None:
    (tmp_path / "folder").write_text("a file, not a folder")
    with pytest.raises(DatasetError, match=r"folder/demos\.hdf5: cannot be written: "):
        DemoWriter(tmp_path / "folder" / "demos.hdf5", {"env_name": "square"})


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (None, "no such demo file"),
        (b"junk", "cannot be read as HDF5"),
        ("empty", "not a demo file"),
    ],
)
def test_what_is_not_a_demo_file_is_refused_by_name(
    tmp_path: Path, content: bytes | str | None, message: str
) -> None:
    path = tmp_path / "demos.hdf5"
    if content == "empty":
        h5py.File(path, "w").close()
    elif isinstance(content, bytes):
        path.write_bytes(content)
    for read in (read_demos, recorded_seeds, recorded_env_args):
        with pytest.raises(DatasetError, match=rf"demos\.hdf5: {message}"):
            read(path)


@pytest.mark.integration
def test_a_counted_collection_records_it_and_repeats_itself(tmp_path: Path) -> None:
    runs = []
    for name in ("a", "b"):
        config = CollectConfig(task="square", episodes=1, out=tmp_path / f"{name}.hdf5")
        collect(replace(config, run=RunConfig().counted()))
        assert recorded_env_args(config.out)["planning"] == "counted"
        runs.append(read_demos(config.out))
    first, second = runs
    assert [d.action for d in first] == ["insert"]
    for a, b in zip(first, second, strict=True):
        assert np.array_equal(a.actions, b.actions) and np.array_equal(a.states, b.states)


def test_a_demo_with_mismatched_lengths_is_refused() -> None:
    demo = _demo(4)
    with pytest.raises(ValueError, match="observation 'eef_pos': 4 entries for 4 steps"):
        Demo(**{**demo.__dict__, "observations": {"eef_pos": np.zeros((4, 3))}})


@pytest.mark.integration
@pytest.mark.timeout(240)
def test_a_killed_collection_leaves_a_readable_file(tmp_path: Path) -> None:
    path = tmp_path / "demos.hdf5"
    command = [sys.executable, "-m", "tamp.cli", "collect", "square", "--episodes", "20"]
    process = subprocess.Popen(
        [*command, "--out", str(path)],
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        deadline = time.monotonic() + 200
        while time.monotonic() < deadline:
            if path.exists() and DemoWriter(path, {}).count >= 1:
                break
            time.sleep(0.2)
        time.sleep(1.0)  # somewhere in the next episode, maybe mid-write
    finally:
        os.kill(process.pid, signal.SIGKILL)
        process.wait()
    demos = read_demos(path)
    assert len(demos) >= 1
    assert recorded_env_args(path)["planning"] == "timed"  # tamp collect's default
    for demo in demos:
        assert (
            demo.action == "insert"
            and len(demo.actions) == demo.observations["eef_pos"].shape[0] - 1
        )


# -- damaged files: one validator names the file, the demo and the dataset (issue 47) --


def _written(tmp_path: Path, *demos: Demo) -> Path:
    path = tmp_path / "demos.hdf5"
    writer = DemoWriter(path, {"env_name": "square"})
    for demo in demos or (_demo(4),):
        writer.add(demo)
    return path


def _damage(path: Path, change: Any) -> None:
    with h5py.File(path, "a") as f:
        change(f)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (
            lambda f: f["data/demo_0/actions"].__setitem__((1, 2), np.nan),
            r"'actions' is not finite at \(1, 2\)",
        ),
        (
            lambda f: f["data/demo_0/obs/eef_pos"].__setitem__((0, 0), np.inf),
            r"'eef_pos' is not finite",
        ),
        (
            lambda f: f["data/demo_0"].__delitem__("actions"),
            r"demo demo_0 has no dataset 'actions'",
        ),
        (
            lambda f: f["data/demo_0"].__delitem__("next_obs"),
            r"demo demo_0 has no 'next_obs' group",
        ),
        (
            lambda f: f["data/demo_0"].attrs.__delitem__("seed"),
            r"demo demo_0 has no attribute 'seed'",
        ),
        (
            lambda f: f["data/demo_0"].attrs.__setitem__("seed", "three"),
            r"attribute 'seed' is 'three'",
        ),
        (lambda f: f["data/demo_0"].attrs.__setitem__("num_samples", 9), r"num_samples is 9 but"),
        (
            lambda f: (
                f["data/demo_0"].__delitem__("rewards"),
                f["data/demo_0"].create_dataset("rewards", data=np.zeros(2)),
            ),
            r"'rewards' has shape \(2,\) for 4 steps",
        ),
        (
            lambda f: (
                f["data/demo_0"].__delitem__("actions"),
                f["data/demo_0"].create_dataset("actions", data=np.zeros((4, 6))),
            ),
            r"'actions' has shape \(4, 6\), not \(T, 7\)",
        ),
        (
            lambda f: (
                f["data/demo_0/obs"].__delitem__("eef_pos"),
                f["data/demo_0/obs"].create_dataset("eef_pos", data=np.zeros((3, 3))),
            ),
            r"obs/eef_pos has shape \(3, 3\)",
        ),
        (
            lambda f: (
                f["data/demo_0"].__delitem__("states"),
                f["data/demo_0"].create_dataset("states", data=np.array([b"x"] * 4)),
            ),
            r"'states' holds \|S1, not numbers",
        ),
        (
            lambda f: (
                f["mask"].__delitem__("insert"),
                f["mask"].create_dataset("insert", data=np.array([b"demo_7"])),
            ),
            r"a mask names demo_7",
        ),
    ],
)
def test_a_damaged_demo_file_is_refused_naming_the_demo_and_the_dataset(
    tmp_path: Path, change: Any, message: str
) -> None:
    from learning.bc.data import read_sections

    path = _written(tmp_path)
    _damage(path, change)
    with pytest.raises(DatasetError, match=message) as caught:
        read_sections(path, "insert", successful_only=False)
    assert str(caught.value).startswith(f"{path}: ")


def test_a_stale_partial_is_never_merged(tmp_path: Path) -> None:
    """A kill during a file's first write leaves its .partial; the next collection starts its own."""
    stale = _written(tmp_path / "old", _demo(3), _demo(5))
    path = tmp_path / "demos.hdf5"
    (tmp_path / "demos.hdf5.partial").write_bytes(stale.read_bytes())  # valid, and another run's
    DemoWriter(path, {"env_name": "square"}).add(_demo(4))
    assert [d.seed for d in read_demos(path)] == [4]
    (tmp_path / "demos.hdf5.partial").write_bytes(b"corrupt")  # and a damaged one
    DemoWriter(path, {"env_name": "square"}).add(_demo(6))
    assert [d.seed for d in read_demos(path)] == [4, 6]


def test_a_killed_episode_is_forgotten_and_a_whole_one_kept(tmp_path: Path) -> None:
    path = _written(tmp_path, _demo(3), _demo(4), _demo(3, action="close"))
    writer = DemoWriter(path, {"env_name": "square"})
    writer.episode_done(4)
    assert writer.episodes == {4}
    assert writer.forget(3) == 2
    demos = read_demos(path)
    assert [(d.seed, d.action) for d in demos] == [(4, "insert")]
    with h5py.File(path, "r") as f:
        assert sorted(f["data"]) == ["demo_0"] and f["data"].attrs["total"] == 4
        assert [n.decode() for n in f["mask/insert"][()]] == ["demo_0"]


@pytest.mark.integration
def test_a_second_collection_into_a_file_writes_no_seed_twice(tmp_path: Path) -> None:
    config = replace(
        CollectConfig(task="square", episodes=2, out=tmp_path / "demos.hdf5"),
        run=RunConfig().counted(),
    )
    collect(config)
    again = collect(replace(config, episodes=3))
    assert again["episodes"] == 1 and again["already_in_file"] == ["0-1"]
    assert sorted(d.seed for d in read_demos(config.out)) == [0, 1, 2]


def test_keyboard_collection_without_a_terminal_is_refused_before_any_episode(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(sys, "stdin", open(os.devnull))  # noqa: SIM115
    out = tmp_path / "kb.hdf5"
    with pytest.raises(DatasetError, match="stdin is not one"):
        collect(CollectConfig(task="square", source="keyboard", out=out))
    assert not out.exists()


def test_a_folder_is_refused_as_a_demo_file(tmp_path: Path) -> None:
    for call in (lambda: DemoWriter(tmp_path, {}), lambda: read_demos(tmp_path)):
        with pytest.raises(DatasetError, match=r"is a folder; a demo file is one \.hdf5 file"):
            call()
