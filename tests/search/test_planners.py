from __future__ import annotations

import pytest

from tamp.errors import BackendUnavailableError
from tamp.grounding import ground
from tamp.language import Task, load_task, parse_problem
from tamp.language._semantics import validate_plan
from tamp.search import PlannerConfig, PlanStatus, driver_path, plan
from tests.helpers import EXAMPLE_TASKS, EXAMPLES, example

CONFIGS = [
    PlannerConfig(search="lazy-gbfs"),
    PlannerConfig(search="lazy-gbfs", preferred_operators=False),
    PlannerConfig(search="gbfs"),
    PlannerConfig(search="gbfs", heuristic="add"),
    PlannerConfig(search="gbfs", heuristic="goal-count"),
    PlannerConfig(search="wastar"),
    PlannerConfig(search="astar"),
    PlannerConfig(search="astar", heuristic="blind"),
]


def _small(name: str) -> Task:
    if name == "blocksworld":
        return load_task(
            EXAMPLES / "blocksworld" / "domain.pddl", EXAMPLES / "blocksworld" / "p04.pddl"
        )
    return example(name)


try:
    driver_path()
    HAVE_FD = True
except BackendUnavailableError:
    HAVE_FD = False

needs_fd = pytest.mark.skipif(
    not HAVE_FD, reason="Fast Downward (up-fast-downward) is not installed"
)


@pytest.mark.parametrize("config", CONFIGS, ids=lambda c: c.label)
@pytest.mark.parametrize("name", sorted(EXAMPLE_TASKS))
def test_every_plan_validates_on_the_parsed_task(name: str, config: PlannerConfig) -> None:
    task = _small(name)
    result = plan(task, config)
    assert result.status is PlanStatus.SOLVED, result.reason
    validation = validate_plan(task, result.plan)
    assert validation.valid, validation.message
    assert result.cost == pytest.approx(validation.cost)
    stats = result.statistics
    assert stats.grounded_actions > 0 and stats.grounded_facts > 0
    assert stats.evaluations >= 1 and {"ground", "search", "total"} <= set(stats.seconds)


@pytest.mark.parametrize("name", sorted(EXAMPLE_TASKS))
def test_optimal_searches_agree_on_the_optimal_cost(name: str) -> None:
    task = _small(name)
    blind = plan(task, PlannerConfig(search="astar", heuristic="blind"))
    hmax = plan(task, PlannerConfig(search="astar", heuristic="max"))
    greedy = plan(task, PlannerConfig())
    assert blind.solved and hmax.solved and greedy.solved
    assert blind.cost == hmax.cost
    assert greedy.cost is not None and blind.cost is not None and greedy.cost >= blind.cost
    assert hmax.statistics.expansions <= blind.statistics.expansions


def test_known_optimal_costs() -> None:
    assert plan(example("gripper"), PlannerConfig(search="astar")).cost == 11  # 4 balls: 3 * 4 - 1
    # p1: truck in c1 (load 1 + drive 2 + unload 1), plane (1 + fly 10 + 1), truck in c2
    # (1 + 5 + 1); p2 rides the plane back (1 + 10 + 1).
    assert plan(example("logistics-costs"), PlannerConfig(search="astar")).cost == 35


def test_action_costs_change_the_optimum_but_not_validity() -> None:
    task = example("logistics-costs")
    by_cost = plan(task, PlannerConfig(search="astar", cost_type="action"))
    by_length = plan(task, PlannerConfig(search="astar", cost_type="unit"))
    assert by_cost.solved and by_length.solved
    assert by_cost.cost is not None and by_length.cost is not None
    assert by_cost.cost <= by_length.cost  # both reported under the metric
    assert len(by_length.plan) <= len(by_cost.plan)


