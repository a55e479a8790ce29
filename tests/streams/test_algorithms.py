from __future__ import annotations

import itertools
import json
import math
import threading
import time
from collections.abc import Iterator
from dataclasses import replace
from types import SimpleNamespace
from typing import Any

import pytest

import tamp.streams._algorithms as algorithms
from tamp.language import parse_domain, parse_problem
from tamp.language._task import Task
from tamp.streams import (
    ALGORITHMS,
    Deferred,
    SolveConfig,
    SolveResult,
    SolveStatus,
    StreamBindingError,
    StreamProblem,
    from_fn,
    from_sampler,
    from_test,
    load_task_directory,
    solve,
)
from tests.helpers import ROOT

EXAMPLES = ROOT / "examples"


def check_line_world(problem: StreamProblem, result: SolveResult) -> None:
    """Replay a 1-D plan on positions: placements never overlap, goal blocks end in the goal."""
    positions = {b: problem.values[f"p{b}"] for b in "abc"}
    for action in result.plan:
        if action.name == "pick":
            positions.pop(action.args[0])
        else:
            block, pose = action.args[0], action.values[1]
            assert all(abs(pose - other) >= 1.0 for other in positions.values()), action
            positions[block] = pose
    assert all(10.5 <= positions[b] <= 13.0 for b in "ab")


def check_kitchen(problem: StreamProblem, result: SolveResult) -> None:
    poses = {name[2:]: pose for name, pose in problem.values.items() if name.startswith("p-")}
    cooked = set()
    for action in result.plan:
        if action.name == "pick":
            poses.pop(action.args[0])
        elif action.name == "place":
            block, (x, y) = action.args[0], action.values[1]
            assert all(abs(x - ox) >= 1.0 or abs(y - oy) >= 1.0 for ox, oy in poses.values()), (
                action
            )
            poses[block] = (x, y)
        elif action.name == "cook":
            x, y = poses[action.args[0]]
            assert 4.5 <= x <= 6.5 and -1.0 <= y <= 1.0, action
            cooked.add(action.args[0])
        elif action.name == "move":
            start, (a, b), end = action.values
            assert a == start and b == end
    assert cooked >= {"b0"}


def check_grid(problem: StreamProblem, result: SolveResult) -> None:
    at = problem.values["start"]
    for action in result.plan:
        if action.name == "drive":
            start, path, end = action.values
            assert start == at == path[0] and path[-1] == end
            assert all(
                abs(r1 - r2) + abs(c1 - c2) == 1 for (r1, c1), (r2, c2) in itertools.pairwise(path)
            )
            at = end


CHECKS = {"continuous_1d": check_line_world, "continuous_2d": check_kitchen, "discrete": check_grid}


@pytest.mark.parametrize("algorithm", ALGORITHMS)
@pytest.mark.parametrize("example", sorted(CHECKS))
def test_examples_solve_with_valid_values(example: str, algorithm: str) -> None:
    problem = load_task_directory(EXAMPLES / example)
    result = solve(problem, SolveConfig(algorithm=algorithm, timeout=30))
    assert result.status is SolveStatus.SOLVED, result.reason
    CHECKS[example](problem, result)
    assert result.cost is not None and result.cost > 0
    assert json.loads(json.dumps(result.to_json()))["status"] == "solved"
    assert {"total", "search"} <= set(result.trace.seconds)


# --- small problems built in the test --------------------------------------------------------

DOMAIN = """(define (domain spots) (:requirements :strips :typing :negative-preconditions)
  (:types item spot)
  (:predicates (Spot ?s - spot) (Good ?s - spot) (Reachable ?s - spot) (Blocked ?s - spot)
               (At ?i - item ?s - spot) (Done ?i - item))
  (:action put :parameters (?i - item ?s - spot)
    :precondition (and (Spot ?s) (Good ?s) (not (Blocked ?s)) (not (Done ?i)))
    :effect (and (At ?i ?s) (Done ?i))))"""

STREAMS = """(define (stream spots)
  (:stream sample-left :inputs (?i - item) :domain (Item ?i) :outputs (?s - spot) :certified (Spot ?s))
  (:stream sample-right :inputs (?i - item) :domain (Item ?i) :outputs (?s - spot) :certified (Spot ?s))
  (:stream test-good :inputs (?s - spot) :domain (Spot ?s) :certified (Good ?s))
  (:predicate (Blocked ?s - spot) (Spot ?s)))"""

