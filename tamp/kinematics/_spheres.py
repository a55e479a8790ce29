"""Is the arm in collision, for many configurations at once?

The arm (and what it holds) as spheres, the scene as oriented boxes, tested over a whole batch
of configurations in one call, as VAMP (Thomason, Kingston and Kavraki, ICRA 2024) does with
SIMD; the loops are compiled (`tamp.kinematics._sphere_kernel`). The spheres cover each link's
collision geometry (the convex hull Drake checks: every point of it lies in a sphere of its
link), and each scene shape is replaced by a box that contains it, so a configuration the
spheres find free of the scene is free of it for Drake too (the converse does not hold). The arm
against itself: links with three or more joints between them by their spheres; nearer ones
(spheres that cover a link overlap those of its neighbour's neighbour) by a table of Drake's
distance over the two joints that move one relative to the other (`SelfTable`); the base link,
which does not move, as boxes of the scene that count against the links Drake checks it with.

Each test runs twice: a link's bounding sphere first (broad), then its spheres where that could
not clear it. Spheres are fitted once per arm (seconds), to points filling each hull.

Forward kinematics follows the joints of Drake's plant: a revolute joint puts its child at
X_PC = X_PF R(axis, q) X_MC^-1 (F and M the joint's frames on parent and child).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from pydrake.geometry import Box, GeometryId, QueryObject, Role, SceneGraphInspector, Shape
from pydrake.multibody.tree import RevoluteJoint

from tamp.kinematics import _sphere_kernel as kernel
from tamp.kinematics._collisions import Attachment, CollisionChecker
from worlds.drake_world import DrakeWorld
from worlds.robot import FINGER_LINKS, HAND_LINK, MAX_FINGER_WIDTH, X_HandGrasp

Array = NDArray[np.float64]

SPACING = 0.004
"""Metres between the points a link's spheres are fitted to; every radius is padded by `PAD`,
so that the spheres cover the hull between the points too."""
PAD = SPACING * 0.87
"""Half a grid cell's diagonal: no point of the hull is further from the nearest point."""
HAND = 7
HELD = 8


