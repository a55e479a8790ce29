"""Mass properties of a link from its parts (mass spread by volume, inertia about the centre),
and the extents planners need (lowest point, bounding radius)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import cast

import numpy as np
from numpy.typing import NDArray

from worlds.spec import Box, Cylinder, Link, Mesh, Part, Shape


@dataclass(frozen=True)
class MassProperties:
    mass: float
    center: tuple[float, float, float]
    """The centre of mass in the link frame."""
    inertia: tuple[tuple[float, float, float], ...]
    """The 3x3 rotational inertia about the centre of mass, in the link frame's axes."""


@lru_cache(maxsize=64)
def _mesh(file: str, scale: float) -> tuple[float, NDArray[np.float64], NDArray[np.float64]]:
    """Volume, centroid and unit-density inertia (about the centroid) of a mesh, via trimesh."""
    import trimesh

    mesh = cast(trimesh.Trimesh, trimesh.load(file, force="mesh"))
    mesh.apply_scale(scale)  # type: ignore[no-untyped-call]
    if not mesh.is_watertight:
        mesh = mesh.convex_hull  # an open mesh has no volume: its hull is the usual stand-in
    return (
        float(mesh.volume),
        np.array(mesh.center_mass),
        np.array(mesh.moment_inertia) / max(mesh.volume, 1e-12),
    )


def volume(shape: Shape) -> float:
    if isinstance(shape, Box):
        hx, hy, hz = shape.half_extents
        return 8 * hx * hy * hz
    if isinstance(shape, Cylinder):
        return math.pi * shape.radius**2 * 2 * shape.half_height
    return _mesh(shape.file, shape.scale)[0]


def _unit_inertia(shape: Shape) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The centroid (in the part frame) and the inertia per unit mass about it."""
    if isinstance(shape, Box):
        x, y, z = (2 * h for h in shape.half_extents)
        return np.zeros(3), np.diag([y * y + z * z, x * x + z * z, x * x + y * y]) / 12
    if isinstance(shape, Cylinder):
        r, h = shape.radius, 2 * shape.half_height
        side = (3 * r * r + h * h) / 12
        return np.zeros(3), np.diag([side, side, r * r / 2])
    assert isinstance(shape, Mesh)
    _, centroid, inertia = _mesh(shape.file, shape.scale)
    return centroid, inertia


def mass_properties(link: Link, mass: float | None = None) -> MassProperties:
    """The link's mass (or `mass`) spread over its parts by volume."""
    total = link.mass if mass is None else mass
    volumes = [volume(p.shape) for p in link.parts]
    whole = sum(volumes)
    masses = [total * v / whole for v in volumes]
    centers = []
    for part in link.parts:
        centroid, _ = _unit_inertia(part.shape)
        centers.append(part.pose.transform(centroid))
    center = sum((m * c for m, c in zip(masses, centers, strict=True)), np.zeros(3)) / max(
        total, 1e-12
    )
    inertia = np.zeros((3, 3))
    for part, m, c in zip(link.parts, masses, centers, strict=True):
        _, unit = _unit_inertia(part.shape)
        rotation = part.pose.rotation()
        d = c - center
        inertia += m * (rotation @ unit @ rotation.T) + m * (d @ d * np.eye(3) - np.outer(d, d))
    cx, cy, cz = (float(v) for v in center)
    rows = tuple((float(r[0]), float(r[1]), float(r[2])) for r in inertia)
    return MassProperties(total, (cx, cy, cz), rows)


def lowest_point(parts: tuple[Part, ...]) -> float:
    """The lowest z of the parts in the link frame (a resting object's height above its surface)."""
    lowest = math.inf
    for part in parts:
        for corner in _corners(part):
            lowest = min(lowest, float(corner[2]))
    return lowest


def highest_point(parts: tuple[Part, ...]) -> float:
    """The highest z of the parts in the link frame."""
    return max(float(c[2]) for part in parts for c in _corners(part))


def bounding_radius(parts: tuple[Part, ...]) -> float:
    """The largest distance of any point of the parts from the link frame's origin."""
    return max(float(np.linalg.norm(c)) for part in parts for c in _corners(part))


def _corners(part: Part) -> list[NDArray[np.float64]]:
    shape = part.shape
    if isinstance(shape, Box):
        hx, hy, hz = shape.half_extents
        points = [(sx * hx, sy * hy, sz * hz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    elif isinstance(shape, Cylinder):
        r, h = shape.radius, shape.half_height
        points = [
            (r * math.cos(a), r * math.sin(a), z)
            for a in np.linspace(0, 2 * math.pi, 16)
            for z in (-h, h)
        ]
    else:
        import trimesh

        mesh = cast(trimesh.Trimesh, trimesh.load(shape.file, force="mesh"))
        points = [tuple(v) for v in mesh.vertices * shape.scale]
    return [part.pose.transform(p) for p in points]
