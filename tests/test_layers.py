"""The layers point one way: every import in the packages goes to its own layer or one below,
no module reaches into another package's private module, and no two packages import each other
(directly or round a longer cycle).

    7  application   tamp.cli, tamp.bench, tamp.viz
    6  learning      learning
    5  tasks         tamp.tasks (task folders: the loader, the vocabulary, the hooks)
    4  execution     tamp.execution (Algorithm 1 over the task protocol it defines), skills
    3  robot streams tamp.kinematics, tamp.motion
    2  scenes        worlds (specs, URDF, the Drake and PyBullet worlds)
    1  planning core tamp.errors, tamp.language, tamp.grounding, tamp.search, tamp.streams
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("tamp", "skills", "learning", "worlds")
LAYERS = {
    "tamp": 1,
    "tamp.errors": 1,
    "tamp.language": 1,
    "tamp.grounding": 1,
    "tamp.search": 1,
    "tamp.streams": 1,
    "worlds": 2,
    "tamp.kinematics": 3,
    "tamp.motion": 3,
    "tamp.execution": 4,
    "skills": 4,
    "tamp.tasks": 5,
    "learning": 6,
    "tamp.cli": 7,
    "tamp.bench": 7,
    "tamp.viz": 7,
}


def layer(module: str) -> int:
    """The layer of `module`: that of the longest prefix LAYERS names."""
    parts = module.split(".")
    for size in range(len(parts), 0, -1):
        prefix = ".".join(parts[:size])
        if prefix in LAYERS:
            return LAYERS[prefix]
    raise KeyError(module)


def modules() -> Iterator[tuple[str, Path]]:
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            parts = path.relative_to(ROOT).with_suffix("").parts
            if "tasks" in parts and package == "worlds":
                continue  # task folders' hooks are the tasks' own files, loaded by path
            name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
            yield name, path


def package_of(module: str, path: Path) -> str:
    """The package a module belongs to (itself for a package's __init__)."""
    return module if path.name == "__init__.py" else module.rpartition(".")[0]


def imports(path: Path) -> Iterator[tuple[str, int]]:
    """Every absolute import of the packages in `path`, and its line (names imported from a
    package that are modules count as those modules)."""
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, node.lineno
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            for alias in node.names:
                candidate = f"{node.module}.{alias.name}"
                is_module = (ROOT / Path(*candidate.split("."))).with_suffix(".py").exists()
                is_package = (ROOT / Path(*candidate.split("."))).is_dir()
                yield (candidate if is_module or is_package else node.module), node.lineno


def _ours(target: str) -> bool:
    return target.split(".")[0] in PACKAGES


EDGES = [
    (module, package_of(module, path), target, line, path)
    for module, path in modules()
    for target, line in imports(path)
    if _ours(target)
]


def test_every_import_points_down_a_layer_or_stays() -> None:
    up = [
        f"{path.relative_to(ROOT)}:{line}: {module} (layer {layer(module)}) imports {target}"
        f" (layer {layer(target)})"
        for module, _, target, line, path in EDGES
        if layer(target) > layer(module)
    ]
    assert not up, "\n".join(up)


def test_no_module_imports_another_packages_private_module() -> None:
    private = []
    for module, package, target, line, path in EDGES:
        parts = target.split(".")
        owner = ".".join(parts[:-1])
        if parts[-1].startswith("_") and not parts[-1].startswith("__") and owner != package:
            private.append(f"{path.relative_to(ROOT)}:{line}: {module} imports {target}")
    assert not private, "\n".join(private)


def _target_package(target: str) -> str:
    """The package `target` belongs to: itself if it is a package, else its parent."""
    if (ROOT / Path(*target.split("."))).is_dir():
        return target
    return target.rpartition(".")[0] or target


def test_no_packages_import_each_other_in_a_cycle() -> None:
    graph: dict[str, set[str]] = {}
    for _, package, target, _, _ in EDGES:
        other = _target_package(target)
        if other != package and not package.startswith(other + "."):
            graph.setdefault(package, set()).add(other)
    cycles = _cycles(graph)
    assert not cycles, "\n".join(" -> ".join(c) for c in cycles)


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """One cycle through each strongly connected component of more than one node."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    found: list[list[str]] = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on.add(node)
        for other in sorted(graph.get(node, ())):
            if other not in index:
                visit(other)
                low[node] = min(low[node], low[other])
            elif other in on:
                low[node] = min(low[node], index[other])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return found


@pytest.mark.parametrize("module", ["tamp.tasks", "tamp.execution"])
def test_the_layer_table_covers_every_module(module: str) -> None:
    assert all(layer(m) >= 1 for m, _ in modules())


def _import_time_imports(path: Path) -> Iterator[str]:
    """The imports `path` makes when it is imported: module level, not in a function or under
    ``if TYPE_CHECKING``."""

    def walk(body: list[ast.stmt]) -> Iterator[str]:
        for node in body:
            if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
                continue
            if isinstance(node, ast.Import):
                yield from (alias.name for alias in node.names)
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                for alias in node.names:
                    candidate = f"{node.module}.{alias.name}"
                    exists = (ROOT / Path(*candidate.split("."))).with_suffix(".py").exists()
                    yield candidate if exists else node.module
            elif isinstance(node, ast.If | ast.Try):
                yield from walk(node.body)
                yield from walk(node.orelse)

    yield from walk(ast.parse(path.read_text()).body)


def test_no_modules_import_each_other_when_imported() -> None:
    """Importing a module imports its packages' ``__init__`` first: a package whose
    ``__init__`` imports a module that, at import time, needs the package back fails (or works
    by import order alone)."""
    known = {module for module, _ in modules()}
    graph: dict[str, set[str]] = {}
    for module, path in modules():
        for target in _import_time_imports(path):
            if not _ours(target):
                continue
            parts = target.split(".")
            for size in range(1, len(parts) + 1):
                other = ".".join(parts[:size])
                if other in known and other != module and not module.startswith(other + "."):
                    graph.setdefault(module, set()).add(other)
    cycles = _cycles(graph)
    assert not cycles, "\n".join(" <-> ".join(c) for c in cycles)
