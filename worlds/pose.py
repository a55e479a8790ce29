"""Rigid poses, named in monogram notation: ``X_WG`` is the pose of frame G in frame W.

A `Pose` is a translation and a unit quaternion in **(w, x, y, z)** order (Drake's); PyBullet's
(x, y, z, w) order only appears at the PyBullet boundary (`to_pybullet`, `from_pybullet`). Poses
are frozen and hashable, so equal poses made by two samplers are one planning object.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Vector = tuple[float, float, float]
Quaternion = tuple[float, float, float, float]
"""(w, x, y, z), unit norm."""


def _normalise(q: Sequence[float]) -> Quaternion:
    w, x, y, z = (float(v) for v in q)
    norm = math.sqrt(w * w + x * x + y * y + z * z)
    if norm == 0:
        raise ValueError("a rotation quaternion cannot be zero")
    if w < 0:  # one sign per rotation, so that equal rotations compare equal
        w, x, y, z = -w, -x, -y, -z
    return (w / norm, x / norm, y / norm, z / norm)


def _multiply(a: Quaternion, b: Quaternion) -> Quaternion:
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


@dataclass(frozen=True)
class Pose:
    xyz: Vector = (0.0, 0.0, 0.0)
    wxyz: Quaternion = (1.0, 0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        object.__setattr__(self, "xyz", tuple(float(v) for v in self.xyz))
        object.__setattr__(self, "wxyz", _normalise(self.wxyz))
        if len(self.xyz) != 3:
            raise ValueError(f"a position has 3 coordinates, not {len(self.xyz)}")

    @classmethod
    def from_rpy(cls, xyz: Sequence[float] = (0, 0, 0), rpy: Sequence[float] = (0, 0, 0)) -> Pose:
        """From roll, pitch, yaw (radians, applied about x, then y, then z of the fixed frame)."""
        roll, pitch, yaw = (float(v) / 2 for v in rpy)
        cr, sr, cp, sp, cy, sy = (
            math.cos(roll),
            math.sin(roll),
            math.cos(pitch),
            math.sin(pitch),
            math.cos(yaw),
            math.sin(yaw),
        )
        quaternion = (
            cr * cp * cy + sr * sp * sy,
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
        )
        return cls(tuple(float(v) for v in xyz), quaternion)  # type: ignore[arg-type]

    @classmethod
    def from_matrix(cls, matrix: NDArray[np.float64]) -> Pose:
        """From a 4x4 homogeneous transform (or 3x4)."""
        r = np.asarray(matrix, dtype=float)[:3, :3]
        trace = r[0, 0] + r[1, 1] + r[2, 2]
        # Shepperd's method: divide by the largest of the four candidates, for accuracy.
        if trace > 0:
            s = 2 * math.sqrt(1 + trace)
            q = (s / 4, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s)
        elif r[0, 0] > r[1, 1] and r[0, 0] > r[2, 2]:
            s = 2 * math.sqrt(1 + r[0, 0] - r[1, 1] - r[2, 2])
            q = ((r[2, 1] - r[1, 2]) / s, s / 4, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s)
        elif r[1, 1] > r[2, 2]:
            s = 2 * math.sqrt(1 + r[1, 1] - r[0, 0] - r[2, 2])
            q = ((r[0, 2] - r[2, 0]) / s, (r[0, 1] + r[1, 0]) / s, s / 4, (r[1, 2] + r[2, 1]) / s)
        else:
            s = 2 * math.sqrt(1 + r[2, 2] - r[0, 0] - r[1, 1])
            q = ((r[1, 0] - r[0, 1]) / s, (r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, s / 4)
        return cls(tuple(float(v) for v in np.asarray(matrix)[:3, 3]), q)  # type: ignore[arg-type]

    @classmethod
    def from_pybullet(cls, position: Sequence[float], xyzw: Sequence[float]) -> Pose:
        x, y, z, w = xyzw
        return cls(tuple(float(v) for v in position), (w, x, y, z))  # type: ignore[arg-type]

    def to_pybullet(self) -> tuple[Vector, tuple[float, float, float, float]]:
        w, x, y, z = self.wxyz
        return self.xyz, (x, y, z, w)

    def rotation(self) -> NDArray[np.float64]:
        w, x, y, z = self.wxyz
        return np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
            ]
        )

    def matrix(self) -> NDArray[np.float64]:
        result = np.eye(4)
        result[:3, :3] = self.rotation()
        result[:3, 3] = self.xyz
        return result

    def __matmul__(self, other: Pose) -> Pose:
        """``X_AC = X_AB @ X_BC``."""
        point = self.rotation() @ np.array(other.xyz) + np.array(self.xyz)
        return Pose(tuple(float(v) for v in point), _multiply(self.wxyz, other.wxyz))  # type: ignore[arg-type]

    def inverse(self) -> Pose:
        w, x, y, z = self.wxyz
        conjugate = (w, -x, -y, -z)
        point = -(Pose((0, 0, 0), conjugate).rotation() @ np.array(self.xyz))
        return Pose(tuple(float(v) for v in point), conjugate)  # type: ignore[arg-type]

    def transform(self, point: Sequence[float] | NDArray[np.float64]) -> NDArray[np.float64]:
        result: NDArray[np.float64] = self.rotation() @ np.asarray(point, dtype=float) + np.array(
            self.xyz
        )
        return result

    def rpy(self) -> Vector:
        """Roll, pitch, yaw (the inverse of `from_rpy`), as URDF writes rotations."""
        r = self.rotation()
        pitch = math.asin(max(-1.0, min(1.0, -r[2, 0])))
        if abs(r[2, 0]) < 1 - 1e-9:
            roll = math.atan2(r[2, 1], r[2, 2])
            yaw = math.atan2(r[1, 0], r[0, 0])
        else:  # gimbal lock: put the rotation in yaw
            roll = 0.0
            yaw = math.atan2(-r[0, 1], r[1, 1])
        return (roll, pitch, yaw)

    @property
    def yaw(self) -> float:
        w, x, y, z = self.wxyz
        return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))

    def angle_to(self, other: Pose) -> float:
        """The rotation angle between the two orientations, in radians."""
        dot = abs(sum(a * b for a, b in zip(self.wxyz, other.wxyz, strict=True)))
        return 2 * math.acos(min(1.0, dot))

    def distance_to(self, other: Pose) -> float:
        return math.dist(self.xyz, other.xyz)

    def rounded(self, digits: int = 6) -> Pose:
        """The same pose with coordinates rounded (stable names, readable JSON)."""
        return Pose(
            tuple(round(v, digits) for v in self.xyz),  # type: ignore[arg-type]
            tuple(round(v, digits) for v in self.wxyz),  # type: ignore[arg-type]
        )


IDENTITY = Pose()
"""The identity pose (immutable, so it can be every default)."""
