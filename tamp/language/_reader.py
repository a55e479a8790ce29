"""Reading the parts every PDDL file shares: the ``(define ...)`` frame, its sections, typed
lists, requirements and types, each error located at its token.

The reader checks every name where it is used, so each error points at the offending token:
undeclared predicates, types, constants, objects, functions and variables, wrong arities, and
malformed sections. Requirements used without being declared are collected as warnings (or raised
under ``strict``), since PDDLStream's domains routinely leave them out. `parse_domain` and
`parse_problem` (``_domain``, ``_problem``) build on it.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import NoReturn

import tamp.language._requirements as _requirements
from tamp.errors import (
    DuplicateNameError,
    ParseError,
    PddlSyntaxError,
    RequirementError,
    SourceLocation,
    UnsupportedFeatureError,
)
from tamp.language._sexpr import SExpr, SList, Symbol, describe, read_sexprs
from tamp.language._syntax import (
    OBJECT,
    Diagnostic,
    TypeDefinition,
    TypeHierarchy,
    is_variable,
)


def fail(
    message: str, at: SExpr | SourceLocation | None, kind: type[ParseError] = PddlSyntaxError
) -> NoReturn:
    location = at.location if isinstance(at, Symbol | SList) else at
    raise kind(message, location)


def suggestion(name: str, candidates: Iterable[str]) -> str:
    close = difflib.get_close_matches(name, list(candidates), n=1, cutoff=0.75)
    return f" (did you mean '{close[0]}'?)" if close else ""


def parse_number(text: str) -> float | None:
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


@dataclass
class Checks:
    """What one file's reading accumulates besides the objects: warnings and requirement use."""

    file: str
    strict: bool
    warnings: list[Diagnostic] = field(default_factory=list)
    used: dict[str, SourceLocation] = field(default_factory=dict)

    def use(self, requirement: str, at: SExpr) -> None:
        earlier = self.used.get(requirement)
        location = at.location
        if earlier is None or (location.line, location.column) < (earlier.line, earlier.column):
            self.used[requirement] = location

    def warn(self, message: str, at: SExpr | SourceLocation, kind: type[ParseError]) -> None:
        if self.strict:
            fail(message, at, kind)
        location = at.location if isinstance(at, Symbol | SList) else at
        self.warnings.append(Diagnostic(message, location))

    def check_requirements(self, declared: frozenset[str]) -> None:
        expanded = _requirements.expand(declared)
        for requirement, location in sorted(
            self.used.items(), key=lambda item: (item[1].line, item[1].column)
        ):
            if requirement not in expanded:
                self.warn(
                    f"{requirement} is used but not declared in :requirements",
                    location,
                    RequirementError,
                )


class Items:
    """Reads the parts of one list left to right, with errors that say what was expected."""

    def __init__(self, expr: SList, what: str) -> None:
        self.expr = expr
        self.what = what
        self.items = expr.items
        self.position = 0

    def done(self) -> bool:
        return self.position >= len(self.items)

    def peek(self) -> SExpr | None:
        return None if self.done() else self.items[self.position]

    def next(self, expected: str) -> SExpr:
        if self.done():
            fail(f"{self.what} ends where {expected} was expected", self._end_location())
        item = self.items[self.position]
        self.position += 1
        return item

    def symbol(self, expected: str) -> Symbol:
        item = self.next(expected)
        if not isinstance(item, Symbol):
            fail(f"expected {expected}, found {describe(item)}", item)
        return item

    def slist(self, expected: str) -> SList:
        item = self.next(expected)
        if not isinstance(item, SList):
            fail(f"expected {expected}, found {describe(item)}", item)
        return item

    def rest(self) -> tuple[SExpr, ...]:
        items = self.items[self.position :]
        self.position = len(self.items)
        return items

    def finish(self) -> None:
        if not self.done():
            item = self.items[self.position]
            fail(f"unexpected {describe(item)} in {self.what}", item)

    def _end_location(self) -> SourceLocation:
        return self.items[-1].location if self.items else self.expr.location


def name_of(symbol: Symbol, what: str) -> str:
    text = symbol.text
    if text.startswith(("?", ":")) or parse_number(text) is not None:
        fail(f"expected {what}, found '{text}'", symbol)
    return text


def read_top_level(text: str, file: str, kind: str) -> tuple[Symbol, Items]:
    """Check the ``(define (KIND name) ...)`` frame and return the name and the sections."""
    exprs = read_sexprs(text, file)
    if not exprs:
        fail(f"the file is empty: expected '(define ({kind} ...) ...)'", SourceLocation(file, 1, 1))
    if len(exprs) > 1:
        fail(f"unexpected {describe(exprs[1])} after the end of the {kind} definition", exprs[1])
    top = exprs[0]
    if not isinstance(top, SList):
        fail(f"expected '(define ({kind} ...) ...)', found {describe(top)}", top)
    items = Items(top, f"the {kind} definition")
    keyword = items.symbol("'define'")
    if keyword.text != "define":
        fail(f"expected 'define', found '{keyword.text}'", keyword)
    header = Items(items.slist(f"'({kind} NAME)'"), f"the {kind} header")
    header_keyword = header.symbol(f"'{kind}'")
    if header_keyword.text != kind:
        fail(f"expected '({kind} NAME)', found '{header_keyword.text}'", header_keyword)
    name = header.symbol(f"the {kind} name")
    name_of(name, f"the {kind} name")
    header.finish()
    return name, items


