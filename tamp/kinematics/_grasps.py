"""Grasps: where an object sits in the gripper.

A `Grasp` is X_GO, the object's pose in the grasp frame G (between the fingertips; z points out
of the palm towards the object, y is the direction the fingers close along), with the finger
opening it needs. The gripper approaches along G's z. Samplers by part shape:

- boxes: top grasps (fingers across a horizontal extent that fits), side grasps (approach along
  a horizontal axis); any named part, such as a nut's handle, is grasped as a box;
- cylinders: top grasps at any angle about the axis, side grasps from any direction; lying on
  their side, top grasps across the diameter anywhere along them;
- meshes: antipodal grasps, two surface points whose normals oppose, found by ray casting.

A friction grip far from an object's centre of mass lets a long object pivot about the fingers'
closing axis under its own weight; a `lever` keeps the grasps near it.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, replace
from typing import cast

import numpy as np
from numpy.typing import NDArray

from worlds.mass import highest_point, lowest_point, mass_properties
from worlds.pose import Pose
from worlds.robot import FINGERTIP_REACH, MAX_FINGER_WIDTH
from worlds.spec import Body, Box, Cylinder, Mesh, Part

_FIT = MAX_FINGER_WIDTH - 0.005
"""Widest span the fingers can close on, with a margin."""

OPEN_MARGIN = 0.02
"""Metres the fingers open beyond a grasp's width before closing on the object: the opening
IK plans the approach with and the executor uses."""

_DEPTH = 0.015
"""How far the fingertips reach past the top of what they grasp."""

_FLOOR_CLEARANCE = 0.001
"""Gap kept between the fingertips and the surface the object rests on, in metres."""

_MIN_CONTACT = 0.002
"""The least height of the part the finger pads must cover, in metres."""


@dataclass(frozen=True)
class Grasp:
    X_GO: Pose
    width: float
    """The finger opening that just fits the object, in metres."""
    kind: str = "top"
    """top, side, handle or antipodal."""

    @property
    def opening(self) -> float:
        """The finger opening to approach with."""
        return min(MAX_FINGER_WIDTH, self.width + OPEN_MARGIN)


def _frame(z_axis: np.ndarray, y_axis: np.ndarray, origin: np.ndarray) -> Pose:
    """A pose from its z and y axes (orthonormalised) and origin, in the part frame."""
    z = z_axis / np.linalg.norm(z_axis)
    y = y_axis - z * (y_axis @ z)
    y = y / np.linalg.norm(y)
    x = np.cross(y, z)
    matrix = np.eye(4)
    matrix[:3, 0], matrix[:3, 1], matrix[:3, 2], matrix[:3, 3] = x, y, z, origin
    return Pose.from_matrix(matrix)


def _slide(rng: np.random.Generator, limit: float, centre: float, lever: float) -> float:
    """A position in [-limit, limit] within `lever` of `centre` (the nearest end to `centre` if
    none is that close)."""
    low, high = max(-limit, centre - lever), min(limit, centre + lever)
    if low > high:
        return float(np.clip(centre, -limit, limit))
    return float(rng.uniform(low, high))


def _box_grasps(
    part: Part, rng: np.random.Generator, kind: str, p_BC: NDArray[np.float64], lever: float
) -> Iterator[Grasp]:
    assert isinstance(part.shape, Box)
    p_PC = part.pose.inverse().transform(p_BC)
    hx, hy, hz = part.shape.half_extents
    half = np.array([hx, hy, hz])
    options = []
    down = np.array([0.0, 0.0, -1.0])
    for axis in (0, 1):  # top grasps: fingers across x or y
        if 2 * half[axis] < _FIT:
            y = np.eye(3)[axis]
            other = 1 - axis
            slide = max(0.0, half[other] - 0.01)
            options.append(
                (
                    "top",
                    down,
                    y,
                    np.array([0.0, 0.0, hz - min(_DEPTH, hz)]),
                    2 * half[axis],
                    other,
                    slide,
                )
            )
    if kind != "top":
        for approach in (0, 1):  # side grasps: approach along x or y, fingers across the other
            across = 1 - approach
            if 2 * half[across] < _FIT:
                for sign in (-1.0, 1.0):
                    z = -sign * np.eye(3)[approach]
                    origin = (
                        sign * np.eye(3)[approach] * (half[approach] - min(_DEPTH, half[approach]))
                    )
                    options.append(
                        (
                            "side",
                            z,
                            np.eye(3)[across],
                            origin,
                            2 * half[across],
                            2,
                            max(0.0, hz - 0.01),
                        )
                    )
    if not options:
        return
    while True:
        label, z, y, origin, width, slide_axis, slide = options[int(rng.integers(len(options)))]
        point = origin.copy()
        point[slide_axis] += _slide(rng, slide, float(p_PC[slide_axis]), lever)
        flip = 1.0 if rng.random() < 0.5 else -1.0  # the gripper is symmetric: both ways round
        X_PG = _frame(z, flip * y, point)
        yield Grasp(
            (part.pose @ X_PG).inverse(), width, "handle" if part.name == "handle" else label
        )


def _cylinder_grasps(
    part: Part,
    rng: np.random.Generator,
    kind: str,
    up: NDArray[np.float64],
    p_BC: NDArray[np.float64],
    lever: float,
) -> Iterator[Grasp]:
    assert isinstance(part.shape, Cylinder)
    r, h = part.shape.radius, part.shape.half_height
    if abs(float(part.pose.rotation()[:, 2] @ up)) < math.cos(math.pi / 4):
        yield from _lying_cylinder_grasps(part, rng, up, p_BC, lever)
        return
    p_PC = part.pose.inverse().transform(p_BC)
    while True:
        angle = rng.uniform(-math.pi, math.pi)
        radial = np.array([math.cos(angle), math.sin(angle), 0.0])
        tangent = np.array([-math.sin(angle), math.cos(angle), 0.0])
        if kind != "top" and 2 * r < _FIT and rng.random() < 0.5:
            height = _slide(rng, max(0.0, h - 0.01), float(p_PC[2]), lever)
            X_PG = _frame(
                -radial, tangent, radial * (r - min(_DEPTH, r)) + np.array([0, 0, height])
            )
            yield Grasp((part.pose @ X_PG).inverse(), 2 * r, "side")
        elif 2 * r < _FIT:
            X_PG = _frame(
                np.array([0.0, 0.0, -1.0]), radial, np.array([0.0, 0.0, h - min(_DEPTH, h)])
            )
            yield Grasp((part.pose @ X_PG).inverse(), 2 * r, "top")
        else:
            return


def _lying_cylinder_grasps(
    part: Part,
    rng: np.random.Generator,
    up: NDArray[np.float64],
    p_BC: NDArray[np.float64],
    lever: float,
) -> Iterator[Grasp]:
    """Top grasps of a cylinder on its side: straight down along `up`, the fingers across its
    diameter, anywhere along it (from its end, the only top a standing cylinder has, the hand
    came in along the table)."""
    assert isinstance(part.shape, Cylinder)
    r, h = part.shape.radius, part.shape.half_height
    if 2 * r >= _FIT:
        return
    axis = part.pose.rotation()[:, 2]
    across = np.cross(axis, up)
    centre = np.array(part.pose.xyz)
    centre_of_mass = float((np.asarray(p_BC) - centre) @ axis)
    while True:
        along = _slide(rng, max(0.0, h - 0.01), centre_of_mass, lever)
        flip = 1.0 if rng.random() < 0.5 else -1.0
        origin = centre + axis * along + up * (r - min(_DEPTH, r))
        yield Grasp(_frame(-up, flip * across, origin).inverse(), 2 * r, "top")


def _ray_hits(origin: np.ndarray, direction: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Distances along the ray to every triangle it crosses (Moller-Trumbore, all at once)."""
    v0, v1, v2 = triangles[:, 0], triangles[:, 1], triangles[:, 2]
    e1, e2 = v1 - v0, v2 - v0
    p = np.cross(direction, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > 1e-12
    inverse = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    t_vec = origin - v0
    u = np.einsum("ij,ij->i", t_vec, p) * inverse
    q = np.cross(t_vec, e1)
    v = (q @ direction) * inverse
    t = np.einsum("ij,ij->i", e2, q) * inverse
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 1e-6)
    hits: np.ndarray = t[hit]
    return hits


