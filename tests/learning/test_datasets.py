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
