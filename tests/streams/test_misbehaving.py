"""Bindings that misbehave are the user's bug, and the solve says so exactly (issue 44); and a
route through a test that keeps failing gives way to another."""

from __future__ import annotations

import ctypes
import math
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

import pytest

from tamp.language import parse_domain, parse_problem
from tamp.language._task import Task
from tamp.streams import (
    SolveConfig,
    SolveStatus,
    StreamBindingError,
    StreamProblem,
    from_fn,
    from_sampler,
    from_test,
    solve,
)
from tests.helpers import ROOT

DOMAIN = """(define (domain routes) (:requirements :strips :typing :existential-preconditions
                                         :action-costs)
  (:types item pose hint)
  (:predicates (Item ?i - item) (Pose ?i - item ?p - pose) (Good ?i - item ?p - pose)
               (Hint ?i - item ?h - hint) (At ?i - item ?p - pose) (Done ?i - item))
  (:functions (Cost ?i - item ?p - pose))
  (:action move :parameters (?i - item ?p1 ?p2 - pose)
    :precondition (and (At ?i ?p1) (Pose ?i ?p2))
    :effect (and (At ?i ?p2) (not (At ?i ?p1)) (increase (total-cost) (Cost ?i ?p2))))
  (:action finish :parameters (?i - item ?p - pose)
    :precondition (and (At ?i ?p) (Good ?i ?p))
    :effect (and (Done ?i) (increase (total-cost) 1))))"""

# Two routes to a good pose: any sampled pose, if the test says it is good (one hop shorter),
# or a pose sampled good from a hint (one stream deeper).
STREAMS = """(define (stream routes)
  (:stream sample-pose :inputs (?i - item) :domain (Item ?i) :outputs (?p - pose)
    :certified (Pose ?i ?p))
  (:stream test-good :inputs (?i - item ?p - pose) :domain (Pose ?i ?p) :certified (Good ?i ?p))
  (:stream sample-hint :inputs (?i - item) :domain (Item ?i) :outputs (?h - hint)
    :certified (Hint ?i ?h))
  (:stream sample-good :inputs (?i - item ?h - hint) :domain (Hint ?i ?h) :outputs (?p - pose)
    :certified (and (Pose ?i ?p) (Good ?i ?p)))
  (:function (Cost ?i - item ?p - pose) (Pose ?i ?p)))"""


def problem(bindings: dict[str, Any], functions: dict[str, Any] | None = None) -> StreamProblem:
    domain = parse_domain(DOMAIN)
    task = Task(
        domain,
        parse_problem(
            """(define (problem p) (:domain routes) (:objects box - item p0 - pose)
              (:init (Item box) (Pose box p0) (At box p0)) (:goal (Done box))
              (:metric minimize (total-cost)))""",
            domain,
        ),
    )
    defaults: dict[str, Any] = {
        "sample-pose": from_sampler(lambda item, rng: (float(rng.uniform(0, 1)),)),
        "test-good": from_test(lambda item, pose: pose > 0.5),
        "sample-hint": from_fn(lambda item: ("north",)),
        "sample-good": from_sampler(lambda item, hint, rng: (float(rng.uniform(0.5, 1)),)),
    }
    return StreamProblem.create(
        task,
        STREAMS,
        {**defaults, **bindings},
        {"cost": lambda item, pose: 1.0, **(functions or {})},
        {"p0": 0.0},
    )


# -- routes --


def test_a_route_whose_test_keeps_failing_gives_way_to_another() -> None:
    never = problem({"test-good": from_test(lambda item, pose: False)})
    for seed in range(3):
        result = solve(never, SolveConfig(timeout=20, seed=seed, report_binding_errors=False))
        assert result.solved, result.reason
        tests = [c for c in result.trace.calls if c.stream == "test-good"]
        assert tests and not any(c.outputs for c in tests)  # the first route was tried
        first, last = result.trace.skeletons[0], result.trace.skeletons[-1]
        assert any("test-good" in entry for entry in first.stream_plan)
        assert any("sample-good" in entry for entry in last.stream_plan)
        assert result.trace.seconds["total"] < 5


# -- the time limit is hard --


def _slow(seconds: float) -> Any:
    def binding(item: str) -> tuple[float]:
        time.sleep(seconds)
        return (0.9,)

    return from_fn(binding)


def _busy(item: str) -> tuple[float]:
    while True:
        pass


@pytest.mark.parametrize("binding", [_slow(60), from_fn(_busy)], ids=["sleeps", "busy loop"])
def test_a_binding_that_never_returns_ends_the_solve_within_a_second_of_the_limit(
    binding: Any,
) -> None:
    start = time.perf_counter()
    result = solve(
        problem({"sample-pose": binding, "sample-hint": binding}), SolveConfig(timeout=1)
    )
    elapsed = time.perf_counter() - start
    assert result.status is SolveStatus.TIMEOUT
    assert elapsed < 2.0, elapsed
    assert "while the binding of 'sample-" in result.reason and "(box)" in result.reason


def test_the_limit_holds_in_another_thread_too() -> None:
    results: list[Any] = []
    slow = problem({"sample-pose": from_fn(_busy), "sample-hint": from_fn(_busy)})
    thread = threading.Thread(target=lambda: results.append(solve(slow, SolveConfig(timeout=1))))
    start = time.perf_counter()
    thread.start()
    thread.join(10)
    assert not thread.is_alive() and time.perf_counter() - start < 2.0
    assert results[0].status is SolveStatus.TIMEOUT and "sample-" in results[0].reason


def _native_sleep(item: str) -> tuple[float]:
    ctypes.PyDLL(None).sleep(60)  # C code that keeps the interpreter: no signal gets through
    return (0.9,)