def _antipodal_grasps(
    part: Part, rng: np.random.Generator, p_BC: NDArray[np.float64], lever: float
) -> Iterator[Grasp]:
    import trimesh

    assert isinstance(part.shape, Mesh)
    mesh = cast(trimesh.Trimesh, trimesh.load(part.shape.file, force="mesh"))
    mesh.apply_scale(part.shape.scale)  # type: ignore[no-untyped-call]
    triangles = np.asarray(mesh.triangles)
    for _ in range(2000):
        points, faces = trimesh.sample.sample_surface(mesh, 1, seed=int(rng.integers(2**31)))
        normal = np.asarray(mesh.face_normals[faces[0]])
        start = np.asarray(points[0])
        distances = _ray_hits(start - normal * 1e-5, -normal, triangles)
        if not len(distances):
            continue
        width = float(distances.min())  # the first wall the ray leaves through
        if width > _FIT or width < 0.002:
            continue
        other = start - normal * width
        center = (start + other) / 2
        if np.linalg.norm(part.pose.transform(center) - p_BC) > lever:
            continue
        y = -normal
        # Approach from above where possible: the z axis orthogonal to the closing direction.
        z = np.array([0.0, 0.0, -1.0]) - y * y[2]
        if np.linalg.norm(z) < 0.1:
            z = np.cross(y, [1.0, 0.0, 0.0])
        X_PG = _frame(z, y, center)
        yield Grasp((part.pose @ X_PG).inverse(), width, "antipodal")


def resting_frame(R_WO: NDArray[np.float64]) -> Pose:
    """X_OR: the object frame turned by quarter turns so that its z axis is the object's axis
    nearest the world's vertical (the identity for an object standing as modelled)."""
    up = np.asarray(R_WO).T @ np.array([0.0, 0.0, 1.0])
    return Pose.from_matrix(_turn_onto_z(up))


