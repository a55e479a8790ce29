"""Mangled domain and problem files: the reader raises a located `ParseError` or succeeds, and
whatever it accepts grounds and plans without crashing. Seeded, so failures reproduce."""

from __future__ import annotations

import random
import re

import pytest

from tamp.errors import GroundingError, ParseError
from tamp.language import Task, parse_domain, parse_problem
from tamp.search import PlannerConfig, plan
from tests.helpers import EXAMPLE_TASKS, EXAMPLES

TRIALS = 1000

_TOKENS = re.compile(r"\(|\)|[^\s()]+")
_VOCABULARY = [
    "(",
    ")",
    "and",
    "or",
    "not",
    "forall",
    "exists",
    "when",
    "imply",
    "=",
    "-",
    "?x",
    "?y",
    "either",
    ":action",
    ":parameters",
    ":effect",
    ":precondition",
    ":derived",
    ":types",
    ":objects",
    "object",
    "increase",
    "(total-cost)",
    "3",
    "-1",
    "1e400",
    "nan",
    ";",
    "\u00e9",
    "\x00",
    "()",
    "((",
    "))",
]


def mutate(text: str, rng: random.Random) -> str:
    tokens = _TOKENS.findall(text)
    kind = rng.randrange(7)
    if kind == 0:  # truncated
        return text[: rng.randrange(len(text))]
    if kind == 1:  # tokens shuffled locally
        i = rng.randrange(len(tokens))
        window = tokens[i : i + rng.randint(2, 8)]
        rng.shuffle(window)
        tokens[i : i + len(window)] = window
    elif kind == 2:  # a token replaced
        tokens[rng.randrange(len(tokens))] = rng.choice(_VOCABULARY + tokens)
    elif kind == 3:  # a token deleted
        del tokens[rng.randrange(len(tokens))]
    elif kind == 4:  # a token duplicated
        i = rng.randrange(len(tokens))
        tokens.insert(i, tokens[i])
    elif kind == 5:  # lines shuffled
        lines = text.splitlines()
        rng.shuffle(lines)
        return "\n".join(lines)
    else:  # a name's case or spelling changed
        i = rng.randrange(len(tokens))
        tokens[i] = tokens[i].upper() if rng.random() < 0.5 else tokens[i][:-1]
    return " ".join(tokens)


@pytest.mark.timeout(240)
@pytest.mark.parametrize("name", sorted(EXAMPLE_TASKS))
def test_mangled_files_fail_with_a_location_or_plan(name: str) -> None:
    folder, problem_file = EXAMPLE_TASKS[name]
    domain_text = (EXAMPLES / folder / "domain.pddl").read_text()
    problem_text = (EXAMPLES / folder / problem_file).read_text()
    original = parse_domain(domain_text, "domain.pddl")
    rng = random.Random(name)
    accepted = 0
    for trial in range(TRIALS):
        mangle_domain = trial % 2 == 0
        try:
            if mangle_domain:
                domain = parse_domain(mutate(domain_text, rng), "domain.pddl")
                task_problem = parse_problem(problem_text, domain, "problem.pddl")
            else:
                domain = original
                task_problem = parse_problem(mutate(problem_text, rng), domain, "problem.pddl")
        except ParseError as error:
            assert error.location is not None, f"trial {trial}: {error!r} has no location"
            assert error.location.line >= 1 and error.location.column >= 1
            continue
        accepted += 1
        if accepted % 5 == 0:  # planning every accepted variant would dominate the run time
            try:
                result = plan(Task(domain, task_problem), PlannerConfig(timeout=0.5))
            except GroundingError as error:
                assert error.location is not None
                continue
            assert result.status.value in ("solved", "unsolvable", "timeout")


def test_deep_nesting_is_an_error_not_a_crash() -> None:
    text = (
        "(define (domain d) (:predicates (p)) (:action a :precondition "
        + "(and " * 5000
        + "(p)"
        + ")" * 5000
        + "))"
    )
    with pytest.raises(ParseError) as caught:
        parse_domain(text)
    assert caught.value.location is not None


@pytest.mark.slow
@pytest.mark.timeout(3600)
@pytest.mark.parametrize("name", sorted(EXAMPLE_TASKS))
def test_many_more_mangled_files(name: str) -> None:
    global TRIALS
    saved, TRIALS = TRIALS, 20000
    try:
        test_mangled_files_fail_with_a_location_or_plan(name)
    finally:
        TRIALS = saved
