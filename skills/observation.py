"""What a learned skill observes: low-dimensional, object-centric state by default, and
optionally an 84 x 84 camera image.

The low-dimensional observation is a dict of float32 arrays (robomimic's convention):

- ``eef_pos`` (3) and ``eef_quat`` (4, w x y z, w >= 0): the grasp frame G in the world;
- ``gripper`` (1): the finger opening in metres;
- ``<param>_pos`` (3) and ``<param>_quat`` (4, w x y z, w >= 0): each object the action acts on,
  relative to G (X_GO), named by the PDDL parameter it binds (``o_pos`` for ``?o``), so that
  every section of one action has the same layout whatever the objects are called;
- ``<param>_joints`` (one per joint): a fixture's joint positions (a lid's angle, a drawer's
  travel), when the object is a fixture with joints.

`ObservationSpec.flatten` concatenates them in a fixed order: the input of a low-dimensional
policy. With `ObservationSpec.relative` it adds the first object in each later object's frame
(X_HO for an insert of ``?o`` into ``?h``): the pose the action's effects test, which a policy
would otherwise have to compose from two poses in G. It gives each orientation as the first two
columns of its rotation matrix, not as the quaternion: a top-down gripper has w near 0, where
keeping w >= 0 flips the sign of the whole quaternion between two nearly equal orientations; the
matrix is continuous (Zhou et al., 2019).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from tamp.errors import require
from worlds.pose import Pose
from worlds.pybullet_world import Camera, PyBulletWorld
from worlds.robot import HAND_LINK
from worlds.spec import WorldSpec

Observation = dict[str, NDArray[Any]]

CAMERAS = ("wrist", "front")


@dataclass(frozen=True)
class ObservationSpec:
    """The observation of one learned action's sections."""

    objects: tuple[str, ...]
    """PDDL parameters (without ``?``) whose objects are observed relative to G."""
    camera: str | None = None
    """``wrist`` or ``front`` adds an RGB image (``<camera>_image``, uint8, size x size x 3)."""
    image_size: int = 84
    relative: bool = False
    """`flatten` adds the first object's pose in each later object's frame (computed from the
    recorded poses in G, so demos need no re-recording)."""

    def __post_init__(self) -> None:
        require(
            self.camera is None or self.camera in CAMERAS,
            self,
            "camera",
            f"None or one of {', '.join(CAMERAS)}",
        )
        require(self.image_size >= 8, self, "image_size", "at least 8 pixels")

    def low_dim_keys(self, joints: Mapping[str, int]) -> tuple[tuple[str, int], ...]:
        """(key, size in `flatten`) of every low-dimensional entry, in `flatten`'s order (each
        quaternion becomes 6 numbers); `joints` gives the joint count of each parameter's object
        (0 for none)."""
        keys = [("eef_pos", 3), ("eef_quat", 6), ("gripper", 1)]
        for name in self.objects:
            keys += [(f"{name}_pos", 3), (f"{name}_quat", 6)]
            if joints.get(name, 0):
                keys.append((f"{name}_joints", joints[name]))
        if self.relative:
            keys += [
                (f"{self.objects[0]}_in_{name}_{part}", size)
                for name in self.objects[1:]
                for part, size in (("pos", 3), ("quat", 6))
            ]
        return tuple(keys)

    def flatten(self, observation: Observation) -> NDArray[np.float32]:
        """The low-dimensional entries as one vector (eef, gripper, then the objects in order)."""
        parts = [
            observation["eef_pos"],
            rotation_6d(observation["eef_quat"]),
            observation["gripper"],
        ]
        R_G = {name: rotation(observation[f"{name}_quat"]) for name in self.objects}
        for name in self.objects:
            parts += [observation[f"{name}_pos"], _first_columns(R_G[name])]
            if f"{name}_joints" in observation:
                parts.append(observation[f"{name}_joints"])
        if self.relative:
            first = self.objects[0]
            R_GO, p_GO = R_G[first], observation[f"{first}_pos"]
            for name in self.objects[1:]:
                R_GH, p_GH = R_G[name], observation[f"{name}_pos"]
                parts += [R_GH.T @ (p_GO - p_GH), _first_columns(R_GH.T @ R_GO)]
        return np.concatenate(parts).astype(np.float32)


def rotation(wxyz: NDArray[Any]) -> NDArray[np.float64]:
    """The rotation matrix of quaternion `wxyz` (any norm; the identity for zero)."""
    w, x, y, z = (float(v) for v in wxyz)
    n = w * w + x * x + y * y + z * z
    s = 2.0 / n if n > 0 else 0.0
    return np.array(
        [
            [1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y)],
            [s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x)],
            [s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y)],
        ]
    )


def rotation_6d(wxyz: NDArray[Any]) -> NDArray[np.float32]:
    """The first two columns of the rotation matrix of quaternion `wxyz` (the same for q and -q)."""
    return _first_columns(rotation(wxyz))


def _first_columns(R: NDArray[np.float64]) -> NDArray[np.float32]:
    return R[:, :2].T.ravel().astype(np.float32)


def _quat(pose: Pose) -> NDArray[np.float32]:
    q = np.array(pose.wxyz, dtype=np.float32)
    return -q if q[0] < 0 else q  # q and -q are one rotation: keep one of them


def fixture_joints(spec: WorldSpec, body: str) -> tuple[str, ...]:
    """The names of the joints of fixture `body` (none for an object or a rigid fixture)."""
    for fixture in spec.fixtures:
        if fixture.name == body:
            return tuple(f"{link.name}_joint" for link in fixture.links[1:])
    return ()


def observe(world: PyBulletWorld, spec: ObservationSpec, bound: Mapping[str, str]) -> Observation:
    """The observation, `bound` mapping each of `spec.objects` to a body name."""
    X_WG = world.grasp_pose()
    X_GW = X_WG.inverse()
    result: Observation = {
        "eef_pos": np.array(X_WG.xyz, dtype=np.float32),
        "eef_quat": _quat(X_WG),
        "gripper": np.array([world.gripper_width()], dtype=np.float32),
    }
    for name in spec.objects:
        body = bound[name]
        X_GO = X_GW @ world.pose(body)
        result[f"{name}_pos"] = np.array(X_GO.xyz, dtype=np.float32)
        result[f"{name}_quat"] = _quat(X_GO)
        joints = fixture_joints(world.spec, body)
        if joints:
            result[f"{name}_joints"] = np.array(
                [world.joint(body, j) for j in joints], dtype=np.float32
            )
    if spec.camera is not None:
        result[f"{spec.camera}_image"] = render(world, spec.camera, spec.image_size)
    return result


def render(world: PyBulletWorld, camera: str, size: int) -> NDArray[np.uint8]:
    """An RGB image from the wrist camera (on the hand, looking along G's z past the fingers)
    or the front camera (facing the robot across the table)."""
    if camera == "wrist":
        X_WH = world.link_pose(HAND_LINK)
        R = X_WH.rotation()
        eye = np.array(X_WH.xyz) + R @ np.array([0.05, 0.0, 0.02])
        target = eye + R[:, 2] * 0.3
        view = Camera(tuple(eye), tuple(target), tuple(R[:, 0]), fov=70.0, width=size, height=size)
    else:
        view = Camera((0.55, 0.0, 0.55), (-0.15, 0.0, 0.1), fov=55.0, width=size, height=size)
    return world.render(view)
