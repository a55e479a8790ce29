"""Execution in PyBullet: the controller tracks a trajectory, the fingers pinch by friction, the
classical actions of a real plan run, learned ones are skipped by their nominal outcomes, and
the Algorithm-1 loop ends in the task's physical success."""

from __future__ import annotations

import re

import numpy as np
import pytest

from tamp.execution import (
    ROLES,
    ControllerConfig,
    ExecutionConfig,
    Handoff,
    Outcome,
    RunConfig,
    StepStatus,
    execute_classical,
    follow,
    nominal_outcomes,
    run_episode,
)
from tamp.execution._loop import RunReport, _execute, _lost
from tamp.streams import PlanAction, SolveConfig, solve
from tamp.tasks import TaskInstance, load_task
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld


@pytest.fixture(scope="module")
def plan(square: TaskInstance) -> tuple[PlanAction, ...]:
    result = solve(square.stream_problem(square.scene()), SolveConfig(timeout=60, seed=0))
    assert result.solved, result.reason
    return result.plan


def test_the_controller_tracks_a_trajectory_to_milliradians(world: PyBulletWorld) -> None:
    home = np.array(world.arm_positions())
    target = home + np.array([0.4, -0.2, 0.3, 0.3, -0.3, 0.2, 0.5])
    path = (tuple(home), tuple(target), tuple(home + 0.1))
    tracking = follow(world, path, ControllerConfig())
    assert tracking.duration > 0
    assert tracking.max_joint_error < 0.02  # radians, at any step of the profile
    assert tracking.final_joint_error < 0.002
    assert tracking.max_position_error < 0.01  # metres of the grasp frame
    assert np.allclose(world.arm_positions(), home + 0.1, atol=0.002)


def test_the_fingers_close_together_and_centre_what_they_pinch(
    world: PyBulletWorld, square: TaskInstance, plan: tuple[PlanAction, ...]
) -> None:
    config = ExecutionConfig()
    move, pick = plan[0], plan[1]
    assert (move.name, pick.name) == ("move", "pick")
    assert execute_classical(world, move, move.name, config).done
    step = execute_classical(world, pick, pick.name, config)
    assert step.status is StepStatus.DONE, step.reason
    assert len(step.tracking) == 2  # down to the grasp, back up the same path
    assert world.pinched("nut")
    left, right = world.finger_positions()
    assert left == pytest.approx(right, abs=0.001)  # coupled, as on the real gripper
    grasp = pick.values[2]
    assert left + right == pytest.approx(grasp.width, abs=0.004)
    nut = world.pose("nut")
    assert nut.xyz[2] > square.poses["nut"].xyz[2] + 0.05  # lifted with the approach path


def test_a_learned_action_is_skipped_by_its_nominal_outcome(
    world: PyBulletWorld, square: TaskInstance, plan: tuple[PlanAction, ...]
) -> None:
    config = ExecutionConfig()
    for action in plan[:3]:  # move, pick, move_holding
        assert execute_classical(world, action, action.name, config).done
    insert = plan[3]
    assert insert.name == "insert"
    assert not load_task("square").success(world)
    nominal_outcomes(square, config)(world, insert)
    assert load_task("square").success(world)
    assert world.gripper_width() > 0.07  # the insert leaves the hand empty
    assert not world.pinched("nut")


def test_a_learned_action_is_not_executed_as_a_classical_one(
    world: PyBulletWorld, plan: tuple[PlanAction, ...]
) -> None:
    with pytest.raises(ValueError, match="not a classical role"):
        execute_classical(world, plan[3], plan[3].name, ExecutionConfig())


def test_learned_actions_in_a_row_are_one_section_told_which_ends_it(
    world: PyBulletWorld,
) -> None:
    """Coffee's close starts where its insert left the hand: only the section's last handoff
    may move the hand away, and the loop stops there, before the move, for the replan."""
    calls: list[tuple[str, bool]] = []

    def handle(world: PyBulletWorld, action: PlanAction, *, last: bool = True) -> Handoff:
        calls.append((action.name, last))
        return Handoff(action.name, action.args, True)

    plan = tuple(PlanAction(name, (), ()) for name in ("insert", "close", "move"))
    classical = {name: name for name in ROLES}
    assert _execute(world, plan, classical, handle, RunConfig(), RunReport()) is None
    assert calls == [("insert", False), ("close", True)]


@pytest.mark.integration
def test_an_episode_runs_algorithm_1_to_the_physical_success(
    world: PyBulletWorld, square: TaskInstance
) -> None:
    report = run_episode(world, square, nominal_outcomes(square))
    assert report.outcome is Outcome.SUCCESS, report.reason
    assert [s.action for s in report.steps] == ["move", "pick", "move_holding"]
    assert [h.action for h in report.handoffs] == ["insert"]
    assert report.replans == 0 and len(report.planning_seconds) == 1
    assert all(t.final_joint_error < 0.01 for s in report.steps for t in s.tracking)


