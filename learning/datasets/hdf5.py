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
file as it was after its last completed section. The copy (``<file>.partial``) is always made
afresh: one left by a killed run is overwritten, never merged; each write holds a lock on the
file's folder, so two collections into one file take turns. Every demo read is
validated first (`read_demos`): its attributes and datasets present, their shapes agreeing,
their numbers finite; a damaged file is a `DatasetError` naming the file, the demo and the
dataset.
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
        if self.path.is_dir():
            raise DatasetError("is a folder; a demo file is one .hdf5 file", str(self.path))
        if not self.path.exists():
            try:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                self._commit(lambda f: f["data"].attrs.__setitem__("episodes", "[]"))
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

    @property
    def episodes(self) -> set[int]:
        """The seeds of the episodes recorded whole (a kill mid-episode leaves its seed out)."""
        with demo_file(self.path) as f:
            return _episodes(f)

    def episode_done(self, seed: int) -> None:
        """Record that every section of the episode of `seed` is written."""

        def mark(f: h5py.File) -> None:
            data = f["data"]
            done = _episodes(f) | {seed}
            data.attrs["episodes"] = _text(json.dumps(sorted(done)))

        self._commit(mark)

    def forget(self, seed: int) -> int:
        """Remove the demos of `seed` (an episode killed midway, to be played again); how many."""
        removed: list[str] = []

        def drop(f: h5py.File) -> None:
            data = f["data"]
            names = sorted(data, key=lambda n: int(n.split("_")[1]))
            keep = [n for n in names if int(data[n].attrs.get("seed", -1)) != seed]
            removed.extend(n for n in names if n not in keep)
            for name in removed:
                del data[name]
            for index, name in enumerate(keep):  # demo_K stays dense, in order
                if name != f"demo_{index}":
                    data.move(name, f"demo_{index}")
            renamed = {name: f"demo_{index}" for index, name in enumerate(keep)}
            for key in list(f["mask"]):
                entries = [n.decode() for n in f["mask"][key][()]]
                del f["mask"][key]
                kept = [renamed[n] for n in entries if n in renamed]
                f["mask"].create_dataset(key, data=np.array(kept, dtype="S"))

        self._commit(drop)
        return len(removed)

    def _commit(self, change: Callable[[h5py.File], None]) -> None:
        partial = self.path.with_name(self.path.name + ".partial")
        with _locked(self.path):  # one writer at a time, whatever the processes
            if self.path.exists():
                shutil.copyfile(self.path, partial)
            else:
                partial.unlink(missing_ok=True)  # one a killed run left: never merged
            with h5py.File(partial, "a") as f:
                data = f.require_group("data")
                data.attrs["env_args"] = _text(json.dumps(self.env_args))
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
                    "action": _text(demo.action),
                    "section": demo.section,
                    "task": _text(demo.task),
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


def _text(value: str) -> np.bytes_:
    """`value` as a fixed-length string attribute. h5py writes a Python str with variable length,
    in the file's global heap, and libhdf5 spins for ever reading one whose heap a damaged byte
    has broken (found by tests/learning/test_fuzz_files.py); a fixed-length one lies in the
    attribute itself. Read back, it is bytes, as robomimic's readers expect of either."""
    return np.bytes_(value.encode())


@contextmanager
def _locked(path: Path) -> Iterator[None]:
    """An exclusive lock on the folder of `path` while the block runs: two collections into one
    file take turns at each write instead of overwriting each other's (a folder, so that no lock
    file is left beside the demos)."""
    import fcntl

    folder = os.open(path.parent, os.O_RDONLY)
    try:
        fcntl.flock(folder, fcntl.LOCK_EX)
        yield
    finally:
        os.close(folder)  # and with it the lock


def _episodes(f: h5py.File) -> set[int]:
    data = f["data"]
    text = data.attrs.get("episodes")
    if text is None:  # written before episodes were recorded: every demo's seed counts
        return {int(g.attrs.get("seed", -1)) for g in data.values()} - {-1}
    return {int(s) for s in json.loads(text)}


