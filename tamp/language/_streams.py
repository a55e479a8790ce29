"""Reading PDDLStream's ``stream.pddl`` format: the symbolic contract of each sampler.

    (define (stream NAME)
      (:stream sample-pose
        :inputs (?b ?r)            ; typed parameters (?b - block) are allowed too
        :domain (Placeable ?b ?r)  ; facts the inputs must satisfy before the stream is called
        :outputs (?p)              ; none for a test
        :certified (and (Pose ?b ?p) (Contained ?b ?p ?r))
        :fluents (AtPose))         ; optional: the stream also sees these facts of the state
      (:function (Distance ?q1 ?q2) (and (Conf ?q1) (Conf ?q2)))
      (:predicate (PoseCollision ?b1 ?p1 ?b2 ?p2) (and (Pose ?b1 ?p1) (Pose ?b2 ?p2)))
      (:rule :inputs (?q ?p) :domain (Kin ?q ?p) :certified (and (Conf ?q) (Pose ?p))))

Every name is checked against the domain, with the location of the offending token. What
PDDLStream accepts is read, with a located warning where it is loose: a predicate that only the
stream file uses is declared by its first use (`StreamFile.implicit_predicates`, which
`StreamFile.extend` adds to the domain so that a problem can state such facts); a name that is not
a domain constant is taken as an object of the problem (`StreamFile.objects`, checked against the
problem later); a ``:function`` or ``:predicate`` the domain does not declare is one no action can
use, so it is ignored (`StreamFile.ignored`). A ``:rule`` is a stream without outputs that always succeeds, named ``rule1``, ``rule2``...
in file order, bound by the planner itself.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace

from tamp.errors import (
    ArityError,
    DuplicateNameError,
    ParseError,
    PddlSyntaxError,
    SourceLocation,
    UndeclaredNameError,
)
from tamp.language._reader import (
    Checks,
    Items,
    fail,
    name_of,
    read_top_level,
    sections,
    suggestion,
)
from tamp.language._sexpr import SExpr, SList, Symbol, describe
from tamp.language._syntax import (
    And,
    Atom,
    Diagnostic,
    Domain,
    Function,
    Parameter,
    Predicate,
    TypedObject,
)
from tamp.language._task import read_text
from tamp.language._vocabulary import Vocabulary


@dataclass(frozen=True)
class StreamDeclaration:
    name: str
    inputs: tuple[Parameter, ...]
    domain: tuple[Atom, ...]
    outputs: tuple[Parameter, ...]
    certified: tuple[Atom, ...]
    fluents: tuple[str, ...] = ()
    """Fluent predicates whose current facts the stream receives."""
    location: SourceLocation | None = field(default=None, compare=False, repr=False)
    rule: bool = False
    """A ``:rule``: its certified facts follow from its domain facts; no binding is called."""

    @property
    def is_test(self) -> bool:
        return not self.outputs


@dataclass(frozen=True)
class FunctionDeclaration:
    """A cost function: its value for inputs satisfying `domain` comes from a Python binding."""

    name: str
    inputs: tuple[Parameter, ...]
    domain: tuple[Atom, ...]
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class PredicateDeclaration:
    """An external predicate: a Boolean test of its inputs, assumed false until evaluated (so
    that ``(not (Collision ...))`` holds optimistically)."""

    name: str
    inputs: tuple[Parameter, ...]
    domain: tuple[Atom, ...]
    location: SourceLocation | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class StreamFile:
    name: str
    streams: tuple[StreamDeclaration, ...]
    functions: tuple[FunctionDeclaration, ...]
    predicates: tuple[PredicateDeclaration, ...]
    source: str = "<string>"
    warnings: tuple[Diagnostic, ...] = field(default=(), compare=False)
    implicit_predicates: tuple[Predicate, ...] = ()
    """Predicates the stream file uses that the domain does not declare (see the module
    docstring); `extend` adds them to the domain."""
    objects: tuple[TypedObject, ...] = ()
    """Names the stream file uses that are not domain constants: they must be problem objects."""
    ignored: tuple[str, ...] = ()
    """The ``:function`` and ``:predicate`` declarations ignored because the domain does not
    declare them (so no action can use them); bindings of them are not needed, nor refused."""

    def extend(self, domain: Domain) -> Domain:
        """`domain` with the stream file's implicit predicates declared (itself if none)."""
        if not self.implicit_predicates:
            return domain
        return replace(domain, predicates=domain.predicates + self.implicit_predicates)

    @property
    def names(self) -> tuple[str, ...]:
        return (
            tuple(s.name for s in self.streams)
            + tuple(f.name for f in self.functions)
            + tuple(p.name for p in self.predicates)
        )

    @property
    def certified_predicates(self) -> frozenset[str]:
        return frozenset(a.predicate for s in self.streams for a in s.certified)


