"""Ctrl-C, as a terminal sends it (SIGINT to the command's whole process group, workers
included), in the middle of `collect`, `train bc`, `train rl` and `eval`: the command says so in
one line, exits 130, and every file it leaves is whole (issue 47)."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import pytest
import torch

from learning.bc.data import read_sections
from learning.datasets import DemoWriter
from learning.datasets.hdf5 import read_demos
from learning.policy import TrainedPolicy
from tests.helpers import untrained_square_policy

pytestmark = pytest.mark.integration

TAMP = str(Path(sys.executable).with_name("tamp"))


def interrupt(args: list[str], cwd: Path, ready: Callable[[], bool]) -> str:
    """Start `tamp args` in `cwd` (its output to `cwd/stdout.txt` and `cwd/stderr.txt`, progress
    in the latter), press Ctrl-C once `ready()` holds; what it printed on stderr, once it has
    exited with 130 and left no process of its group behind."""
    process = subprocess.Popen(
        [TAMP, *args],
        cwd=cwd,
        stdout=(cwd / "stdout.txt").open("w"),
        stderr=(cwd / "stderr.txt").open("w"),
        env={**os.environ, "PYTHONUNBUFFERED": "1"},  # each line in stdout.txt as printed
        start_new_session=True,  # its own group, as a terminal's foreground job
    )
    try:
        deadline = time.monotonic() + 240
        while not ready():
            assert process.poll() is None, f"tamp {args[0]} ended before the interrupt"
            assert time.monotonic() < deadline, f"tamp {args[0]} never got ready"
            time.sleep(0.2)
        os.killpg(process.pid, signal.SIGINT)
        process.wait(timeout=120)
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
    err = (cwd / "stderr.txt").read_text()
    assert process.returncode == 130, err
    gone = time.monotonic() + 10
    while _alive(process.pid):  # no worker outlives it (beyond its own exit's few seconds)
        assert time.monotonic() < gone, f"tamp {args[0]} left processes running: {err}"
        time.sleep(0.2)
    return err


def _alive(group: int) -> bool:
    try:
        os.killpg(group, 0)
    except ProcessLookupError:
        return False
    return True


def one_line(err: str, command: str) -> None:
    """After the progress lines, the one line that says so; no traceback from any process."""
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert err.splitlines()[-1] == f"tamp {command}: interrupted; every file written is complete"


def test_collect(tmp_path: Path) -> None:
    demos = tmp_path / "demos.hdf5"
    args = ["collect", "square", "--episodes", "20", "--counted", "--out", str(demos)]
    err = interrupt(args, tmp_path, lambda: "episode 1/" in (tmp_path / "stderr.txt").read_text())
    one_line(err, "collect")
    writer = DemoWriter(demos, {})
    assert writer.count >= 1 and 1 <= len(writer.episodes) < 20
    assert read_sections(demos, "insert", successful_only=False)
    # Collected again, it plays what it lacks (an episode cut midway, again) and writes no seed
    # twice.
    again = ["collect", "square", "--episodes", "2", "--counted", "--out", str(demos)]
    assert subprocess.call([TAMP, *again], cwd=tmp_path, stdout=subprocess.DEVNULL) == 0
    seeds = [d.seed for d in read_demos(demos)]
    assert writer.episodes >= {0, 1} and len(set(seeds)) == len(seeds)
    assert not any(p.name.endswith(".partial") for p in tmp_path.iterdir())


@pytest.fixture(scope="module")
def demos(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("demos") / "demos.hdf5"
    code = subprocess.call(
        [TAMP, "collect", "square", "--episodes", "2", "--counted", "--out", str(path)],
        stdout=subprocess.DEVNULL,
    )
    assert code == 0
    return path


def test_train_bc(tmp_path: Path, demos: Path) -> None:
    out = tmp_path / "bc"
    checkpoint = out / "insert" / "checkpoint.pt"
    args = ["train", "bc", "square", "--data", str(demos), "--action", "insert"]
    err = interrupt([*args, "--steps", "1000000", "--out", str(out)], tmp_path, checkpoint.exists)
    one_line(err, "train")
    torch.load(checkpoint, weights_only=False)
    rows = list(csv.DictReader((out / "insert" / "log.csv").open()))
    assert rows and all(row["step"].isdigit() for row in rows)
    if (out / "insert.pt").exists():
        TrainedPolicy.load(out / "insert.pt")


def test_train_rl(tmp_path: Path) -> None:
    bc, out = tmp_path / "bc", tmp_path / "rl"
    bc.mkdir()
    untrained_square_policy().save(bc / "insert.pt")
    checkpoint = out / "insert" / "checkpoint.pt"
    args = ["train", "rl", "square", "--action", "insert", "--bc", str(bc), "--out", str(out)]
    options = ["--frames", "1000000", "--workers", "2", "--counted", "--checkpoint-every", "20"]
    err = interrupt([*args, *options], tmp_path, checkpoint.exists)
    one_line(err, "train")
    torch.load(checkpoint, weights_only=False)
    TrainedPolicy.load(out / "insert.pt")


def test_eval(tmp_path: Path) -> None:
    out = tmp_path / "eval.json"
    args = ["eval", "square", "--episodes", "50", "--workers", "2", "--out", str(out)]
    err = interrupt(args, tmp_path, lambda: "seed 10" in (tmp_path / "stderr.txt").read_text())
    one_line(err, "eval")
    if out.exists():  # an evaluation cut short writes nothing, or the episodes it ran
        json.loads(out.read_text())
