"""Is the arm in collision, for many configurations at once?

The arm (and what it holds) as spheres, the scene as oriented boxes, both tested in NumPy over a
whole batch of configurations in one call, as VAMP (Thomason, Kingston and Kavraki, ICRA 2024)
does with SIMD. The spheres cover each link's collision geometry (the convex hull Drake checks:
every point of it lies in a sphere of its link), and each scene shape is replaced by a box that
contains it, so a configuration the spheres find free of the scene is free of it for Drake too;
the converse does not hold. Self-collision is tested between links three or more apart along the
chain only (spheres that cover a link overlap those of its neighbour's neighbour), so the exact
checker confirms what a planner returns.

Arrays are laid out with the batch last (``... x N``), so that every step is a few NumPy calls
over long rows. Each test runs twice: once per link against its bounding sphere (broad), then
sphere by sphere for the (link, box, configuration) triples the broad test could not clear.

Forward kinematics follows the joints of Drake's plant: a revolute joint puts its child at
X_PC = X_PF R(axis, q) X_MC^-1 (F and M the joint's frames on parent and child).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from pydrake.geometry import Box, GeometryId, Role, SceneGraphInspector, Shape
from pydrake.multibody.tree import RevoluteJoint

from tamp.kinematics._collisions import Attachment, CollisionChecker
from worlds.robot import FINGER_LINKS, HAND_LINK, X_HandGrasp

Array = NDArray[np.float64]

SPACING = 0.004
"""Metres between the points a link's spheres are fitted to; every radius is padded by `PAD`,
so that the spheres cover the hull between the points too."""
PAD = SPACING * 0.87
"""Half a grid cell's diagonal: no point of the hull is further from the nearest point."""
SELF_SKIP = 3
"""Links this many apart along the chain or more (the hand piece is the eighth link, a held
object the ninth) are tested against each other."""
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


def _rotations(axes: Array, angles: Array) -> Array:
    """Rotation matrices (J x 3 x 3 x N) about unit `axes` (J x 3) by `angles` (J x N)."""
    x, y, z = (a[:, None] for a in axes.T)
    c, s = np.cos(angles), np.sin(angles)
    t = 1.0 - c
    return np.stack(
        [
            np.stack([t * x * x + c, t * x * y - s * z, t * x * z + s * y], 1),
            np.stack([t * x * y + s * z, t * y * y + c, t * y * z - s * x], 1),
            np.stack([t * x * z - s * y, t * y * z + s * x, t * z * z + c], 1),
        ],
        1,
    )


def _product(A: Array, B: Array) -> Array:
    """Batched 3 x 3 products (3 x 3 x N each)."""
    product: Array = (A[:, :, None] * B[None]).sum(axis=1)
    return product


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
    each in the frame of link `ride`, S), outer `radii` and `inner` radii (S), and `group` (S).
    Per group (a link, the hand piece, a held object): its spheres `first` .. `first + count`,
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
            np.vstack([g.centres for g in groups]),
            np.concatenate([g.radii for g in groups]),
            np.concatenate([g.inner for g in groups]),
            np.repeat(np.array(ride), count),
            np.concatenate([[0], np.cumsum(count)[:-1]]),
            count,
            np.array(ride),
            middle,
            np.array(bound),
        )

    def members(self, groups: NDArray[np.intp]) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
        """For each entry of `groups`, its spheres: (the entry's index, the sphere) per sphere."""
        counts = self.count[groups]
        entry = np.repeat(np.arange(len(groups)), counts)
        offset = np.arange(len(entry)) - np.repeat(np.cumsum(counts) - counts, counts)
        return entry, self.first[groups][entry] + offset


