"""Motion planning on small 2-D problems whose geometry is known exactly."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from tamp.motion import (
    PLANNERS,
    JointLimits,
    JointSpace,
    MotionConfig,
    MotionProblem,
    MotionStatus,
    plan_motion,
    retime,
)

SPACE = JointSpace((0.0, 0.0), (1.0, 1.0), (1.0, 1.0))


def wall(thickness: float, gap_above: float = 0.9) -> MotionProblem:
    """A vertical wall at x = 0.5, open above `gap_above`."""

    def free(q: np.ndarray) -> bool:
        return not (abs(q[0] - 0.5) <= thickness / 2 and q[1] < gap_above)

    return MotionProblem(SPACE, free)


def crosses_wall(path: tuple[tuple[float, ...], ...], thickness: float) -> bool:
    """Whether the path, followed densely, goes through the wall of `wall(thickness)`.

    The verification checks every `verify_resolution` of sweep, so a path may graze a corner
    by less than half of it (the deepest a point can be between two free checks); it may not
    go through."""
    grazing = MotionConfig().verify_resolution / 2
    return any(
        abs(q[0] - 0.5) <= thickness / 2 - grazing and q[1] < 0.9 - grazing
        for a, b in itertools.pairwise(path)
        for q in SPACE.steps(a, b, 1e-4)
    )


def test_a_coarse_step_tunnels_and_the_fine_one_does_not() -> None:
    problem = wall(0.02)
    straight = [(0.13, 0.5), (0.93, 0.5)]  # checked at x = 0.48 and 0.53 with a 5 cm step
    assert problem.first_invalid_segment(straight, resolution=0.05) is None  # tunnels
    assert problem.first_invalid_segment(straight, resolution=0.01) == 0


def test_a_segment_is_checked_middle_first_and_a_free_one_at_every_step() -> None:
    problem = wall(0.02)
    across, beside = ((0.1, 0.5), (0.9, 0.5)), ((0.1, 0.95), (0.9, 0.95))
    assert not problem.segment_valid(*across, resolution=0.01)
    assert problem.checks == 1  # the wall is in the middle: found by the first check of 80
    assert problem.segment_valid(*beside, resolution=0.01)
    assert problem.checks == 1 + 80


def test_a_finer_check_within_a_coarser_one_checks_only_the_steps_in_between() -> None:
    problem = wall(0.02)
    beside = ((0.1, 0.95), (0.9, 0.95))  # 0.8 of sweep
    assert problem.segment_valid(*beside, resolution=0.03)
    assert problem.checks == 27  # ceil(0.8 / 0.03)
    coarse = SPACE.steps(*beside, 0.03)
    fine = SPACE.steps(*beside, 0.01, within=0.03)
    assert len(fine) == 3 * 27 + 1 and np.array_equal(fine[::3], coarse)  # the same floats
    assert problem.segment_valid(*beside, resolution=0.01, within=0.03)
    assert problem.checks == 27 + 2 * 27  # the coarse steps were not checked again
    in_wall = np.array([0.5, 0.5])
    assert not problem.valid(in_wall) and not problem.valid(in_wall.copy())
    assert problem.checks == 27 + 2 * 27 + 1


@pytest.mark.parametrize("planner", ["rrt-connect", "plain-rrt-connect"])
def test_the_path_around_a_thin_wall_never_crosses_it(planner: str) -> None:
    problem = wall(0.02)
    # A coarse planning step lets the planner tunnel; the verification must catch it.
    config = MotionConfig(planner=planner, resolution=0.1, range=0.2, timeout=5.0)
    for seed in range(5):
        result = plan_motion(problem, (0.1, 0.5), (0.9, 0.5), np.random.default_rng(seed), config)
        assert result.status is MotionStatus.SOLVED, result.reason
        assert result.path[0] == (0.1, 0.5) and result.path[-1] == (0.9, 0.5)
        assert not crosses_wall(result.path, 0.02)
        assert max(q[1] for q in result.path) >= 0.9  # it went over the wall
        assert result.length <= result.raw_length + 1e-9


def test_a_free_straight_segment_skips_the_planner() -> None:
    result = plan_motion(wall(0.02), (0.1, 0.1), (0.3, 0.8), np.random.default_rng(0))
    assert result.solved and result.direct and len(result.path) == 2


@pytest.mark.parametrize("planner", ["rrt-connect", "plain-rrt-connect"])
def test_a_goal_in_collision_is_no_motion_at_once(planner: str) -> None:
    result = plan_motion(
        wall(0.02), (0.1, 0.5), (0.5, 0.5), np.random.default_rng(0), MotionConfig(planner=planner)
    )
    assert result.status is MotionStatus.NO_MOTION
    assert result.reason == "goal in collision"


@pytest.mark.parametrize("planner", ["rrt-connect", "plain-rrt-connect"])
def test_a_start_touching_an_obstacle_is_left_by_one_short_segment(planner: str) -> None:
    problem = wall(0.02)
    start = (0.505, 0.5)  # inside the wall by 5 mm: a blocked arm left touching it
    config = MotionConfig(planner=planner)
    result = plan_motion(problem, start, (0.1, 0.5), np.random.default_rng(0), config)
    assert result.solved and result.escaped
    assert result.path[0] == start and result.path[-1] == (0.1, 0.5)
    assert SPACE.sweep(result.path[0], result.path[1]) <= config.start_escape + 1e-9
    assert problem.valid(np.array(result.path[1]))
    assert problem.first_invalid_segment(result.path[1:], config.verify_resolution) is None
    refused = plan_motion(
        problem, start, (0.1, 0.5), np.random.default_rng(0), MotionConfig(start_escape=0.0)
    )
    assert refused.status is MotionStatus.NO_MOTION and refused.reason == "start in collision"
    deep = plan_motion(wall(0.2), (0.5, 0.5), (0.1, 0.5), np.random.default_rng(0), config)
    assert deep.reason == "start in collision"  # 10 cm deep: no escape within 4 cm


def test_a_start_one_joint_away_from_free_escapes_along_that_joint() -> None:
    """Seven joints, free only where joint 0 has moved 3.5 cm of the 4 cm budget: a random
    direction rarely puts 7/8 of its sweep into one joint (a folded wrist)."""
    space = JointSpace((-1.0,) * 7, (1.0,) * 7, (1.0,) * 7)
    problem = MotionProblem(space, lambda q: bool(q[0] > 0.035 or q[0] < -0.5))
    start, goal = (0.0,) * 7, (0.5,) + (0.0,) * 6
    result = plan_motion(problem, start, goal, np.random.default_rng(0), MotionConfig())
    assert result.solved and result.escaped
    step = np.array(result.path[1]) - np.array(result.path[0])
    assert step[0] > 0.035 and np.allclose(step[1:], 0.0)


def test_a_start_stuck_in_itself_leaves_further_without_crossing_the_world() -> None:
    """8 cm deep in a self-collision (a folded wrist), a wall of the world 4 cm to its right."""

    def world_free(q: np.ndarray) -> bool:
        return not 0.24 <= q[0] <= 0.25

    def valid(q: np.ndarray) -> bool:
        return world_free(q) and math.dist(q, (0.2, 0.5)) > 0.08

    start, goal = (0.2, 0.5), (0.05, 0.9)
    stuck = MotionProblem(SPACE, valid, world_free)
    result = plan_motion(stuck, start, goal, np.random.default_rng(0))
    assert result.solved and result.escaped
    escape = np.array(result.path[1])
    assert math.dist(escape, start) > 0.08 and escape[0] < 0.24  # not through the wall
    assert SPACE.sweep(start, escape) <= MotionConfig().self_escape + 1e-9
    refused = plan_motion(MotionProblem(SPACE, valid), start, goal, np.random.default_rng(0))
    assert refused.reason == "start in collision"  # too deep for the unchecked 4 cm


@pytest.mark.parametrize("planner", ["rrt-connect", "plain-rrt-connect"])
def test_an_enclosed_goal_is_no_motion_within_the_time_limit(planner: str) -> None:
    def free(q: np.ndarray) -> bool:  # a closed box around the goal
        return not (0.05 >= max(abs(q[0] - 0.8), abs(q[1] - 0.8)) >= 0.03)

    config = MotionConfig(planner=planner, timeout=0.5)
    result = plan_motion(
        MotionProblem(SPACE, free), (0.1, 0.1), (0.8, 0.8), np.random.default_rng(0), config
    )
    assert result.status is MotionStatus.NO_MOTION
    assert "no verified path" in result.reason
    assert result.seconds < config.timeout + 1.0  # gives up, never hangs


def test_outside_the_limits_is_no_motion_and_a_wrong_shape_is_an_error() -> None:
    problem = wall(0.02)
    result = plan_motion(problem, (0.1, 0.5), (1.5, 0.5), np.random.default_rng(0))
    assert result.reason == "goal outside the joint limits"
    with pytest.raises(ValueError, match="shape"):
        plan_motion(problem, (0.1, 0.5, 0.0), (0.9, 0.5), np.random.default_rng(0))


def test_bad_options_are_rejected() -> None:
    with pytest.raises(ValueError, match=r"MotionConfig\.planner = 'a-star': one of"):
        MotionConfig(planner="a-star")
    with pytest.raises(ValueError, match=r"MotionConfig\.timeout = 0: positive"):
        MotionConfig(timeout=0)
    with pytest.raises(ValueError, match=r"MotionConfig\.max_checks = 0: at least 1"):
        MotionConfig(max_checks=0)
    with pytest.raises(ValueError, match="second thread"):
        MotionConfig(planner="prm", max_checks=1000)
    with pytest.raises(ValueError, match="weights"):
        JointSpace((0.0,), (1.0,), (0.0,))


@pytest.mark.parametrize("planner", [p for p in PLANNERS if p != "plain-rrt-connect"])
def test_every_ompl_planner_runs(planner: str) -> None:
    config = MotionConfig(planner=planner, timeout=1.0, try_direct=False, resolution=0.01)
    result = plan_motion(wall(0.02), (0.1, 0.5), (0.9, 0.5), np.random.default_rng(0), config)
    # An optimising planner uses its whole second and returns its best path; each must solve
    # this one-gap wall, and none may cross it.
    assert result.solved, (planner, result.status)
    assert result.path[0] == (0.1, 0.5) and result.path[-1] == (0.9, 0.5)
    assert not crosses_wall(result.path, 0.02)


@pytest.mark.parametrize("planner", ["rrt-connect", "plain-rrt-connect"])
def test_the_same_seed_gives_the_same_path(planner: str) -> None:
    config = MotionConfig(planner=planner)
    paths = [
        plan_motion(wall(0.02), (0.1, 0.5), (0.9, 0.5), np.random.default_rng(7), config).path
        for _ in range(2)
    ]
    assert paths[0] == paths[1]


@pytest.mark.parametrize("planner", ["rrt-connect", "plain-rrt-connect"])
def test_a_budget_in_checks_ends_a_query_at_the_same_point_whatever_ran_before(
    planner: str,
) -> None:
    def enclosed(q: np.ndarray) -> bool:  # a closed box around the goal: never solved
        return not (0.05 >= max(abs(q[0] - 0.8), abs(q[1] - 0.8)) >= 0.03)

    def query(problem: MotionProblem, seed: int, checks: int = 400) -> tuple[object, ...]:
        config = MotionConfig(planner=planner, max_checks=checks, try_direct=False)
        result = plan_motion(problem, (0.1, 0.5), (0.8, 0.8), np.random.default_rng(seed), config)
        return result.status, result.path, result.checks, result.reason

    first = query(MotionProblem(SPACE, enclosed), 7)
    query(MotionProblem(SPACE, enclosed), 3)  # other draws in between (OMPL's generator is global)
    assert query(MotionProblem(SPACE, enclosed), 7) == first
    status, _, checks, reason = first
    assert status is MotionStatus.NO_MOTION and "within 400 checks" in str(reason)
    # The budget is asked between extensions: one extension and its connect may overshoot it.
    assert 400 <= int(str(checks)) < 400 + 1000

    solved = [query(wall(0.02), seed, checks=20_000) for seed in (7, 3, 7)]
    assert solved[0][0] is MotionStatus.SOLVED and solved[0] == solved[2]


def test_retiming_respects_the_limits_and_passes_through_the_waypoints() -> None:
    path = [(0.0, 0.0), (1.0, 0.2), (1.0, 0.21), (0.0, 1.0)]
    limits = JointLimits(velocity=(1.0, 2.0), acceleration=(4.0, 1.0), scale=0.5)
    trajectory = retime(path, limits)
    for k, t in enumerate(trajectory.times):
        q, v = trajectory.sample(t)
        assert np.allclose(q, path[k]) and np.allclose(v, 0.0)  # rest at every waypoint
    dt = 1e-3
    positions, velocities = trajectory.at_rate(1 / dt)
    assert np.allclose(positions[-1], path[-1])
    assert (np.abs(velocities) <= np.array([0.5, 1.0]) + 1e-9).all()
    accelerations = np.diff(velocities, axis=0) / dt
    assert (np.abs(accelerations) <= np.array([2.0, 0.5]) * 1.05 + 1e-6).all()
    # Finite differences of the positions agree with the velocities.
    assert np.allclose(np.diff(positions, axis=0)[:-1] / dt, velocities[:-2], atol=2e-3)
