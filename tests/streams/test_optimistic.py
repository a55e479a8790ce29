from __future__ import annotations

from tamp.deadline import Deadline
from tamp.language import parse_domain, parse_problem
from tamp.language._task import Task
from tamp.streams import StreamProblem, from_sampler, from_test
from tamp.streams._context import SolveContext
from tamp.streams._optimistic import instantiate, make_joins

DOMAIN = """(define (domain chain) (:requirements :strips :typing) (:types thing)
  (:predicates (Source ?x - thing) (Mid ?m - thing) (Good ?x - thing))
  (:action use :parameters (?x - thing) :precondition (Good ?x) :effect (Source ?x)))"""

# `slow` comes before `fast` in the file and reaches Good through Mid, one level deeper.
STREAMS = """(define (stream chain)
  (:stream first :inputs (?x - thing) :domain (Source ?x) :outputs (?m - thing)
   :certified (Mid ?m))
  (:stream slow :inputs (?x - thing ?m - thing) :domain (and (Source ?x) (Mid ?m))
   :certified (Good ?x))
  (:stream fast :inputs (?x - thing) :domain (Source ?x) :certified (Good ?x)))"""


def _context() -> SolveContext:
    domain = parse_domain(DOMAIN)
    problem = parse_problem(
        "(define (problem p) (:domain chain) (:objects a - thing) (:init (Source a)) "
        "(:goal (Good a)))",
        domain,
    )
    bindings = {
        "first": from_sampler(lambda x: ("m",)),
        "slow": from_test(lambda x, m: True),
        "fast": from_test(lambda x: True),
    }
    stream_problem = StreamProblem.create(Task(domain, problem), STREAMS, bindings)
    return SolveContext(stream_problem, 0, Deadline.after(10.0))


def test_an_optimistic_fact_gets_its_least_complexity() -> None:
    context = _context()
    optimistic = instantiate(context, 2, make_joins(context))
    good = next(atom for atom in optimistic.facts if atom[0].lower() == "good")
    certifier = optimistic.facts[good]
    # Met first through `slow` (level 2) in file order, it is certified by `fast` (level 1).
    assert certifier.complexity == 1 and certifier.instance.stream.name == "fast"
    assert not optimistic.cut


def test_results_above_the_limit_are_left_out() -> None:
    context = _context()
    optimistic = instantiate(context, 1, make_joins(context))
    levels = {atom[0].lower(): r.complexity for atom, r in optimistic.facts.items()}
    assert levels == {"mid": 1, "good": 1}
    assert optimistic.cut  # slow's result would have level 2
