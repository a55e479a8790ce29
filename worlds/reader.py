"""Reading YAML strictly: every value keeps where it was read (file, line, column and its key
path), so that every error about it, found while reading or after, names the place.

    reader = Reader(str(path))
    root = reader.parse(read_text(path))
    keys = reader.mapping(root, ("name",), ("pose",))
    pose = reader.pose(keys["pose"])   # SpecError at its line and column if malformed

Numbers must be finite (a NaN or an infinity is refused where it stands), and files UTF-8.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

import yaml

from tamp.errors import SourceLocation, SpecError
from worlds.pose import Pose

T = TypeVar("T")


def read_text(path: str | Path) -> str:
    """The UTF-8 text of `path`; `SpecError` naming the place of the first byte that is not."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as error:
        raise SpecError(f"cannot read {path}: {error.strerror or error}") from None
    try:
        return data.decode("utf-8").removeprefix("\ufeff")
    except UnicodeDecodeError as error:
        before = data[: error.start]
        line = before.count(b"\n") + 1
        column = error.start - (before.rfind(b"\n") + 1) + 1
        location = SourceLocation(str(path), line, column)
        raise SpecError("the file is not UTF-8 text", location) from None


@dataclass
class Node:
    value: Any
    location: SourceLocation
    path: str


class Reader:
    """Reads one file's nodes; each method checks a node's shape and raises `SpecError` at it."""

    def __init__(self, file: str) -> None:
        self.file = file
        self.locations: dict[str, SourceLocation] = {}
        self._constructor = yaml.SafeLoader("")  # turns scalar nodes into numbers, strings, ...

    def wrap(self, node: yaml.Node, path: str) -> Node:
        location = SourceLocation(self.file, node.start_mark.line + 1, node.start_mark.column + 1)
        self.locations[path] = location
        if isinstance(node, yaml.MappingNode):
            value: Any = {}
            for key_node, value_node in node.value:
                key = str(key_node.value)
                if key in value:
                    raise SpecError(
                        "this key appears twice", location, f"{path}.{key}" if path else key
                    )
                value[key] = self.wrap(value_node, f"{path}.{key}" if path else key)
            return Node(value, location, path)
        if isinstance(node, yaml.SequenceNode):
            return Node(
                [self.wrap(n, f"{path}[{i}]") for i, n in enumerate(node.value)], location, path
            )
        try:
            return Node(self._constructor.construct_object(node), location, path)
        except yaml.YAMLError as error:  # a tag safe YAML does not construct (`!!python/...`)
            problem = getattr(error, "problem", None) or error
            raise SpecError(f"not valid YAML: {problem}", location, path) from None

    def parse(self, text: str) -> Node:
        """The root node of `text`; `SpecError` for YAML that does not parse, or no YAML."""
        try:
            root = yaml.compose(text)
        except yaml.YAMLError as error:
            mark = getattr(error, "problem_mark", None)
            if mark is not None:
                line, column = mark.line + 1, mark.column + 1
            else:  # a ReaderError (a character YAML forbids) has only the offset
                offset = getattr(error, "position", 0)
                line = text.count("\n", 0, offset) + 1
                column = offset - (text.rfind("\n", 0, offset) + 1) + 1
            problem = getattr(error, "problem", None) or getattr(error, "reason", None) or error
            if isinstance(error, yaml.reader.ReaderError):
                problem = f"character {error.character!r} is not allowed"
            raise SpecError(
                f"not valid YAML: {problem}", SourceLocation(self.file, line, column)
            ) from None
        if root is None:
            raise SpecError("the file is empty", SourceLocation(self.file, 1, 1))
        return self.wrap(root, "")

    def fail(self, node: Node, message: str) -> SpecError:
        return SpecError(message, node.location, node.path)

    def mapping(
        self, node: Node, required: Sequence[str], optional: Sequence[str] = ()
    ) -> dict[str, Node]:
        if not isinstance(node.value, dict):
            raise self.fail(
                node, f"expected a mapping with keys {', '.join(required) or ', '.join(optional)}"
            )
        allowed = set(required) | set(optional)
        for key, child in node.value.items():
            if key not in allowed:
                raise SpecError(
                    f"unknown key '{key}'; expected one of {', '.join(sorted(allowed))}",
                    child.location,
                    child.path,
                )
        for key in required:
            if key not in node.value:
                raise self.fail(node, f"missing key '{key}'")
        return dict(node.value)

    def number(self, node: Node) -> float:
        if isinstance(node.value, bool) or not isinstance(node.value, int | float):
            raise self.fail(node, f"expected a number, found {node.value!r}")
        if not math.isfinite(node.value):
            raise self.fail(node, f"expected a finite number, found {node.value!r}")
        return float(node.value)

    def positive(self, node: Node) -> float:
        value = self.number(node)
        if value <= 0:
            raise self.fail(node, f"expected a positive number, found {value}")
        return value

    def numbers(self, node: Node, count: int) -> tuple[float, ...]:
        if not isinstance(node.value, list) or len(node.value) != count:
            raise self.fail(node, f"expected a list of {count} numbers")
        return tuple(self.number(n) for n in node.value)

    def interval(self, node: Node) -> tuple[float, float]:
        low, high = self.numbers(node, 2)
        if low > high:
            raise self.fail(node, f"the interval [{low}, {high}] is empty")
        return low, high

    def text(self, node: Node) -> str:
        if not isinstance(node.value, str) or not node.value:
            raise self.fail(node, f"expected a name, found {node.value!r}")
        return node.value

    def named(self, node: Node, read: Callable[[str, Node], T]) -> Iterator[T]:
        if node.value is None:
            return
        if not isinstance(node.value, dict):
            raise self.fail(node, "expected a mapping from names to entries")
        for name, child in node.value.items():
            yield read(name, child)

    def pose(self, node: Node) -> Pose:
        """A pose: ``xyz`` (metres) and either ``rpy`` (radians, fixed axes x, y, z) or
        ``wxyz`` (a unit quaternion, scalar first)."""
        keys = self.mapping(node, (), ("xyz", "rpy", "wxyz"))
        xyz = self.numbers(keys["xyz"], 3) if "xyz" in keys else (0.0, 0.0, 0.0)
        if "rpy" in keys and "wxyz" in keys:
            raise self.fail(node, "give the orientation as rpy or as wxyz, not both")
        if "wxyz" in keys:
            wxyz = self.numbers(keys["wxyz"], 4)
            if abs(math.hypot(*wxyz) - 1.0) > 1e-6:
                raise self.fail(
                    keys["wxyz"], f"expected a unit quaternion, found norm {math.hypot(*wxyz):.6g}"
                )
            return Pose(xyz, wxyz)  # type: ignore[arg-type]
        rpy = self.numbers(keys["rpy"], 3) if "rpy" in keys else (0.0, 0.0, 0.0)
        return Pose.from_rpy(xyz, rpy)
