from __future__ import annotations

import pytest

from tamp.errors import (
    ArityError,
    DuplicateNameError,
    ParseError,
    PddlSyntaxError,
    UndeclaredNameError,
)
from tamp.language import load_domain, load_streams, parse_domain, parse_streams
from tests.helpers import ROOT

KITCHEN = ROOT / "examples" / "continuous_2d"
DOMAIN = load_domain(KITCHEN / "domain.pddl")


def error_at(
    kind: type[ParseError], text: str, line: int, column: int, *, strict: bool = False
) -> ParseError:
    with pytest.raises(kind) as caught:
        parse_streams(text, DOMAIN, "stream.pddl", strict=strict)
    location = caught.value.location
    assert location is not None and (location.file, location.line, location.column) == (
        "stream.pddl",
        line,
        column,
    ), caught.value
    return caught.value


def warned_at(kind: type[ParseError], text: str, line: int, column: int) -> str:
    """What PDDLStream accepts is read with one warning at (line, column); strict refuses it."""
    streams = parse_streams(text, DOMAIN, "stream.pddl")
    assert [(w.location.line, w.location.column) for w in streams.warnings] == [(line, column)]
    error = error_at(kind, text, line, column, strict=True)
    assert error.message == streams.warnings[0].message
    return error.message


def test_the_example_stream_file() -> None:
    streams = load_streams(str(KITCHEN / "stream.pddl"), DOMAIN)
    names = [s.name for s in streams.streams]
    assert names == [
        "sample-pose",
        "inverse-kinematics",
        "plan-motion",
        "test-region",
        "test-cfree",
    ]
    pose = streams.streams[0]
    assert [p.types for p in pose.inputs] == [("block",), ("region",)]
    assert pose.outputs[0].name == "?p" and pose.outputs[0].types == ("pose",)
    assert [a.predicate for a in pose.certified] == ["pose", "contained"]
    assert streams.streams[3].is_test and not pose.is_test
    assert streams.functions[0].name == "distance"


def test_untyped_pddlstream_style_with_fluents_and_predicates() -> None:
    domain = parse_domain("""(define (domain d) (:requirements :strips)
      (:predicates (Block ?o) (OnTable ?o) (Feasible ?o ?t) (Collision ?a ?b) (Holding ?o))
      (:action pick :parameters (?o ?t) :precondition (and (OnTable ?o) (Feasible ?o ?t))
        :effect (and (Holding ?o) (not (OnTable ?o)))))""")
    streams = parse_streams(
        """(define (stream s)
      (:stream test-feasible :inputs (?o) :domain (Block ?o) :fluents (OnTable)
        :outputs (?t) :certified (Feasible ?o ?t))
      (:predicate (Collision ?a ?b) (and (Block ?a) (Block ?b))))""",
        domain,
    )
    assert streams.streams[0].fluents == ("ontable",)
    assert streams.predicates[0].name == "collision"


def test_predicates_only_streams_use_are_declared_by_their_first_use() -> None:
    text = """(define (stream s)
  (:stream sample :inputs (?b - block ?r - region) :domain (Placeable ?b ?r)
    :outputs (?p - pose) :certified (and (Pose ?b ?p) (Insde ?b ?p ?r))))"""
    message = warned_at(UndeclaredNameError, text, 3, 56)
    assert "predicate 'insde'" in message and "3 argument(s)" in message
    streams = parse_streams(text, DOMAIN, "stream.pddl")
    assert [(p.name, p.arity) for p in streams.implicit_predicates] == [("insde", 3)]
    extended = streams.extend(DOMAIN)
    assert "insde" in extended.predicates_by_name and "insde" not in DOMAIN.predicates_by_name
    wrong = text.replace("(Pose ?b ?p) (Insde ?b ?p ?r)", "(Insde ?b ?p) (Insde ?b ?p ?r)")
    error_at(ArityError, wrong, 3, 56)


