from __future__ import annotations

from pathlib import Path

import pytest

from tamp.errors import SpecError
from tamp.tasks import builtin_tasks, load_task
from worlds.spec import Box, Cylinder, load_world, parse_world

GOOD = """name: spec
fixtures:
  peg:
    pose: {xyz: [0.2, 0.1, 0.1]}
    parts: [{box: [0.016, 0.016, 0.1]}]
objects:
  can:
    mass: 0.1
    region: {x: [0.0, 0.1], y: [-0.1, 0.0]}
    parts: [{cylinder: [0.03, 0.05], at: {xyz: [0, 0, 0.05]}}]
"""


def error(text: str) -> SpecError:
    with pytest.raises(SpecError) as caught:
        parse_world(text, "world.yaml")
    return caught.value


def test_a_good_spec_reads_into_dataclasses() -> None:
    spec = parse_world(GOOD, "world.yaml")
    assert isinstance(spec.fixtures[0].base.parts[0].shape, Box)
    can = spec.objects[0]
    assert isinstance(can.base.parts[0].shape, Cylinder) and can.movable and can.base.mass == 0.1
    assert can.region is not None and can.region.x == (0.0, 0.1)


@pytest.mark.parametrize(
    ("change", "key", "line", "message"),
    [
        (("mass: 0.1", "mas: 0.1"), "objects.can.mas", 8, "unknown key 'mas'"),
        (("    mass: 0.1\n", ""), "objects.can", 8, "needs a positive 'mass'"),
        (("[0.016, 0.016, 0.1]", "[0.016, 0.1]"), "fixtures.peg.parts[0].box", 5, "3 numbers"),
        (
            ("[0.016, 0.016, 0.1]", "[0.016, yes, 0.1]"),
            "fixtures.peg.parts[0].box[1]",
            5,
            "expected a number",
        ),
        (
            ("parts: [{box: [0.016, 0.016, 0.1]}]", "parts: []"),
            "fixtures.peg.parts",
            5,
            "no collision geometry",
        ),
        (("x: [0.0, 0.1]", "x: [0.2, 0.1]"), "objects.can.region.x", 9, "is empty"),
        (
            ("{cylinder: [0.03, 0.05]", "{sphere: [0.03]"),
            "objects.can.parts[0].sphere",
            10,
            "unknown key 'sphere'",
        ),
        (("name: spec\n", ""), "", 1, "missing key 'name'"),
    ],
)
def test_malformed_specs_name_the_file_line_and_key(
    change: tuple[str, str], key: str, line: int, message: str
) -> None:
    caught = error(GOOD.replace(*change))
    assert caught.key == key and message in caught.message
    assert caught.location is not None and (caught.location.file, caught.location.line) == (
        "world.yaml",
        line,
    )
    assert str(caught).startswith(f"world.yaml:{line}:")


def test_a_link_s_friction_reaches_pybullet() -> None:
    import pybullet as p

    from worlds.pybullet_world import PyBulletWorld

    spec = load_task("coffee_preparation").world
    (drawer,) = [link for link in spec.body("cabinet").links if link.name == "drawer"]
    assert drawer.friction == 2.0
    with PyBulletWorld(spec) as world:
        body = world.bodies["cabinet"]
        frictions = [
            p.getDynamicsInfo(body, link, physicsClientId=world.client)[1]
            for link in range(-1, p.getNumJoints(body, physicsClientId=world.client))
        ]
    assert frictions == [0.5, 2.0]  # the shell keeps Bullet's default


def test_a_link_s_friction_must_be_positive() -> None:
    text = GOOD.replace(
        "    parts: [{box: [0.016, 0.016, 0.1]}]",
        "    links:\n      post:\n        friction: -1\n        parts: [{box: [0.016, 0.016, 0.1]}]",
    )
    caught = error(text)
    assert caught.key == "fixtures.peg.links.post.friction"
    assert "expected a positive number" in caught.message


def test_yaml_syntax_errors_and_missing_files(tmp_path: Path) -> None:
    caught = error("name: [spec\n")
    assert caught.location is not None and "not valid YAML" in caught.message
    with pytest.raises(SpecError, match="cannot read"):
        load_world(tmp_path / "none.yaml")
    mesh = GOOD.replace("{cylinder: [0.03, 0.05], at: {xyz: [0, 0, 0.05]}}", "{mesh: missing.obj}")
    assert "does not exist" in error(mesh).message


def test_variants_replace_regions_and_must_name_objects() -> None:
    spec = parse_world(GOOD + "variants:\n  broad:\n    can: {x: [-0.2, 0.2], y: [-0.2, 0.2]}\n")
    broad = spec.variant("broad")
    assert broad.objects[0].region is not None and broad.objects[0].region.x == (-0.2, 0.2)
    with pytest.raises(SpecError, match="no variant 'wide'"):
        spec.variant("wide")
    assert (
        "not a movable object"
        in error(GOOD + "variants:\n  broad:\n    peg: {x: [0, 1], y: [0, 1]}\n").message
    )


@pytest.mark.parametrize("name", builtin_tasks())
def test_every_task_world_loads_with_its_broad_variant(name: str) -> None:
    spec = load_task(name).world
    assert spec.objects and spec.variant("broad").objects != spec.objects
