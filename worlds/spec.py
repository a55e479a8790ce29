"""World specs: a scene as data, read strictly from YAML into frozen dataclasses.

    name: square
    robot: {base: {xyz: [-0.56, 0, 0]}, home: [0, -0.6, 0, -2.4, 0, 1.85, 0.785]}
    table: {size: [1.0, 1.2], thickness: 0.05}
    fixtures:
      peg:
        pose: {xyz: [0.23, 0.1, 0.1]}
        parts: [{box: [0.016, 0.016, 0.1]}]
    objects:
      nut:
        mass: 0.05
        region: {x: [-0.12, -0.08], y: [-0.22, -0.18], yaw: [-3.14, 3.14]}
        parts:
          - {box: [0.0105, 0.04375, 0.01], at: {xyz: [0.03325, 0, 0]}}
          - {name: handle, box: [0.02525, 0.015875, 0.01], at: {xyz: [0.054, 0, 0]}}

Sizes are in metres; boxes are given by half extents, cylinders by radius and half height. The
table top is the plane z = 0. A body has `parts` (one link) or `links` (an articulated fixture:
each link has a `parent` and a `joint`). Every error names the file, line, column and key.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

from tamp.errors import SourceLocation, SpecError
from worlds.pose import IDENTITY, Pose, Vector
from worlds.reader import Node, Reader, read_text

RGBA = tuple[float, float, float, float]


@dataclass(frozen=True)
class Box:
    half_extents: Vector


@dataclass(frozen=True)
class Cylinder:
    """Its axis is the z axis of its part frame."""

    radius: float
    half_height: float


@dataclass(frozen=True)
class Mesh:
    file: str
    """An absolute path to an .obj file."""
    scale: float = 1.0
    decompose: bool = False
    """Collide with a convex decomposition instead of the convex hull (both engines otherwise
    use the hull): for non-convex meshes such as a mug with its handle."""


Shape = Box | Cylinder | Mesh


@dataclass(frozen=True)
class Part:
    shape: Shape
    pose: Pose = IDENTITY
    """X_LP: the part in its link's frame."""
    name: str = ""
    """Grasp samplers look parts up by name (a nut's "handle")."""
    color: RGBA = (0.6, 0.6, 0.6, 1.0)


@dataclass(frozen=True)
class Joint:
    kind: str
    """``revolute`` or ``prismatic``."""
    axis: Vector
    origin: Pose
    """X_PC at joint position 0: the child link's frame in the parent link's frame."""
    lower: float
    upper: float
    initial: float = 0.0


@dataclass(frozen=True)
class Link:
    name: str
    parts: tuple[Part, ...]
    mass: float = 0.0
    """0 for a link of a fixture that never moves."""
    parent: str | None = None
    joint: Joint | None = None
    friction: float | None = None
    """The surfaces' Coulomb friction coefficient in PyBullet (Bullet multiplies the two
    surfaces' coefficients); None for Bullet's 0.5. A drawer's knob, pulled by friction
    alone, slipped through the fingers at 0.5."""


@dataclass(frozen=True)
class Region:
    """Where a body's initial pose is sampled: x, y of its frame on the table, and its yaw."""

    x: tuple[float, float]
    y: tuple[float, float]
    yaw: tuple[float, float] = (0.0, 0.0)
    z: float = 0.0
    """Height of the surface it rests on (the table top is 0)."""


@dataclass(frozen=True)
class Body:
    name: str
    links: tuple[Link, ...]
    movable: bool
    pose: Pose = IDENTITY
    """X_WB of a fixture's base link (for movable objects: the default before sampling)."""
    region: Region | None = None

    @property
    def base(self) -> Link:
        return self.links[0]


@dataclass(frozen=True)
class Robot:
    urdf: str = "franka_panda/panda.urdf"
    """Relative to ``pybullet_data``, or absolute."""
    base: Pose = IDENTITY
    home: tuple[float, ...] = (0.0, -0.6, 0.0, -2.4, 0.0, 1.85, 0.785)
    """The arm's seven joint positions at the start."""


@dataclass(frozen=True)
class Table:
    size: tuple[float, float] = (1.0, 1.2)
    thickness: float = 0.05
    center: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True)
