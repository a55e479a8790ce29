"""The training data of one learned action: its handoff sections, read from demo files, as
(observation, action) pairs, and the normalisation that travels with a policy trained on them."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from learning.datasets import read_demos
from learning.datasets.hdf5 import Demo, demo_file, mask_names
from learning.features import stack_history
from skills.observation import CAMERAS, ObservationSpec
from tamp.errors import DatasetError, TampError
from tamp.execution import RobotTask
from tamp.tasks import load_task


@dataclass(frozen=True)
class SectionData:
    """Every step of the chosen sections of one learned action."""

    task: str
    action: str
    spec: ObservationSpec
    """The observation layout the sections were recorded with."""
    low_dim: NDArray[np.float32]
    """(N, D): `spec.flatten` of each step's observation."""
    actions: NDArray[np.float32]
    """(N, 7)."""
    images: NDArray[np.uint8] | None
    """(N, H, W, 3) when `spec` has a camera."""
    demos: int
    """Sections the steps come from."""
    history: int = 0
    """Past steps whose observation changes follow each observation in `low_dim`."""
    seeds: tuple[int, ...] = ()
    """The episode seeds the sections were recorded in."""

    @property
    def size(self) -> int:
        return len(self.actions)


def observation_spec(
    task: RobotTask, action: str, keys: Sequence[str], image_size: int = 84, relative: bool = True
) -> ObservationSpec:
    """The spec a section's observation `keys` were recorded with: the action's object
    parameters that appear in them, in the PDDL schema's order (`LearnedSkill`'s default);
    `relative` as in `ObservationSpec`."""
    schema = next(a for a in task.domain.actions if a.name == action)
    objects = tuple(
        p.name.lstrip("?") for p in schema.parameters if f"{p.name.lstrip('?')}_pos" in keys
    )
    cameras = [c for c in CAMERAS if f"{c}_image" in keys]
    return ObservationSpec(objects, cameras[0] if cameras else None, image_size, relative)


def select_sections(
    paths: Sequence[Path | str],
    action: str,
    *,
    successful_only: bool = True,
    max_demos: int | None = None,
) -> list[Demo]:
    """The sections `load_sections` trains on, as recorded: those of `action` in `paths`, in
    file order, the first `max_demos` if given, only the successful ones unless told otherwise."""
    demos: list[Demo] = []
    for path in paths:
        demos += read_sections(Path(path), action, successful_only)
        if max_demos is not None and len(demos) >= max_demos:
            demos = demos[:max_demos]
            break
    if not demos:
        kind = "successful sections" if successful_only else "sections"
        raise DatasetError(f"no {kind} of learned action '{action}'", ", ".join(map(str, paths)))
    return demos


def load_sections(
    paths: Sequence[Path | str],
    action: str,
    *,
    successful_only: bool = True,
    max_demos: int | None = None,
    history: int = 0,
    relative: bool = True,
    task: str | RobotTask | None = None,
) -> SectionData:
    """The sections of learned action `action` in the demo files `paths`, in file order (the
    first `max_demos` of them, if given); only the successful ones unless told otherwise; each
    observation followed by its last `history` changes (`stack_history`); `relative` as in
    `ObservationSpec`; `task` the task the demos are of (a name or folder, `load_task`; by
    default the one they record, which must then be a built-in task)."""
    demos = select_sections(paths, action, successful_only=successful_only, max_demos=max_demos)
    where = ", ".join(str(p) for p in paths)
    tasks = {d.task for d in demos}
    if len(tasks) > 1:
        raise DatasetError(f"the files mix tasks {sorted(tasks)}; train on one task", where)
    recorded = demos[0].task
    try:
        definition = (
            load_task(recorded)
            if task is None
            else (load_task(task) if isinstance(task, str) else task)
        )
    except TampError as error:
        raise DatasetError(f"the demos are of task {recorded!r}: {error}", where) from None
    if definition.name != recorded:
        raise DatasetError(f"the demos are of task {recorded!r}, not {definition.name!r}", where)
    keys = sorted(demos[0].observations)
    images_of = [demos[0].observations[k] for k in keys if k.endswith("_image")]
    spec = observation_spec(
        definition, action, keys, images_of[0].shape[1] if images_of else 84, relative
    )
    for demo in demos:
        if sorted(demo.observations) != keys:
            raise DatasetError(
                f"demo of seed {demo.seed} observes {sorted(demo.observations)}, not {keys}", where
            )
    low_dim = np.concatenate([stack_history(_flatten(spec, d), history) for d in demos])
    images = None
    if spec.camera is not None:
        key = f"{spec.camera}_image"
        images = np.concatenate([d.observations[key][:-1] for d in demos]).astype(np.uint8)
    actions = np.concatenate([d.actions for d in demos]).astype(np.float32)
    seeds = tuple(d.seed for d in demos)
    return SectionData(recorded, action, spec, low_dim, actions, images, len(demos), history, seeds)


def _flatten(spec: ObservationSpec, demo: Demo) -> NDArray[np.float32]:
    """`spec.flatten` of each observation before a step of `demo`."""
    steps = range(len(demo.actions))
    return np.stack([spec.flatten({k: v[t] for k, v in demo.observations.items()}) for t in steps])


def read_sections(path: Path, action: str, successful_only: bool) -> list[Demo]:
    """The non-empty sections of `action` in one demo file, in episode order."""
    with demo_file(path) as f:
        names = mask_names(f, action, str(path))
        if successful_only:
            good = set(mask_names(f, "success", str(path)))
            names = [n for n in names if n in good]
    try:
        names.sort(key=lambda n: int(n.split("_")[1]))
    except (IndexError, ValueError):
        raise DatasetError(f"mask/{action} names demos not called demo_K", str(path)) from None
    return [d for d in read_demos(path, names) if len(d.actions)]
