"""One spec, one URDF: how both engines get the same bodies.

Each body of a `WorldSpec` is written as a URDF document (its links, parts as visual and
collision elements, inertials from `worlds.mass`, joints); PyBullet loads it from a file and Drake
from the string. The geometry both engines see is therefore the same by construction, and
`tests/worlds/test_agreement.py` checks it.
"""

from __future__ import annotations

from collections.abc import Callable
from xml.sax.saxutils import quoteattr

from worlds.decomposition import convex_pieces
from worlds.mass import mass_properties
from worlds.pose import Pose
from worlds.spec import Body, Box, Cylinder, Link, Mesh, Part, Table

_MOVING_FIXTURE_MASS = 0.5
"""Mass of an articulated fixture's moving link when the spec gives none (a lid, a drawer)."""


def _origin(pose: Pose) -> str:
    xyz = " ".join(f"{v:.9g}" for v in pose.xyz)
    rpy = " ".join(f"{v:.9g}" for v in pose.rpy())
    return f'<origin xyz="{xyz}" rpy="{rpy}"/>'


def _geometry(part: Part, uri: Callable[[str], str] = str) -> str:
    shape = part.shape
    if isinstance(shape, Box):
        size = " ".join(f"{2 * h:.9g}" for h in shape.half_extents)
        return f'<geometry><box size="{size}"/></geometry>'
    if isinstance(shape, Cylinder):
        return f'<geometry><cylinder radius="{shape.radius:.9g}" length="{2 * shape.half_height:.9g}"/></geometry>'
    scale = f"{shape.scale:.9g}"
    return f'<geometry><mesh filename={quoteattr(uri(shape.file))} scale="{scale} {scale} {scale}"/></geometry>'


def _link(link: Link, body: Body, uri: Callable[[str], str]) -> str:
    mass = link.mass
    if mass <= 0 and (body.movable or link.joint is not None):
        mass = _MOVING_FIXTURE_MASS
    lines = [f"  <link name={quoteattr(link.name)}>"]
    if link.friction is not None:  # read by PyBullet; Drake's checker has no use for it
        lines.append(f'    <contact><lateral_friction value="{link.friction:.9g}"/></contact>')
    if mass <= 0:  # a fixed link: an explicit zero keeps PyBullet from inventing one
        lines.append(
            '    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>'
        )
    else:
        properties = mass_properties(link, mass)
        (ixx, ixy, ixz), (_, iyy, iyz), (_, _, izz) = properties.inertia
        lines.append(
            f'    <inertial>{_origin(Pose(properties.center))}<mass value="{mass:.9g}"/>'
            f'<inertia ixx="{ixx:.9g}" ixy="{ixy:.9g}" ixz="{ixz:.9g}" iyy="{iyy:.9g}" iyz="{iyz:.9g}" izz="{izz:.9g}"/>'
            "</inertial>"
        )
    for index, part in enumerate(link.parts):
        name = quoteattr(part.name or f"{link.name}_{index}")
        rgba = " ".join(f"{c:.4g}" for c in part.color)
        lines.append(
            f"    <visual name={name}>{_origin(part.pose)}{_geometry(part, uri)}"
            f'<material name="{body.name}_{link.name}_{index}"><color rgba="{rgba}"/></material></visual>'
        )
        if isinstance(part.shape, Mesh) and part.shape.decompose:
            hulls = [
                Part(Mesh(piece, part.shape.scale), part.pose)
                for piece in convex_pieces(part.shape.file)
            ]
        else:
            hulls = [part]
        for index_in_part, hull in enumerate(hulls):
            label = (
                name
                if len(hulls) == 1
                else quoteattr(f"{part.name or link.name}_{index}_{index_in_part}")
            )
            lines.append(
                f"    <collision name={label}>{_origin(part.pose)}{_geometry(hull, uri)}</collision>"
            )
    lines.append("  </link>")
    return "\n".join(lines)


def _joint(link: Link) -> str:
    joint = link.joint
    assert joint is not None and link.parent is not None
    axis = " ".join(f"{v:.9g}" for v in joint.axis)
    return (
        f'  <joint name="{link.name}_joint" type="{joint.kind}">'
        f'<parent link="{link.parent}"/><child link="{link.name}"/>{_origin(joint.origin)}'
        f'<axis xyz="{axis}"/><limit lower="{joint.lower:.9g}" upper="{joint.upper:.9g}" effort="100" velocity="2"/>'
        '<dynamics damping="0.1" friction="0.0"/></joint>'
    )


def body_urdf(body: Body, uri: Callable[[str], str] = str) -> str:
    """`body` as URDF; `uri` turns a mesh's path into what the reader wants (Drake, reading a
    string, wants ``file://`` URIs; PyBullet wants paths)."""
    parts = [f'<?xml version="1.0"?>\n<robot name={quoteattr(body.name)}>']
    parts += [_link(link, body, uri) for link in body.links]
    parts += [_joint(link) for link in body.links[1:]]
    parts.append("</robot>\n")
    return "\n".join(parts)


def table_body(table: Table) -> Body:
    """The table as a fixture: a box whose top is the plane z = 0."""
    half = (table.size[0] / 2, table.size[1] / 2, table.thickness / 2)
    part = Part(Box(half), Pose((0.0, 0.0, -table.thickness / 2)), "top", (0.76, 0.6, 0.42, 1.0))
    x, y = table.center
    return Body("table", (Link("base", (part,)),), False, Pose((x, y, 0.0)))