@contextmanager
def demo_file(path: Path | str) -> Iterator[h5py.File]:
    """`path` open for reading; a `DatasetError` naming it if it is missing, cannot be read as
    HDF5 or is not a demo file."""
    if Path(path).is_dir():
        raise DatasetError("is a folder; a demo file is one .hdf5 file", str(path))
    if not Path(path).is_file():
        raise DatasetError("no such demo file", str(path))
    try:
        f = h5py.File(path, "r")
    except OSError as error:
        raise DatasetError(f"cannot be read as HDF5 ({error})", str(path)) from error
    with f:
        try:
            groups = [f.get(g) for g in ("data", "mask")]
        except (OSError, KeyError, RuntimeError, ValueError) as error:
            raise DatasetError(f"is damaged ({error})", str(path)) from error
        if not all(isinstance(g, h5py.Group) for g in groups):
            raise DatasetError("not a demo file (no data/ and mask/ groups)", str(path))
        try:
            yield f
        except (OSError, KeyError, RuntimeError, ValueError, TypeError) as error:  # damage
            raise DatasetError(f"is damaged ({error})", str(path)) from error


def recorded_env_args(path: Path | str) -> dict[str, Any]:
    """The setting `path`'s demos were collected in (`collect`'s `env_args`)."""
    with demo_file(path) as f:
        text = f["data"].attrs.get("env_args")
    if not text:
        return {}
    try:
        recorded = json.loads(text)
    except (TypeError, ValueError):
        raise DatasetError("data/ has an env_args attribute that is not JSON", str(path)) from None
    if not isinstance(recorded, dict):
        raise DatasetError("data/ has an env_args attribute that is not a mapping", str(path))
    return recorded


def mask_names(f: h5py.File, key: str, path: str) -> list[str]:
    """The demo names of filter `key` of the open file `f` (none if it has no such filter)."""
    mask = f["mask"]
    if key not in mask:
        return []
    entry = mask[key]
    try:
        names = [n.decode() if isinstance(n, bytes) else str(n) for n in entry[()]]
    except (AttributeError, TypeError, ValueError, OSError):
        raise DatasetError(f"mask/{key} is not a list of demo names", path) from None
    return names


def recorded_seeds(path: Path | str) -> set[int]:
    """The episode seeds `path`'s demos came from (their attributes only; no arrays read)."""
    with demo_file(path) as f:
        return {_attributes(group, name, str(path))["seed"] for name, group in f["data"].items()}


_ATTRIBUTES: dict[str, type] = {
    "num_samples": int,
    "action": str,
    "section": int,
    "task": str,
    "seed": int,
    "success": bool,
}


def _attributes(group: Any, name: str, path: str) -> dict[str, Any]:
    """A demo's attributes, each present and of its type."""
    if not isinstance(group, h5py.Group):
        raise DatasetError(f"data/{name} is not a demo group", path)
    values: dict[str, Any] = {}
    for key, kind in _ATTRIBUTES.items():
        if key not in group.attrs:
            raise DatasetError(f"demo {name} has no attribute {key!r}", path)
        raw = group.attrs[key]
        if isinstance(raw, bytes):
            raw = raw.decode(errors="replace")
        try:
            if kind is bool:
                if not isinstance(raw, bool | np.bool_ | int | np.integer):
                    raise TypeError
                values[key] = bool(raw)
            elif kind is int:
                if isinstance(raw, bool | np.bool_) or float(raw) != int(raw):
                    raise TypeError
                values[key] = int(raw)
            else:
                values[key] = str(raw)
        except (TypeError, ValueError, OverflowError):
            raise DatasetError(
                f"demo {name}: attribute {key!r} is {raw!r}, not a {kind.__name__}", path
            ) from None
    return values


