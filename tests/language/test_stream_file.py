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


def error_at(kind: type[ParseError], text: str, line: int, column: int) -> ParseError:
    with pytest.raises(kind) as caught:
        parse_streams(text, DOMAIN, "stream.pddl")
    location = caught.value.location
    assert location is not None and (location.file, location.line, location.column) == (
        "stream.pddl",
        line,
        column,
    ), caught.value
    return caught.value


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


def test_certified_facts_over_undeclared_predicates() -> None:
    text = """(define (stream s)
  (:stream sample :inputs (?b - block ?r - region) :domain (Placeable ?b ?r)
    :outputs (?p - pose) :certified (and (Pose ?b ?p) (Insde ?b ?p ?r))))"""
    error = error_at(UndeclaredNameError, text, 3, 56)
    assert "'insde'" in error.message


def test_streams_cannot_certify_what_actions_change() -> None:
    text = """(define (stream s)
  (:stream bad :inputs (?b - block ?p - pose) :domain (Pose ?b ?p) :certified (AtPose ?b ?p)))"""
    error = error_at(PddlSyntaxError, text, 2, 79)
    assert "actions change it" in error.message


def test_inputs_must_appear_in_the_domain() -> None:
    text = """(define (stream s)
  (:stream lonely :inputs (?b - block ?q - conf) :domain (Block ?b) :outputs (?p - pose) :certified (Pose ?b ?p)))"""
    with pytest.raises(UndeclaredNameError, match="predicate 'block'"):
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
    error_at(
        PddlSyntaxError,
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
        UndeclaredNameError,
        """(define (stream s)
  (:function (Cost ?q1 ?q2 - conf) (and (Conf ?q1) (Conf ?q2))))""",
        2,
        15,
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