class WorldSpec:
    name: str
    robot: Robot
    table: Table
    fixtures: tuple[Body, ...]
    objects: tuple[Body, ...]
    source: str = "<string>"
    variants: dict[str, dict[str, Region]] = field(default_factory=dict, compare=False)
    """Named variants (``broad``) replacing the sampling regions of some objects."""
    locations: dict[str, SourceLocation] = field(default_factory=dict, compare=False, repr=False)
    """Where each key path was read, for errors found after loading."""

    def variant(self, name: str) -> WorldSpec:
        """This world with variant `name`'s regions (``default`` is the world itself)."""
        if name == "default":
            return self
        regions = self.variants.get(name)
        if regions is None:
            known = ", ".join(["default", *self.variants]) or "default"
            raise SpecError(f"world '{self.name}' has no variant '{name}' (it has: {known})")
        objects = tuple(replace(b, region=regions.get(b.name, b.region)) for b in self.objects)
        return replace(self, name=f"{self.name}-{name}", objects=objects)

    @property
    def bodies(self) -> tuple[Body, ...]:
        return self.fixtures + self.objects

    def body(self, name: str) -> Body:
        for body in self.bodies:
            if body.name == name:
                return body
        raise KeyError(f"no body '{name}' in world '{self.name}'")


# --- Reading ----------------------------------------------------------------------------------


class _SpecReader(Reader):
    """The world spec's schema, on the strict reader."""

    # -- the schema --

    def part(self, node: Node, folder: Path) -> Part:
        keys = self.mapping(
            node, (), ("box", "cylinder", "mesh", "scale", "decompose", "at", "name", "color")
        )
        shapes = [k for k in ("box", "cylinder", "mesh") if k in keys]
        if len(shapes) != 1:
            raise self.fail(node, "a part needs exactly one of box, cylinder or mesh")
        kind = shapes[0]
        shape: Shape
        if kind == "box":
            half = self.numbers(keys["box"], 3)
            if min(half) <= 0:
                raise self.fail(keys["box"], "box half extents must be positive")
            shape = Box(half)  # type: ignore[arg-type]
        elif kind == "cylinder":
            radius, half_height = self.numbers(keys["cylinder"], 2)
            if radius <= 0 or half_height <= 0:
                raise self.fail(
                    keys["cylinder"], "cylinder radius and half height must be positive"
                )
            shape = Cylinder(radius, half_height)
        else:
            file = folder / self.text(keys["mesh"])
            if not file.exists():
                raise self.fail(keys["mesh"], f"mesh file {file} does not exist")
            if file.suffix.lower() != ".obj":
                raise self.fail(keys["mesh"], "meshes must be .obj files (both engines read them)")
            scale = self.positive(keys["scale"]) if "scale" in keys else 1.0
            decompose = keys["decompose"].value if "decompose" in keys else False
            if not isinstance(decompose, bool):
                raise self.fail(keys["decompose"], "expected true or false")
            shape = Mesh(str(file.resolve()), scale, decompose)
        for key in ("scale", "decompose"):
            if key in keys and kind != "mesh":
                raise self.fail(keys[key], f"only meshes take '{key}'")
        color = self.numbers(keys["color"], 4) if "color" in keys else (0.6, 0.6, 0.6, 1.0)
        return Part(
            shape,
            self.pose(keys["at"]) if "at" in keys else Pose(),
            self.text(keys["name"]) if "name" in keys else "",
            color,  # type: ignore[arg-type]
        )

    def parts(self, node: Node, folder: Path) -> tuple[Part, ...]:
        if not isinstance(node.value, list):
            raise self.fail(node, "expected a list of parts")
        if not node.value:
            raise self.fail(node, "a link needs at least one part: it has no collision geometry")
        return tuple(self.part(n, folder) for n in node.value)

    def joint(self, node: Node) -> Joint:
        keys = self.mapping(node, ("type", "axis", "range"), ("origin", "initial"))
        kind = self.text(keys["type"])
        if kind not in ("revolute", "prismatic"):
            raise self.fail(keys["type"], f"joint type must be revolute or prismatic, not {kind!r}")
        axis = self.numbers(keys["axis"], 3)
        if not any(axis):
            raise self.fail(keys["axis"], "the joint axis cannot be zero")
        lower, upper = self.interval(keys["range"])
        initial = self.number(keys["initial"]) if "initial" in keys else lower
        if not lower <= initial <= upper:
            raise self.fail(
                keys["initial"], f"the initial position {initial} is outside [{lower}, {upper}]"
            )
        origin = self.pose(keys["origin"]) if "origin" in keys else Pose()
        return Joint(kind, axis, origin, lower, upper, initial)  # type: ignore[arg-type]

    def body(self, name: str, node: Node, folder: Path, movable: bool) -> Body:
        optional = ["pose", "mass", "parts", "links", "region"]
        keys = self.mapping(node, (), optional)
        if ("parts" in keys) == ("links" in keys):
            raise self.fail(node, "a body needs either 'parts' (one link) or 'links'")
        mass = self.positive(keys["mass"]) if "mass" in keys else 0.0
        if movable and "links" in keys:
            raise self.fail(keys["links"], "only fixtures can be articulated")
        if movable and mass <= 0:
            raise self.fail(node, "a movable object needs a positive 'mass'")
        if "parts" in keys:
            links: tuple[Link, ...] = (Link("base", self.parts(keys["parts"], folder), mass),)
        else:
            links = tuple(self.named(keys["links"], lambda n, child: self.link(n, child, folder)))
            if not links:
                raise self.fail(keys["links"], "a body needs at least one link")
            names = {link.name for link in links}
            if links[0].parent is not None:
                raise self.fail(keys["links"], "the first link is the base: it has no parent")
            for link in links[1:]:
                if link.parent not in names or link.parent == link.name:
                    raise SpecError(
                        f"link '{link.name}' has parent {link.parent!r}, which is not another link of this body",
                        self.locations.get(f"{keys['links'].path}.{link.name}"),
                        f"{keys['links'].path}.{link.name}",
                    )
        region = self.region(keys["region"]) if "region" in keys else None
        if movable and region is None:
            raise self.fail(
                node, "a movable object needs a 'region' to sample its initial pose from"
            )
        return Body(
            name, links, movable, self.pose(keys["pose"]) if "pose" in keys else Pose(), region
        )

    def link(self, name: str, node: Node, folder: Path) -> Link:
        keys = self.mapping(node, ("parts",), ("mass", "parent", "joint", "friction"))
        parent = self.text(keys["parent"]) if "parent" in keys else None
        if (parent is None) != ("joint" not in keys):
            raise self.fail(node, "a link other than the base needs both 'parent' and 'joint'")
        return Link(
            name,
            self.parts(keys["parts"], folder),
            self.positive(keys["mass"]) if "mass" in keys else 0.0,
            parent,
            self.joint(keys["joint"]) if "joint" in keys else None,
            self.positive(keys["friction"]) if "friction" in keys else None,
        )

    def region(self, node: Node) -> Region:
        keys = self.mapping(node, ("x", "y"), ("yaw", "z"))
        return Region(
            self.interval(keys["x"]),
            self.interval(keys["y"]),
            self.interval(keys["yaw"]) if "yaw" in keys else (0.0, 0.0),
            self.number(keys["z"]) if "z" in keys else 0.0,
        )

    def robot(self, node: Node) -> Robot:
        keys = self.mapping(node, (), ("urdf", "base", "home"))
        return Robot(
            self.text(keys["urdf"]) if "urdf" in keys else Robot.urdf,
            self.pose(keys["base"]) if "base" in keys else Pose(),
            self.numbers(keys["home"], 7) if "home" in keys else Robot.home,
        )

    def table(self, node: Node) -> Table:
        keys = self.mapping(node, (), ("size", "thickness", "center"))
        size = self.numbers(keys["size"], 2) if "size" in keys else Table.size
        if min(size) <= 0:
            raise self.fail(keys["size"], "the table size must be positive")
        return Table(
            size,  # type: ignore[arg-type]
            self.positive(keys["thickness"]) if "thickness" in keys else Table.thickness,
            self.numbers(keys["center"], 2) if "center" in keys else Table.center,  # type: ignore[arg-type]
        )


