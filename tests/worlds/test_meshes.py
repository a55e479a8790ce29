"""Mesh objects: mass properties from trimesh, convex decomposition for both engines, and
antipodal grasps."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from tamp.kinematics._grasps import sample_grasps
from worlds.decomposition import convex_pieces
from worlds.drake_world import DrakeWorld
from worlds.mass import mass_properties
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.robot import MAX_FINGER_WIDTH
from worlds.spec import Mesh, parse_world
from worlds.urdf import body_urdf

DATA = Path(__file__).parent / "data"

SPEC = """
name: meshes
robot: {base: {xyz: [-0.5, 0, 0]}}
objects:
  mug:
    mass: 0.2
    region: {x: [0.0, 0.1], y: [0.0, 0.1], yaw: [-3.14, 3.14]}
    parts: [{mesh: mug.obj, decompose: true}]
"""


@pytest.fixture(scope="module")
def spec():  # type: ignore[no-untyped-def]
    return parse_world(SPEC, str(DATA / "world.yaml"), DATA)


def test_a_mesh_part_reads_with_its_file_resolved(spec) -> None:  # type: ignore[no-untyped-def]
    shape = spec.body("mug").base.parts[0].shape
    assert isinstance(shape, Mesh) and shape.decompose and Path(shape.file).is_absolute()


def test_mass_properties_come_from_the_mesh(spec) -> None:  # type: ignore[no-untyped-def]
    properties = mass_properties(spec.body("mug").base)
    assert properties.mass == 0.2
    x, y, z = properties.center
    assert 0 < x < 0.01 and abs(y) < 1e-3 and 0.04 < z < 0.05  # the handle pulls it to +x
    inertia = np.array(properties.inertia)
    assert np.all(np.linalg.eigvalsh(inertia) > 0)


def test_the_decomposition_has_several_convex_pieces_in_the_urdf(spec) -> None:  # type: ignore[no-untyped-def]
    pieces = convex_pieces(spec.body("mug").base.parts[0].shape.file)
    assert len(pieces) > 1
    assert body_urdf(spec.body("mug")).count("<collision") == len(pieces)
    assert convex_pieces(spec.body("mug").base.parts[0].shape.file) == pieces  # cached


def test_both_engines_see_the_same_pieces(spec) -> None:  # type: ignore[no-untyped-def]
    bullet, drake = PyBulletWorld(spec), DrakeWorld(spec)
    X = Pose.from_rpy((0.0, 0.05, 0.0001), (0, 0, 0.4))
    bullet.set_pose("mug", X)
    drake.set_pose("mug", X)
    rng = np.random.default_rng(0)
    compared = 0
    for _ in range(400):
        q = rng.uniform(
            [-2.8, -1.7, -2.8, -3.0, -2.8, 0.0, -2.8], [2.8, 1.7, 2.8, -0.1, 2.8, 3.7, 2.8]
        )
        bullet.set_arm(q)
        drake.set_arm(q)
        a, b = bullet.robot_distances(0.05), drake.robot_distances(0.05)
        if "mug" in a or "mug" in b:
            compared += 1
            assert abs(a.get("mug", 0.05) - b.get("mug", 0.05)) < 0.003
    bullet.close()
    assert compared > 5


def test_antipodal_grasps_fit_the_fingers(spec) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(1)
    grasps = [g for g, _ in zip(sample_grasps(spec.body("mug"), rng), range(10), strict=False)]
    assert len(grasps) == 10
    for grasp in grasps:
        assert grasp.kind == "antipodal" and 0.002 <= grasp.width <= MAX_FINGER_WIDTH
        centre = grasp.X_GO.inverse().xyz
        assert -0.05 < centre[0] < 0.06 and abs(centre[1]) < 0.05 and 0 < centre[2] < 0.1


def test_antipodal_grasps_keep_within_a_lever_of_the_centre_of_mass(spec) -> None:  # type: ignore[no-untyped-def]
    mug = spec.body("mug")
    centre = np.array(mass_properties(mug.base).center)

    def distances(lever: float) -> list[float]:
        grasps = sample_grasps(mug, np.random.default_rng(2), lever=lever)
        return [
            float(np.linalg.norm(np.array(g.X_GO.inverse().xyz) - centre))
            for g, _ in zip(grasps, range(20), strict=False)
        ]

    assert max(distances(math.inf)) > 0.04  # the mug's walls, all round
    near = distances(0.025)
    assert len(near) == 20 and max(near) <= 0.025 + 1e-9