def _dataset(group: Any, key: str, name: str, path: str) -> NDArray[Any]:
    """One of a demo's arrays, read, numeric and finite."""
    if key not in group or not isinstance(group[key], h5py.Dataset):
        raise DatasetError(f"demo {name} has no dataset {key!r}", path)
    try:
        array = group[key][()]
    except (OSError, ValueError, TypeError) as error:
        raise DatasetError(f"demo {name}: dataset {key!r} cannot be read ({error})", path) from None
    array = np.asarray(array)
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise DatasetError(f"demo {name}: dataset {key!r} holds {array.dtype}, not numbers", path)
    if np.issubdtype(array.dtype, np.floating) and not np.isfinite(array).all():
        bad = np.argwhere(~np.isfinite(array))[0]
        raise DatasetError(
            f"demo {name}: dataset {key!r} is not finite at {tuple(int(i) for i in bad)}", path
        )
    return array


def _read_demo(group: Any, name: str, path: str) -> Demo:
    """One demo, validated: a `DatasetError` naming it and the dataset at fault."""
    attrs = _attributes(group, name, path)
    actions = _dataset(group, "actions", name, path)
    if actions.ndim != 2 or actions.shape[1] != 7:
        raise DatasetError(f"demo {name}: 'actions' has shape {actions.shape}, not (T, 7)", path)
    steps = len(actions)
    if attrs["num_samples"] != steps:
        raise DatasetError(
            f"demo {name}: num_samples is {attrs['num_samples']} but 'actions' has {steps} rows",
            path,
        )
    arrays = {key: _dataset(group, key, name, path) for key in ("rewards", "dones", "states")}
    for key, array in arrays.items():
        if len(array.shape) < 1 or array.shape[0] != steps or (key != "states" and array.ndim != 1):
            raise DatasetError(
                f"demo {name}: {key!r} has shape {array.shape} for {steps} steps", path
            )
    if arrays["states"].ndim != 2:
        raise DatasetError(f"demo {name}: 'states' has shape {arrays['states'].shape}", path)
    for part in ("obs", "next_obs"):
        if part not in group or not isinstance(group[part], h5py.Group):
            raise DatasetError(f"demo {name} has no {part!r} group", path)
    keys = sorted(group["obs"])
    if keys != sorted(group["next_obs"]):
        raise DatasetError(
            f"demo {name}: obs has {keys}, next_obs has {sorted(group['next_obs'])}", path
        )
    observations = {}
    for key in keys:
        before = _dataset(group["obs"], key, name, path)
        after = _dataset(group["next_obs"], key, name, path)
        if before.shape != after.shape or (before.shape[:1] != (steps,)):
            raise DatasetError(
                f"demo {name}: obs/{key} has shape {before.shape}, next_obs/{key} "
                f"{after.shape}, for {steps} steps",
                path,
            )
        observations[key] = np.concatenate([before, after[-1:]]) if steps else after[:0]
    if steps == 0:  # nothing recorded in the section: its observations are empty too
        observations = {k: np.zeros((1, *v.shape[1:]), v.dtype) for k, v in observations.items()}
    return Demo(
        attrs["action"],
        attrs["section"],
        attrs["task"],
        attrs["seed"],
        attrs["success"],
        observations,
        actions.astype(np.float64),
        arrays["rewards"].astype(np.float64),
        arrays["dones"].astype(bool),
        arrays["states"].astype(np.float64),
    )


def read_demos(path: Path | str, names: Sequence[str] | None = None) -> list[Demo]:
    """The demos of `path` (all, or those named), each validated (see the module docstring)."""
    demos = []
    with demo_file(path) as f:
        data = f["data"]
        if names is None:
            try:
                names = sorted(data, key=lambda n: int(n.split("_")[1]))
            except (IndexError, ValueError):
                raise DatasetError("data/ holds groups not named demo_K", str(path)) from None
        for name in names:
            if name not in data:
                raise DatasetError(f"a mask names {name}, which data/ does not hold", str(path))
            demos.append(_read_demo(data[name], name, str(path)))
    return demos
