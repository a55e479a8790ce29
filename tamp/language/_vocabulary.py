"""The names a formula may use, and the checks applied to each use: formulas, effects, atoms and
numeric expressions read in a scope, and the declarations (objects, predicates, functions) that
make the vocabulary."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TypeVar

from tamp.errors import (
    ArityError,
    DuplicateNameError,
    SourceLocation,
    TypeMismatchError,
    UndeclaredNameError,
    UnsupportedFeatureError,
)
from tamp.language._reader import (
    Checks,
    Items,
    fail,
    name_of,
    parse_number,
    suggestion,
    typed_list,
)
from tamp.language._sexpr import SExpr, SList, Symbol, describe
from tamp.language._syntax import (
    EQUALITY,
    OBJECT,
    TOTAL_COST,
    AddEffect,
    And,
    Arithmetic,
    Atom,
    ConditionalEffect,
    ConjunctiveEffect,
    CostEffect,
    DeleteEffect,
    Effect,
    Exists,
    ForAll,
    Formula,
    Function,
    FunctionTerm,
    Imply,
    Not,
    NumericConstant,
    NumericExpression,
    Or,
    Parameter,
    Predicate,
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


IMPLICIT_KINDS = frozenset({"predicate", "function", "object"})


class Vocabulary:
    """The names a formula may use, and the checks applied to each use.

    A name of a kind in `implicit` that is used without being declared is declared by its first
    use (all arguments of type ``object``), with a warning at that use; later uses must agree
    with it. PDDLStream's files rely on this: a stream file's predicates that no action mentions
    (``Placeable``), a cost function only the stream file declares, a constant of the problem in a
    stream's facts. `declared` keeps what was declared so.
    """

    def __init__(
        self,
        checks: Checks,
        types: TypeHierarchy,
        predicates: Mapping[str, Predicate],
        functions: Mapping[str, Function],
        objects: Mapping[str, TypedObject],
        derived: frozenset[str] = frozenset(),
        implicit: frozenset[str] = frozenset(),
    ) -> None:
        assert implicit <= IMPLICIT_KINDS, implicit
        self.checks = checks
        self.types = types
        self.predicates = dict(predicates)
        self.functions = dict(functions)
        self.objects = dict(objects)
        self.derived = derived
        self.implicit = implicit
        self.declared: dict[str, dict[str, Predicate | Function | TypedObject]] = {
            kind: {} for kind in implicit
        }
        self.free: dict[str, Symbol] | None = None
        """While reading an axiom's body: its variables bound nowhere, where first used."""

    def _declare(self, kind: str, name: str, arity: int, at: Symbol, where: str) -> bool:
        """Declare `name` by its use at `at`, if names of `kind` may be implicit."""
        if kind not in self.implicit:
            return False
        self.checks.warn(
            f"{kind} '{name}' in {where} is not declared; taken as declared here"
            + (f" with {arity} argument(s) of type object" if kind != "object" else ", an object"),
            at,
            UndeclaredNameError,
        )
        parameters = tuple(Parameter(f"?x{i}", (OBJECT,), at.location) for i in range(arity))
        declared: Predicate | Function | TypedObject
        if kind == "predicate":
            declared = self.predicates[name] = Predicate(name, parameters, at.location)
        elif kind == "function":
            declared = self.functions[name] = Function(name, parameters, at.location)
        else:
            declared = self.objects[name] = TypedObject(name, OBJECT, at.location)
        self.declared[kind][name] = declared
        return True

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
        items = Items(expr, "the atom")
        head = items.symbol("a predicate name")
        name = name_of(head, "a predicate name")
        where = "the goal" if context == "goal" else f"the {context}"
        terms = [
            self.term(items.symbol("a term"), scope, where) for _ in range(len(expr.items) - 1)
        ]
        args = tuple(t for t, _ in terms)
        if name == EQUALITY:
            self.checks.use(":equality", head)
            if len(args) != 2:
                fail(f"'=' takes two terms, found {len(args)}", expr, ArityError)
            return Atom(name, args, expr.location)
        predicate = self.predicates.get(name)
        if predicate is None and self._declare("predicate", name, len(args), head, where):
            predicate = self.predicates[name]
        if predicate is None:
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

    def term(
        self, symbol: Symbol, scope: Scope, where: str = "a formula"
    ) -> tuple[str, tuple[str, ...]]:
        text = symbol.text
        if is_variable(text):
            if text not in scope and self.free is not None:
                if text not in self.free:
                    self.checks.warn(
                        f"variable '{text}' is not bound here (bound: {', '.join(scope) or 'none'}); "
                        "taken as existentially quantified over the axiom's body, as Fast "
                        "Downward reads it",
                        symbol,
                        UndeclaredNameError,
                    )
                    self.free[text] = symbol
                return text, (OBJECT,)
            if text not in scope:
                bound = ", ".join(scope) or "none"
                fail(
                    f"variable '{text}' is not bound here (bound: {bound})",
                    symbol,
                    UndeclaredNameError,
                )
            return text, scope[text]
        obj = self.objects.get(text)
        if obj is None and self._declare("object", text, 0, symbol, where):
            obj = self.objects[text]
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
        items = Items(expr, "the numeric expression")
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
        if function is None and self._declare("function", name, len(args), head, "a cost"):
            function = self.functions[name]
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


def read_objects(
    section: SList | None,
    vocabulary: Vocabulary,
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
    vocabulary: Vocabulary,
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
        parameters = vocabulary.parameters(SList(item.items[1:], item.location), f"{what} '{name}'")
        earlier = result.get(name)
        if earlier is not None:
            if [p.types for p in earlier.parameters] != [p.types for p in parameters]:
                fail(
                    f"{what} '{name}' is declared twice, with different arguments",
                    head,
                    DuplicateNameError,
                )
            vocabulary.checks.warn(f"{what} '{name}' is declared twice", head, DuplicateNameError)
            continue
        result[name] = make(name, parameters, item.location)
    return result