class SphereArm:
    """The Panda of a `CollisionChecker`'s world as spheres, with its forward kinematics batched:
    links 1-7, then the hand with its fingers where they stand (one rigid piece on link 7)."""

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
        self._axes = np.array([j.revolute_axis() for j in joints])  # type: ignore[attr-defined]
        self._plain_child = [np.allclose(X, np.eye(4)) for X in X_MC]
        """Joints whose frame on the child is the child's frame (all the Panda's)."""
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
        parts.append([(name, on_link7(name)) for name in (HAND_LINK, *FINGER_LINKS)])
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
        self.pairs = _checked_pairs(owners, inspector)
        """Group pairs (a < b) whose spheres are tested against each other."""

    def link_frames(self, q: Array) -> tuple[Array, Array]:
        """R_WL (7 x 3 x 3 x N) and p_WL (7 x 3 x N) of links 1-7 at each row of `q` (N x 7)."""
        q = np.atleast_2d(q)
        turns = _rotations(self._axes, q.T)
        R = np.repeat(self.X_WBase[:3, :3, None], len(q), axis=2)
        p = np.repeat(self.X_WBase[:3, 3, None], len(q), axis=1)
        rotations, positions = [], []
        for i in range(7):
            p = p + np.einsum("ijn,j->in", R, self._p_PF[i])
            local = np.tensordot(self._R_PF[i], turns[i], axes=(1, 0))  # R_PF R(axis, q)
            R = _product(R, local)
            if not self._plain_child[i]:
                p = p + np.einsum("ijn,j->in", R, self._p_MC[i])
                R = np.tensordot(R, self._R_MC[i], axes=(1, 0)).transpose(0, 2, 1)
            rotations.append(R)
            positions.append(p)
        return np.array(rotations), np.array(positions)


def _checked_pairs(
    owners: dict[GeometryId, int], inspector: SceneGraphInspector
) -> list[tuple[int, int]]:
    pairs = set()
    ids = list(owners)
    for i, a in enumerate(ids):
        for b in ids[i + 1 :]:
            ga, gb = sorted((owners[a], owners[b]))
            if gb - ga >= SELF_SKIP and not inspector.CollisionFiltered(a, b):
                pairs.add((ga, gb))
    return sorted(pairs)


@dataclass(frozen=True)
class BoxScene:
    """Oriented boxes in the world: rotations `R_WB` (B x 3 x 3), centres `p_WB` (B x 3) and
    half extents `half` (B x 3)."""

    R_WB: Array
    p_WB: Array
    half: Array
    exact: NDArray[np.bool_]
    """Per box, whether it is the shape itself (not a box containing it)."""

    def squared_distances(self, points: Array, boxes: NDArray[np.intp] | None = None) -> Array:
        """Squared distances (0 inside) of points (... x 3 x N) to every box (... x B x N),
        or, given `boxes` (N), of each column to its own box (... x N)."""
        if boxes is None:
            local = np.einsum("bji,...jn->...bin", self.R_WB, points)
            local -= np.einsum("bji,bj->bi", self.R_WB, self.p_WB)[..., None]
            outside = np.abs(local) - self.half[..., None]
        else:
            R, p, half = self.R_WB[boxes], self.p_WB[boxes], self.half[boxes]
            local = np.einsum("nji,...jn->...in", R, points - p.T)
            outside = np.abs(local) - half.T
        np.maximum(outside, 0.0, out=outside)
        squared: Array = np.einsum("...in,...in->...n", outside, outside)
        return squared


def scene_boxes(checker: CollisionChecker, leave_out: Sequence[str] = ()) -> BoxScene:
    """Every body of the world but the robot and those in `leave_out`, each geometry as the box
    that contains it (a box: itself; another shape: its hull's bounding box), where it stands."""
    query = checker.world.query()
    inspector = query.inspector()
    rotations, centres, halves, exact = [], [], [], []
    for name, ids in checker.geometries.items():
        if name in leave_out:
            continue
        for g in ids:
            X_WG = query.GetPoseInWorld(g).GetAsMatrix4()
            shape = inspector.GetShape(g)
            if isinstance(shape, Box):
                high = np.array([shape.width(), shape.depth(), shape.height()]) / 2
                low = -high
            else:  # the hull's vertices bound it
                hull = shape.GetConvexHull()  # type: ignore[attr-defined]
                vertices = np.array([hull.vertex(i) for i in range(hull.num_vertices())])
                low, high = vertices.min(0), vertices.max(0)
            exact.append(isinstance(shape, Box))
            rotations.append(X_WG[:3, :3])
            centres.append(X_WG[:3, :3] @ ((low + high) / 2) + X_WG[:3, 3])
            halves.append((high - low) / 2)
    return BoxScene(
        np.array(rotations).reshape(-1, 3, 3),
        np.array(centres).reshape(-1, 3),
        np.array(halves).reshape(-1, 3),
        np.array(exact, dtype=bool),
    )