def _turn_onto_z(direction: NDArray[np.float64]) -> NDArray[np.float64]:
    """The quarter-turn rotation M (a 4x4 matrix) whose z axis is the coordinate axis nearest
    `direction`, signed, with its x and y axes the other two in cyclic order."""
    k = int(np.argmax(np.abs(direction)))
    sign = 1.0 if direction[k] > 0 else -1.0
    eye = np.eye(3)
    M = np.eye(4)
    M[:3, 0], M[:3, 1], M[:3, 2] = sign * eye[(k + 1) % 3], eye[(k + 2) % 3], sign * eye[k]
    return M


def _upright(part: Part) -> Part:
    """The same box described with its axis nearest the vertical as its z: the box sampler
    grasps "from the top" along the part's own z."""
    if not isinstance(part.shape, Box):
        return part  # a cylinder on its side is grasped across its body (`_lying_cylinder_grasps`)
    X_RP = part.pose.matrix()
    M = _turn_onto_z(X_RP[2, :3])  # the part's axes' vertical components
    half = np.abs(M[:3, :3]).T @ np.array(part.shape.half_extents)
    return replace(
        part,
        shape=Box(cast(tuple[float, float, float], tuple(float(v) for v in half))),
        pose=Pose.from_matrix(X_RP @ M),
    )


def sample_grasps(
    body: Body,
    rng: np.random.Generator,
    *,
    kind: str = "any",
    part: str | None = None,
    R_WO: NDArray[np.float64] | None = None,
    up: NDArray[np.float64] | None = None,
    lever: float = math.inf,
) -> Iterator[Grasp]:
    """Grasps of `body` (of its part named `part`, if given), forever or until none exist.
    `kind` "top" keeps to top grasps (and handles). Given the object's orientation `R_WO`,
    "top" is the side that is up in the world: a box that fell on its side is grasped from
    above, not along the table. `up`: the world's vertical in the body's frame (its z by
    default; `R_WO` gives it), which a cylinder lying on its side is grasped along. `lever`:
    metres a grasp may be from the body's centre of mass along the part (an antipodal one: in
    any direction); where no grasp is that close, the part's nearest end to it."""
    if R_WO is not None:
        X_RO = resting_frame(R_WO).inverse()
        up_R = X_RO.rotation() @ (np.asarray(R_WO).T @ np.array([0.0, 0.0, 1.0]))
        if not np.allclose(X_RO.rotation(), np.eye(3)):
            turned = tuple(_upright(replace(p, pose=X_RO @ p.pose)) for p in body.base.parts)
            resting = replace(body, links=(replace(body.base, parts=turned), *body.links[1:]))
            turned_grasps = sample_grasps(resting, rng, kind=kind, part=part, up=up_R, lever=lever)
            for in_resting in turned_grasps:
                yield replace(in_resting, X_GO=in_resting.X_GO @ X_RO)  # X_GR @ X_RO
            return
    parts = [p for p in body.base.parts if part is None or p.name == part]
    if not parts:
        raise ValueError(f"{body.name} has no part named {part!r}")
    floor = lowest_point(body.base.parts)
    vertical = np.array([0.0, 0.0, 1.0]) if up is None else np.asarray(up, dtype=float)
    # The centre of mass only matters within a finite lever (and a mesh's costs a trimesh load).
    p_BC = np.array(mass_properties(body.base).center) if math.isfinite(lever) else np.zeros(3)
    generators = []
    for candidate in parts:
        if isinstance(candidate.shape, Box):
            grasps = _box_grasps(candidate, rng, kind, p_BC, lever)
        elif isinstance(candidate.shape, Cylinder):
            grasps = _cylinder_grasps(candidate, rng, kind, vertical, p_BC, lever)
        else:
            grasps = _antipodal_grasps(candidate, rng, p_BC, lever)
        top = highest_point((candidate,))
        if top - floor - _FLOOR_CLEARANCE >= _MIN_CONTACT:  # else too thin to pinch off the table
            generators.append((grasps, top))
    while generators:
        grasps, top = generators[int(rng.integers(len(generators)))]
        grasp = next(grasps, None)
        if grasp is None:
            generators.remove((grasps, top))
            continue
        yield _clear_of_floor(grasp, floor)


def _clear_of_floor(grasp: Grasp, floor: float) -> Grasp:
    """`grasp` raised so that the fingertips stay above the body's resting surface (z = `floor`
    in the body frame). Only grasps approaching from above can reach it; the others pass."""
    matrix = grasp.X_GO.inverse().matrix()
    z_axis = matrix[:3, 2]
    if z_axis[2] > -0.5:
        return grasp
    lift = floor + _FLOOR_CLEARANCE - (matrix[2, 3] + z_axis[2] * FINGERTIP_REACH)
    if lift <= 0:
        return grasp
    matrix[2, 3] += lift
    return Grasp(Pose.from_matrix(matrix).inverse(), grasp.width, grasp.kind)