PROBLEM = """(define (problem p) (:domain spots) (:objects box - item)
  (:init (Item box)) (:goal (At box {spot})))"""


def spots_problem(
    bindings: dict[str, Any], goal: str = "(exists (?s - spot) (At box ?s))"
) -> StreamProblem:
    domain = parse_domain(DOMAIN.replace("(Done ?i - item))", "(Done ?i - item) (Item ?i - item))"))
    problem = parse_problem(
        f"(define (problem p) (:domain spots) (:objects box - item) (:init (Item box)) (:goal {goal}))",
        domain,
    )
    defaults: dict[str, Any] = {
        "sample-left": from_sampler(lambda item, rng: (float(rng.uniform(-1, 0)),)),
        "sample-right": from_sampler(lambda item, rng: (float(rng.uniform(0, 1)),)),
        "test-good": from_test(lambda s: s > 0.5),
        "blocked": from_test(lambda s: False),
    }
    return StreamProblem.create(Task(domain, problem), STREAMS, {**defaults, **bindings})


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_algorithms_agree_on_small_problems(algorithm: str) -> None:
    feasible = solve(spots_problem({}), SolveConfig(algorithm=algorithm, timeout=10))
    assert feasible.solved and feasible.plan[0].values[1] > 0.5
    # Nothing can ever be good: the test never certifies, so the run ends within its limit.
    never = spots_problem({"test-good": from_test(lambda s: False)})
    result = solve(never, SolveConfig(algorithm=algorithm, timeout=2))
    assert result.status in (SolveStatus.INFEASIBLE, SolveStatus.TIMEOUT)
    assert result.trace.seconds["total"] < 5
    done = spots_problem({}, goal="(Done box)")
    assert solve(done, SolveConfig(algorithm=algorithm, timeout=10)).solved, algorithm
    # A goal no action can reach: the optimistic algorithms see it at once; incremental cannot
    # tell more samples would not help, and stops at its limit.
    impossible = spots_problem({}, goal="(and (Done box) (not (Done box)))")
    result = solve(impossible, SolveConfig(algorithm=algorithm, timeout=2))
    expected = SolveStatus.TIMEOUT if algorithm == "incremental" else SolveStatus.INFEASIBLE
    assert result.status is expected and result.trace.seconds["total"] < 4


def test_adaptive_binds_a_progressing_skeleton_before_searching_again() -> None:
    """Coffee Preparation's first plan searched five more times while its first skeleton was
    still binding, and got that skeleton back four times."""

    def slow(item: str) -> tuple[float]:  # succeeds, at a motion planner's pace
        time.sleep(0.05)
        return (0.9,)

    problem = spots_problem(
        {
            "sample-left": from_sampler(slow),
            "sample-right": from_sampler(slow),
            "test-good": from_test(lambda s: True),
        }
    )
    result = solve(problem, SolveConfig(timeout=10))
    assert result.solved
    assert sum(it.optimistic_plan is not None for it in result.trace.iterations) == 1
    assert len(result.trace.skeletons) == 1


def test_streams_that_never_certify_end_within_the_limit() -> None:
    def nothing(item: str) -> Iterator[None]:
        while True:
            yield None

    problem = spots_problem(
        {"sample-left": from_sampler(lambda item: None), "sample-right": nothing}
    )
    for algorithm in ALGORITHMS:
        result = solve(problem, SolveConfig(algorithm=algorithm, timeout=1.5))
        assert result.status in (SolveStatus.INFEASIBLE, SolveStatus.TIMEOUT), algorithm
        assert result.trace.seconds["total"] < 4


