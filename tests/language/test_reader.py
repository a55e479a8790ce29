from __future__ import annotations

import pytest

from tamp.errors import (
    ArityError,
    DuplicateNameError,
    ParseError,
    PddlSyntaxError,
    RequirementError,
    TypeMismatchError,
    UndeclaredNameError,
    UnsupportedFeatureError,
)
from tamp.language import (
    And,
    Atom,
    ConditionalEffect,
    ConjunctiveEffect,
    CostEffect,
    Domain,
    Exists,
    ForAll,
    FunctionTerm,
    Imply,
    Not,
    Or,
    UniversalEffect,
    load_domain,
    parse_domain,
    parse_problem,
)
from tamp.language._printer import domain_to_pddl, problem_to_pddl
from tests.helpers import EXAMPLE_TASKS, EXAMPLES, example

BLOCKS = (EXAMPLES / "blocksworld" / "domain.pddl").read_text()


def error_at(
    kind: type[ParseError],
    text: str,
    line: int,
    column: int,
    *,
    problem: str | None = None,
    strict: bool = False,
) -> ParseError:
    """Parse (domain `text`, or `problem` for it) and check the error's kind and location."""
    with pytest.raises(kind) as caught:
        if problem is None:
            parse_domain(text, "d.pddl", strict=strict)
        else:
            parse_problem(problem, parse_domain(text, "d.pddl"), "p.pddl", strict=strict)
    error = caught.value
    assert error.location is not None, error
    assert (error.location.file, error.location.line, error.location.column) == (
        "d.pddl" if problem is None else "p.pddl",
        line,
        column,
    ), error
    assert str(error).startswith(f"{error.location.file}:{line}:{column}: ")
    return error


@pytest.mark.parametrize("name", sorted(EXAMPLE_TASKS))
def test_every_example_parses_and_round_trips(name: str) -> None:
    task = example(name)
    domain = parse_domain(domain_to_pddl(task.domain))
    problem = parse_problem(problem_to_pddl(task.problem), domain)
    assert domain.actions == task.domain.actions
    assert domain.axioms == task.domain.axioms
    assert domain.predicates == task.domain.predicates
    assert set(domain.types.parents.items()) == set(task.domain.types.parents.items())
    assert problem.init == task.problem.init
    assert problem.goal == task.problem.goal
    assert dict(problem.function_values) == {
        k: v for k, v in task.problem.function_values.items() if k[0] != "total-cost"
    } | ({("total-cost", ()): 0.0} if task.problem.metric else {})


def test_types_hierarchy_and_either() -> None:
    domain = load_domain(EXAMPLES / "logistics" / "domain.pddl")
    assert domain.types.ancestors("airport") == ("airport", "location", "object")
    assert domain.types.ancestors("truck") == ("truck", "vehicle", "physobj", "object")
    text = """(define (domain d) (:requirements :typing)
      (:types a b - object) (:predicates (p ?x - (either a b))))"""
    assert parse_domain(text).predicates[0].parameters[0].types == ("a", "b")


def test_formulas_are_read_into_their_connectives() -> None:
    briefcase = example("briefcase").domain
    move = briefcase.actions_by_name["move"]
    assert isinstance(move.precondition, And)
    assert isinstance(move.precondition.operands[1], Not)
    assert move.precondition.operands[1].operand == Atom("=", ("?from", "?to"))
    assert isinstance(move.precondition.operands[2], Or)
    effects = move.effect
    assert isinstance(effects, ConjunctiveEffect)
    universal = effects.effects[2]
    assert isinstance(universal, UniversalEffect)
    assert isinstance(universal.effect, ConditionalEffect)
    lock = briefcase.actions_by_name["lock"]
    assert isinstance(lock.precondition, And)
    forall = lock.precondition.operands[1]
    assert isinstance(forall, ForAll) and isinstance(forall.body, Imply)
    unlock = briefcase.actions_by_name["unlock"]
    assert isinstance(unlock.precondition, And)
    assert isinstance(unlock.precondition.operands[1], Exists)


