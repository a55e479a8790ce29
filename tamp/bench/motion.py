"""The motion benchmark: free and holding queries drawn from the task scenes, run by OMPL's
RRT-Connect and by the plain RRT-Connect over the same injected functions, side by side.

A free query joins two configurations the planner really asks for: the home configuration
or an approach configuration of one object, and an approach configuration of another. A
holding query carries an object from where it is picked to where it is placed (a placement
sampled in its region), the grasp attached. Each path the pipeline returns is checked again at
`recheck_resolution` (2 mm of sweep by default) by a check of its own.

The ``hard`` suite draws its queries from cluttered scenes instead (`tamp.bench.hard_scenes`:
a bookshelf, a cage, under a low table, boxes, slots in a wall), and reports each scene apart.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Iterator
from dataclasses import dataclass, field, replace
from itertools import islice
from typing import Any

import numpy as np

from tamp.errors import require
from tamp.kinematics import Attachment, Conf, RobotStreams, Scene, arm_motion_problem, end_clearance
from tamp.motion import MotionConfig, MotionResult, plan_motion

SUITES = ("tasks", "hard")


@dataclass(frozen=True)
class MotionBenchConfig:
    queries: int = 50
    """Queries of each kind (free, holding), per scene in the ``hard`` suite."""
    planners: tuple[str, ...] = ("rrt-connect", "plain-rrt-connect")
    """Run on the same queries, one after the other, a name ending in ``+spheres`` planning on
    the sphere screen first (`MotionConfig.screen`)."""
    motion: MotionConfig = field(default_factory=lambda: MotionConfig(try_direct=False))
    """Options of every run (the planner field is replaced by each of `planners`). The
    straight-segment shortcut is off so that the planners plan every query: it would answer
    most tabletop queries alone (how many is reported as ``straight_free``)."""
    holding_clearance: float = 0.005
    """Metres holding queries keep from everything away from their ends, as the motion
    streams do (`Scene.holding_clearance`); the re-check counts contact only."""
    recheck_resolution: float = 0.002
    """Metres of sweep between the checks of the independent re-check."""
    suite: str = "tasks"
    """Where the queries come from, ``tasks`` (those the task scenes' planners ask for) or
    ``hard`` (cluttered scenes, `tamp.bench.hard_scenes`, their straight segment blocked by
    design)."""
    tasks: tuple[str, ...] = ()
    """Task names to draw from (all when empty; the ``tasks`` suite)."""
    scenes: tuple[str, ...] = ()
    """Scene names to draw from (all when empty; the ``hard`` suite)."""
    seed: int = 0
    """Seeds the queries' sampler."""

    def __post_init__(self) -> None:
        require(self.queries >= 1, self, "queries", "at least 1")
        require(bool(self.planners), self, "planners", "at least one planner")
        require(self.suite in SUITES, self, "suite", f"one of {', '.join(SUITES)}")
        for planner in self.planners:
            _motion(MotionConfig(), planner)  # a name no backend has is refused there


@dataclass(frozen=True)
class Query:
    task: str
    kind: str
    """free or holding"""
    start: Conf
    goal: Conf
    attachment: Attachment | None
    scene: Scene = field(repr=False)
    ends: tuple[str, str] = ("", "")
    """The hard suite's two targets (empty for the task scenes' queries)."""


def _queries(config: MotionBenchConfig) -> Iterator[Query]:
    from tamp.tasks import builtin_tasks, load_task, sample_task

    names = config.tasks or builtin_tasks()
    rng = np.random.default_rng(config.seed)
    seed = 0
    while True:
        for name in names:
            instance = sample_task(load_task(name), seed)
            scene = instance.scene()
            robot = RobotStreams(scene)
            home = tuple(instance.spec.robot.home)
            approaches: list[tuple[str, Any, Conf]] = []
            for obj in instance.poses:
                for (grasp,), _ in zip(robot.sample_grasp(obj, rng), range(4), strict=False):
                    found = robot.inverse_kinematics(obj, instance.poses[obj], grasp, rng)
                    if found is not None:
                        approaches.append((obj, grasp, found[0]))
                        break
            if not approaches:
                continue
            first = approaches[int(rng.integers(len(approaches)))]
            yield Query(name, "free", home, first[2], None, scene)
            if len(approaches) > 1:
                a, b = rng.choice(len(approaches), 2, replace=False)
                yield Query(name, "free", approaches[a][2], approaches[b][2], None, scene)
            obj, grasp, start = first
            body = instance.spec.body(obj)
            assert body.region is not None
            for (X_WO,), _ in zip(
                robot.sample_placement(obj, body.region, rng), range(20), strict=False
            ):
                placed = robot.inverse_kinematics(obj, X_WO, grasp, rng)
                if placed is not None:
                    yield Query(
                        name, "holding", start, placed[0], Attachment(obj, grasp.X_GO), scene
                    )
                    break
        seed += 1


def _hard_queries(config: MotionBenchConfig) -> list[Query]:
    """`queries` of each kind in each scene."""
    from tamp.bench.hard_scenes import build, draw, load_scene, scene_names

    rng = np.random.default_rng(config.seed)
    queries = []
    for name in config.scenes or scene_names():
        scene = load_scene(name)
        kinematic = build(scene)
        for kind in ("free", "holding"):
            for drawn in islice(draw(scene, kinematic, kind, rng), config.queries):
                queries.append(
                    Query(
                        name, kind, drawn.start, drawn.goal, drawn.attachment, kinematic, drawn.ends
                    )
                )
    return queries


def draw_queries(config: MotionBenchConfig) -> list[Query]:
    if config.suite == "hard":
        return _hard_queries(config)
    free: list[Query] = []
    holding: list[Query] = []
    for query in _queries(config):
        chosen = free if query.kind == "free" else holding
        if len(chosen) < config.queries:
            chosen.append(query)
        if len(free) == len(holding) == config.queries:
            return free + holding
    raise AssertionError("unreachable")


SCREENED = "+spheres"


def _motion(motion: MotionConfig, planner: str) -> MotionConfig:
    """`motion` run by `planner` (a name of `PLANNERS`, with or without `SCREENED`)."""
    name = planner.removesuffix(SCREENED)
    return replace(motion, planner=name, screen=name != planner)


def _run(
    query: Query, planner: str, config: MotionBenchConfig, rng: np.random.Generator
) -> dict[str, Any]:
    motion = _motion(config.motion, planner)
    clearance = None
    if query.attachment is not None:
        checker = query.scene.checker
        with checker.world.preserved():
            clearance = end_clearance(
                checker,
                query.attachment,
                np.array(query.start),
                np.array(query.goal),
                config.holding_clearance,
            )
    with arm_motion_problem(
        query.scene.kinematics, attachment=query.attachment, clearance=clearance
    ) as problem:
        result: MotionResult = plan_motion(problem, query.start, query.goal, rng, motion)
    in_collision = False
    if result.solved:
        with arm_motion_problem(query.scene.kinematics, attachment=query.attachment) as problem:
            in_collision = (
                problem.first_invalid_segment(result.path, config.recheck_resolution) is not None
            )
    return {
        "task": query.task,
        "kind": query.kind,
        "ends": list(query.ends),
        "solved": result.solved,
        "reason": result.reason,
        "direct": result.direct,
        "seconds": result.seconds,
        "checks": result.checks,
        "raw_length": result.raw_length,
        "length": result.length,
        "waypoints": len(result.path),
        "in_collision": in_collision,
    }


def _median(values: list[float]) -> float | None:
    return statistics.median(values) if values else None


def _summary(runs: list[dict[str, Any]], timeout: float) -> dict[str, Any]:
    solved = [r for r in runs if r["solved"]]
    seconds = [r["seconds"] for r in runs]
    checks = sum(r["checks"] for r in runs)
    return {
        "queries": len(runs),
        "solved": len(solved),
        "solved_within_limit": sum(r["seconds"] <= timeout for r in solved),
        "median_seconds": _median(seconds),
        "max_seconds": max(seconds) if seconds else None,
        "median_raw_length": _median([r["raw_length"] for r in solved]),
        "median_length": _median([r["length"] for r in solved]),
        "checks_per_second": round(checks / max(sum(seconds), 1e-9)),
        "in_collision": sum(r["in_collision"] for r in runs),
    }


def _kinds(rows: list[dict[str, Any]], timeout: float) -> dict[str, Any]:
    return {
        "all": _summary(rows, timeout),
        "free": _summary([r for r in rows if r["kind"] == "free"], timeout),
        "holding": _summary([r for r in rows if r["kind"] == "holding"], timeout),
    }


def motion_benchmark(config: MotionBenchConfig | None = None) -> dict[str, Any]:
    """Per planner: queries, solved, median and max planning time (s), path lengths (metres of
    sweep) before and after shortcutting, checks per second, and paths found in collision."""
    config = config or MotionBenchConfig()
    start = time.perf_counter()
    queries = draw_queries(config)
    drawing = time.perf_counter() - start
    runs: dict[str, list[dict[str, Any]]] = {p: [] for p in config.planners}
    rng = np.random.default_rng(config.seed)
    straight: dict[str, dict[str, int]] = {}
    for query in queries:  # planners alternate per query, so machine load hits both alike
        with arm_motion_problem(query.scene.kinematics, attachment=query.attachment) as problem:
            segment = [query.start, query.goal]
            free = problem.first_invalid_segment(segment, config.motion.verify_resolution) is None
            if any(p.endswith(SCREENED) for p in config.planners) and problem.screen:
                problem.screen(np.array([query.start]))  # fitted and compiled before the clock
        counts = straight.setdefault(query.task, {"free": 0, "holding": 0})
        counts[query.kind] += free
        for planner in config.planners:
            runs[planner].append(_run(query, planner, config, rng))
    timeout = config.motion.timeout
    groups = {}
    for name, counts in straight.items():
        drawn = sum(q.task == name for q in queries)
        groups[name] = {
            "straight_free": counts,
            "straight_free_fraction": round(sum(counts.values()) / drawn, 4),
            "planners": {
                planner: _kinds([r for r in rows if r["task"] == name], timeout)
                for planner, rows in runs.items()
            },
        }
    return {
        "benchmark": "motion",
        "suite": config.suite,
        "queries_per_kind": config.queries,
        "timeout": config.motion.timeout,
        "verify_resolution": config.motion.verify_resolution,
        "recheck_resolution": config.recheck_resolution,
        "holding_clearance": config.holding_clearance,
        "seconds_drawing_queries": round(drawing, 2),
        "straight_free": {
            kind: sum(counts[kind] for counts in straight.values()) for kind in ("free", "holding")
        },
        "planners": {planner: _kinds(rows, timeout) for planner, rows in runs.items()},
        "scenes" if config.suite == "hard" else "tasks": groups,
        "runs": runs,
    }