class SphereChecker:
    """Which of many configurations collide, by spheres against boxes: the world as it stands
    (objects where they are), holding `attachment` (its spheres ride on the grasp frame). A
    configuration it finds free is free of the scene for `CollisionChecker` under the same
    holding (see the module's note on self-collision)."""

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
        self.scene = scene_boxes(checker, [attachment.body] if attachment is not None else [])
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
        self.spheres = SphereSet.of(ride, groups)
        self.pairs = np.array(pairs, dtype=np.intp).reshape(-1, 2)

    def _place(self, q: Array) -> tuple[Array, Array]:
        """World centres of every sphere (S x 3 x N) and of every bounding sphere (G x 3 x N)."""
        R, p = self.arm.link_frames(q)
        s = self.spheres
        centres = np.einsum("sijn,sj->sin", R[s.ride], s.centres) + p[s.ride]
        ride = s.group_ride
        bounds = np.einsum("gijn,gj->gin", R[ride], s.bound_centres) + p[ride]
        return centres, bounds

    def held_positions(self, q: Array) -> Array:
        """p_WO of the held object (the grasp frame without one) at each row of `q` (N x 3)."""
        R, p = self.arm.link_frames(q)
        positions: Array = np.einsum("ijn,j->ni", R[6], self._X_L7O[:3, 3]) + p[6].T
        return positions

    def colliding(self, q: Array, padding: float | Array = 0.0) -> NDArray[np.bool_]:
        """Per configuration (rows of `q`, N x 7): whether it may be in collision (see
        `classify`): True for every one that is, and for some that are not."""
        return ~self.classify(q, padding)[0]

    def classify(
        self, q: Array, padding: float | Array = 0.0
    ) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
        """Per configuration (rows of `q`, N x 7), whether it is certainly free and whether it
        is certainly in collision; neither, where the spheres cannot tell. Free: no outer sphere
        comes within `padding` (a number, or one per row) of a box, nor touches one of a group
        tested against its own. In collision: an inner sphere reaches into a box that is exactly
        its shape, or into an inner sphere of a group tested against its own."""
        q = np.atleast_2d(q)
        centres, bounds = self._place(q)
        s, scene = self.spheres, self.scene
        free, hit = np.ones(len(q), dtype=bool), np.zeros(len(q), dtype=bool)
        margin = np.broadcast_to(np.asarray(padding, dtype=float), (len(q),))
        # The scene: bounding spheres first, then the spheres of the (group, box, column) left.
        reach = (s.bound_radii[:, None] + margin[None]) ** 2
        group, box, column = np.nonzero(scene.squared_distances(bounds) < reach[:, None])
        if len(group):
            entry, sphere = s.members(group)
            box, column = box[entry], column[entry]
            squared = scene.squared_distances(centres[sphere, :, column].T, box)
            free[column[squared < (s.radii[sphere] + margin[column]) ** 2]] = False
            inside = (squared < s.inner[sphere] ** 2) & scene.exact[box]
            hit[column[inside]] = True
        # The arm itself, and what it holds against it, the same way.
        a, b = self.pairs.T
        gaps = bounds[a] - bounds[b]
        reach = (s.bound_radii[a] + s.bound_radii[b]) ** 2
        pair, column = np.nonzero(np.einsum("pin,pin->pn", gaps, gaps) < reach[:, None])
        if len(pair):
            # The spheres of a that reach b's bounding sphere, then each against b's spheres.
            entry, one = s.members(a[pair])
            column, other_group = column[entry], b[pair][entry]
            gaps = centres[one, :, column] - bounds[other_group, :, column]
            near = (
                np.einsum("ti,ti->t", gaps, gaps) < (s.radii[one] + s.bound_radii[other_group]) ** 2
            )
            one, column, other_group = one[near], column[near], other_group[near]
            entry, other = s.members(other_group)
            one, column = one[entry], column[entry]
            gaps = centres[one, :, column] - centres[other, :, column]
            squared = np.einsum("ti,ti->t", gaps, gaps)
            free[column[squared < (s.radii[one] + s.radii[other]) ** 2]] = False
            deep = (s.inner[one] > 0) & (s.inner[other] > 0)
            hit[column[deep & (squared < (s.inner[one] + s.inner[other]) ** 2)]] = True
        return free, hit