def test_costs_constants_and_metric() -> None:
    task = example("logistics-costs")
    drive = task.domain.actions_by_name["drive-truck"]
    assert isinstance(drive.effect, ConjunctiveEffect)
    cost = drive.effect.effects[-1]
    assert isinstance(cost, CostEffect)
    assert cost.amount == FunctionTerm("drive-cost", ("?city",))
    assert task.problem.function_values[("flight-cost", ("a1", "a2"))] == 10
    assert task.problem.metric is not None


def test_names_compare_case_insensitively() -> None:
    domain = parse_domain("""(DEFINE (DOMAIN Mixed) (:Requirements :STRIPS)
      (:PREDICATES (On ?X ?y)) (:action Go :parameters (?A ?b) :precondition (on ?a ?B)
      :effect (NOT (ON ?a ?b))))""")
    problem = parse_problem(
        "(define (problem P) (:domain mixed) (:objects A b) (:init (ON a B)) (:goal (not (on A b))))",
        domain,
    )
    assert domain.name == "mixed"
    assert domain.actions[0].precondition == Atom("on", ("?a", "?b"))
    assert problem.init == frozenset({Atom("on", ("a", "b"))})


def test_undeclared_requirements_are_warnings_with_locations() -> None:
    domain = load_domain(EXAMPLES / "kitchen" / "domain.pddl")
    messages = {w.message.split()[0]: w.location for w in domain.warnings}
    assert set(messages) == {
        ":action-costs",
        ":negative-preconditions",
        ":universal-preconditions",
        ":disjunctive-preconditions",
        ":derived-predicates",
        ":existential-preconditions",
        ":equality",
    }
    location = messages[":universal-preconditions"]
    assert location is not None and location.line == 26
    with pytest.raises(RequirementError):
        load_domain(EXAMPLES / "kitchen" / "domain.pddl", strict=True)


def test_declared_requirements_imply_others() -> None:
    text = """(define (domain d) (:requirements :adl)
      (:predicates (p ?x) (q))
      (:action a :parameters (?x) :precondition (or (p ?x) (forall (?y) (not (p ?y))))
       :effect (when (q) (p ?x))))"""
    assert parse_domain(text, strict=True).warnings == ()


# --- every kind of error, at its location ---------------------------------------------------


def test_unbalanced_parentheses() -> None:
    error_at(PddlSyntaxError, "(define (domain d)\n  (:predicates (p ?x)\n", 2, 3)
    error_at(PddlSyntaxError, "(define (domain d))\n)", 2, 1)


def test_empty_and_wrong_frame() -> None:
    error_at(PddlSyntaxError, "  ; nothing\n", 1, 1)
    error_at(PddlSyntaxError, "(definition (domain d))", 1, 2)
    error_at(PddlSyntaxError, "(define (problem d))", 1, 10)
    error_at(PddlSyntaxError, "(define (domain d) (:predicates (p)))\n(extra)", 2, 1)


def test_undeclared_predicate_in_an_action_with_a_suggestion() -> None:
    text = BLOCKS.replace(
        "(holding ?x)\n    :effect (and (not (holding ?x)) (clear ?x)",
        "(holdin ?x)\n    :effect (and (not (holding ?x)) (clear ?x)",
    )
    error = error_at(UndeclaredNameError, text, 8, 20)
    assert "'holdin'" in error.message and "did you mean 'holding'" in error.message


def test_undeclared_type_constant_and_variable() -> None:
    error_at(
        UndeclaredNameError,
        "(define (domain d) (:requirements :typing) (:types a)\n (:predicates (p ?x - b)))",
        2,
        23,
    )
    error_at(
        UndeclaredNameError,
        "(define (domain d) (:predicates (p ?x))\n (:action a :precondition (p c)))",
        2,
        30,
    )
    error = error_at(
        UndeclaredNameError,
        "(define (domain d) (:predicates (p ?x))\n (:action a :parameters (?x) :effect (p ?y)))",
        2,
        41,
    )
    assert "?y" in error.message and "?x" in error.message