def test_a_grasp_that_closes_on_nothing_fails_with_its_reason(
    world: PyBulletWorld, square: TaskInstance, plan: tuple[PlanAction, ...]
) -> None:
    config = ExecutionConfig()
    assert execute_classical(world, plan[0], plan[0].name, config).done
    x, y, z = square.poses["nut"].xyz
    world.set_pose("nut", Pose((x, y + 0.15, z), square.poses["nut"].wxyz))
    step = execute_classical(world, plan[1], plan[1].name, config)
    assert step.status is StepStatus.FAILED
    assert "without nut" in step.reason


def test_an_object_that_turned_in_the_hand_fails_its_holding_motion(
    world: PyBulletWorld, plan: tuple[PlanAction, ...]
) -> None:
    from dataclasses import replace

    config = ExecutionConfig()
    for action in plan[:2]:  # move, pick
        assert execute_classical(world, action, action.name, config).done
    move_holding = plan[2]
    assert move_holding.name == "move_holding"
    # As if the plan had the nut 40 degrees round from how the hand holds it.
    grasp = move_holding.values[4]
    turned = replace(grasp, X_GO=grasp.X_GO @ Pose.from_rpy(rpy=(0.0, 0.0, np.radians(40))))
    values = (*move_holding.values[:4], turned)
    step = execute_classical(world, replace(move_holding, values=values), "move_holding", config)
    assert step.status is StepStatus.FAILED
    assert re.fullmatch(r"nut turned (39|40|41) degrees in the hand", step.reason), step.reason
    assert world.pinched("nut")  # still held: the replan starts from the observed grasp


def test_an_object_off_the_table_ends_the_episode_without_planning(
    world: PyBulletWorld, square: TaskInstance
) -> None:
    world.set_pose("nut", Pose((0.3, 0.7, -0.4)))  # fallen past the table's far edge
    report = run_episode(world, square, nominal_outcomes(square))
    assert report.outcome is Outcome.OBJECT_LOST
    assert report.reason == "nut fell off the table (at 0.30, 0.70, -0.40 m)"
    assert report.plans == [] and report.planning_seconds == []
    # An origin past the edge at the table's height is an object overhanging it, not lost.
    overhanging = Pose((0.0, square.spec.table.size[1] / 2 + 0.02, -1e-5))
    assert _lost(square, {"nut": overhanging}) == ""