def fluent_predicates(domain: Domain) -> frozenset[str]:
    """The predicates some action changes."""
    return domain.fluent_predicates


class _StreamReader:
    def __init__(self, domain: Domain, checks: Checks) -> None:
        self.domain = domain
        self.checks = checks
        self.fluent = fluent_predicates(domain)
        constants: Mapping[str, TypedObject] = {c.name: c for c in domain.constants}
        self.vocabulary = Vocabulary(
            checks,
            domain.types,
            domain.predicates_by_name,
            domain.functions_by_name,
            constants,
            domain.derived_predicates,
            implicit=frozenset({"predicate", "object"}),
        )
        self.ignored: list[str] = []

    def conjunction(
        self, expr: SExpr, scope: dict[str, tuple[str, ...]], what: str
    ) -> tuple[Atom, ...]:
        formula = self.vocabulary.formula(expr, scope, what)
        parts = formula.operands if isinstance(formula, And) else (formula,)
        atoms = []
        for part, source in zip(parts, _operands(expr), strict=True):
            if not isinstance(part, Atom):
                fail(f"the {what} must be a conjunction of atoms, found {describe(source)}", source)
            atoms.append(part)
        return tuple(atoms)

    def check_static(
        self, atoms: tuple[Atom, ...], what: str, sources: tuple[SExpr, ...], *, certified: bool
    ) -> None:
        for atom, source in zip(atoms, sources, strict=True):
            if atom.predicate in self.fluent and certified:
                # PDDLStream adds such facts to the initial state, where actions may change them.
                self.checks.warn(
                    f"the {what} mention '{atom.predicate}', which actions change: each certified "
                    "fact holds in the initial state, and actions may change it from there",
                    source,
                    PddlSyntaxError,
                )
            elif atom.predicate in self.fluent:
                fail(
                    f"the {what} cannot mention '{atom.predicate}': actions change it, so it "
                    "cannot be a test of its inputs alone",
                    source,
                )
            if atom.predicate in self.domain.derived_predicates:
                fail(f"the {what} cannot mention derived predicate '{atom.predicate}'", source)

    def stream(self, section: SList, rule_name: str = "") -> StreamDeclaration:
        """A ``:stream`` section, or a ``:rule`` one named `rule_name`."""
        items = Items(section, "the stream")
        items.next("':rule'" if rule_name else "':stream'")
        name = rule_name or name_of(items.symbol("the stream name"), "the stream name")
        what = f"rule {rule_name[4:]}" if rule_name else f"stream '{name}'"
        parts: dict[str, SExpr] = {}
        allowed = (
            (":inputs", ":domain", ":certified")
            if rule_name
            else (":inputs", ":domain", ":outputs", ":certified", ":fluents")
        )
        while not items.done():
            key = items.symbol(f"one of {', '.join(allowed)} in {what}")
            if key.text not in allowed:
                fail(f"unknown key '{key.text}' in {what}; expected {', '.join(allowed)}", key)
            if key.text in parts:
                fail(f"'{key.text}' appears twice in {what}", key, DuplicateNameError)
            parts[key.text] = items.next(f"the value of '{key.text}' in {what}")
        if ":certified" not in parts:
            self.checks.warn(
                f"{what} has no ':certified' facts, so no plan can need it", section, ParseError
            )
        inputs = self.vocabulary.parameters(
            parts.get(":inputs", SList((), section.location)), f"the inputs of {what}"
        )
        outputs = self.vocabulary.parameters(
            parts.get(":outputs", SList((), section.location)), f"the outputs of {what}"
        )
        for output in outputs:
            if any(output.name == i.name for i in inputs):
                fail(
                    f"'{output.name}' is both an input and an output of {what}",
                    section,
                    DuplicateNameError,
                )
        scope = {p.name: p.types for p in inputs}
        domain_expr = parts.get(":domain", SList((), section.location))
        domain_atoms = self.conjunction(domain_expr, scope, f"domain of {what}")
        self._check_inputs_used(inputs, domain_atoms, domain_expr, what)
        certified_expr = parts.get(":certified", SList((), section.location))
        certified = self.conjunction(
            certified_expr,
            {**scope, **{p.name: p.types for p in outputs}},
            f"certified facts of {what}",
        )
        self.check_static(
            certified, f"certified facts of {what}", _operands(certified_expr), certified=True
        )
        fluents: tuple[str, ...] = ()
        if ":fluents" in parts:
            fluents = self._fluents(parts[":fluents"], what)
        return StreamDeclaration(
            name,
            inputs,
            domain_atoms,
            outputs,
            certified,
            fluents,
            section.location,
            bool(rule_name),
        )

    def _check_inputs_used(
        self, inputs: tuple[Parameter, ...], atoms: tuple[Atom, ...], expr: SExpr, what: str
    ) -> None:
        used = {a for atom in atoms for a in atom.args}
        for parameter in inputs:
            if parameter.name not in used:
                fail(
                    f"input '{parameter.name}' of {what} appears in no :domain fact, so no instance "
                    "of it can ever be made",
                    parameter.location or expr.location,
                    UndeclaredNameError,
                )

    def _fluents(self, expr: SExpr, what: str) -> tuple[str, ...]:
        if not isinstance(expr, SList):
            fail(f"expected a list of predicate names after ':fluents' in {what}", expr)
        names = []
        for item in expr.items:
            if not isinstance(item, Symbol):
                fail(
                    f"expected a predicate name in ':fluents' of {what}, found {describe(item)}",
                    item,
                )
            if item.text not in self.domain.predicates_by_name:
                fail(
                    f"fluent '{item.text}' of {what} is not a declared predicate"
                    f"{suggestion(item.text, self.domain.predicates_by_name)}",
                    item,
                    UndeclaredNameError,
                )
            names.append(item.text)
        return tuple(names)

    def head(self, section: SList, kind: str) -> tuple[Symbol, tuple[Parameter, ...], SExpr]:
        items = Items(section, f"the {kind} declaration")
        items.next(f"':{kind}'")
        head = items.slist(f"the {kind} '(name ?x ...)'")
        domain = (
            items.next(f"the domain of the {kind}")
            if not items.done()
            else SList((), section.location)
        )
        items.finish()
        if not head.items or not isinstance(head.items[0], Symbol):
            fail(f"expected the {kind} '(name ?x ...)'", head)
        name = head.items[0]
        name_of(name, f"a {kind} name")
        parameters = self.vocabulary.parameters(
            SList(head.items[1:], head.location), f"{kind} '{name.text}'"
        )
        return name, parameters, domain

    def function(self, section: SList) -> FunctionDeclaration | None:
        """The function, or None if the domain does not declare it (so nothing can use it)."""
        head = self._declared(section, "function", self.domain.functions_by_name, ":functions")
        if head is None:
            return None
        name, inputs, domain = head
        return FunctionDeclaration(name.text, inputs, domain, section.location)

    def predicate(self, section: SList) -> PredicateDeclaration | None:
        """The external predicate, or None if the domain does not declare it."""
        head = self._declared(section, "predicate", self.domain.predicates_by_name, ":predicates")
        if head is None:
            return None
        name, inputs, domain = head
        return PredicateDeclaration(name.text, inputs, domain, section.location)

    def _declared(
        self,
        section: SList,
        kind: str,
        declared_by_name: Mapping[str, Function] | Mapping[str, Predicate],
        where: str,
    ) -> tuple[Symbol, tuple[Parameter, ...], tuple[Atom, ...]] | None:
        """A `:function` or `:predicate` section's name, inputs and domain, checked against the
        domain's declaration of it; None (and a warning) if the domain has none: PDDLStream
        accepts one the domain does not use."""
        name, inputs, domain_expr = self.head(section, kind)
        declared = declared_by_name.get(name.text)
        if declared is None:
            self.checks.warn(
                f"{kind} '{name.text}' is not declared in the domain's {where}"
                f"{suggestion(name.text, declared_by_name)}; no action can use it, "
                "so it is ignored",
                name,
                UndeclaredNameError,
            )
            self.ignored.append(name.text)
            return None
        if declared.arity != len(inputs):
            fail(
                f"{kind} '{name.text}' takes {declared.arity} argument(s), found {len(inputs)}",
                section,
                ArityError,
            )
        if kind == "predicate":
            self.check_static(
                (Atom(name.text, tuple(p.name for p in inputs)),),
                f"predicate '{name.text}'",
                (name,),
                certified=False,
            )
        scope = {p.name: p.types for p in inputs}
        domain = self.conjunction(domain_expr, scope, f"domain of {kind} '{name.text}'")
        self._check_inputs_used(inputs, domain, domain_expr, f"{kind} '{name.text}'")
        return name, inputs, domain


