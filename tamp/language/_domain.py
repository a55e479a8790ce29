"""Reading a PDDL domain: requirements, types, constants, predicates, functions, actions and
derived predicates (stratified)."""

from __future__ import annotations

from collections.abc import Sequence

from tamp.errors import (
    ArityError,
    DuplicateNameError,
    UndeclaredNameError,
)
from tamp.language._reader import (
    Checks,
    Items,
    fail,
    name_of,
    read_requirements,
    read_top_level,
    read_types,
    sections,
    suggestion,
)
from tamp.language._sexpr import SExpr, SList, Symbol
from tamp.language._strata import StratificationFailure, literals, stratify
from tamp.language._syntax import (
    OBJECT,
    TOTAL_COST,
    Action,
    And,
    Axiom,
    ConjunctiveEffect,
    Domain,
    Exists,
    Formula,
    Function,
    Parameter,
    Predicate,
)
from tamp.language._vocabulary import (
    Vocabulary,
    read_objects,
    read_signatures,
)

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
    checks = Checks(file, strict)
    name, items = read_top_level(text, file, "domain")
    found = sections(items, _DOMAIN_SECTIONS, "the domain")

    requirements = read_requirements(found.get(":requirements"), checks)
    types = read_types(found.get(":types"), checks)
    bare = Vocabulary(checks, types, {}, {}, {})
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
    # A cost function the domain uses without declaring it (PDDLStream's stream files declare
    # them) is declared by its use; an undeclared predicate stays an error, as in Fast Downward.
    vocabulary = Vocabulary(
        checks,
        types,
        predicates,
        functions,
        {c.name: c for c in constants},
        frozenset(head.name for head, _ in axiom_heads),
        implicit=frozenset({"function"}),
    )
    axioms = tuple(
        Axiom(head, read_axiom_body(head, body, vocabulary), section.location)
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
        functions=tuple(vocabulary.functions.values()),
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


def read_axiom_head(
    section: SList, vocabulary: Vocabulary, predicates: dict[str, Predicate]
) -> tuple[Predicate, SExpr]:
    vocabulary.checks.use(":derived-predicates", section.items[0])
    items = Items(section, "the :derived section")
    items.next("':derived'")
    head = items.slist("the derived predicate '(name ?x ...)'")
    body = items.next("the formula defining the derived predicate")
    items.finish()
    if not head.items or not isinstance(head.items[0], Symbol):
        fail("expected the derived predicate '(name ?x ...)'", head)
    name = name_of(head.items[0], "a predicate name")
    parameters = vocabulary.parameters(
        SList(head.items[1:], head.location), f"derived predicate '{name}'"
    )
    declared = predicates.get(name)
    if declared is None:
        # Fast Downward (and so PDDLStream) takes an axiom's head as its declaration.
        vocabulary.checks.warn(
            f"derived predicate '{name}' is not declared in :predicates"
            f"{suggestion(name, predicates)}; taken as declared by its :derived head",
            head.items[0],
            UndeclaredNameError,
        )
        declared = predicates[name] = Predicate(name, parameters, head.location)
    if len(parameters) != declared.arity:
        fail(
            f"predicate '{name}' takes {declared.arity} argument(s), found {len(parameters)}",
            head,
            ArityError,
        )
    return Predicate(name, parameters, head.location), body


def read_axiom_body(head: Predicate, body: SExpr, vocabulary: Vocabulary) -> Formula:
    """The axiom's body; a variable bound nowhere in it is existentially quantified (with a
    warning), as in Fast Downward, whose rules take such variables so."""
    vocabulary.free = {}
    try:
        formula = vocabulary.formula(body, {p.name: p.types for p in head.parameters}, "axiom")
        free = vocabulary.free
    finally:
        vocabulary.free = None
    if not free:
        return formula
    variables = tuple(Parameter(name, (OBJECT,), at.location) for name, at in free.items())
    return Exists(variables, formula, body.location)


def read_action(section: SList, vocabulary: Vocabulary) -> Action:
    items = Items(section, "the action")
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