def test_a_solve_without_a_plan_stops_after_its_searches_whatever_the_clock(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """A counted solve that finds no plan ends after `max_searches` optimistic searches: the
    same calls on a quiet machine and on one whose every clock reading is a second later."""

    def nothing(item: str) -> Iterator[None]:
        while True:
            yield None

    problem = spots_problem(
        {"sample-left": from_sampler(lambda item: None), "sample-right": nothing}
    )

    def calls(config: SolveConfig) -> list[tuple[str, tuple[str, ...]]]:
        result = solve(problem, config)
        assert result.status is SolveStatus.SEARCH_LIMIT, (config.algorithm, result.reason)
        assert "search limit of 3" in result.reason
        assert len(result.trace.iterations) == 3
        return [(c.stream, c.inputs) for c in result.trace.calls]

    for algorithm in ALGORITHMS:
        config = SolveConfig(algorithm=algorithm, timeout=600, max_searches=3, round_attempts=2)
        quiet = calls(config)
        with monkeypatch.context() as patch:
            patch.setattr(algorithms, "time", _late_clock())
            assert calls(config) == quiet, algorithm


def _late_clock() -> SimpleNamespace:
    """A `time` module whose every reading of the clock is a second after the last."""
    clock = itertools.count(start=time.perf_counter())
    return SimpleNamespace(perf_counter=lambda: next(clock))


def test_a_stream_that_raises_is_reported_and_the_planner_goes_on() -> None:
    def broken(item: str) -> tuple[float]:
        raise RuntimeError("the camera is unplugged")

    problem = spots_problem({"sample-left": from_sampler(broken)})
    for algorithm in ALGORITHMS:
        result = solve(problem, SolveConfig(algorithm=algorithm, timeout=10))
        assert result.solved, algorithm
        errors = [c for c in result.trace.calls if c.error]
        assert errors and errors[0].stream == "sample-left" and errors[0].inputs == ("box",)
        assert "RuntimeError: the camera is unplugged" in errors[0].error


def test_wrong_outputs_are_an_error_at_the_binding() -> None:
    problem = spots_problem({"sample-right": from_sampler(lambda item: 0.7)})
    with pytest.raises(StreamBindingError, match=r"stream 'sample-right'.* gave 0\.7"):
        solve(problem, SolveConfig(timeout=3))


def test_external_predicates_are_checked_on_real_values() -> None:
    problem = spots_problem({"blocked": from_test(lambda s: s < 0.9)})
    for algorithm in ALGORITHMS:
        result = solve(problem, SolveConfig(algorithm=algorithm, timeout=10))
        assert result.solved and result.plan[0].values[1] >= 0.9, algorithm


def test_bindings_get_the_seeded_rng_and_results_reproduce() -> None:
    for algorithm in ("focused", "incremental"):
        first = solve(spots_problem({}), SolveConfig(algorithm=algorithm, seed=3))
        again = solve(spots_problem({}), SolveConfig(algorithm=algorithm, seed=3))
        other = solve(spots_problem({}), SolveConfig(algorithm=algorithm, seed=4))
        assert first.plan == again.plan
        assert first.plan[0].values != other.plan[0].values


def test_two_problems_in_two_threads_do_not_see_each_other() -> None:
    kitchen = load_task_directory(EXAMPLES / "continuous_2d")
    grid = load_task_directory(EXAMPLES / "discrete")
    alone = [solve(p, SolveConfig(algorithm="focused")) for p in (kitchen, grid)]
    together: list[SolveResult | None] = [None, None]

    def run(index: int, problem: StreamProblem) -> None:
        together[index] = solve(problem, SolveConfig(algorithm="focused"))

    threads = [threading.Thread(target=run, args=(i, p)) for i, p in enumerate((kitchen, grid))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert [r.plan for r in alone] == [r.plan for r in together if r is not None]


def test_fluent_streams_see_the_state_they_are_used_in() -> None:
    domain = parse_domain("""(define (domain lamp) (:requirements :strips :typing :negative-preconditions)
      (:types switch)
      (:predicates (Switch ?s - switch) (On ?s - switch) (Safe ?s - switch) (Done))
      (:action flip :parameters (?s - switch) :precondition (and (Switch ?s) (not (On ?s))) :effect (On ?s))
      (:action finish :parameters (?s - switch) :precondition (and (On ?s) (Safe ?s)) :effect (Done)))""")
    problem = parse_problem(
        """(define (problem p) (:domain lamp) (:objects a b - switch)
      (:init (Switch a) (Switch b) (On a)) (:goal (and (Done) (On b))))""",
        domain,
    )
    streams = """(define (stream lamp)
      (:stream check :inputs (?s - switch) :domain (Switch ?s) :fluents (On) :certified (Safe ?s)))"""
    seen: list[list[tuple[str, ...]]] = []

    def check(switch: str, fluents: list[tuple[str, ...]]) -> bool:
        seen.append(sorted(fluents))
        return ("on", "b") in fluents  # safe only once b is on

    stream_problem = StreamProblem.create(
        Task(domain, problem), streams, {"check": from_test(check)}
    )
    for algorithm in ("adaptive", "focused"):
        seen.clear()
        result = solve(stream_problem, SolveConfig(algorithm=algorithm, timeout=10))
        assert result.solved, (algorithm, result.reason)
        assert [a.name for a in result.plan] == ["flip", "finish"]
        assert [("on", "a"), ("on", "b")] in seen


def test_a_fluent_stream_that_keeps_failing_makes_way_for_a_longer_plan() -> None:
    # The gate is never passable in a state where a lamp is lit (every state here): the short
    # plan fails each time it is bound, and the optimistic planner must learn that, as it does
    # for streams without fluents, rather than propose it again and again.
    domain = parse_domain("""(define (domain gate) (:requirements :strips :typing)
      (:types gate lamp route)
      (:predicates (Gate ?g - gate) (Lit ?l - lamp) (Passable ?g - gate) (Route ?r - route)
                   (Walked) (Done))
      (:action pass :parameters (?g - gate) :precondition (and (Gate ?g) (Passable ?g)) :effect (Done))
      (:action walk :parameters () :precondition (and) :effect (Walked))
      (:action light :parameters (?l - lamp) :precondition (and) :effect (Lit ?l))
      (:action arrive :parameters (?r - route) :precondition (and (Walked) (Route ?r)) :effect (Done)))""")
    problem = parse_problem(
        """(define (problem p) (:domain gate) (:objects g - gate l - lamp)
      (:init (Gate g) (Lit l)) (:goal (Done)))""",
        domain,
    )
    streams = """(define (stream gate)
      (:stream passable :inputs (?g - gate) :domain (Gate ?g) :fluents (Lit)
       :certified (Passable ?g))
      (:stream route :inputs (?l - lamp) :domain (Lit ?l) :outputs (?r - route)
       :certified (Route ?r)))"""
    bindings = {
        "passable": from_test(lambda gate, fluents: False),
        "route": from_sampler(lambda lamp: ("r1",)),
    }
    stream_problem = StreamProblem.create(Task(domain, problem), streams, bindings)
    for algorithm in ("adaptive", "focused"):
        result = solve(stream_problem, SolveConfig(algorithm=algorithm, timeout=5))
        assert result.solved, (algorithm, result.reason)
        assert [a.name for a in result.plan] == ["walk", "arrive"]
        assert len(result.trace.iterations) < 10  # not one short plan after another


@pytest.mark.integration
def test_anytime_improvement_keeps_the_best_plan() -> None:
    problem = load_task_directory(EXAMPLES / "continuous_2d")
    first = solve(problem, SolveConfig(timeout=20))
    assert first.solved and [c for _, c in first.trace.solutions] == [first.cost]
    # Anytime: it keeps improving until the time runs out (6 s: room for a loaded machine).
    anytime = solve(problem, SolveConfig(algorithm="focused", timeout=6, success_cost=0))
    costs = [c for _, c in anytime.trace.solutions]
    assert anytime.solved and costs and anytime.cost == costs[-1]
    assert all(later < earlier for earlier, later in itertools.pairwise(costs))
    assert "best plan found" in anytime.reason


def test_counted_rounds_do_not_depend_on_the_clock(monkeypatch: pytest.MonkeyPatch) -> None:
    """A loaded machine, as the planner sees it: every reading of the clock is a second later.
    Timed rounds would then make one attempt each; counted ones make the same calls."""
    problem = load_task_directory(EXAMPLES / "continuous_2d")
    config = SolveConfig(timeout=30, seed=1, round_attempts=2)

    def calls() -> list[tuple[str, tuple[str, ...], tuple[tuple[str, ...], ...]]]:
        result = solve(problem, config)
        assert result.solved
        return [(c.stream, c.inputs, c.outputs) for c in result.trace.calls]

    quiet = calls()
    assert len(quiet) > 2  # more than one round
    monkeypatch.setattr(algorithms, "time", _late_clock())
    assert calls() == quiet


def test_config_rejects_bad_options() -> None:
    with pytest.raises(ValueError, match=r"SolveConfig\.algorithm = 'binding': one of"):
        SolveConfig(algorithm="binding")
    with pytest.raises(ValueError):
        SolveConfig(timeout=0)
    with pytest.raises(ValueError, match="round_attempts"):
        SolveConfig(round_attempts=0)
    with pytest.raises(ValueError, match="max_searches"):
        SolveConfig(max_searches=0)
    assert math.isinf(SolveConfig().success_cost)


def test_function_values_from_bindings_set_the_cost() -> None:
    problem = load_task_directory(EXAMPLES / "discrete")
    result = solve(problem, SolveConfig(algorithm="focused"))
    drives = [a for a in result.plan if a.name == "drive"]
    expected = sum(len(a.values[1]) - 1 for a in drives) + sum(
        1 for a in result.plan if a.name != "drive"
    )
    assert result.cost == pytest.approx(expected)


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_a_goal_that_holds_gives_an_empty_plan(algorithm: str) -> None:
    problem = spots_problem({}, goal="(Item box)")
    result = solve(problem, SolveConfig(algorithm=algorithm, timeout=5))
    assert result.solved and result.plan == () and result.cost == 0


def test_a_deadline_inside_a_later_search_keeps_the_plan_found(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from tamp.errors import DeadlineExceeded
    from tamp.streams import _algorithms

    instantiate = _algorithms.instantiate

    def interrupted(context: Any, *args: Any) -> Any:
        if context.best is not None:  # the deadline strikes while a plan is being improved on
            raise DeadlineExceeded("the time limit was reached")
        return instantiate(context, *args)

    monkeypatch.setattr(_algorithms, "instantiate", interrupted)
    problem = load_task_directory(EXAMPLES / "continuous_2d")
    for algorithm in ("adaptive", "focused"):
        result = solve(problem, SolveConfig(algorithm=algorithm, timeout=20, success_cost=0))
        assert result.solved and result.plan, (algorithm, result.reason)
        assert result.cost == result.trace.solutions[-1][1]
        assert "best plan found" in result.reason


RELAY_DOMAIN = """(define (domain relay) (:requirements :strips :typing)
  (:types conf traj)
  (:predicates (Conf ?q - conf) (Home ?q - conf) (Far ?q - conf) (Smooth ?t - traj) (Traj ?t - traj)
               (Motion ?q1 - conf ?t - traj ?q2 - conf) (At ?q - conf) (Tossed) (Rested))
  (:action move :parameters (?q1 - conf ?t - traj ?q2 - conf)
    :precondition (and (Motion ?q1 ?t ?q2) (At ?q1) {smooth})
    :effect (and (At ?q2) (not (At ?q1))))
  (:action toss :parameters (?q - conf) :precondition (and (At ?q) (Far ?q)) :effect (Tossed))
  (:action rest :parameters (?q - conf)
    :precondition (and (Tossed) (At ?q) (Home ?q)) :effect (Rested)))"""

RELAY_STREAMS = """(define (stream relay)
  (:stream sample-far :inputs (?q - conf) :domain (Home ?q) :outputs (?f - conf)
    :certified (and (Conf ?f) (Far ?f)))
  (:stream plan-motion :inputs (?q1 ?q2 - conf) :domain (and (Conf ?q1) (Conf ?q2))
    :outputs (?t - traj) :certified (and (Traj ?t) (Motion ?q1 ?t ?q2)))
  (:stream test-smooth :inputs (?t - traj) :domain (Traj ?t) :certified (Smooth ?t)))"""


def relay_problem(smooth: bool, planned: list[tuple[Any, Any]]) -> StreamProblem:
    """Go out, toss (after which the caller replans), come home and rest."""
    domain = parse_domain(RELAY_DOMAIN.format(smooth="(Smooth ?t)" if smooth else ""))
    problem = parse_problem(
        "(define (problem p) (:domain relay) (:objects q0 - conf)"
        " (:init (Conf q0) (Home q0) (At q0)) (:goal (Rested)))",
        domain,
    )

    def motion(q1: Any, q2: Any) -> tuple[tuple[Any, Any]]:
        planned.append((q1, q2))
        return ((q1, q2),)

    bindings = {
        "sample-far": from_sampler(lambda q: (5.0,)),
        "plan-motion": from_fn(motion),
        "test-smooth": from_test(lambda t: True),
    }
    return StreamProblem.create(Task(domain, problem), RELAY_STREAMS, bindings)


@pytest.mark.parametrize("algorithm", ["adaptive", "focused"])
def test_a_deferred_stream_is_not_called_after_the_first_replan_step(algorithm: str) -> None:
    deferring = SolveConfig(
        algorithm=algorithm,
        timeout=10,
        deferred_streams=frozenset({"plan-motion"}),
        replan_after=frozenset({"toss"}),
    )
    planned: list[tuple[Any, Any]] = []
    result = solve(relay_problem(False, planned), deferring)
    assert [a.name for a in result.plan] == ["move", "toss", "move", "rest"]
    out, home = result.plan[0], result.plan[2]
    assert planned == [("q0", 5.0)] and out.values[1] == ("q0", 5.0)
    assert isinstance(home.values[1], Deferred) and home.values[1].stream == "plan-motion"
    skeleton = result.trace.skeletons[-1]  # its one deferred entry, the motion home
    assert len(skeleton.deferred) == 1 and skeleton.deferred[0] in skeleton.stream_plan
    assert skeleton.deferred[0].startswith("plan-motion(#") and " q0)" in skeleton.deferred[0]
    # The same plan in full without the option; and a result another stream reads (a test
    # of the trajectory) is computed even where only later steps need it.
    for smooth, config in (
        (False, replace(deferring, deferred_streams=frozenset())),
        (True, deferring),
    ):
        planned.clear()
        result = solve(relay_problem(smooth, planned), config)
        assert result.solved and planned == [("q0", 5.0), (5.0, "q0")]
        assert not any(isinstance(v, Deferred) for a in result.plan for v in a.values)


def test_a_stream_read_only_by_deferred_streams_is_deferred_with_them() -> None:
    tested: list[Any] = []
    planned: list[tuple[Any, Any]] = []
    problem = relay_problem(True, planned)

    def smooth(t: Any) -> bool:
        tested.append(t)
        return True

    problem.bindings["test-smooth"] = from_test(smooth)
    config = SolveConfig(
        timeout=10,
        deferred_streams=frozenset({"plan-motion", "test-smooth"}),
        replan_after=frozenset({"toss"}),
    )
    result = solve(problem, config)
    assert [a.name for a in result.plan] == ["move", "toss", "move", "rest"]
    # The way out is planned and tested; the way home, and its test, are left to the replan.
    assert planned == [("q0", 5.0)] and tested == [("q0", 5.0)]
    assert isinstance(result.plan[2].values[1], Deferred)
    assert len(result.trace.skeletons[-1].deferred) == 2


def test_deferral_names_must_be_the_problems() -> None:
    problem = relay_problem(False, [])
    with pytest.raises(ValueError, match="deferred_streams names plan-motions"):
        solve(problem, SolveConfig(deferred_streams=frozenset({"plan-motions"})))
    with pytest.raises(ValueError, match="replan_after names throw"):
        solve(problem, SolveConfig(replan_after=frozenset({"throw"})))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_focused_calls_again_an_instance_that_gave_nothing_before_it_replans(seed: int) -> None:
    """PDDLStream's unreliable inverse kinematics, found once in a hundred calls: calling it
    again within the skeleton solves at once; replanning after every empty call does not in
    thirty searches. Counted (`round_attempts`), so the same on any machine."""
    task = load_task_directory(
        EXAMPLES / "pddlstream" / "continuous_tamp", problem="unreliable", arguments={"blocks": 1}
    )
    config = SolveConfig(algorithm="focused", timeout=20, seed=seed, max_searches=30)
    again = solve(task, replace(config, round_attempts=1000))
    assert again.solved and len(again.trace.iterations) <= 10
    replanned = solve(task, replace(config, round_attempts=1))
    assert replanned.status is SolveStatus.SEARCH_LIMIT