def fit_spheres(points: Array, radius: float, most: int = 24) -> tuple[Array, Array]:
    """Spheres covering every one of `points` (M x 3), as few as give none a radius over
    `radius` (at most `most`): centres by k-means from farthest-point seeds on a sample of the
    points (deterministic), each then moved towards the middle of its points (Badoiu and
    Clarkson's iteration); each radius the distance to the farthest of all the points nearest
    its centre."""
    step = max(1, len(points) // 3000)
    sample = points[::step]
    for count in range(1, most + 1):
        centres = _cover(sample, count)
        nearest = np.argmin(np.linalg.norm(points[:, None] - centres[None], axis=2), axis=1)
        radii = np.array(
            [np.linalg.norm(points[nearest == k] - centres[k], axis=1).max() for k in range(count)]
        )
        if radii.max() <= radius:
            break
    return centres, radii


def _cover(points: Array, count: int) -> Array:
    chosen = [points[np.argmin(np.linalg.norm(points - points.mean(0), axis=1))]]
    for _ in range(count - 1):
        gaps = np.min(np.linalg.norm(points[:, None] - np.array(chosen)[None], axis=2), axis=1)
        chosen.append(points[np.argmax(gaps)])
    centres = np.array(chosen)
    for _ in range(15):
        nearest = np.argmin(np.linalg.norm(points[:, None] - centres[None], axis=2), axis=1)
        centres = np.array([points[nearest == k].mean(0) for k in range(count)])
    nearest = np.argmin(np.linalg.norm(points[:, None] - centres[None], axis=2), axis=1)
    for k in range(count):
        cluster = points[nearest == k]
        for step in range(1, 40):  # towards the farthest point: the minimal enclosing sphere
            far = cluster[np.argmax(np.linalg.norm(cluster - centres[k], axis=1))]
            centres[k] = centres[k] + (far - centres[k]) / (step + 1)
    return centres


def hull(shape: Shape) -> tuple[Array, Array, Array]:
    """`shape` as Drake checks it (a mesh: its convex hull), in its frame: its vertices, and
    the half-spaces {x: normal . x <= offset} it is the intersection of (normals, offsets)."""
    if isinstance(shape, Box):
        half = np.array([shape.width(), shape.depth(), shape.height()]) / 2
        corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
        return corners * half, np.vstack([np.eye(3), -np.eye(3)]), np.concatenate([half, half])
    mesh = shape.GetConvexHull()  # type: ignore[attr-defined]
    vertices = np.array([mesh.vertex(i) for i in range(mesh.num_vertices())])
    normals = np.array([mesh.face_normal(f) for f in range(mesh.num_faces())])
    offsets = np.array(
        [normals[f] @ mesh.vertex(mesh.element(f).vertex(0)) for f in range(mesh.num_faces())]
    )
    return vertices, normals, offsets


def hull_points(vertices: Array, normals: Array, offsets: Array) -> Array:
    """Points filling a hull: its vertices and a grid of `SPACING` inside it."""
    low, high = vertices.min(0), vertices.max(0)
    axes = [np.arange(lo, hi + SPACING, SPACING) for lo, hi in zip(low, high, strict=True)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    inside = np.all(grid @ normals.T <= offsets + 1e-9, axis=1)
    return np.vstack([vertices, grid[inside]])


def inscribed(centres: Array, hulls: Sequence[tuple[Array, Array]]) -> Array:
    """Per centre, the radius of the largest sphere about it inside one of `hulls` (normals,
    offsets), 0 for a centre inside none."""
    depth = np.zeros(len(centres))
    for normals, offsets in hulls:
        depth = np.maximum(depth, np.min(offsets - centres @ normals.T, axis=1))
    return depth


def _moved(X: Array, normals: Array, offsets: Array) -> tuple[Array, Array]:
    """Half-spaces given in a frame F, in the frame X = X_LF is given in."""
    moved = normals @ X[:3, :3].T
    return moved, offsets + moved @ X[:3, 3]


def _transform(X: Array, points: Array) -> Array:
    return points @ X[:3, :3].T + X[:3, 3]


@dataclass(frozen=True)
class Group:
    """The spheres of one rigid piece, in its frame: outer ones covering its geometry (`centres`,
    `radii`), and about the same centres inner ones inside it (`inner`, 0 where a centre lies
    outside every hull)."""

    centres: Array
    radii: Array
    inner: Array

    @classmethod
    def fit(cls, shapes: Sequence[tuple[Array, Shape]], radius: float) -> Group:
        """Spheres of radius at most about `radius` for `shapes` (each with its pose X_LS in
        the piece's frame L)."""
        hulls = [(X, *hull(shape)) for X, shape in shapes]
        points = np.vstack([_transform(X, hull_points(v, n, d)) for X, v, n, d in hulls])
        centres, radii = fit_spheres(points, radius - PAD)
        inner = inscribed(centres, [_moved(X, n, d) for X, _, n, d in hulls])
        return cls(centres, radii + PAD, inner)


@dataclass(frozen=True)
class SphereSet:
    """Spheres riding on the arm's frames, all groups' one after the other: `centres` (S x 3,
    each in the frame of link `ride`, S), outer `radii` and `inner` radii (S). Per group (a link, the hand piece, a held object): its spheres `first` .. `first + count`,
    its frame `group_ride`, and its bounding sphere (`bound_centres`, G x 3; `bound_radii`)."""

    centres: Array
    radii: Array
    inner: Array
    ride: NDArray[np.intp]
    first: NDArray[np.intp]
    count: NDArray[np.intp]
    group_ride: NDArray[np.intp]
    bound_centres: Array
    bound_radii: Array

    @classmethod
    def of(cls, ride: Sequence[int], groups: Sequence[Group]) -> SphereSet:
        count = np.array([len(g.radii) for g in groups])
        middle = np.array([(g.centres.max(0) + g.centres.min(0)) / 2 for g in groups])
        bound = [
            np.max(np.linalg.norm(g.centres - m, axis=1) + g.radii)
            for g, m in zip(groups, middle, strict=True)
        ]
        return cls(
            np.ascontiguousarray(np.vstack([g.centres for g in groups])),
            np.concatenate([g.radii for g in groups]),
            np.concatenate([g.inner for g in groups]),
            np.repeat(np.array(ride), count),
            np.concatenate([[0], np.cumsum(count)[:-1]]),
            count,
            np.array(ride),
            middle,
            np.array(bound),
        )


class SphereArm:
    """The Panda of a `CollisionChecker`'s world as spheres, with its forward kinematics batched:
    links 1-7, then the hand with its fingers at any opening (one rigid piece on link 7)."""

    def __init__(
        self, checker: CollisionChecker, link_radius: float = 0.06, hand_radius: float = 0.03
    ) -> None:
        world = checker.world
        plant, context = world.plant, world.plant_context
        inspector = world.query().inspector()
        base = plant.EvalBodyPoseInWorld(context, plant.GetBodyByName("panda_link0", world.robot))
        self.X_WBase = base.GetAsMatrix4()
        joints = [plant.GetJointByName(f"panda_joint{i}", world.robot) for i in range(1, 8)]
        assert all(isinstance(j, RevoluteJoint) for j in joints)
        X_PF = [j.frame_on_parent().GetFixedPoseInBodyFrame().GetAsMatrix4() for j in joints]
        X_CM = [j.frame_on_child().GetFixedPoseInBodyFrame().GetAsMatrix4() for j in joints]
        self._R_PF = np.array([X[:3, :3] for X in X_PF])
        self._p_PF = np.array([X[:3, 3] for X in X_PF])
        X_MC = [np.linalg.inv(X) for X in X_CM]
        self._R_MC = np.array([X[:3, :3] for X in X_MC])
        self._p_MC = np.array([X[:3, 3] for X in X_MC])
        axes = np.array([j.revolute_axis() for j in joints])  # type: ignore[attr-defined]
        # Joints whose frame on the child is the child's frame (all the Panda's) skip X_MC.
        plain = np.array([np.allclose(X, np.eye(4)) for X in X_MC])
        self.chain: tuple[Any, ...] = (
            self.X_WBase,
            self._R_PF,
            self._p_PF,
            axes,
            self._R_MC,
            self._p_MC,
            plain,
        )
        """The joints as `tamp.kinematics._sphere_kernel` takes them."""
        link7 = joints[-1].child_body()
        X_7W = plant.EvalBodyPoseInWorld(context, link7).inverse()

        def on_link7(name: str) -> Array:
            body = plant.GetBodyByName(name, world.robot)
            X: Array = (X_7W @ plant.EvalBodyPoseInWorld(context, body)).GetAsMatrix4()
            return X

        self.X_L7G = on_link7(HAND_LINK) @ X_HandGrasp.matrix()
        """The grasp frame G in link 7's frame."""
        parts: list[list[tuple[str, Array]]] = [
            [(j.child_body().name(), np.eye(4))] for j in joints
        ]
        # The fingers at every opening the streams set (a grasp closes them), so that the
        # spheres cover them however wide the gripper stands.
        hand = [(HAND_LINK, on_link7(HAND_LINK))]
        with world.preserved():
            for width in np.linspace(0.0, MAX_FINGER_WIDTH, 5):
                world.set_gripper(float(width))
                hand += [(name, on_link7(name)) for name in FINGER_LINKS]
        parts.append(hand)
        self.groups: list[Group] = []
        owners: dict[GeometryId, int] = {}
        for group, members in enumerate(parts):
            shapes = []
            for name, X_LB in members:
                frame = plant.GetBodyFrameIdOrThrow(plant.GetBodyByName(name, world.robot).index())
                for g in inspector.GetGeometries(frame, Role.kProximity):
                    owners[g] = group
                    X_LG = X_LB @ inspector.GetPoseInFrame(g).GetAsMatrix4()
                    shapes.append((X_LG, inspector.GetShape(g)))
            radius = hand_radius if group == HAND else link_radius
            self.groups.append(Group.fit(shapes, radius))
        self.base = self._base(checker, owners)
        """The base link (link 0) as boxes, counting against the groups Drake checks it with."""
        checked = _checked_pairs(owners, inspector)
        self.pairs = [pair for pair in checked if _joints_between(*pair) > 2]
        """Group pairs (a < b) whose spheres are tested against each other."""
        tabled = [pair for pair in checked if _joints_between(*pair) <= 2]
        self.tables = [
            SelfTable.build(world, pair, checked[pair], self._levers(pair[1])) for pair in tabled
        ]
        """The pairs whose pose relative to one another depends on two joints at most: their
        distance, tabulated over those joints, with the fingers as the world has them when the
        spheres are fitted (open); a grasp that closes them is left to the exact check of the
        path."""

    @staticmethod
    def _base(checker: CollisionChecker, owners: dict[GeometryId, int]) -> BoxScene:
        world = checker.world
        query = world.query()
        inspector = query.inspector()
        body = world.plant.GetBodyByName("panda_link0", world.robot)
        ids = inspector.GetGeometries(
            world.plant.GetBodyFrameIdOrThrow(body.index()), Role.kProximity
        )
        first = min(
            (owners[g] for b in ids for g in owners if not inspector.CollisionFiltered(b, g)),
            default=HELD,
        )
        return _boxes(query, ids, [first] * len(ids))

    def _levers(self, group: int) -> Array:
        """Per joint j, how far from its axis a point of `group` can be (metres), when the
        group rides beyond it: the joint offsets up to the group's link, then the group's reach
        in that link's frame."""
        ride = min(group, 6)
        centres, radii = self.groups[group].centres, self.groups[group].radii
        reach = float(np.max(np.linalg.norm(centres, axis=1) + radii))
        offsets = np.linalg.norm(self._p_PF, axis=1)
        return np.array([offsets[j + 1 : ride + 1].sum() + reach for j in range(7)])

    def link_frames(self, q: Array) -> tuple[Array, Array]:
        """R_WL (N x 7 x 3 x 3) and p_WL (N x 7 x 3) of links 1-7 at each row of `q` (N x 7)."""
        return kernel.link_frames(np.ascontiguousarray(np.atleast_2d(q), dtype=float), self.chain)


def _checked_pairs(
    owners: dict[GeometryId, int], inspector: SceneGraphInspector
) -> dict[tuple[int, int], list[tuple[GeometryId, GeometryId]]]:
    """Group pairs (a < b) with the geometry pairs between them that Drake checks."""
    pairs: dict[tuple[int, int], list[tuple[GeometryId, GeometryId]]] = {}
    ids = list(owners)
    for i, a in enumerate(ids):
        for b in ids[i + 1 :]:
            if owners[a] != owners[b] and not inspector.CollisionFiltered(a, b):
                (ga, first), (gb, second) = sorted(((owners[a], a), (owners[b], b)))
                pairs.setdefault((ga, gb), []).append((first, second))
    return dict(sorted(pairs.items()))


def _joints_between(a: int, b: int) -> int:
    """How many joints move group b relative to group a (link i rides on joint i, the hand
    piece on joint 6)."""
    return min(b, 6) - a


@dataclass(frozen=True)
class SelfTable:
    """Whether two groups touch, over the two joints that move one relative to the other
    (`joints`): per grid cell, 0 surely not, 1 surely, 2 unsure. A cell is sure when Drake's
    signed distance at all four of its corners is beyond how far any point moves within it."""

    pair: tuple[int, int]
    joints: tuple[int, int]
    low: tuple[float, float]
    step: float
    cells: NDArray[np.int8]

    @classmethod
    def build(
        cls,
        world: DrakeWorld,
        pair: tuple[int, int],
        geometries: Sequence[tuple[GeometryId, GeometryId]],
        levers: Array,
        step: float = 0.05,
    ) -> SelfTable:
        last = min(pair[1], 6)
        joints = (last - 1, last)
        plant = world.plant
        lower, upper = plant.GetPositionLowerLimits(), plant.GetPositionUpperLimits()
        arm = world.arm_indices()
        middle = np.array([(lower[i] + upper[i]) / 2 for i in arm])
        grids = [np.arange(lower[arm[j]], upper[arm[j]] + step, step) for j in joints]
        distance = np.empty((len(grids[0]), len(grids[1])))
        with world.preserved():
            for i, first in enumerate(grids[0]):
                for k, second in enumerate(grids[1]):
                    q = middle.copy()
                    q[joints[0]], q[joints[1]] = first, second
                    world.set_arm(q)
                    query = world.query()
                    distance[i, k] = min(
                        query.ComputeSignedDistancePairClosestPoints(a, b).distance
                        for a, b in geometries
                    )
        corners = np.stack(
            [distance[:-1, :-1], distance[1:, :-1], distance[:-1, 1:], distance[1:, 1:]]
        )
        moves = (levers[joints[0]] + levers[joints[1]]) * step
        cells = np.full(corners.shape[1:], 2, dtype=np.int8)
        cells[corners.min(axis=0) > moves] = 0
        cells[corners.max(axis=0) < -moves] = 1
        return cls(pair, joints, (float(grids[0][0]), float(grids[1][0])), step, cells)


@dataclass(frozen=True)
class BoxScene:
    """Oriented boxes in the world: rotations `R_WB` (B x 3 x 3), centres `p_WB` (B x 3) and
    half extents `half` (B x 3)."""

    R_WB: Array
    p_WB: Array
    half: Array
    exact: NDArray[np.bool_]
    """Per box, whether it is the shape itself (not a box containing it)."""
    from_group: NDArray[np.intp]
    """Per box, the first group it counts against (the arm's base: not its first links)."""

    def joined(self, other: BoxScene) -> BoxScene:
        return BoxScene(
            *(
                np.concatenate([a, b])
                for a, b in zip(vars(self).values(), vars(other).values(), strict=True)
            )
        )


def _table_layout(tables: Sequence[SelfTable]) -> tuple[Any, ...]:
    """`tables` as the kernel takes them."""
    rows = max((t.cells.shape[0] for t in tables), default=1)
    columns = max((t.cells.shape[1] for t in tables), default=1)
    cells = np.zeros((len(tables), rows, columns), dtype=np.int8)
    for index, table in enumerate(tables):
        cells[index, : table.cells.shape[0], : table.cells.shape[1]] = table.cells
    return (
        np.array([t.joints for t in tables], dtype=np.intp).reshape(-1, 2),
        np.array([t.low for t in tables], dtype=float).reshape(-1, 2),
        np.array([t.step for t in tables], dtype=float),
        np.array([t.cells.shape for t in tables], dtype=np.intp).reshape(-1, 2),
        cells,
    )


def scene_boxes(checker: CollisionChecker, leave_out: Sequence[str] = ()) -> BoxScene:
    """Every body of the world but the robot and those in `leave_out`, each geometry as the box
    that contains it (a box: itself; another shape: its hull's bounding box), where it stands."""
    ids = [g for name, found in checker.geometries.items() if name not in leave_out for g in found]
    return _boxes(checker.world.query(), ids, [0] * len(ids))


def _bounds(shape: Shape) -> tuple[Array, Array]:
    """The corners of the box, in the shape's frame, that contains it (a box: itself; another
    shape: its hull's vertices' bounds)."""
    if isinstance(shape, Box):
        high = np.array([shape.width(), shape.depth(), shape.height()]) / 2
        return -high, high
    mesh = shape.GetConvexHull()  # type: ignore[attr-defined]
    vertices = np.array([mesh.vertex(i) for i in range(mesh.num_vertices())])
    return vertices.min(0), vertices.max(0)


def _boxes(query: QueryObject, ids: Sequence[GeometryId], from_group: Sequence[int]) -> BoxScene:
    """The geometries `ids` where they stand, each as the box that contains it."""
    inspector = query.inspector()
    rotations, centres, halves, exact = [], [], [], []
    for g in ids:
        X_WG = query.GetPoseInWorld(g).GetAsMatrix4()
        shape = inspector.GetShape(g)
        low, high = _bounds(shape)
        exact.append(isinstance(shape, Box))
        rotations.append(X_WG[:3, :3])
        centres.append(X_WG[:3, :3] @ ((low + high) / 2) + X_WG[:3, 3])
        halves.append((high - low) / 2)
    return BoxScene(
        np.array(rotations, dtype=float).reshape(-1, 3, 3),
        np.array(centres, dtype=float).reshape(-1, 3),
        np.array(halves, dtype=float).reshape(-1, 3),
        np.array(exact, dtype=bool),
        np.array(from_group, dtype=np.intp),
    )


class SphereChecker:
    """Which of many configurations collide, by spheres against boxes: the world as it stands
    (objects where they are), holding `attachment` (its spheres ride on the grasp frame). What
    it is sure of, `CollisionChecker` finds too under the same holding."""

    def __init__(
        self,
        arm: SphereArm,
        checker: CollisionChecker,
        attachment: Attachment | None = None,
        object_radius: float = 0.025,
    ) -> None:
        self.arm = arm
        self._X_L7O = arm.X_L7G @ (
            attachment.X_GO.matrix() if attachment is not None else np.eye(4)
        )
        held = [attachment.body] if attachment is not None else []
        self.scene = scene_boxes(checker, held).joined(arm.base)
        groups, ride, pairs = list(arm.groups), [0, 1, 2, 3, 4, 5, 6, 6], list(arm.pairs)
        if attachment is not None:
            inspector = checker.world.query().inspector()
            shapes = [
                (self._X_L7O @ inspector.GetPoseInFrame(g).GetAsMatrix4(), inspector.GetShape(g))
                for g in checker.geometries[attachment.body]
            ]
            groups.append(Group.fit(shapes, object_radius))
            ride.append(6)
            # The held object counts against the arm's links, not the hand that holds it.
            pairs += [(link, HELD) for link in range(HAND)]
        self.spheres = spheres = SphereSet.of(ride, groups)
        self.pairs = np.array(pairs, dtype=np.intp).reshape(-1, 2)
        box = self.scene
        self._layout = (
            (spheres.centres, spheres.radii, spheres.inner, spheres.ride),
            (
                spheres.first,
                spheres.count,
                spheres.group_ride,
                spheres.bound_centres,
                spheres.bound_radii,
            ),
            (box.R_WB, box.p_WB, box.half, box.exact, box.from_group),
            self.pairs,
            _table_layout(arm.tables),
        )

    def held_positions(self, q: Array) -> Array:
        """p_WO of the held object (the grasp frame without one) at each row of `q` (N x 3)."""
        R, p = self.arm.link_frames(q)
        positions: Array = R[:, 6] @ self._X_L7O[:3, 3] + p[:, 6]
        return positions

    def classify(
        self, q: Array, padding: float | Array = 0.0
    ) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
        """Per configuration (rows of `q`, N x 7), whether it is certainly free and whether it
        is certainly in collision; neither, where the spheres cannot tell. Free: no outer sphere
        comes within `padding` (a number, or one per row) of a box, nor touches one of a group
        tested against its own. In collision: an inner sphere reaches into a box that is exactly
        its shape, or into an inner sphere of a group tested against its own."""
        q = np.ascontiguousarray(np.atleast_2d(q), dtype=float)
        margins = np.ascontiguousarray(np.broadcast_to(np.asarray(padding, dtype=float), len(q)))
        return kernel.classify(q, margins, self.arm.chain, *self._layout)