def sections(items: Items, allowed: Sequence[str], what: str) -> dict[str, SList]:
    """The ``(:keyword ...)`` sections of a definition, each at most once (``:action`` and
    ``:derived`` and other repeated kinds are returned under keys ``":action#N"``)."""
    found: dict[str, SList] = {}
    repeated = {":action", ":derived", ":stream", ":function", ":predicate", ":rule"}
    for item in items.rest():
        if not isinstance(item, SList) or not item.items or not isinstance(item.items[0], Symbol):
            fail(
                f"expected a section such as '({allowed[0]} ...)' in {what}, found {describe(item)}",
                item,
            )
        keyword = item.items[0].text
        if keyword not in allowed:
            fail(
                f"unknown section '{keyword}' in {what}; expected one of {', '.join(allowed)}",
                item.items[0],
            )
        if keyword in repeated:
            found[f"{keyword}#{len(found)}"] = item
        elif keyword in found:
            fail(f"section '{keyword}' appears twice in {what}", item.items[0], DuplicateNameError)
        else:
            found[keyword] = item
    return found


@dataclass(frozen=True)
class TypedName:
    name: str
    types: tuple[str, ...]
    symbol: Symbol
    type_symbol: SExpr | None


def typed_list(
    exprs: Sequence[SExpr], what: str, checks: Checks, *, variables: bool
) -> list[TypedName]:
    """Read ``a b - t c - (either u v) d`` into names with their types (``object`` by default)."""
    result: list[TypedName] = []
    pending: list[Symbol] = []
    index = 0
    while index < len(exprs):
        expr = exprs[index]
        if isinstance(expr, Symbol) and expr.text == "-":
            checks.use(":typing", expr)
            if not pending:
                fail(f"'-' with no names before it in {what}", expr)
            if index + 1 >= len(exprs):
                fail(f"'-' at the end of {what}: expected a type after it", expr)
            type_expr = exprs[index + 1]
            types = type_names(type_expr)
            result.extend(TypedName(s.text, types, s, type_expr) for s in pending)
            pending = []
            index += 2
            continue
        if not isinstance(expr, Symbol):
            fail(
                f"expected a {'variable' if variables else 'name'} in {what}, found {describe(expr)}",
                expr,
            )
        if variables and not is_variable(expr.text):
            fail(f"expected a variable (starting with '?') in {what}, found '{expr.text}'", expr)
        if not variables:
            name_of(expr, f"a name in {what}")
        if variables and len(expr.text) == 1:
            fail(f"'?' is not a variable name in {what}", expr)
        pending.append(expr)
        index += 1
    result.extend(TypedName(s.text, (OBJECT,), s, None) for s in pending)
    return result


def type_names(expr: SExpr) -> tuple[str, ...]:
    if isinstance(expr, Symbol):
        return (name_of(expr, "a type name"),)
    items = Items(expr, "the 'either' type")
    head = items.symbol("'either'")
    if head.text != "either":
        fail(f"expected a type name or '(either ...)', found {describe(expr)}", expr)
    names = tuple(
        name_of(items.symbol("a type name"), "a type name") for _ in range(len(expr.items) - 1)
    )
    if not names:
        fail("'(either)' names no types", expr)
    return names


def read_requirements(section: SList | None, checks: Checks) -> frozenset[str]:
    if section is None:
        return frozenset({":strips"})
    flags = set()
    for item in section.items[1:]:
        if not isinstance(item, Symbol) or not item.text.startswith(":"):
            fail(f"expected a requirement flag such as ':strips', found {describe(item)}", item)
        if item.text in _requirements.UNSUPPORTED:
            fail(f"requirement '{item.text}' is not supported", item, UnsupportedFeatureError)
        if item.text not in _requirements.SUPPORTED:
            fail(
                f"unknown requirement '{item.text}'{suggestion(item.text, _requirements.SUPPORTED)}",
                item,
            )
        flags.add(item.text)
    return frozenset(flags)


def read_types(section: SList | None, checks: Checks) -> TypeHierarchy:
    definitions: dict[str, TypeDefinition] = {OBJECT: TypeDefinition(OBJECT, None)}
    if section is None:
        return TypeHierarchy(tuple(definitions.values()))
    checks.use(":typing", section.items[0])
    entries = typed_list(section.items[1:], "the :types section", checks, variables=False)
    for entry in entries:
        if len(entry.types) > 1:
            fail(
                "a type's parent cannot be an '(either ...)' type",
                entry.type_symbol or entry.symbol,
                UnsupportedFeatureError,
            )
        parent = entry.types[0]
        if entry.name == OBJECT:
            if parent != OBJECT:
                fail("'object' is the root type and has no parent", entry.symbol)
            continue
        previous = definitions.get(entry.name)
        if previous is not None and previous.parent != parent and previous.location is not None:
            fail(
                f"type '{entry.name}' is declared with parent '{previous.parent}' and with '{parent}'",
                entry.symbol,
                DuplicateNameError,
            )
        definitions[entry.name] = TypeDefinition(entry.name, parent, entry.symbol.location)
        if parent not in definitions:
            # A parent named only as a supertype (common in IPC domains) is a child of object.
            definitions[parent] = TypeDefinition(parent, OBJECT)
    hierarchy = TypeHierarchy(tuple(definitions.values()))
    for definition in hierarchy.definitions:
        seen = {definition.name}
        ancestor = definition.parent
        while ancestor is not None:
            if ancestor in seen:
                fail(f"type '{definition.name}' is its own ancestor", definition.location)
            seen.add(ancestor)
            ancestor = hierarchy.parents.get(ancestor)
    return hierarchy
