"""A plan action's effects, grounded with its arguments, and the effects execution cannot read."""

from __future__ import annotations

import pytest

from tamp.errors import SourceLocation, UnsupportedFeatureError
from tamp.execution import GroundEffect, ground_effects
from tamp.language import parse_domain
from tamp.streams import PlanAction

DOMAIN = """(define (domain d)
  (:predicates (holding ?o) (on ?o ?r) (free))
  (:action place :parameters (?o ?r)
    :effect (and (on ?o ?r) (free) (not (holding ?o))))
  (:action sweep :parameters (?r)
    :effect (forall (?o) (not (on ?o ?r)))))
"""


def test_effects_are_grounded_with_the_actions_names_and_values() -> None:
    domain = parse_domain(DOMAIN, "d.pddl")
    effects = ground_effects(domain, PlanAction("place", ("cup", "shelf"), ("CUP", (0.1, 0.2))))
    assert effects == (
        GroundEffect(True, "on", ("cup", "shelf"), ("CUP", (0.1, 0.2))),
        GroundEffect(True, "free", (), ()),
        GroundEffect(False, "holding", ("cup",), ("CUP",)),
    )
    assert effects[0].fact == "(on cup shelf)"


def test_a_quantified_effect_is_refused_where_the_domain_wrote_it() -> None:
    domain = parse_domain(DOMAIN, "d.pddl")
    with pytest.raises(UnsupportedFeatureError, match="action 'sweep' has a forall effect") as e:
        ground_effects(domain, PlanAction("sweep", ("shelf",), ("shelf",)))
    assert e.value.location == SourceLocation("d.pddl", 6, 13)