def test_certified_facts_that_actions_change_hold_initially() -> None:
    text = """(define (stream s)
  (:stream odd :inputs (?b - block ?p - pose) :domain (Pose ?b ?p) :certified (AtPose ?b ?p)))"""
    assert "which actions change" in warned_at(PddlSyntaxError, text, 2, 79)
    text = """(define (stream s)
  (:predicate (AtPose ?b - block ?p - pose) (Pose ?b ?p)))"""
    assert "actions change it" in error_at(PddlSyntaxError, text, 2, 16).message


def test_a_stream_file_names_problem_objects() -> None:
    text = """(define (stream s)
  (:stream at-home :inputs (?b - block) :domain (Placeable ?b home) :outputs (?p - pose)
    :certified (Contained ?b ?p home)))"""
    assert "'home'" in warned_at(UndeclaredNameError, text, 2, 63)
    assert [o.name for o in parse_streams(text, DOMAIN).objects] == ["home"]


def test_rules_are_streams_that_always_succeed() -> None:
    streams = parse_streams(
        """(define (stream s)
  (:rule :inputs (?b ?p ?r) :domain (Contained ?b ?p ?r) :certified (Placeable ?b ?r))
  (:rule :inputs (?q) :domain (Conf ?q) :certified (Conf ?q)))""",
        DOMAIN,
    )
    assert [(s.name, s.rule, s.is_test) for s in streams.streams] == [
        ("rule1", True, True),
        ("rule2", True, True),
    ]
    error_at(
        PddlSyntaxError,
        """(define (stream s)
  (:rule :inputs (?q) :domain (Conf ?q) :outputs (?p) :certified (Conf ?q)))""",
        2,
        41,
    )


def test_declarations_the_domain_cannot_use_are_ignored() -> None:
    text = """(define (stream s)
  (:function (Duration ?q1 ?q2 - conf) (and (Conf ?q1) (Conf ?q2))))"""
    assert "ignored" in warned_at(UndeclaredNameError, text, 2, 15)
    streams = parse_streams(text, DOMAIN)
    assert streams.functions == () and streams.ignored == ("duration",)
    text = """(define (stream s)
  (:predicate (Blocked ?q - conf) (Conf ?q)))"""
    assert "ignored" in warned_at(UndeclaredNameError, text, 2, 16)


def test_inputs_must_appear_in_the_domain() -> None:
    text = """(define (stream s)
  (:stream lonely :inputs (?b - block ?q - conf) :domain (Block ?b) :outputs (?p - pose) :certified (Pose ?b ?p)))"""
    with pytest.raises(UndeclaredNameError, match=r"input '\?q'"):
        parse_streams(text, DOMAIN, "stream.pddl")
    text = text.replace("(Block ?b)", "(Placeable ?b ?r)").replace(
        "?q - conf", "?r - region ?q - conf"
    )
    error = error_at(UndeclaredNameError, text, 2, 51)
    assert "'?q'" in error.message


def test_other_errors() -> None:
    error_at(
        DuplicateNameError,
        """(define (stream s)
  (:stream a :inputs (?q - conf) :domain (Conf ?q) :certified (Conf ?q))
  (:stream a :inputs (?q - conf) :domain (Conf ?q) :certified (Conf ?q)))""",
        3,
        3,
    )
    warned_at(
        ParseError,
        """(define (stream s)
  (:stream a :inputs (?q - conf) :domain (Conf ?q)))""",
        2,
        3,
    )
    error_at(
        PddlSyntaxError,
        """(define (stream s)
  (:stream a :input (?q - conf) :domain (Conf ?q) :certified (Conf ?q)))""",
        2,
        14,
    )
    error_at(
        ArityError,
        """(define (stream s)
  (:function (Distance ?q - conf) (Conf ?q)))""",
        2,
        3,
    )
    error_at(
        UndeclaredNameError,
        """(define (stream s)
  (:stream a :inputs (?q - conf) :domain (Conf ?q) :fluents (AtPse) :outputs (?t - traj) :certified (Motion ?q ?t ?q)))""",
        2,
        62,
    )
    error_at(
        PddlSyntaxError,
        """(define (stream s)
  (:stream a :inputs (?q - conf) :domain (or (Conf ?q) (Conf ?q)) :certified (Conf ?q)))""",
        2,
        42,
    )