@pytest.mark.integration
def test_each_plan_of_an_episode_draws_its_own_samples(
    world: PyBulletWorld, square: TaskInstance, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A replan from nearly the state of the last one must not draw the same samples: with one
    seed, the move that had just been blocked at its goal was planned to that goal again. Nor
    may two episodes: every Coffee episode put the pod in with the wrist at one angle."""
    from tamp.execution import _loop

    seeds: list[int] = []

    def recording(problem: object, config: SolveConfig) -> object:
        seeds.append(config.seed)
        return solve(problem, config)  # type: ignore[arg-type]

    def failing(world: PyBulletWorld, action: PlanAction, *, last: bool = True) -> Handoff:
        return Handoff(action.name, action.args, False, 0, "failed on purpose")

    monkeypatch.setattr(_loop, "solve", recording)
    config = RunConfig(solve=SolveConfig(timeout=60, seed=7), max_plans=3)
    report = run_episode(world, square, failing, config)
    assert report.outcome is Outcome.REPLAN_LIMIT, report.reason
    assert seeds == [_loop.plan_seed(7, square.seed, k) for k in range(3)]
    assert len(set(seeds)) == 3
    other_episodes = {_loop.plan_seed(7, episode, 0) for episode in range(100)}
    assert len(other_episodes) == 100 and _loop.plan_seed(7, 0, 0) == _loop.plan_seed(7, 0, 0)


@pytest.mark.integration
def test_steps_after_the_first_learned_action_are_left_to_the_replan(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Three Piece's first plan picks the second piece and carries it to the first after the
    first handoff: those steps start from wherever the skill leaves the arm, so their grasp,
    IK and motions are computed only by the replan that starts there."""
    from tamp.execution import _loop
    from tamp.streams import Deferred, SolveResult
    from tamp.tasks import load_task, sample_task

    results: list[SolveResult] = []

    def recording(problem: object, config: SolveConfig) -> SolveResult:
        results.append(solve(problem, config))  # type: ignore[arg-type]
        return results[-1]

    monkeypatch.setattr(_loop, "solve", recording)
    instance = sample_task(load_task("three_piece"), 0)
    with PyBulletWorld(instance.spec) as world:
        for name, pose in instance.poses.items():
            world.set_pose(name, pose)
        report = run_episode(world, instance, nominal_outcomes(instance))
        assert report.outcome is Outcome.SUCCESS, report.reason
        first = results[0].plan
        handoff = next(
            i for i, a in enumerate(first) if a.name not in ("move", "move_holding", "pick")
        )
        deferred = [
            i for i, a in enumerate(first) if any(isinstance(v, Deferred) for v in a.values)
        ]
        assert deferred and min(deferred) > handoff
        # Everything about the second piece: the move to it (from the skill's end), its grasp
        # and pick, the carry, and the start of its placing.
        assert [first[i].name for i in deferred] == ["move", "pick", "move_holding", "place-on"]
        last = results[-1].plan  # planned from the first skill's end: its motions are real
        assert not any(isinstance(v, Deferred) for a in last for v in a.values)
        # A deferred trajectory is never run: it says so if it is asked to be.
        step = execute_classical(
            world, first[deferred[0]], first[deferred[0]].name, ExecutionConfig()
        )
        assert (
            step.status is StepStatus.FAILED and "left this trajectory to a replan" in step.reason
        )
    # Without deferral, every motion of the first plan is real.
    results.clear()
    with PyBulletWorld(instance.spec) as world:
        for name, pose in instance.poses.items():
            world.set_pose(name, pose)
        config = RunConfig(deferred_streams=frozenset(), max_plans=1)
        run_episode(world, instance, nominal_outcomes(instance), config)
    assert not any(isinstance(v, Deferred) for a in results[0].plan for v in a.values)


@pytest.mark.integration
def test_a_plan_that_only_redoes_what_holds_is_made_again_with_every_step_checked(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Piece 1 is in the base and piece 2 lies out of the arm's reach. The first plan (steps
    after its learned action unchecked) takes piece 1 out and inserts it again, leaving piece 2
    to the replan: the detour Three Piece's planner once made 7 or 8 times in a row. Today's
    planner makes it only by chance, so the test hands the executor that plan in place of the
    first solve's; the second solve is real, with every step checked, and finds none."""
    from dataclasses import replace

    from tamp.execution import _loop
    from tamp.streams import SolveResult, SolveStatus
    from tamp.tasks import sample_task

    task = load_task("three_piece")
    INSERTED = task.pre_actions["insert"].outcome
    assert INSERTED is not None
    args = ("piece_1", "g", "q", "base", "ph", "p", "insert-policy")
    detour = PlanAction("insert", args, args)
    solves: list[tuple[frozenset[str] | None, SolveResult]] = []

    def recording(problem: object, config: SolveConfig) -> SolveResult:
        result = solve(problem, config)  # type: ignore[arg-type]
        if not solves:
            result = replace(result, status=SolveStatus.SOLVED, plan=(detour,), cost=1.0)
        solves.append((config.deferred_streams, result))
        return result

    monkeypatch.setattr(_loop, "solve", recording)
    instance = sample_task(task, 0)
    with PyBulletWorld(instance.spec) as world:
        for name, pose in instance.poses.items():
            world.set_pose(name, pose)
        world.set_pose("piece_1", instance.poses["base"] @ INSERTED)
        x, y, z = instance.poses["piece_2"].xyz
        world.set_pose("piece_2", Pose.from_rpy(xyz=(x + 1.5, y, z), rpy=(0.0, 0.0, 0.0)))
        config = replace(RunConfig().counted(searches=6), max_plans=3)
        report = run_episode(world, instance, nominal_outcomes(instance), config)
    (deferred, _), (checked, whole) = solves
    assert deferred and checked == frozenset() and not whole.solved
    assert report.outcome is Outcome.NO_PLAN and report.handoffs == [] and report.steps == []
    assert report.reason.endswith(
        "; the plan left unchecked redid (inserted piece_1 base insert-policy), which held"
    )


def test_redone_names_the_learned_facts_only_when_all_of_them_hold() -> None:
    from tamp.execution._loop import _redone
    from tamp.tasks import sample_task

    task = load_task("three_piece")
    instance = sample_task(task, 0)
    learned = frozenset({"insert", "place-on"})
    args = ("piece_1", "g", "q", "base", "ph", "p", "insert-policy")
    insert = PlanAction("insert", args, args)
    move = PlanAction("move", ("q0", "q1", "t"), ("q0", "q1", "t"))
    held = ("(inserted piece_1 base insert-policy)",)
    assert _redone(task.domain, instance, held, (move, insert), learned) == (
        "(inserted piece_1 base insert-policy)",
    )
    assert _redone(task.domain, instance, (), (move, insert), learned) == ()
    assert _redone(task.domain, instance, held, (move,), learned) == ()
