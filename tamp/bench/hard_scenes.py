"""The hard motion suite's scenes and queries: cluttered scenes in the style of
MotionBenchMaker's Panda problems (a bookshelf, a cage, under a low table, boxes, slots in a
wall), each a folder of ``tamp/bench/scenes/`` holding a ``world.yaml`` and a ``targets.yaml``.

A target is a set of grasp-frame poses: a box of positions, an orientation and a spin about the
approach axis. A query joins an arm configuration reaching into one target with one reaching
into another, found by IK free of collisions. Free queries move the empty hand; holding queries
carry the scene's object ``block`` in it. Nothing filters the queries by their straight segment:
the scenes are built so that it is blocked, and the benchmark reports how often it is not.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tamp.errors import SpecError
from tamp.kinematics import Attachment, Conf, Scene, resting_pose
from worlds.pose import Pose
from worlds.reader import Node, Reader, read_text
from worlds.spec import WorldSpec, load_world

SCENES = Path(__file__).resolve().parent / "scenes"
HELD = "block"
"""The object every scene holds for its holding queries (grasped at its centre)."""


@dataclass(frozen=True)
class Target:
    """Grasp-frame poses X_WG: the position drawn uniformly from the box `low`..`high` (world
    frame, metres), the orientation `rpy` (radians, fixed axes x, y, z) turned about G's
    approach axis z by an angle drawn from `spin`."""

    name: str
    low: tuple[float, float, float]
    high: tuple[float, float, float]
    rpy: tuple[float, float, float]
    spin: tuple[float, float] = (0.0, 0.0)

    def sample(self, rng: np.random.Generator) -> Pose:
        xyz = tuple(float(v) for v in rng.uniform(self.low, self.high))
        turn = Pose.from_rpy((0.0, 0.0, 0.0), (0.0, 0.0, float(rng.uniform(*self.spin))))
        return Pose.from_rpy(xyz, self.rpy) @ turn


@dataclass(frozen=True)
class HardScene:
    name: str
    spec: WorldSpec
    targets: tuple[Target, ...]


def scene_names() -> tuple[str, ...]:
    """The scenes that ship with the package."""
    return tuple(sorted(p.name for p in SCENES.iterdir() if (p / "targets.yaml").exists()))


def load_scene(name: str | Path) -> HardScene:
    """The scene `name` (one that ships, or a folder of one's own holding the two files);
    `SpecError` (located) for a malformed file or an unknown name."""
    folder = Path(name) if Path(name).is_dir() else SCENES / name
    if not (folder / "targets.yaml").exists():
        there = ", ".join(scene_names())
        raise SpecError(
            f"no hard motion scene '{name}': not a folder with a targets.yaml, nor one of {there}"
        )
    spec = load_world(folder / "world.yaml")
    file = folder / "targets.yaml"
    reader = Reader(str(file))
    keys = reader.mapping(reader.parse(read_text(file)), ("targets",))
    targets = tuple(reader.named(keys["targets"], lambda n, node: _target(reader, n, node)))
    if len(targets) < 2:
        raise reader.fail(keys["targets"], "a query joins two targets: give at least two")
    if HELD not in {b.name for b in spec.objects}:
        where = spec.locations.get("objects")
        raise SpecError(f"the scene has no movable '{HELD}' for its holding queries", where)
    return HardScene(folder.name, spec, targets)


def _target(reader: Reader, name: str, node: Node) -> Target:
    keys = reader.mapping(node, ("x", "y", "z", "rpy"), ("spin",))
    box = [reader.interval(keys[axis]) for axis in "xyz"]
    spin = reader.interval(keys["spin"]) if "spin" in keys else (0.0, 0.0)
    return Target(
        name,
        tuple(low for low, _ in box),  # type: ignore[arg-type]
        tuple(high for _, high in box),  # type: ignore[arg-type]
        reader.numbers(keys["rpy"], 3),  # type: ignore[arg-type]
        spin,
    )


@dataclass(frozen=True)
class SceneQuery:
    kind: str
    """free or holding"""
    start: Conf
    goal: Conf
    attachment: Attachment | None
    ends: tuple[str, str]
    """The two targets joined."""


def build(scene: HardScene) -> Scene:
    """The kinematic scene, the held object resting in its region (out of the arm's way)."""
    kinematic = Scene.build(scene.spec)
    body = scene.spec.body(HELD)
    assert body.region is not None
    x, y = (float(np.mean(body.region.x)), float(np.mean(body.region.y)))
    kinematic.set_poses({HELD: resting_pose(body, x, y, 0.0, body.region.z)})
    return kinematic


def draw(
    scene: HardScene, kinematic: Scene, kind: str, rng: np.random.Generator, attempts: int = 20
) -> Iterator[SceneQuery]:
    """Queries of `kind` between two different targets chosen uniformly, forever; a target
    pose whose IK fails is drawn again (up to `attempts` times, else the pair is skipped)."""
    attachment = Attachment(HELD, Pose()) if kind == "holding" else None
    home = scene.spec.robot.home
    while True:
        a, b = rng.choice(len(scene.targets), 2, replace=False)
        ends = []
        for target in (scene.targets[a], scene.targets[b]):
            for _ in range(attempts):
                found = kinematic.kinematics.solve(
                    target.sample(rng), rng, seed=home, attachment=attachment
                )
                if found.solved:
                    ends.append(tuple(float(v) for v in found.q))
                    break
        if len(ends) == 2:
            names = (scene.targets[a].name, scene.targets[b].name)
            yield SceneQuery(kind, ends[0], ends[1], attachment, names)