def test_wrong_arity() -> None:
    error_at(
        ArityError,
        "(define (domain d) (:predicates (p ?x))\n (:action a :parameters (?x) :effect (p ?x ?x)))",
        2,
        38,
    )


def test_problem_errors() -> None:
    error_at(
        UndeclaredNameError,
        BLOCKS,
        1,
        70,
        problem="(define (problem p) (:domain blocksworld) (:objects a) (:init (clear b)) (:goal (clear a)))",
    )
    error = error_at(
        UndeclaredNameError,
        BLOCKS,
        2,
        18,
        problem="(define (problem p) (:domain blocksworld) (:objects a)\n (:init) (:goal (stacked a)))",
    )
    assert "goal" in error.message
    error_at(
        ArityError,
        BLOCKS,
        1,
        63,
        problem="(define (problem p) (:domain blocksworld) (:objects a) (:init (on a)) (:goal (clear a)))",
    )
    error_at(
        PddlSyntaxError,
        BLOCKS,
        1,
        1,
        problem="(define (problem p) (:domain blocksworld) (:objects a) (:init))",
    )


def test_duplicates() -> None:
    error_at(DuplicateNameError, "(define (domain d) (:predicates (p) (p ?x)))", 1, 38)
    error_at(DuplicateNameError, "(define (domain d) (:predicates (p ?x ?x)))", 1, 39)
    error_at(
        DuplicateNameError, "(define (domain d) (:predicates (p))\n (:action a) (:action a))", 2, 14
    )
    error_at(DuplicateNameError, "(define (domain d) (:predicates (p)) (:predicates (q)))", 1, 39)


def test_structure_errors() -> None:
    error_at(PddlSyntaxError, "(define (domain d) (:predicates (p))\n (:action a :pre (p)))", 2, 13)
    error_at(PddlSyntaxError, "(define (domain d) (:predikates (p)))", 1, 21)
    error_at(PddlSyntaxError, "(define (domain d) (:requirements :strips :typin))", 1, 43)
    error_at(
        PddlSyntaxError,
        "(define (domain d) (:predicates (p))\n (:action a :precondition p))",
        2,
        27,
    )
    error_at(PddlSyntaxError, "(define (domain d) (:predicates (p ?x -)))", 1, 39)


def test_unsupported_features_are_named() -> None:
    error_at(
        UnsupportedFeatureError, "(define (domain d) (:requirements :durative-actions))", 1, 35
    )
    error_at(
        UnsupportedFeatureError,
        "(define (domain d) (:predicates (p)) (:functions (f))\n (:action a :precondition (> (f) 1)))",
        2,
        27,
    )
    error_at(
        UnsupportedFeatureError,
        "(define (domain d) (:predicates (p)) (:functions (f))\n (:action a :effect (assign (f) 1)))",
        2,
        21,
    )


def test_type_mismatch_is_a_warning_or_an_error_under_strict() -> None:
    text = """(define (domain d) (:requirements :typing) (:types a b)
      (:predicates (p ?x - a)) (:action go :parameters (?y - b) :effect (p ?y)))"""
    domain = parse_domain(text)
    assert any("can never be a a" in w.message for w in domain.warnings)
    with pytest.raises(TypeMismatchError):
        parse_domain(text, strict=True)


def warned_at(kind: type[ParseError], text: str, line: int, column: int) -> Domain:
    """Fast Downward's parser (so PDDLStream) accepts `text`: one warning at (line, column);
    strict refuses it there."""
    domain = parse_domain(text, "d.pddl")
    assert [(w.location.line, w.location.column) for w in domain.warnings] == [(line, column)]
    error = error_at(kind, text, line, column, strict=True)
    assert error.message == domain.warnings[0].message
    return domain


