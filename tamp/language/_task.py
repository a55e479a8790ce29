"""A planning task: a domain with one of its problems, and the questions both answer together."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

from tamp.errors import ParseError, SourceLocation
from tamp.language._domain import parse_domain
from tamp.language._problem import parse_problem
from tamp.language._syntax import Diagnostic, Domain, Problem, TypedObject


@dataclass(frozen=True)
class Task:
    domain: Domain
    problem: Problem

    @cached_property
    def objects(self) -> tuple[TypedObject, ...]:
        """The domain's constants followed by the problem's objects."""
        names = {o.name for o in self.problem.objects}
        return tuple(c for c in self.domain.constants if c.name not in names) + self.problem.objects

    @cached_property
    def objects_by_type(self) -> Mapping[str, tuple[str, ...]]:
        """Every type mapped to the names of its objects, those of its subtypes included."""
        result: dict[str, list[str]] = {name: [] for name in self.domain.types}
        for obj in self.objects:
            for ancestor in self.domain.types.ancestors(obj.type):
                result.setdefault(ancestor, []).append(obj.name)
        return {name: tuple(members) for name, members in result.items()}

    def objects_of(self, types: tuple[str, ...]) -> tuple[str, ...]:
        """The objects having any of `types` (one entry per `either` alternative, deduplicated)."""
        if len(types) == 1:
            return self.objects_by_type.get(types[0], ())
        seen: dict[str, None] = {}
        for name in types:
            seen.update(dict.fromkeys(self.objects_by_type.get(name, ())))
        return tuple(seen)

    @cached_property
    def object_types(self) -> Mapping[str, str]:
        return {o.name: o.type for o in self.objects}

    def is_of(self, name: str, types: tuple[str, ...]) -> bool:
        """Whether object `name` has one of `types` (or a subtype)."""
        kind = self.object_types.get(name)
        if kind is None:
            return False
        ancestors = self.domain.types.ancestors(kind)
        return any(t in ancestors for t in types)

    @property
    def warnings(self) -> tuple[Diagnostic, ...]:
        return self.domain.warnings + self.problem.warnings

    @property
    def uses_action_costs(self) -> bool:
        """Whether plans are measured by total cost (a `:metric`) rather than by length."""
        return self.problem.metric is not None


def read_text(path: str | Path) -> str:
    try:
        data = Path(path).read_bytes()
    except OSError as error:
        raise ParseError(f"cannot read {path}: {error.strerror or error}") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        before = data[: error.start]
        line = before.count(b"\n") + 1
        column = error.start - (before.rfind(b"\n") + 1) + 1
        raise ParseError(
            "the file is not UTF-8 text", SourceLocation(str(path), line, column)
        ) from None


def load_domain(path: str | Path, *, strict: bool = False) -> Domain:
    return parse_domain(read_text(path), str(path), strict=strict)


def load_problem(path: str | Path, domain: Domain, *, strict: bool = False) -> Problem:
    return parse_problem(read_text(path), domain, str(path), strict=strict)


def load_task(domain_path: str | Path, problem_path: str | Path, *, strict: bool = False) -> Task:
    """Read a domain file and a problem file. Raises a `ParseError` naming the file location."""
    domain = load_domain(domain_path, strict=strict)
    return Task(domain, load_problem(problem_path, domain, strict=strict))


def parse_task(domain_text: str, problem_text: str, *, strict: bool = False) -> Task:
    domain = parse_domain(domain_text, "<domain>", strict=strict)
    return Task(domain, parse_problem(problem_text, domain, "<problem>", strict=strict))
