"""The conditions a task file states its success and its facts with, read into tests of the
physics state. Every name is checked against the world as it is read, so a condition about a
body, joint or part the world lacks is an error at its line and column.

    position: {of: B, relative_to: R, link: L, axes: relative|world, at: [x, y, z],
               x: [lo, hi], y: [lo, hi], z: [lo, hi], horizontal: r, distance: r}
        B's origin, less `at`, in R's frame (its link L's, if given: a drawer's) with
        ``axes: relative``, the default, or along the world's axes from R's origin with
        ``axes: world``; without R, in the world. Each bound given must
        hold: an interval per axis (``null`` for no bound on that side), the horizontal distance
        from `at`, the distance from `at`.
    upright: {of: B, relative_to: R, within: degrees}
        B's z axis within that many degrees of R's (of the world's without R).
    joint: {of: F, name: J, below: v, above: v}
        Fixture F's joint J (``<link>_joint``) below and/or above a position (rad or m).
    touching: {between: [A, B], within: metres}     A and B (``robot`` for the robot) within
                                                    `within` (default 2 mm).
    grasped: {of: B}                                either finger touches B.
    hook: NAME                                      the function NAME of the folder's hooks.py.
    all: [C, ...]    any: [C, ...]    not: C
    NAME                                            the condition of that name under `conditions`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import ModuleType

import numpy as np

from tamp.errors import SpecError
from tamp.execution import Test
from tamp.tasks.hooks import State
from worlds.pybullet_world import PyBulletWorld
from worlds.reader import Node, Reader
from worlds.spec import WorldSpec

KINDS = ("position", "upright", "joint", "touching", "grasped", "hook", "all", "any", "not")


@dataclass
class Conditions:
    """Reads the conditions of one task file, against its world and its hooks."""

    reader: Reader
    world: WorldSpec
    named: Mapping[str, Node] = field(default_factory=dict)
    """The task file's `conditions`, read when first named."""
    hooks: Callable[[], ModuleType | None] = lambda: None
    """The folder's hooks.py, imported when a hook is first named (None: there is none)."""
    _done: dict[str, Test] = field(default_factory=dict)
    _reading: list[str] = field(default_factory=list)

    def read(self, node: Node) -> Test:
        """The test `node` states."""
        if isinstance(node.value, str):
            return self._named(node)
        if not isinstance(node.value, dict) or len(node.value) != 1:
            raise self.reader.fail(
                node, f"expected a condition: one of {', '.join(KINDS)}, or a named condition"
            )
        ((kind, body),) = node.value.items()
        read = getattr(self, f"_{kind}", None)
        if kind not in KINDS or read is None:
            raise SpecError(
                f"unknown condition '{kind}'; expected one of {', '.join(KINDS)}",
                body.location,
                body.path,
            )
        test: Test = read(body)
        return test

    def _named(self, node: Node) -> Test:
        name = node.value
        if name in self._done:
            return self._done[name]
        if name not in self.named:
            known = ", ".join(self.named) or "none"
            raise self.reader.fail(node, f"no condition named '{name}' (conditions: {known})")
        if name in self._reading:
            cycle = " -> ".join([*self._reading[self._reading.index(name) :], name])
            raise self.reader.fail(node, f"the conditions name each other in a cycle: {cycle}")
        self._reading.append(name)
        test = self.read(self.named[name])
        self._reading.pop()
        self._done[name] = test
        return test

    # -- the vocabulary --

    def _body(self, node: Node, *, fixture: bool = False, robot: bool = False) -> str:
        name = self.reader.text(node)
        if robot and name == "robot":
            return name
        bodies = self.world.fixtures if fixture else self.world.bodies
        if name not in {b.name for b in bodies}:
            kind = "fixture" if fixture else "body"
            known = ", ".join(b.name for b in bodies)
            raise self.reader.fail(
                node, f"world '{self.world.name}' has no {kind} '{name}' ({known})"
            )
        return name

    def _bounds(self, node: Node) -> tuple[float, float]:
        if not isinstance(node.value, list) or len(node.value) != 2:
            raise self.reader.fail(node, "expected [low, high], null for no bound on a side")
        low = -math.inf if node.value[0].value is None else self.reader.number(node.value[0])
        high = math.inf if node.value[1].value is None else self.reader.number(node.value[1])
        if low > high:
            raise self.reader.fail(node, f"the interval [{low}, {high}] is empty")
        return low, high

    def _position(self, node: Node) -> Test:
        keys = self.reader.mapping(
            node,
            ("of",),
            ("relative_to", "link", "axes", "at", "x", "y", "z", "horizontal", "distance"),
        )
        body = self._body(keys["of"])
        reference = self._body(keys["relative_to"]) if "relative_to" in keys else None
        link = self._link(keys["link"], reference) if "link" in keys else None
        axes = self.reader.text(keys["axes"]) if "axes" in keys else "relative"
        if axes not in ("relative", "world"):
            raise self.reader.fail(keys["axes"], "axes: relative (the default) or world")
        at = np.array(self.reader.numbers(keys["at"], 3) if "at" in keys else (0.0, 0.0, 0.0))
        intervals = {i: self._bounds(keys[a]) for i, a in enumerate("xyz") if a in keys}
        horizontal = self.reader.positive(keys["horizontal"]) if "horizontal" in keys else None
        distance = self.reader.positive(keys["distance"]) if "distance" in keys else None
        if not intervals and horizontal is None and distance is None:
            raise self.reader.fail(
                node, "a position needs a bound: x, y, z, horizontal or distance"
            )

        def test(world: PyBulletWorld) -> bool:
            X_WB = world.pose(body)
            if reference is None:
                p = np.array(X_WB.xyz)
            else:
                X_WR = world.pose(reference) if link is None else world.link_pose(link, reference)
                if axes == "world":
                    p = np.array(X_WB.xyz) - np.array(X_WR.xyz)
                else:
                    p = np.array((X_WR.inverse() @ X_WB).xyz)
            d = p - at
            if any(not low <= d[i] <= high for i, (low, high) in intervals.items()):
                return False
            if horizontal is not None and math.hypot(d[0], d[1]) > horizontal:
                return False
            return distance is None or float(np.linalg.norm(d)) <= distance

        return test

    def _link(self, node: Node, body: str | None) -> str:
        """A link of fixture `body` (the frame a position is read in)."""
        name = self.reader.text(node)
        if body is None:
            raise self.reader.fail(node, "a link needs 'relative_to', the fixture it belongs to")
        links = [link.name for link in self.world.body(body).links]
        if name not in links:
            raise self.reader.fail(node, f"'{body}' has no link '{name}' ({', '.join(links)})")
        return name

    def _upright(self, node: Node) -> Test:
        keys = self.reader.mapping(node, ("of", "within"), ("relative_to",))
        body = self._body(keys["of"])
        reference = self._body(keys["relative_to"]) if "relative_to" in keys else None
        cosine = math.cos(math.radians(self.reader.positive(keys["within"])))

        def test(world: PyBulletWorld) -> bool:
            X_WB = world.pose(body)
            X = X_WB if reference is None else world.pose(reference).inverse() @ X_WB
            return bool(X.rotation()[2, 2] >= cosine)

        return test

    def _joint(self, node: Node) -> Test:
        keys = self.reader.mapping(node, ("of", "name"), ("below", "above"))
        fixture = self._body(keys["of"], fixture=True)
        joint = self.reader.text(keys["name"])
        links = self.world.body(fixture).links[1:]
        joints = [f"{link.name}_joint" for link in links]
        if joint not in joints:
            known = ", ".join(joints) or "none"
            raise self.reader.fail(
                keys["name"], f"fixture '{fixture}' has no joint '{joint}' ({known})"
            )
        if "below" not in keys and "above" not in keys:
            raise self.reader.fail(node, "a joint condition needs 'below' or 'above'")
        below = self.reader.number(keys["below"]) if "below" in keys else math.inf
        above = self.reader.number(keys["above"]) if "above" in keys else -math.inf
        return lambda world: above < world.joint(fixture, joint) < below

    def _touching(self, node: Node) -> Test:
        keys = self.reader.mapping(node, ("between",), ("within",))
        pair = keys["between"]
        if not isinstance(pair.value, list) or len(pair.value) != 2:
            raise self.reader.fail(pair, "expected two bodies: [A, B]")
        a, b = (self._body(n, robot=True) for n in pair.value)
        within = self.reader.positive(keys["within"]) if "within" in keys else 0.002
        return lambda world: world.touching(a, b, within)

    def _grasped(self, node: Node) -> Test:
        keys = self.reader.mapping(node, ("of",))
        body = self._body(keys["of"])
        return lambda world: world.grasped(body)

    def _hook(self, node: Node) -> Test:
        name = self.reader.text(node)
        module = self.hooks()
        if module is None:
            raise self.reader.fail(
                node, f"hook '{name}' named, but the task folder has no hooks.py"
            )
        hook = getattr(module, name, None)
        if not callable(hook):
            raise self.reader.fail(node, f"hooks.py defines no function '{name}'")
        return lambda world: bool(hook(State(world)))

    def _list(self, node: Node) -> list[Test]:
        if not isinstance(node.value, list) or not node.value:
            raise self.reader.fail(node, "expected a list of conditions")
        return [self.read(n) for n in node.value]

    def _all(self, node: Node) -> Test:
        tests = self._list(node)
        return lambda world: all(t(world) for t in tests)

    def _any(self, node: Node) -> Test:
        tests = self._list(node)
        return lambda world: any(t(world) for t in tests)

    def _not(self, node: Node) -> Test:
        test = self.read(node)
        return lambda world: not test(world)
