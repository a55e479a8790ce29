"""The sphere check's inner loops, compiled by Numba: per configuration, forward kinematics,
then bounding spheres before spheres, stopping at the first sure collision.

One configuration at a time, with early exits, is what makes it fast: the NumPy form of the same
tests over a batch ran at Drake's rate (16k configurations per second at d75904f), because every
test ran on every configuration and every batch paid some sixty calls' overhead (see
docs/decisions.md, "Collision checking"). Compiled once per machine (``cache=True``).
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

Array = NDArray[np.float64]
Chain = tuple[Array, Array, Array, Array, Array, Array, NDArray[np.bool_]]
"""The joints: X_WBase, R_PF, p_PF, axes, R_MC, p_MC and whether X_MC is the identity."""
Spheres = tuple[Array, Array, Array, NDArray[np.intp]]
"""Centres (S x 3, each in its link's frame), outer radii, inner radii, the link each rides on."""
Groups = tuple[NDArray[np.intp], NDArray[np.intp], NDArray[np.intp], Array, Array]
"""Per group: its first sphere, its count, its link, its bounding centre (G x 3) and radius."""
Boxes = tuple[Array, Array, Array, NDArray[np.bool_], NDArray[np.intp]]
"""R_WB (B x 3 x 3), p_WB, half extents, whether each is the shape itself, and the first group
each counts against."""
Tables = tuple[NDArray[np.intp], Array, Array, NDArray[np.intp], NDArray[np.int8]]
"""Per table: its two joints (T x 2), its grid's first values (T x 2), its step, its shape
(T x 2), and its cells (T x rows x columns: 0 apart, 1 touching, 2 unsure)."""


@njit(cache=True)
def _apply(R: Array, v: Array, p: Array, out: Array) -> None:
    """out = R v + p, for 3 x 3 R (written out: Numba's matrix product needs SciPy's BLAS)."""
    for i in range(3):
        out[i] = R[i, 0] * v[0] + R[i, 1] * v[1] + R[i, 2] * v[2] + p[i]


@njit(cache=True)
def _product(A: Array, B: Array, out: Array) -> None:
    """out = A B for 3 x 3 matrices (`out` may not be either)."""
    for i in range(3):
        for j in range(3):
            out[i, j] = A[i, 0] * B[0, j] + A[i, 1] * B[1, j] + A[i, 2] * B[2, j]


@njit(cache=True)
def _frames(q: Array, chain: Chain, R: Array, p: Array) -> None:
    """R_WL and p_WL of links 1-7 at `q` into `R` (7 x 3 x 3) and `p` (7 x 3)."""
    X_WBase, R_PF, p_PF, axes, R_MC, p_MC, plain = chain
    Rc = X_WBase[:3, :3].copy()
    pc = X_WBase[:3, 3].copy()
    turn = np.empty((3, 3))
    local = np.empty((3, 3))
    moved = np.empty(3)
    for i in range(7):
        _apply(Rc, p_PF[i], pc, moved)
        pc[:] = moved
        x, y, z = axes[i, 0], axes[i, 1], axes[i, 2]
        c, s = np.cos(q[i]), np.sin(q[i])
        t = 1.0 - c
        turn[0, 0], turn[0, 1], turn[0, 2] = t * x * x + c, t * x * y - s * z, t * x * z + s * y
        turn[1, 0], turn[1, 1], turn[1, 2] = t * x * y + s * z, t * y * y + c, t * y * z - s * x
        turn[2, 0], turn[2, 1], turn[2, 2] = t * x * z - s * y, t * y * z + s * x, t * z * z + c
        _product(R_PF[i], turn, local)
        _product(Rc, local, R[i])
        Rc[:] = R[i]
        if not plain[i]:
            _apply(Rc, p_MC[i], pc, moved)
            pc[:] = moved
            _product(Rc, R_MC[i], R[i])
            Rc[:] = R[i]
        p[i] = pc


@njit(cache=True)
def link_frames(qs: Array, chain: Chain) -> tuple[Array, Array]:
    """R_WL (N x 7 x 3 x 3) and p_WL (N x 7 x 3) at each row of `qs`."""
    R = np.empty((len(qs), 7, 3, 3))
    p = np.empty((len(qs), 7, 3))
    for n in range(len(qs)):
        _frames(qs[n], chain, R[n], p[n])
    return R, p


@njit(cache=True)
def _squared(a: Array, b: Array) -> float:
    x, y, z = a[0] - b[0], a[1] - b[1], a[2] - b[2]
    squared: float = x * x + y * y + z * z
    return squared


@njit(cache=True)
def _box_squared(point: Array, R_WB: Array, p_WB: Array, half: Array) -> float:
    """The squared distance from `point` to the box (0 inside)."""
    total: float = 0.0
    for axis in range(3):
        local = (
            R_WB[0, axis] * (point[0] - p_WB[0])
            + R_WB[1, axis] * (point[1] - p_WB[1])
            + R_WB[2, axis] * (point[2] - p_WB[2])
        )
        outside = abs(local) - half[axis]
        if outside > 0.0:
            total += outside * outside
    return total


CLEAR, UNSURE, HIT = 0, 1, 2
"""A configuration's verdict: surely free, not sure, surely in collision."""


@njit(cache=True)
def _tabled(q: Array, tables: Tables) -> int:
    """The verdict of the pairs judged by their tables (`SelfTable`)."""
    joints, low, step, shape, cells = tables
    verdict = CLEAR
    for t in range(len(step)):
        row = min(max(int((q[joints[t, 0]] - low[t, 0]) / step[t]), 0), shape[t, 0] - 1)
        column = min(max(int((q[joints[t, 1]] - low[t, 1]) / step[t]), 0), shape[t, 1] - 1)
        state = cells[t, row, column]
        if state == 1:
            return HIT
        if state == 2:
            verdict = UNSURE
    return verdict


@njit(cache=True)
def _against_scene(
    world: Array, bounds: Array, margin: float, spheres: Spheres, groups: Groups, boxes: Boxes
) -> int:
    """The verdict of the spheres against the boxes."""
    _, radii, inner, _ = spheres
    first, count, _, _, bound_radii = groups
    R_WB, p_WB, half, exact, from_group = boxes
    verdict = CLEAR
    for g in range(len(first)):
        reach = bound_radii[g] + margin
        for b in range(len(half)):
            if g < from_group[b]:
                continue
            if _box_squared(bounds[g], R_WB[b], p_WB[b], half[b]) >= reach * reach:
                continue
            for s in range(first[g], first[g] + count[g]):
                squared = _box_squared(world[s], R_WB[b], p_WB[b], half[b])
                if squared < (radii[s] + margin) ** 2:
                    if exact[b] and squared < inner[s] * inner[s]:
                        return HIT
                    verdict = UNSURE
    return verdict


@njit(cache=True)
def _against_itself(
    world: Array, bounds: Array, spheres: Spheres, groups: Groups, pairs: NDArray[np.intp]
) -> int:
    """The verdict of the spheres of the pairs of groups tested against each other."""
    _, radii, inner, _ = spheres
    first, count, _, _, bound_radii = groups
    verdict = CLEAR
    for k in range(len(pairs)):
        a, b = pairs[k, 0], pairs[k, 1]
        if _squared(bounds[a], bounds[b]) >= (bound_radii[a] + bound_radii[b]) ** 2:
            continue
        for i in range(first[a], first[a] + count[a]):
            if _squared(world[i], bounds[b]) >= (radii[i] + bound_radii[b]) ** 2:
                continue
            for j in range(first[b], first[b] + count[b]):
                squared = _squared(world[i], world[j])
                if squared < (radii[i] + radii[j]) ** 2:
                    deep = inner[i] + inner[j]
                    if inner[i] > 0 and inner[j] > 0 and squared < deep * deep:
                        return HIT
                    verdict = UNSURE
    return verdict


@njit(cache=True)
def classify(
    qs: Array,
    margins: Array,
    chain: Chain,
    spheres: Spheres,
    groups: Groups,
    boxes: Boxes,
    pairs: NDArray[np.intp],
    tables: Tables,
) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """Per row of `qs`: sure free, and sure in collision (`SphereChecker.classify`)."""
    centres, _, _, ride = spheres
    _, _, group_ride, bound_centres, _ = groups
    free = np.ones(len(qs), dtype=np.bool_)
    hit = np.zeros(len(qs), dtype=np.bool_)
    R = np.empty((7, 3, 3))
    p = np.empty((7, 3))
    world = np.empty((len(ride), 3))
    bounds = np.empty((len(group_ride), 3))
    for n in range(len(qs)):
        verdict = _tabled(qs[n], tables)
        if verdict != HIT:
            _frames(qs[n], chain, R, p)
            for s in range(len(ride)):
                _apply(R[ride[s]], centres[s], p[ride[s]], world[s])
            for g in range(len(group_ride)):
                _apply(R[group_ride[g]], bound_centres[g], p[group_ride[g]], bounds[g])
            verdict = max(
                verdict, _against_scene(world, bounds, margins[n], spheres, groups, boxes)
            )
        if verdict != HIT:
            verdict = max(verdict, _against_itself(world, bounds, spheres, groups, pairs))
        free[n] = verdict == CLEAR
        hit[n] = verdict == HIT
    return free, hit