def _operands(expr: SExpr) -> tuple[SExpr, ...]:
    """The source of each conjunct of a formula as `Vocabulary.formula` splits it."""
    if (
        isinstance(expr, SList)
        and expr.items
        and isinstance(expr.items[0], Symbol)
        and expr.items[0].text == "and"
    ):
        return expr.items[1:]
    if isinstance(expr, SList) and not expr.items:
        return ()
    return (expr,)


_STREAM_SECTIONS = (":stream", ":function", ":predicate", ":rule")


def parse_streams(
    text: str, domain: Domain, file: str = "<string>", *, strict: bool = False
) -> StreamFile:
    """Read a stream file for `domain`. Raises a `ParseError` subclass naming the location."""
    checks = Checks(file, strict)
    name, items = read_top_level(text, file, "stream")
    found = sections(items, _STREAM_SECTIONS, "the stream file")
    reader = _StreamReader(domain, checks)
    streams: list[StreamDeclaration] = []
    functions: list[FunctionDeclaration] = []
    predicates: list[PredicateDeclaration] = []
    seen: dict[str, SList] = {}
    rules = 0
    for key, section in found.items():
        kind = key.split("#")[0]
        declaration: StreamDeclaration | FunctionDeclaration | PredicateDeclaration | None
        if kind in (":stream", ":rule"):
            rules += kind == ":rule"
            declaration = reader.stream(section, f"rule{rules}" if kind == ":rule" else "")
            streams.append(declaration)
        elif kind == ":function":
            declaration = reader.function(section)
            if declaration is None:
                continue
            functions.append(declaration)
        else:
            declaration = reader.predicate(section)
            if declaration is None:
                continue
            predicates.append(declaration)
        if declaration.name in seen:
            fail(
                f"'{declaration.name}' is declared twice in the stream file",
                section,
                DuplicateNameError,
            )
        seen[declaration.name] = section
    declared = reader.vocabulary.declared
    return StreamFile(
        name.text,
        tuple(streams),
        tuple(functions),
        tuple(predicates),
        file,
        tuple(checks.warnings),
        tuple(p for p in declared["predicate"].values() if isinstance(p, Predicate)),
        tuple(o for o in declared["object"].values() if isinstance(o, TypedObject)),
        tuple(reader.ignored),
    )


def load_streams(path: str, domain: Domain, *, strict: bool = False) -> StreamFile:
    return parse_streams(read_text(path), domain, str(path), strict=strict)
