"""Reading PDDL domain and problem text into the frozen objects of `_syntax`.

The reader checks every name where it is used, so each error points at the offending token:
undeclared predicates, types, constants, objects, functions and variables, wrong arities, and
malformed sections. Requirements used without being declared are collected as warnings (or raised
under ``strict``), since PDDLStream's domains routinely leave them out.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import NoReturn, TypeVar

from tamp.errors import (
    ArityError,
    DuplicateNameError,
    ParseError,
    PddlSyntaxError,
    RequirementError,
    SourceLocation,
    TypeMismatchError,
    UndeclaredNameError,
    UnsupportedFeatureError,
)
from tamp.language import _requirements
from tamp.language._sexpr import SExpr, SList, Symbol, describe, read_sexprs
from tamp.language._strata import StratificationFailure, literals, stratify
from tamp.language._syntax import (
    EQUALITY,
    OBJECT,
    TOTAL_COST,
    Action,
    AddEffect,
    And,
    Arithmetic,
    Atom,
    Axiom,
    ConditionalEffect,
    ConjunctiveEffect,
    CostEffect,
    DeleteEffect,
    Diagnostic,
    Domain,
    Effect,
    Exists,
    ForAll,
    Formula,
    Function,
    FunctionTerm,
    Imply,
    Metric,
    Not,
    NumericConstant,
    NumericExpression,
    Or,
    Parameter,
    Predicate,
    Problem,
    TypeDefinition,
    TypedObject,
    TypeHierarchy,
    UniversalEffect,
    is_variable,
)

Scope = Mapping[str, tuple[str, ...]]
"""The variables visible at a point of a formula, with their types."""

_Signature = TypeVar("_Signature", Predicate, Function)

_NUMERIC_COMPARISONS = frozenset({"<", ">", "<=", ">="})
_ARITHMETIC = frozenset({"+", "-", "*", "/"})
_NUMERIC_UPDATES = frozenset({"assign", "decrease", "scale-up", "scale-down"})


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
class _Checks:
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


class _Items:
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


def read_top_level(text: str, file: str, kind: str) -> tuple[Symbol, _Items]:
    """Check the ``(define (KIND name) ...)`` frame and return the name and the sections."""
    exprs = read_sexprs(text, file)
    if not exprs:
        fail(f"the file is empty: expected '(define ({kind} ...) ...)'", SourceLocation(file, 1, 1))
    if len(exprs) > 1:
        fail(f"unexpected {describe(exprs[1])} after the end of the {kind} definition", exprs[1])
    top = exprs[0]
    if not isinstance(top, SList):
        fail(f"expected '(define ({kind} ...) ...)', found {describe(top)}", top)
    items = _Items(top, f"the {kind} definition")
    keyword = items.symbol("'define'")
    if keyword.text != "define":
        fail(f"expected 'define', found '{keyword.text}'", keyword)
    header = _Items(items.slist(f"'({kind} NAME)'"), f"the {kind} header")
    header_keyword = header.symbol(f"'{kind}'")
    if header_keyword.text != kind:
        fail(f"expected '({kind} NAME)', found '{header_keyword.text}'", header_keyword)
    name = header.symbol(f"the {kind} name")
    name_of(name, f"the {kind} name")
    header.finish()
    return name, items


def sections(items: _Items, allowed: Sequence[str], what: str) -> dict[str, SList]:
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
    exprs: Sequence[SExpr], what: str, checks: _Checks, *, variables: bool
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
    items = _Items(expr, "the 'either' type")
    head = items.symbol("'either'")
    if head.text != "either":
        fail(f"expected a type name or '(either ...)', found {describe(expr)}", expr)
    names = tuple(
        name_of(items.symbol("a type name"), "a type name") for _ in range(len(expr.items) - 1)
    )
    if not names:
        fail("'(either)' names no types", expr)
    return names


class _Vocabulary:
    """The names a formula may use, and the checks applied to each use."""

    def __init__(
        self,
        checks: _Checks,
        types: TypeHierarchy,
        predicates: Mapping[str, Predicate],
        functions: Mapping[str, Function],
        objects: Mapping[str, TypedObject],
        derived: frozenset[str] = frozenset(),
    ) -> None:
        self.checks = checks
        self.types = types
        self.predicates = predicates
        self.functions = functions
        self.objects = objects
        self.derived = derived

    # -- types and parameters --

    def check_types(self, names: tuple[str, ...], at: SExpr) -> tuple[str, ...]:
        for name in names:
            if name not in self.types:
                fail(
                    f"type '{name}' is not declared{suggestion(name, self.types)}",
                    at,
                    UndeclaredNameError,
                )
        return names

    def parameters(self, expr: SExpr, what: str) -> tuple[Parameter, ...]:
        if not isinstance(expr, SList):
            fail(
                f"expected a parenthesised list of parameters for {what}, found {describe(expr)}",
                expr,
            )
        seen: set[str] = set()
        result = []
        for typed in typed_list(expr.items, what, self.checks, variables=True):
            if typed.name in seen:
                fail(
                    f"parameter '{typed.name}' appears twice in {what}",
                    typed.symbol,
                    DuplicateNameError,
                )
            seen.add(typed.name)
            self.check_types(typed.types, typed.type_symbol or typed.symbol)
            result.append(Parameter(typed.name, typed.types, typed.symbol.location))
        return tuple(result)

    # -- formulas --

    def formula(self, expr: SExpr, scope: Scope, context: str) -> Formula:
        """`context` is "precondition", "goal", "condition" or "axiom" (for requirement checks)."""
        if isinstance(expr, Symbol):
            fail(f"expected a formula in parentheses in the {context}, found '{expr.text}'", expr)
        if not expr.items:
            return And((), expr.location)
        head = expr.items[0]
        if not isinstance(head, Symbol):
            fail(f"expected a predicate or connective after '(', found {describe(head)}", head)
        keyword = head.text
        args = expr.items[1:]
        if keyword == "and":
            return And(tuple(self.formula(a, scope, context) for a in args), expr.location)
        if keyword == "or":
            self.checks.use(":disjunctive-preconditions", head)
            return Or(tuple(self.formula(a, scope, context) for a in args), expr.location)
        if keyword == "not":
            if len(args) != 1:
                fail(f"'not' takes one formula, found {len(args)}", expr, ArityError)
            self.checks.use(":negative-preconditions", head)
            return Not(self.formula(args[0], scope, context), expr.location)
        if keyword == "imply":
            if len(args) != 2:
                fail(f"'imply' takes two formulas, found {len(args)}", expr, ArityError)
            self.checks.use(":disjunctive-preconditions", head)
            return Imply(
                self.formula(args[0], scope, context),
                self.formula(args[1], scope, context),
                expr.location,
            )
        if keyword in ("exists", "forall"):
            if len(args) != 2:
                fail(f"'{keyword}' takes a variable list and a formula", expr, ArityError)
            self.checks.use(
                ":existential-preconditions" if keyword == "exists" else ":universal-preconditions",
                head,
            )
            variables = self.parameters(args[0], f"the '{keyword}' variables")
            inner = {**scope, **{v.name: v.types for v in variables}}
            body = self.formula(args[1], inner, context)
            cls = Exists if keyword == "exists" else ForAll
            return cls(variables, body, expr.location)
        if keyword in _NUMERIC_COMPARISONS or (
            keyword == EQUALITY and any(isinstance(a, SList) for a in args)
        ):
            fail(
                f"numeric conditions ('{keyword}' over numbers) are not supported",
                expr,
                UnsupportedFeatureError,
            )
        return self.atom(expr, scope, context)

    def atom(self, expr: SList, scope: Scope, context: str) -> Atom:
        items = _Items(expr, "the atom")
        head = items.symbol("a predicate name")
        name = name_of(head, "a predicate name")
        terms = [self.term(items.symbol("a term"), scope) for _ in range(len(expr.items) - 1)]
        args = tuple(t for t, _ in terms)
        if name == EQUALITY:
            self.checks.use(":equality", head)
            if len(args) != 2:
                fail(f"'=' takes two terms, found {len(args)}", expr, ArityError)
            return Atom(name, args, expr.location)
        predicate = self.predicates.get(name)
        if predicate is None:
            where = "the goal" if context == "goal" else f"the {context}"
            fail(
                f"predicate '{name}' in {where} is not declared in :predicates"
                f"{suggestion(name, self.predicates)}",
                head,
                UndeclaredNameError,
            )
        if len(args) != predicate.arity:
            fail(
                f"predicate '{name}' takes {predicate.arity} argument(s), found {len(args)}",
                expr,
                ArityError,
            )
        for (term, types), parameter, symbol in zip(
            terms, predicate.parameters, expr.items[1:], strict=True
        ):
            if not self.types.compatible(types, parameter.types):
                self.checks.warn(
                    f"'{term}' of type {' or '.join(types)} can never be a "
                    f"{' or '.join(parameter.types)} (argument {parameter.name} of '{name}')",
                    symbol,
                    TypeMismatchError,
                )
        return Atom(name, args, expr.location)

    def term(self, symbol: Symbol, scope: Scope) -> tuple[str, tuple[str, ...]]:
        text = symbol.text
        if is_variable(text):
            if text not in scope:
                bound = ", ".join(scope) or "none"
                fail(
                    f"variable '{text}' is not bound here (bound: {bound})",
                    symbol,
                    UndeclaredNameError,
                )
            return text, scope[text]
        obj = self.objects.get(text)
        if obj is None:
            fail(
                f"'{text}' is not a declared constant or object{suggestion(text, self.objects)}",
                symbol,
                UndeclaredNameError,
            )
        return text, (obj.type,)

    # -- effects --

    def effect(self, expr: SExpr, scope: Scope) -> Effect:
        if isinstance(expr, Symbol):
            fail(f"expected an effect in parentheses, found '{expr.text}'", expr)
        if not expr.items:
            return ConjunctiveEffect((), expr.location)
        head = expr.items[0]
        if not isinstance(head, Symbol):
            fail(f"expected an effect, found {describe(expr)}", expr)
        keyword = head.text
        args = expr.items[1:]
        if keyword == "and":
            return ConjunctiveEffect(tuple(self.effect(a, scope) for a in args), expr.location)
        if keyword == "not":
            if len(args) != 1 or not isinstance(args[0], SList):
                fail("'not' in an effect takes one atom", expr)
            return DeleteEffect(self.effect_atom(args[0], scope), expr.location)
        if keyword == "forall":
            if len(args) != 2:
                fail("'forall' in an effect takes a variable list and an effect", expr, ArityError)
            self.checks.use(":conditional-effects", head)
            variables = self.parameters(args[0], "the 'forall' variables")
            inner = {**scope, **{v.name: v.types for v in variables}}
            effect = self.effect(args[1], inner)
            if contains_cost(effect):
                fail("costs inside 'forall' are not supported", args[1], UnsupportedFeatureError)
            return UniversalEffect(variables, effect, expr.location)
        if keyword == "when":
            if len(args) != 2:
                fail("'when' takes a condition and an effect", expr, ArityError)
            self.checks.use(":conditional-effects", head)
            condition = self.formula(args[0], scope, "condition")
            effect = self.effect(args[1], scope)
            if contains_cost(effect):
                fail("costs inside 'when' are not supported", args[1], UnsupportedFeatureError)
            return ConditionalEffect(condition, effect, expr.location)
        if keyword == "increase":
            return self.cost_effect(expr, scope)
        if keyword in _NUMERIC_UPDATES:
            fail(f"numeric effects ('{keyword}') are not supported", expr, UnsupportedFeatureError)
        return AddEffect(self.effect_atom(expr, scope), expr.location)

    def effect_atom(self, expr: SList, scope: Scope) -> Atom:
        atom = self.atom(expr, scope, "effect")
        if atom.predicate == EQUALITY:
            fail("'=' cannot be an effect", expr)
        if atom.predicate in self.derived:
            fail(
                f"derived predicate '{atom.predicate}' cannot be an effect: it is defined by its "
                "axioms",
                expr,
            )
        return atom

    def cost_effect(self, expr: SList, scope: Scope) -> CostEffect:
        head = expr.items[0]
        assert isinstance(head, Symbol)
        self.checks.use(":action-costs", head)
        if len(expr.items) != 3:
            fail("'increase' takes a function and an amount", expr, ArityError)
        target = expr.items[1]
        if not (
            isinstance(target, SList)
            and len(target.items) == 1
            and isinstance(target.items[0], Symbol)
            and target.items[0].text == TOTAL_COST
        ):
            fail(
                f"only '(increase (total-cost) ...)' is supported, found {describe(target)}",
                target,
                UnsupportedFeatureError,
            )
        return CostEffect(self.numeric(expr.items[2], scope), expr.location)

    def numeric(self, expr: SExpr, scope: Scope) -> NumericExpression:
        if isinstance(expr, Symbol):
            value = parse_number(expr.text)
            if value is None:
                fail(f"expected a number or a function term, found '{expr.text}'", expr)
            return NumericConstant(value, expr.location)
        items = _Items(expr, "the numeric expression")
        head = items.symbol("a function name or an arithmetic operator")
        if head.text in _ARITHMETIC:
            operands = tuple(self.numeric(a, scope) for a in items.rest())
            if not operands or (head.text in ("/",) and len(operands) != 2):
                fail(f"wrong number of operands for '{head.text}'", expr, ArityError)
            return Arithmetic(head.text, operands, expr.location)
        name = name_of(head, "a function name")
        args = tuple(
            self.term(items.symbol("a term"), scope)[0] for _ in range(len(expr.items) - 1)
        )
        function = self.functions.get(name)
        if function is None:
            fail(
                f"function '{name}' is not declared in :functions{suggestion(name, self.functions)}",
                head,
                UndeclaredNameError,
            )
        if len(args) != function.arity:
            fail(
                f"function '{name}' takes {function.arity} argument(s), found {len(args)}",
                expr,
                ArityError,
            )
        return FunctionTerm(name, args, expr.location)


def contains_cost(effect: Effect) -> bool:
    if isinstance(effect, CostEffect):
        return True
    if isinstance(effect, ConjunctiveEffect):
        return any(contains_cost(e) for e in effect.effects)
    if isinstance(effect, UniversalEffect | ConditionalEffect):
        return contains_cost(effect.effect)
    return False


# --- Domains ----------------------------------------------------------------------------------

_DOMAIN_SECTIONS = (
    ":requirements",
    ":types",
    ":constants",
    ":predicates",
    ":functions",
    ":action",
    ":derived",
)


def parse_domain(text: str, file: str = "<string>", *, strict: bool = False) -> Domain:
    """Read a PDDL domain. Raises a `ParseError` subclass that names the file, line and column."""
    checks = _Checks(file, strict)
    name, items = read_top_level(text, file, "domain")
    found = sections(items, _DOMAIN_SECTIONS, "the domain")

    requirements = read_requirements(found.get(":requirements"), checks)
    types = read_types(found.get(":types"), checks)
    bare = _Vocabulary(checks, types, {}, {}, {})
    constants = read_objects(found.get(":constants"), bare, "constant", {})
    predicates = read_signatures(found.get(":predicates"), bare, "predicate", Predicate)
    functions = read_signatures(found.get(":functions"), bare, "function", Function)
    if TOTAL_COST not in functions:
        # `:action-costs` domains often use total-cost without declaring it.
        functions[TOTAL_COST] = Function(TOTAL_COST, ())
    elif functions[TOTAL_COST].arity:
        fail("'total-cost' takes no arguments", functions[TOTAL_COST].location, ArityError)

    derived_sections = [s for key, s in found.items() if key.startswith(":derived#")]
    axiom_heads = [read_axiom_head(s, bare, predicates) for s in derived_sections]
    vocabulary = _Vocabulary(
        checks,
        types,
        predicates,
        functions,
        {c.name: c for c in constants},
        frozenset(head.name for head, _ in axiom_heads),
    )
    axioms = tuple(
        Axiom(
            head,
            vocabulary.formula(body, {p.name: p.types for p in head.parameters}, "axiom"),
            section.location,
        )
        for (head, body), section in zip(axiom_heads, derived_sections, strict=True)
    )
    check_stratified(axioms)
    actions: list[Action] = []
    seen_actions: dict[str, Action] = {}
    for key, section in found.items():
        if key.startswith(":action#"):
            action = read_action(section, vocabulary)
            if action.name in seen_actions:
                fail(f"action '{action.name}' is defined twice", section, DuplicateNameError)
            seen_actions[action.name] = action
            actions.append(action)

    checks.check_requirements(requirements)
    return Domain(
        name=name.text,
        requirements=requirements,
        types=types,
        constants=tuple(constants),
        predicates=tuple(predicates.values()),
        functions=tuple(functions.values()),
        actions=tuple(actions),
        axioms=axioms,
        source=file,
        warnings=tuple(checks.warnings),
    )


def check_stratified(axioms: Sequence[Axiom]) -> None:
    try:
        stratify((a.head.name, literals(a.body)) for a in axioms)
    except StratificationFailure as failure:
        at = next(a.location for a in axioms if a.head.name == failure.predicate)
        fail(
            f"derived predicate '{failure.predicate}' depends on its own negation through its "
            "axioms: the axioms cannot be stratified",
            at,
        )


def read_requirements(section: SList | None, checks: _Checks) -> frozenset[str]:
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


def read_types(section: SList | None, checks: _Checks) -> TypeHierarchy:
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


def read_objects(
    section: SList | None,
    vocabulary: _Vocabulary,
    what: str,
    existing: Mapping[str, TypedObject],
) -> list[TypedObject]:
    if section is None:
        return []
    result: dict[str, TypedObject] = {}
    for entry in typed_list(section.items[1:], f"the {what}s", vocabulary.checks, variables=False):
        if len(entry.types) > 1:
            fail(
                f"a {what} must have a single type, not '(either ...)'",
                entry.type_symbol or entry.symbol,
            )
        vocabulary.check_types(entry.types, entry.type_symbol or entry.symbol)
        obj = TypedObject(entry.name, entry.types[0], entry.symbol.location)
        earlier = result.get(entry.name) or existing.get(entry.name)
        if earlier is not None:
            if earlier.type != obj.type:
                fail(
                    f"{what} '{entry.name}' is declared as '{earlier.type}' and as '{obj.type}'",
                    entry.symbol,
                    DuplicateNameError,
                )
            vocabulary.checks.warn(
                f"{what} '{entry.name}' is declared twice", entry.symbol, DuplicateNameError
            )
            continue
        result[entry.name] = obj
    return list(result.values())


def read_signatures(
    section: SList | None,
    vocabulary: _Vocabulary,
    what: str,
    make: Callable[[str, tuple[Parameter, ...], SourceLocation], _Signature],
) -> dict[str, _Signature]:
    result: dict[str, _Signature] = {}
    if section is None:
        return result
    items = list(section.items[1:])
    index = 0
    while index < len(items):
        item = items[index]
        index += 1
        if isinstance(item, Symbol) and item.text == "-" and what == "function":
            # `(:functions (f ?x) - number ...)`: the value type, always a number here.
            if index >= len(items) or not isinstance(items[index], Symbol):
                fail("expected a type after '-' in :functions", item)
            index += 1
            continue
        if not isinstance(item, SList) or not item.items:
            fail(f"expected a {what} declaration '(name ?x ...)', found {describe(item)}", item)
        head = item.items[0]
        if not isinstance(head, Symbol):
            fail(f"expected a {what} name, found {describe(head)}", head)
        name = name_of(head, f"a {what} name")
        if name == EQUALITY:
            fail("'=' is built in and cannot be declared", head)
        if name in result:
            fail(f"{what} '{name}' is declared twice", head, DuplicateNameError)
        parameters = vocabulary.parameters(SList(item.items[1:], item.location), f"{what} '{name}'")
        result[name] = make(name, parameters, item.location)
    return result


def read_axiom_head(
    section: SList, vocabulary: _Vocabulary, predicates: Mapping[str, Predicate]
) -> tuple[Predicate, SExpr]:
    vocabulary.checks.use(":derived-predicates", section.items[0])
    items = _Items(section, "the :derived section")
    items.next("':derived'")
    head = items.slist("the derived predicate '(name ?x ...)'")
    body = items.next("the formula defining the derived predicate")
    items.finish()
    if not head.items or not isinstance(head.items[0], Symbol):
        fail("expected the derived predicate '(name ?x ...)'", head)
    name = name_of(head.items[0], "a predicate name")
    declared = predicates.get(name)
    if declared is None:
        fail(
            f"derived predicate '{name}' is not declared in :predicates{suggestion(name, predicates)}",
            head.items[0],
            UndeclaredNameError,
        )
    parameters = vocabulary.parameters(
        SList(head.items[1:], head.location), f"derived predicate '{name}'"
    )
    if len(parameters) != declared.arity:
        fail(
            f"predicate '{name}' takes {declared.arity} argument(s), found {len(parameters)}",
            head,
            ArityError,
        )
    return Predicate(name, parameters, head.location), body


def read_action(section: SList, vocabulary: _Vocabulary) -> Action:
    items = _Items(section, "the action")
    items.next("':action'")
    name = name_of(items.symbol("the action name"), "the action name")
    what = f"action '{name}'"
    parts: dict[str, SExpr] = {}
    while not items.done():
        key = items.symbol(f"':parameters', ':precondition' or ':effect' in {what}")
        if key.text not in (":parameters", ":precondition", ":effect"):
            fail(
                f"unknown key '{key.text}' in {what}; expected :parameters, :precondition or :effect",
                key,
            )
        if key.text in parts:
            fail(f"'{key.text}' appears twice in {what}", key, DuplicateNameError)
        parts[key.text] = items.next(f"the value of '{key.text}' in {what}")
    parameters = vocabulary.parameters(parts[":parameters"], what) if ":parameters" in parts else ()
    scope = {p.name: p.types for p in parameters}
    precondition = (
        vocabulary.formula(parts[":precondition"], scope, "precondition")
        if ":precondition" in parts
        else And(())
    )
    effect = (
        vocabulary.effect(parts[":effect"], scope) if ":effect" in parts else ConjunctiveEffect(())
    )
    return Action(name, parameters, precondition, effect, section.location)


# --- Problems ---------------------------------------------------------------------------------

_PROBLEM_SECTIONS = (":domain", ":requirements", ":objects", ":init", ":goal", ":metric")


def parse_problem(
    text: str, domain: Domain, file: str = "<string>", *, strict: bool = False
) -> Problem:
    """Read a PDDL problem for `domain`. Raises a `ParseError` subclass with the location."""
    checks = _Checks(file, strict)
    name, items = read_top_level(text, file, "problem")
    found = sections(items, _PROBLEM_SECTIONS, "the problem")
    domain_section = found.get(":domain")
    if domain_section is None:
        fail("the problem has no '(:domain NAME)' section", items.expr)
    domain_items = _Items(domain_section, "the :domain section")
    domain_items.next("':domain'")
    domain_name = domain_items.symbol("the domain name")
    domain_items.finish()
    if domain_name.text != domain.name:
        checks.warn(
            f"the problem is for domain '{domain_name.text}' but the domain is '{domain.name}'",
            domain_name,
            ParseError,
        )
    requirements = read_requirements(found.get(":requirements"), checks) | domain.requirements

    constants = {c.name: c for c in domain.constants}
    bare = _Vocabulary(checks, domain.types, {}, {}, {})
    objects = read_objects(found.get(":objects"), bare, "object", constants)
    every_object = {**constants, **{o.name: o for o in objects}}
    vocabulary = _Vocabulary(
        checks,
        domain.types,
        domain.predicates_by_name,
        domain.functions_by_name,
        every_object,
        domain.derived_predicates,
    )
    init, function_values = read_init(found.get(":init"), vocabulary)
    goal_section = found.get(":goal")
    if goal_section is None:
        fail("the problem has no '(:goal ...)' section", items.expr)
    if len(goal_section.items) != 2:
        fail("'(:goal ...)' takes exactly one formula", goal_section, ArityError)
    goal = vocabulary.formula(goal_section.items[1], {}, "goal")
    metric = read_metric(found.get(":metric"), vocabulary)
    checks.check_requirements(requirements)
    return Problem(
        name=name.text,
        domain_name=domain_name.text,
        objects=tuple(objects),
        init=frozenset(init),
        function_values=function_values,
        goal=goal,
        metric=metric,
        source=file,
        warnings=tuple(checks.warnings),
    )


def read_init(
    section: SList | None, vocabulary: _Vocabulary
) -> tuple[list[Atom], dict[tuple[str, tuple[str, ...]], float]]:
    atoms: list[Atom] = []
    values: dict[tuple[str, tuple[str, ...]], float] = {}
    if section is None:
        return atoms, values
    for item in section.items[1:]:
        if not isinstance(item, SList) or not item.items or not isinstance(item.items[0], Symbol):
            fail(f"expected a ground atom in :init, found {describe(item)}", item)
        keyword = item.items[0].text
        if keyword == EQUALITY and len(item.items) == 3 and isinstance(item.items[1], SList):
            vocabulary.checks.use(":action-costs", item.items[0])
            term = vocabulary.numeric(item.items[1], {})
            if not isinstance(term, FunctionTerm):
                fail("expected '(= (function args) number)' in :init", item)
            value = vocabulary.numeric(item.items[2], {})
            if not isinstance(value, NumericConstant):
                fail(
                    f"expected a number as the value of {term}, found {describe(item.items[2])}",
                    item.items[2],
                )
            key = (term.function, term.args)
            if key in values and values[key] != value.value:
                fail(f"{term} is given two values in :init", item, DuplicateNameError)
            values[key] = value.value
            continue
        if keyword == "not":
            vocabulary.checks.warn(
                "negative literals in :init are redundant (the init is closed-world) and ignored",
                item,
                ParseError,
            )
            continue
        atom = vocabulary.atom(item, {}, "init")
        if atom.predicate == EQUALITY:
            fail("'=' between objects cannot be stated in :init", item)
        if atom.predicate in vocabulary.derived:
            fail(f"derived predicate '{atom.predicate}' cannot be stated in :init", item)
        atoms.append(atom)
    return atoms, values


def read_metric(section: SList | None, vocabulary: _Vocabulary) -> Metric | None:
    if section is None:
        return None
    items = _Items(section, "the :metric section")
    items.next("':metric'")
    direction = items.symbol("'minimize'")
    if direction.text != "minimize":
        fail(
            f"only 'minimize' metrics are supported, found '{direction.text}'",
            direction,
            UnsupportedFeatureError,
        )
    expression = vocabulary.numeric(items.next("the metric expression"), {})
    items.finish()
    if not (isinstance(expression, FunctionTerm) and expression.function == TOTAL_COST):
        fail(
            "only '(:metric minimize (total-cost))' is supported", section, UnsupportedFeatureError
        )
    vocabulary.checks.use(":action-costs", section.items[0])
    return Metric(expression, section.location)
