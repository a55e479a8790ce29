"""Demonstration files in robomimic's HDF5 layout, so that robomimic and other tools read them:

    data/                       attrs: total (samples), env_args (JSON: task, variant, source, planning)
    data/demo_K/                attrs: num_samples, action, section, task, seed, success
    data/demo_K/obs/<key>       (T, ...) one array per observation key
    data/demo_K/next_obs/<key>  (T, ...) the observation after each step
    data/demo_K/actions         (T, 7)
    data/demo_K/rewards         (T,)   sparse: 1 where the action's effects hold
    data/demo_K/dones           (T,)
    data/demo_K/states          (T, D) the world's configuration before each step
    mask/<filter>               names of demos: one filter per learned action, and "success"

A demo is one handoff section. Writes are atomic: each completed section is added to a copy of
the file, which then replaces it (`os.replace`), so a collection killed at any moment leaves the
file as it was after its last completed section.
"""

from __future__ import annotations

import json
import os
import shutil
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np
from numpy.typing import NDArray

from tamp.errors import DatasetError, mismatches


@dataclass(frozen=True)
class Demo:
    """One recorded section."""

    action: str
    section: int
    """The section's index among the task's learned actions."""
    task: str
    seed: int
    success: bool
    observations: Mapping[str, NDArray[Any]]
    """Per key, T + 1 observations: before each step, and the last one after."""
    actions: NDArray[np.float64]
    rewards: NDArray[np.float64]
    dones: NDArray[np.bool_]
    states: NDArray[np.float64]

    def __post_init__(self) -> None:
        steps = len(self.actions)
        for key, values in self.observations.items():
            if len(values) != steps + 1:
                raise ValueError(
                    f"observation {key!r}: {len(values)} entries for {steps} steps (expected {steps + 1})"
                )
        for name in ("rewards", "dones", "states"):
            if len(getattr(self, name)) != steps:
                raise ValueError(f"{name}: {len(getattr(self, name))} entries for {steps} steps")


class DemoWriter:
    """Appends demos to `path` (created if missing; demos already there are kept). A file holds
    demos of one setting: appending under other `env_args` (another task, variant, source or
    planning budget) is refused, so a file's `env_args` always describe every demo in it."""

    def __init__(self, path: Path | str, env_args: Mapping[str, Any]) -> None:
        self.path = Path(path)
        self.env_args = dict(env_args)
        if not self.path.exists():
            try:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                self._commit(lambda f: None)
            except OSError as error:  # said before any episode is played for it
                reason = error.strerror or str(error)
                raise DatasetError(f"cannot be written: {reason}", str(self.path)) from error
            return
        recorded = recorded_env_args(self.path)
        # A key the file does not record (written before it was) stays unknown there.
        shown = mismatches(recorded, self.env_args)
        if shown:
            raise DatasetError(
                f"holds demos of another setting ({shown}); write to a new file", str(self.path)
            )
        self.env_args = recorded

    @property
    def count(self) -> int:
        with h5py.File(self.path, "r") as f:
            return len(f["data"])

    def _commit(self, change: Callable[[h5py.File], None]) -> None:
        partial = self.path.with_name(self.path.name + ".partial")
        if self.path.exists():
            shutil.copyfile(self.path, partial)
        with h5py.File(partial, "a") as f:
            data = f.require_group("data")
            data.attrs["env_args"] = json.dumps(self.env_args)
            f.require_group("mask")
            change(f)
            data.attrs["total"] = int(sum(int(d.attrs["num_samples"]) for d in data.values()))
        os.replace(partial, self.path)

    def add(self, demo: Demo) -> str:
        """Write `demo` (atomically); its name in the file."""
        names: list[str] = []

        def write(f: h5py.File) -> None:
            data = f["data"]
            name = f"demo_{len(data)}"
            group = data.create_group(name)
            group.attrs.update(
                {
                    "num_samples": len(demo.actions),
                    "action": demo.action,
                    "section": demo.section,
                    "task": demo.task,
                    "seed": demo.seed,
                    "success": demo.success,
                }
            )
            for key, values in demo.observations.items():
                array = np.asarray(values)
                group.create_dataset(f"obs/{key}", data=array[:-1], compression="gzip")
                group.create_dataset(f"next_obs/{key}", data=array[1:], compression="gzip")
            group.create_dataset("actions", data=demo.actions)
            group.create_dataset("rewards", data=demo.rewards)
            group.create_dataset("dones", data=demo.dones.astype(np.int64))
            group.create_dataset("states", data=demo.states)
            filters = [demo.action] + (["success"] if demo.success else [])
            for key in filters:
                old = [n.decode() for n in f["mask"][key][()]] if key in f["mask"] else []
                if key in f["mask"]:
                    del f["mask"][key]
                f["mask"].create_dataset(key, data=np.array([*old, name], dtype="S"))
            names.append(name)

        self._commit(write)
        return names[0]


@contextmanager
def demo_file(path: Path | str) -> Iterator[h5py.File]:
    """`path` open for reading; a `DatasetError` naming it if it is missing, cannot be read as
    HDF5 or is not a demo file."""
    if not Path(path).is_file():
        raise DatasetError("no such demo file", str(path))
    try:
        with h5py.File(path, "r") as f:
            if "mask" not in f or "data" not in f:
                raise DatasetError("not a demo file (no data/ and mask/ groups)", str(path))
            yield f
    except OSError as error:
        raise DatasetError(f"cannot be read as HDF5 ({error})", str(path)) from error


def recorded_env_args(path: Path | str) -> dict[str, Any]:
    """The setting `path`'s demos were collected in (`collect`'s `env_args`)."""
    with demo_file(path) as f:
        text = f["data"].attrs.get("env_args")
    return dict(json.loads(text)) if text else {}


def recorded_seeds(path: Path | str) -> set[int]:
    """The episode seeds `path`'s demos came from (their attributes only; no arrays read)."""
    with demo_file(path) as f:
        return {int(group.attrs["seed"]) for group in f["data"].values()}


def read_demos(path: Path | str, names: Sequence[str] | None = None) -> list[Demo]:
    """The demos of `path` (all, or those named)."""
    demos = []
    with demo_file(path) as f:
        data = f["data"]
        for name in (
            names if names is not None else sorted(data, key=lambda n: int(n.split("_")[1]))
        ):
            group = data[name]
            keys = list(group["obs"])
            observations = {
                k: np.concatenate([group["obs"][k][()], group["next_obs"][k][-1:]]) for k in keys
            }
            attrs = group.attrs
            demos.append(
                Demo(
                    str(attrs["action"]),
                    int(attrs["section"]),
                    str(attrs["task"]),
                    int(attrs["seed"]),
                    bool(attrs["success"]),
                    observations,
                    group["actions"][()],
                    group["rewards"][()],
                    group["dones"][()].astype(bool),
                    group["states"][()],
                )
            )
    return demos
