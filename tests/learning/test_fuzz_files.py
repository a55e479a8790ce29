"""Mangled demo files and policy files: reading them raises the project's own error or succeeds,
never anything else (issue 47). Seeded, so failures reproduce; each case prints its trial."""

from __future__ import annotations

import random
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import pytest
import torch

from learning.bc.data import read_sections
from learning.datasets import DemoWriter
from learning.datasets.hdf5 import recorded_env_args, recorded_seeds
from learning.features import Normalizer
from learning.network import NetworkConfig
from learning.policy import TrainedPolicy
from skills.observation import ObservationSpec
from tamp.errors import DatasetError, SkillError
from tests.helpers import synthetic_section

pytestmark = pytest.mark.integration  # thousands of mangled files

TRIALS = 2000
_ODD = [np.nan, np.inf, -np.inf, 1e300, -1.0, 0, 2**62, "text", b"\xff\xfe", True, None]


def _bytes(data: bytes, rng: random.Random) -> bytes:
    """Truncated, bytes flipped, a run overwritten or zeroed."""
    kind = rng.randrange(4)
    if kind == 0:
        return data[: rng.randrange(len(data))]
    out = bytearray(data)
    if kind == 1:
        for _ in range(rng.randint(1, 20)):
            out[rng.randrange(len(out))] ^= 1 << rng.randrange(8)
    else:
        start = rng.randrange(len(out))
        length = rng.randint(1, 256)
        filler = bytes(length) if kind == 2 else rng.randbytes(length)
        out[start : start + length] = filler[: len(out) - start]
    return bytes(out)


# -- demo files --


@pytest.fixture(scope="module")
def demo_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("fuzz") / "demos.hdf5"
    writer = DemoWriter(path, {"env_name": "square"})
    rng = np.random.default_rng(0)
    for steps in (6, 4):
        writer.add(synthetic_section(rng, steps))
    return path


def _structural(path: Path, rng: random.Random) -> None:
    """One change made through h5py: a member deleted, a dataset's contents or shape replaced, an
    attribute retyped, a demo renamed."""
    with h5py.File(path, "a") as f:
        members: list[str] = []
        f.visit(members.append)
        target = rng.choice(members)
        item = f[target]
        kind = rng.randrange(5)
        if kind == 0:
            del f[target]
        elif kind == 1 and isinstance(item, h5py.Dataset):
            parent, name = item.parent, target.rsplit("/", 1)[-1]
            shape = tuple(rng.randint(0, 9) for _ in range(rng.randint(0, 3)))
            value: Any = rng.choice(_ODD)
            del parent[name]
            if isinstance(value, str | bytes) or value is None:
                parent.create_dataset(
                    name, data=np.array([b"x"] * max(1, shape[0] if shape else 1))
                )
            else:
                parent.create_dataset(name, data=np.full(shape, value, dtype=np.float64))
        elif kind == 2:
            keys = list(item.attrs) or ["extra"]
            value = rng.choice(_ODD)
            item.attrs[rng.choice(keys)] = "none" if value is None else value
        elif kind == 3 and isinstance(item, h5py.Dataset) and item.dtype.kind == "f" and item.size:
            array = item[()]
            array.flat[rng.randrange(array.size)] = rng.choice([np.nan, np.inf, 1e308])
            item[...] = array
        elif target.startswith("data/demo_") and target.count("/") == 1:
            f.move(target, rng.choice(["data/demo_9", "data/other", "data/demo_x"]))


def _read_everything(path: Path) -> None:
    read_sections(path, "insert", successful_only=False)
    recorded_seeds(path)
    recorded_env_args(path)
    DemoWriter(path, {"env_name": "square"}).count  # noqa: B018


def _fuzz(
    original: Path,
    tmp_path: Path,
    level: str,
    damage: Callable[[Path, random.Random], None],
    read: Callable[[Path], object],
    error: type[Exception],
) -> None:
    """TRIALS // 2 copies of `original`, each damaged once (bytes, or `damage`'s structure):
    `read` succeeds or raises `error` naming the file in one line, never anything else."""
    rng = random.Random(47)
    data = original.read_bytes()
    accepted = 0
    for trial in range(TRIALS // 2):
        path = tmp_path / f"trial-{trial % 4}{original.suffix}"
        if level == "bytes":
            path.write_bytes(_bytes(data, rng))
        else:
            damage(path, rng)
        try:
            read(path)
            accepted += 1
        except error as raised:
            text = str(raised)
            assert text.startswith(f"{path}: ") and "\n" not in text.strip(), (trial, text)
        except Exception as raised:  # pragma: no cover - the failure being tested for
            pytest.fail(f"trial {trial} ({level}): {type(raised).__name__}: {raised}")
    assert accepted < TRIALS // 2  # the mutations do damage


@pytest.mark.parametrize("level", ["bytes", "structure"])
def test_mangled_demo_files_raise_dataset_errors_only(
    demo_file: Path, tmp_path: Path, level: str
) -> None:
    def damage(path: Path, rng: random.Random) -> None:
        shutil.copyfile(demo_file, path)
        _structural(path, rng)

    _fuzz(demo_file, tmp_path, level, damage, _read_everything, DatasetError)


# -- policy files --


@pytest.fixture(scope="module")
def policy_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("fuzz") / "insert.pt"
    TrainedPolicy.create(
        "square",
        "insert",
        ObservationSpec(("o", "h")),
        Normalizer(np.zeros(28, np.float32), np.ones(28, np.float32)),
        Normalizer(np.zeros(7, np.float32), np.ones(7, np.float32)),
        NetworkConfig(hidden=8),
        0,
    ).save(path)
    return path


def _mutate_state(state: dict[str, Any], rng: random.Random) -> None:
    """One change to a policy's saved state: a key dropped, a value retyped, a tensor reshaped
    or made non-finite."""
    paths: list[tuple[Any, Any]] = []

    def walk(node: Any) -> None:
        if isinstance(node, dict):
            for key, value in node.items():
                paths.append((node, key))
                walk(value)

    walk(state)
    parent, key = rng.choice(paths)
    value = parent[key]
    kind = rng.randrange(4)
    if kind == 0:
        del parent[key]
    elif kind == 1:
        parent[key] = rng.choice([*_ODD[:-1], [], {}, (1, 2)])
    elif kind == 2 and isinstance(value, torch.Tensor):
        parent[key] = torch.zeros(*(rng.randint(1, 5) for _ in range(rng.randint(1, 3))))
    elif isinstance(value, torch.Tensor) and value.is_floating_point() and value.numel():
        value = value.clone()
        value.view(-1)[rng.randrange(value.numel())] = rng.choice([float("nan"), float("inf")])
        parent[key] = value
    elif isinstance(value, list) and value:
        value[rng.randrange(len(value))] = rng.choice(_ODD[:-1])


@pytest.mark.parametrize("level", ["bytes", "structure"])
def test_mangled_policy_files_raise_skill_errors_only(
    policy_file: Path, tmp_path: Path, level: str
) -> None:
    def damage(path: Path, rng: random.Random) -> None:
        state = torch.load(policy_file, weights_only=True)  # a fresh copy to mutate
        _mutate_state(state, rng)
        torch.save(state, path)

    _fuzz(policy_file, tmp_path, level, damage, TrainedPolicy.load, SkillError)
