"""Reading a PDDL problem for a domain: objects, the initial state with function values, the
goal and the metric."""

from __future__ import annotations

from tamp.errors import (
    ArityError,
    DuplicateNameError,
    ParseError,
    UnsupportedFeatureError,
)
from tamp.language._reader import (
    Checks,
    Items,
    fail,
    read_requirements,
    read_top_level,
    sections,
)
from tamp.language._sexpr import SList, Symbol, describe
from tamp.language._syntax import (
    EQUALITY,
    TOTAL_COST,
    Atom,
    Domain,
    FunctionTerm,
    Metric,
    NumericConstant,
    Problem,
)
from tamp.language._vocabulary import (
    Vocabulary,
    read_objects,
)

_PROBLEM_SECTIONS = (":domain", ":requirements", ":objects", ":init", ":goal", ":metric")


def parse_problem(
    text: str, domain: Domain, file: str = "<string>", *, strict: bool = False
) -> Problem:
    """Read a PDDL problem for `domain`. Raises a `ParseError` subclass with the location."""
    checks = Checks(file, strict)
    name, items = read_top_level(text, file, "problem")
    found = sections(items, _PROBLEM_SECTIONS, "the problem")
    domain_section = found.get(":domain")
    if domain_section is None:
        fail("the problem has no '(:domain NAME)' section", items.expr)
    domain_items = Items(domain_section, "the :domain section")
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
    bare = Vocabulary(checks, domain.types, {}, {}, {})
    objects = read_objects(found.get(":objects"), bare, "object", constants)
    every_object = {**constants, **{o.name: o for o in objects}}
    vocabulary = Vocabulary(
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
    section: SList | None, vocabulary: Vocabulary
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


def read_metric(section: SList | None, vocabulary: Vocabulary) -> Metric | None:
    if section is None:
        return None
    items = Items(section, "the :metric section")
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