def test_bindings_in_native_code_are_stopped_when_isolated() -> None:
    native = problem({"sample-pose": from_fn(_native_sleep), "sample-hint": from_fn(_native_sleep)})
    start = time.perf_counter()
    result = solve(native, SolveConfig(timeout=1, isolate_bindings=True))
    assert time.perf_counter() - start < 2.0
    assert result.status is SolveStatus.TIMEOUT and "sample-" in result.reason
    # Isolated bindings still plan, with the seeded rng.
    fine = solve(problem({}), SolveConfig(timeout=10, isolate_bindings=True, seed=2))
    again = solve(problem({}), SolveConfig(timeout=10, isolate_bindings=True, seed=2))
    assert fine.solved and fine.plan == again.plan


# -- errors --


def test_a_binding_that_raises_is_reported_once_and_the_planner_goes_on(
    capsys: pytest.CaptureFixture[str],
) -> None:
    def picky(item: str, pose: float) -> bool:
        if pose < 0.5:
            raise RuntimeError(f"cannot see {pose}\nthe camera is unplugged")
        return True

    bindings = {"test-good": from_test(picky), "sample-hint": from_fn(lambda item: None)}
    result = solve(problem(bindings), SolveConfig(timeout=20, seed=1))
    assert result.solved and result.plan[-1].values[1] >= 0.5
    err = capsys.readouterr().err
    assert err.count("the binding of 'test-good' raised on (box ") == 1, err
    assert "the camera is unplugged (reported once; the planner goes on" in err
    errors = [c for c in result.trace.calls if c.error]
    assert len(errors) >= 1 and errors[0].error.startswith("RuntimeError: cannot see")


def test_when_every_failure_raised_the_status_says_so() -> None:
    def broken(*inputs: Any) -> tuple[float]:
        raise ValueError("bad input")

    bindings = {name: from_fn(broken) for name in ("sample-pose", "sample-good")}
    bindings["test-good"] = from_test(broken)
    result = solve(problem(bindings), SolveConfig(timeout=20, report_binding_errors=False))
    assert result.status is SolveStatus.BINDING_ERROR
    assert "ValueError: bad input" in result.reason and "infeasible" not in result.reason
    # One failure that did not raise, and the problem may well be infeasible: it says both.
    bindings["test-good"] = from_test(lambda item, pose: False)
    result = solve(problem(bindings), SolveConfig(timeout=20, report_binding_errors=False))
    assert result.status is SolveStatus.INFEASIBLE
    assert "binding call(s) raised, the first:" in result.reason


def test_sys_exit_in_a_binding_does_not_end_the_solve() -> None:
    def leaving(item: str, pose: float) -> bool:
        if pose < 0.5:
            sys.exit(3)
        return True

    bindings = {"test-good": from_test(leaving), "sample-hint": from_fn(lambda item: None)}
    result = solve(problem(bindings), SolveConfig(timeout=20, report_binding_errors=False, seed=1))
    assert result.solved
    assert any(c.error == "SystemExit: 3" for c in result.trace.calls)


def test_a_wrong_output_arity_is_an_error_at_the_binding() -> None:
    def two(item: str) -> tuple[float, float]:
        return (0.5, 0.6)

    with pytest.raises(StreamBindingError) as caught:
        solve(problem({"sample-hint": from_fn(two)}), SolveConfig(timeout=20))
    error = caught.value
    assert "stream 'sample-hint'" in error.message and "(0.5, 0.6)" in error.message
    assert error.location is not None and error.location.file == __file__
    assert error.location.line == two.__code__.co_firstlineno


@pytest.mark.parametrize("value", [math.nan, -1.0])
def test_a_cost_function_returning_nan_or_a_negative_number_is_an_error(value: float) -> None:
    def cost(item: str, pose: float) -> float:
        return value

    with pytest.raises(StreamBindingError) as caught:
        solve(problem({}, {"cost": cost}), SolveConfig(timeout=20))
    assert "cost function 'cost' returned" in caught.value.message
    assert caught.value.location is not None and caught.value.location.file == __file__


def test_the_cli_reports_a_binding_error_and_an_exit(tmp_path: Path) -> None:
    folder = tmp_path / "task"
    folder.mkdir()
    (folder / "domain.pddl").write_text(DOMAIN)
    (folder / "stream.pddl").write_text(STREAMS)
    (folder / "problem.pddl").write_text(
        """(define (problem p) (:domain routes) (:objects box - item p0 - pose)
          (:init (Item box) (Pose box p0) (At box p0)) (:goal (Done box)))"""
    )
    (folder / "streams.py").write_text(
        "import sys\n"
        "from tamp.streams import from_fn, from_sampler, from_test\n"
        "STREAMS = {\n"
        "    'sample-pose': from_fn(lambda i: sys.exit(3)),\n"
        "    'test-good': from_test(lambda i, p: [][0]),\n"
        "    'sample-hint': from_fn(lambda i: 1 / 0),\n"
        "    'sample-good': from_sampler(lambda i, h: (0.7,)),\n"
        "}\n"
        "FUNCTIONS = {'cost': lambda i, p: 1.0}\n"
        "VALUES = {'p0': 0.0}\n"
    )
    run = subprocess.run(
        [sys.executable, "-m", "tamp.cli", "solve", str(folder), "--timeout", "10"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=False,
    )
    assert run.returncode == 1, run.stderr
    assert "the binding of 'sample-pose' raised on (box): SystemExit: 3" in run.stderr
    assert "ZeroDivisionError" in run.stderr and "IndexError" in run.stderr
    assert "no plan (binding error)" in run.stderr