def parse_world(text: str, file: str = "<string>", folder: Path | None = None) -> WorldSpec:
    """Read a world spec. Raises `SpecError` naming the file, line, column and key."""
    reader = _SpecReader(file)
    node = reader.parse(text)
    keys = reader.mapping(node, ("name", "objects"), ("robot", "table", "fixtures", "variants"))
    base = folder if folder is not None else Path(file).parent
    fixtures = (
        tuple(reader.named(keys["fixtures"], lambda n, c: reader.body(n, c, base, False)))
        if "fixtures" in keys
        else ()
    )
    objects = tuple(reader.named(keys["objects"], lambda n, c: reader.body(n, c, base, True)))
    names = [b.name for b in fixtures + objects]
    for name in names:
        if names.count(name) > 1:
            raise SpecError(f"two bodies are named '{name}'", node.location, name)
        if name in ("robot", "table"):
            raise SpecError(f"'{name}' is reserved", node.location, name)
    variants: dict[str, dict[str, Region]] = {}
    if "variants" in keys:
        movable = {b.name for b in objects}
        for variant, regions in reader.named(keys["variants"], lambda n, c: (n, c)):
            variants[variant] = {}
            for name, region in reader.named(regions, lambda n, c: (n, c)):
                if name not in movable:
                    raise reader.fail(region, f"'{name}' is not a movable object of this world")
                variants[variant][name] = reader.region(region)
    return WorldSpec(
        name=reader.text(keys["name"]),
        variants=variants,
        robot=reader.robot(keys["robot"]) if "robot" in keys else Robot(),
        table=reader.table(keys["table"]) if "table" in keys else Table(),
        fixtures=fixtures,
        objects=objects,
        source=file,
        locations=reader.locations,
    )


def load_world(path: str | Path) -> WorldSpec:
    path = Path(path)
    return parse_world(read_text(path), str(path), path.parent)