def test_what_fast_downward_accepts_is_read_with_a_warning() -> None:
    domain = warned_at(
        DuplicateNameError, "(define (domain d) (:predicates (p ?x) (q) (p ?y)))", 1, 45
    )
    assert [p.name for p in domain.predicates] == ["p", "q"]
    # A cost function only the stream file declares (PDDLStream's namo).
    domain = warned_at(
        UndeclaredNameError,
        """(define (domain d) (:requirements :action-costs) (:predicates (p ?x))
      (:action go :parameters (?x ?y) :effect (and (p ?y) (increase (total-cost) (Cost ?x ?y)))))""",
        2,
        83,
    )
    assert domain.functions_by_name["cost"].arity == 2
    # A derived predicate declared by its head (PDDLStream's pr2_rel).
    domain = warned_at(
        UndeclaredNameError,
        """(define (domain d) (:requirements :derived-predicates) (:predicates (p ?x))
      (:derived (above ?x) (p ?x)))""",
        2,
        18,
    )
    assert domain.predicates_by_name["above"].arity == 1
    # A variable bound nowhere in an axiom is existential (PDDLStream's ffrob).
    domain = warned_at(
        UndeclaredNameError,
        """(define (domain d) (:requirements :derived-predicates) (:predicates (p ?x ?y) (q ?x))
      (:derived (q ?x) (p ?x ?z)))""",
        2,
        30,
    )
    body = domain.axioms[0].body
    assert isinstance(body, Exists) and [v.name for v in body.variables] == ["?z"]


def test_what_fast_downward_refuses_stays_an_error() -> None:
    error_at(DuplicateNameError, "(define (domain d) (:predicates (p ?x) (p ?x ?y)))", 1, 41)
    # An undeclared predicate in an action, and an unbound variable outside axioms.
    error_at(UndeclaredNameError, "(define (domain d) (:action a :precondition (p)))", 1, 46)
    error_at(
        UndeclaredNameError,
        "(define (domain d) (:predicates (p ?x)) (:action a :precondition (p ?x)))",
        1,
        69,
    )


def test_derived_predicates_must_be_stratifiable() -> None:
    text = """(define (domain d) (:requirements :derived-predicates :negative-preconditions)
      (:predicates (p) (q))
      (:derived (p) (not (q)))
      (:derived (q) (not (p))))"""
    with pytest.raises(ParseError, match="stratified"):
        parse_domain(text)


def test_derived_predicates_cannot_be_effects_or_init() -> None:
    circuit = (EXAMPLES / "circuit" / "domain.pddl").read_text()
    error_at(ParseError, circuit.replace("(not (broken ?n))))", "(powered ?n)))"), 26, 13)
    with pytest.raises(ParseError, match="cannot be stated"):
        parse_problem(
            "(define (problem p) (:domain circuit) (:objects n - node) (:init (powered n)) (:goal (lit n)))",
            parse_domain(circuit),
        )


def test_unreadable_files(tmp_path) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ParseError, match="cannot read"):
        load_domain(tmp_path / "missing.pddl")
    binary = tmp_path / "binary.pddl"
    binary.write_bytes(b"(define (domain d)\n  \xff\xfe)")
    with pytest.raises(ParseError) as caught:
        load_domain(binary)
    assert caught.value.location is not None and caught.value.location.line == 2


def test_a_byte_order_mark_before_the_text_is_read_past(tmp_path) -> None:  # type: ignore[no-untyped-def]
    text = "(define (domain d)\n  (:predicates (p))\n  (:action a :effect (p)))\n"
    marked = tmp_path / "domain.pddl"
    marked.write_bytes(b"\xef\xbb\xbf" + text.encode())
    assert load_domain(marked).actions[0].name == "a"
    broken = tmp_path / "broken.pddl"
    broken.write_bytes(b"\xef\xbb\xbf(define (domain d) (:predicates (p) )")
    with pytest.raises(ParseError) as caught:  # columns count from the first visible character
        load_domain(broken)
    assert caught.value.location is not None and caught.value.location.column == 1


def test_input_errors_show_as_one_line_in_a_notebook() -> None:
    from tamp.errors import SourceLocation, SpecError, UndeclaredNameError

    error = UndeclaredNameError("predicate 'x' is not declared", SourceLocation("d.pddl", 3, 7))
    assert error._render_traceback_() == [
        "UndeclaredNameError: d.pddl:3:7: predicate 'x' is not declared"
    ]
    assert SpecError("bad", key="peg")._render_traceback_() == ["SpecError: peg: bad"]