UNSOLVABLE = {
    # Relaxed-reachable but impossible: a two-block cycle.
    "blocksworld": "(define (problem cycle) (:domain blocksworld) (:objects a b)"
    " (:init (ontable a) (ontable b) (clear a) (clear b) (handempty)) (:goal (and (on a b) (on b a))))",
    # Relaxed-unreachable: nothing wires the lamp to the generator.
    "circuit": "(define (problem dark) (:domain circuit) (:objects gen lamp - node s - switch)"
    " (:init (source gen) (lamp lamp) (wire lamp gen s)) (:goal (lit lamp)))",
    # Negated derived predicate: repairing needs the lamp unpowered, but it is a source itself.
    # The relaxation ignores the negation, so only the search can tell.
    "circuit-sourced": "(define (problem sourced) (:domain circuit) (:objects lamp - node s - switch)"
    " (:init (source lamp) (lamp lamp) (broken lamp)) (:goal (lit lamp)))",
    # A universal goal that contradicts the briefcase's contents.
    "briefcase": "(define (problem stuck) (:domain briefcase) (:objects home - location book - portable)"
    " (:init (is-at home) (at book home) (in book)) (:goal (and (locked) (forall (?p - portable) (in ?p)))))",
}


@pytest.mark.parametrize("config", CONFIGS, ids=lambda c: c.label)
@pytest.mark.parametrize("case", sorted(UNSOLVABLE))
def test_unsolvable_problems_are_reported_unsolvable(case: str, config: PlannerConfig) -> None:
    domain = _small(case.split("-")[0]).domain
    task = Task(domain, parse_problem(UNSOLVABLE[case], domain))
    result = plan(task, config)
    assert result.status is PlanStatus.UNSOLVABLE
    assert result.plan == () and result.cost is None and result.reason


def test_sourced_circuit_is_unsolvable_only_because_of_the_negated_derived_predicate() -> None:
    domain = _small("circuit").domain
    task = Task(domain, parse_problem(UNSOLVABLE["circuit-sourced"], domain))
    assert not ground(task).relaxed_unsolvable
    fed = UNSOLVABLE["circuit-sourced"].replace(
        "(source lamp)", "(source gen) (wire gen lamp s) (closed s)"
    )
    fed = fed.replace("(:objects lamp - node", "(:objects gen lamp - node")
    assert plan(Task(domain, parse_problem(fed, domain))).solved


def test_timeout_is_reported_not_raised() -> None:
    task = load_task(
        EXAMPLES / "blocksworld" / "domain.pddl", EXAMPLES / "blocksworld" / "p10.pddl"
    )
    result = plan(task, PlannerConfig(search="astar", heuristic="blind", timeout=0.2))
    assert result.status is PlanStatus.TIMEOUT
    assert "time limit" in result.reason
    assert result.statistics.expansions > 0


def test_two_tasks_solved_interleaved_do_not_interfere() -> None:
    first, second = _small("briefcase"), _small("kitchen")
    a1, b1 = plan(first), plan(second)
    a2, b2 = plan(first), plan(second)
    assert a1.plan == a2.plan and b1.plan == b2.plan


def test_config_rejects_bad_options() -> None:
    with pytest.raises(ValueError, match=r"PlannerConfig\.search = 'bfs': one of"):
        PlannerConfig(search="bfs")
    with pytest.raises(ValueError, match="planner"):
        PlannerConfig(planner="lama")
    with pytest.raises(ValueError, match="timeout"):
        PlannerConfig(timeout=0)


@needs_fd
@pytest.mark.parametrize("name", sorted(EXAMPLE_TASKS))
def test_fast_downward_plans_validate(name: str) -> None:
    task = _small(name)
    result = plan(task, PlannerConfig(planner="fd", search="lama-first", timeout=60))
    assert result.status is PlanStatus.SOLVED, result.reason
    assert validate_plan(task, result.plan).valid
    assert result.statistics.expansions >= 0 and result.statistics.seconds["total"] > 0


@needs_fd
def test_fast_downward_optimal_cost_matches_ours() -> None:
    task = example("logistics-costs")
    ours = plan(task, PlannerConfig(search="astar", heuristic="blind"))
    theirs = plan(task, PlannerConfig(planner="fd", search="astar(blind())", timeout=60))
    assert theirs.solved and theirs.cost == ours.cost


@needs_fd
@pytest.mark.parametrize("case", ["blocksworld", "circuit"])
def test_fast_downward_reports_unsolvable(case: str) -> None:
    domain = _small(case).domain
    task = Task(domain, parse_problem(UNSOLVABLE[case], domain))
    result = plan(task, PlannerConfig(planner="fd", timeout=60))
    assert result.status is PlanStatus.UNSOLVABLE and result.reason
