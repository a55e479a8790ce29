"""The execution loop of the paper's Algorithm 1: observe, plan, run the classical actions up to
the first learned one, hand that one off, then observe and plan again."""

from __future__ import annotations

import enum
import itertools
import time
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Protocol

import numpy as np

from tamp.errors import require
from tamp.execution._actions import ExecutionConfig, StepReport, execute_classical
from tamp.execution._controller import hold
from tamp.execution._effects import ground_effects
from tamp.execution._task import RobotTaskInstance
from tamp.kinematics import STREAM_MOTION
from tamp.language import Domain
from tamp.motion import MotionConfig
from tamp.streams import PlanAction, SolveConfig, solve
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld


class Outcome(enum.Enum):
    SUCCESS = "success"
    """The task's success test holds."""
    NO_PLAN = "no plan"
    ACTION_FAILED = "action failed"
    """An action failed and the config says not to replan after it (`replan_after_failure`,
    `retry_learned`)."""
    REPLAN_LIMIT = "replan limit"
    TIME_LIMIT = "time limit"
    OBJECT_LOST = "object lost"
    """An object fell off the table: no plan can reach it, so none is looked for (the episode
    would otherwise count as the planner's failure)."""


@dataclass(frozen=True)
class RunConfig:
    solve: SolveConfig = field(default_factory=lambda: SolveConfig(timeout=120.0))
    """Each (re)plan's options; each plan's sampler seed mixes `solve.seed` with the episode's
    seed and the plan's index (`plan_seed`)."""
    execution: ExecutionConfig = field(default_factory=ExecutionConfig)
    max_plans: int = 10
    """Plans in one episode (the first and the replans)."""
    replan_after_failure: bool = True
    """A classical action that fails (a dropped object) ends in a replan from the observed
    state, as a learned one does; off, it ends the episode."""
    retry_learned: bool = True
    """A learned action that fails ends in a replan from the observed state, which hands the
    section to the skill again (Algorithm 1); off, the failure ends the episode, as when an
    evaluation scores each section's one attempt."""
    max_seconds: float = 600.0
    """Wall-clock seconds for the episode."""
    deferred_streams: frozenset[str] | None = None
    """Streams each plan leaves to the replans where only steps after its first learned action
    need them (`SolveConfig.deferred_streams`, set for each plan; names the task does not
    declare are left out): those steps are never run as planned, since the replan after the
    learned action plans them again from where it ended. A plan whose first learned action only
    adds tested facts that hold already is a detour those unchecked steps made look feasible:
    it is made again with every step computed. None for every stream the task declares (grasps,
    IK, placements, motions); empty to compute every step of every plan."""
    motion: MotionConfig | None = None
    """Motion planning inside the streams; None for the scene's default (`Scene.motion`)."""

    def __post_init__(self) -> None:
        require(self.max_plans >= 1, self, "max_plans", "at least 1")
        require(self.max_seconds > 0, self, "max_seconds", "positive")

    @property
    def is_counted(self) -> bool:
        """Whether the plan search's budget is counted in searches, as `counted` sets it, rather
        than in seconds only."""
        return self.solve.max_searches is not None

    def counted(
        self, motion_checks: int = 20_000, round_attempts: int = 4, searches: int = 40
    ) -> RunConfig:
        """These options with every planning budget counted in work instead of seconds: each
        motion query ends after `motion_checks` validity checks (`MotionConfig.max_checks`),
        each round of adaptive sampling after `round_attempts` binding attempts
        (`SolveConfig.round_attempts`), and a plan not found after `searches` optimistic
        searches (`SolveConfig.max_searches`). A seeded episode then plays the same on any
        machine under any load, so two evaluations of one policy differ only when the policy does.
        `max_seconds` and `solve.timeout` stay as safety stops, stretched `SAFETY` times so
        that a loaded machine does not reach them first (once: counting counted options again
        changes nothing). The defaults match the timed budgets: 20,000 checks take 0.6 s of
        free motion and 3.4 s holding an object (`benchmarks/results/motion.json`: 36k and
        5.8k checks a second) against the streams' 2 s; the timed rounds of first plans made 1 to 11 attempts, most 2 to 6; and Three
        Piece broad's replans, which found their plans in at most 10 searches but for one in 30,
        made 24 to 30 searches in 120 s on a busy machine
        (docs/experiments.md, search-limit)."""
        motion = self.motion or STREAM_MOTION
        stretch = 1.0 if self.is_counted else SAFETY
        return replace(
            self,
            motion=replace(motion, max_checks=motion_checks),
            solve=replace(
                self.solve,
                round_attempts=round_attempts,
                max_searches=searches,
                timeout=self.solve.timeout * stretch,
            ),
            max_seconds=self.max_seconds * stretch,
        )


SAFETY = 10.0
"""How far `RunConfig.counted` stretches the clock's limits, which stay only as safety stops."""


@dataclass(frozen=True)
class Handoff:
    """What became of one learned action."""

    action: str
    args: tuple[str, ...]
    success: bool
    """Its effects held when it stopped."""
    steps: int = 0
    """Control steps it ran (0 for a nominal outcome)."""
    reason: str = ""
    """Why it stopped short (the step limit, a policy error)."""


@dataclass(frozen=True)
class Failure:
    """An action that failed during an episode (each one leads to a replan)."""

    action: str
    reason: str
    classical: bool

    def __str__(self) -> str:
        return f"{self.action}: {self.reason}"


class LearnedHandler(Protocol):
    """Runs a learned action in the world and says how it went (the replan that follows reads
    what really happened either way)."""

    def __call__(self, world: PyBulletWorld, action: PlanAction, *, last: bool = True) -> Handoff:
        """`last`: no learned action follows `action` in its section, so the hand may leave
        where it ended (another starts from there: Coffee's close after its insert)."""
        ...


@dataclass
class RunReport:
    outcome: Outcome = Outcome.NO_PLAN
    reason: str = ""
    steps: list[StepReport] = field(default_factory=list)
    handoffs: list[Handoff] = field(default_factory=list)
    failures: list[Failure] = field(default_factory=list)
    """Each failed action, in order."""
    plans: list[tuple[str, ...]] = field(default_factory=list)
    """Each plan's action names."""
    planning_seconds: list[float] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def replans(self) -> int:
        return max(0, len(self.plans) - 1)


def run_episode(
    world: PyBulletWorld,
    instance: RobotTaskInstance,
    learned: LearnedHandler,
    config: RunConfig | None = None,
) -> RunReport:
    """Run `instance`'s task in `world` (already in the instance's initial state) to success,
    failure or a limit."""
    config = config or RunConfig()
    start = time.perf_counter()
    report = RunReport()
    definition = instance.definition
    scene = instance.scene(motion=config.motion)
    domain = definition.domain
    declared = frozenset(s.name for s in definition.streams.streams)
    deferred = declared if config.deferred_streams is None else config.deferred_streams & declared
    handed_off = frozenset(a.name for a in domain.actions if a.name not in definition.classical)
    controller = config.execution.controller
    hold(world, controller, 1, (world.gripper_width(), controller.grip_force))
    while True:
        if definition.success(world):
            report.outcome = Outcome.SUCCESS
            break
        if len(report.plans) >= config.max_plans:
            report.outcome, report.reason = Outcome.REPLAN_LIMIT, f"{config.max_plans} plans made"
            if report.failures:
                report.reason += f"; the last failure: {report.failures[-1]}"
            break
        remaining = config.max_seconds - (time.perf_counter() - start)
        if remaining <= 0:
            report.outcome, report.reason = Outcome.TIME_LIMIT, f"{config.max_seconds:g} s spent"
            break
        state = instance.observe(world)
        lost = _lost(instance, state.poses)
        if lost:
            report.outcome, report.reason = Outcome.OBJECT_LOST, lost
            break
        planning = time.perf_counter()
        solve_config = replace(
            config.solve,
            seed=plan_seed(config.solve.seed, instance.seed, len(report.planning_seconds)),
            timeout=min(config.solve.timeout, remaining),
            deferred_streams=deferred,
            replan_after=handed_off,
        )
        result = solve(instance.stream_problem(scene, state), solve_config)
        redone = (
            _redone(domain, instance, state.achieved, result.plan, handed_off) if deferred else ()
        )
        if redone:
            # The plan's learned action only redoes what holds: a detour that looked feasible
            # because the steps after it were left unchecked (Three Piece's piece 1 taken out of
            # the base and inserted again, 7 or 8 times, while piece 2 lay where no plan could
            # take it). Made again with every step checked, it is the plan or there is none.
            left = config.max_seconds - (time.perf_counter() - start)
            whole = replace(solve_config, deferred_streams=frozenset(), timeout=max(left, 1.0))
            result = solve(instance.stream_problem(scene, state), whole)
        report.planning_seconds.append(time.perf_counter() - planning)
        if not result.solved:
            report.outcome, report.reason = Outcome.NO_PLAN, result.reason
            if redone:
                report.reason += f"; the plan left unchecked redid {', '.join(redone)}, which held"
            break
        report.plans.append(tuple(a.name for a in result.plan))
        if not result.plan:  # the goal facts hold but the physics test does not
            report.outcome = Outcome.NO_PLAN
            report.reason = "the plan is empty yet the success test fails"
            break
        failure = _execute(world, result.plan, definition.classical, learned, config, report)
        if failure is not None:
            report.failures.append(failure)
            retry = config.replan_after_failure if failure.classical else config.retry_learned
            if not retry:
                report.outcome, report.reason = Outcome.ACTION_FAILED, str(failure)
                break
    report.seconds = time.perf_counter() - start
    return report


def _redone(
    domain: Domain,
    instance: RobotTaskInstance,
    achieved: tuple[str, ...],
    plan: tuple[PlanAction, ...],
    learned: frozenset[str],
) -> tuple[str, ...]:
    """The tested facts that `plan`'s first learned action adds, if every one of them holds
    already (`achieved`); empty otherwise, or when it adds none."""
    first = next((a for a in plan if a.name in learned), None)
    if first is None:
        return ()
    tested = {fact.lower() for fact in instance.definition.achievements}
    adds = tuple(e.fact for e in ground_effects(domain, first) if e.added and e.fact in tested)
    holding = {fact.lower() for fact in achieved}
    return adds if adds and all(fact in holding for fact in adds) else ()


def plan_seed(seed: int, episode: int, plan: int) -> int:
    """The sampler seed of an episode's `plan`-th plan. Each plan draws its own samples: with
    one seed for all, a replan from nearly the same state drew the same goal configuration as
    the move that had just been blocked there. Each episode does too: with the seed of its
    plan's index alone, every episode drew the same sequence, so Coffee's pod went into the
    machine with the wrist at the same angle in 19 episodes of 20, and a change anywhere in
    the samplers turned every handoff of a benchmark at once."""
    return int(np.random.SeedSequence((seed, episode, plan)).generate_state(1)[0])


def _lost(instance: RobotTaskInstance, poses: Mapping[str, Pose]) -> str:
    """Which object fell off the table, and where ("" if none): below the table's underside.
    (Not "outside the table's footprint": an object's origin can overhang the edge while the
    object lies on the table, as Tool Hang's frame, 18 cm long, does.)"""
    for name, pose in poses.items():
        if pose.xyz[2] < -instance.spec.table.thickness:
            x, y, z = pose.xyz
            return f"{name} fell off the table (at {x:.2f}, {y:.2f}, {z:.2f} m)"
    return ""


def _execute(
    world: PyBulletWorld,
    plan: tuple[PlanAction, ...],
    classical: Mapping[str, str],
    learned: LearnedHandler,
    config: RunConfig,
    report: RunReport,
) -> Failure | None:
    """Run `plan` up to and including its first learned section; the failure, if any.
    `classical`: each classical action's name -> its role."""
    for index, action in enumerate(plan):
        if action.name not in classical:
            # Learned actions in a row are one section (insert then close): all of it runs
            # before the replan that reads what it did, unless a part fails.
            section = list(itertools.takewhile(lambda a: a.name not in classical, plan[index:]))
            for k, following in enumerate(section):
                handoff = learned(world, following, last=k == len(section) - 1)
                report.handoffs.append(handoff)
                if not handoff.success:
                    reason = handoff.reason or "its effects do not hold"
                    return Failure(following.name, reason, classical=False)
            return None
        step = execute_classical(world, action, classical[action.name], config.execution)
        report.steps.append(step)
        if not step.done:
            return Failure(action.name, step.reason, classical=True)
    return None


def nominal_outcomes(
    instance: RobotTaskInstance, config: ExecutionConfig | None = None
) -> LearnedHandler:
    """A handler that skips each learned action by setting its nominal outcome."""
    from tamp.execution._nominal import apply_nominal_outcome

    controller = (config or ExecutionConfig()).controller

    def handle(world: PyBulletWorld, action: PlanAction, *, last: bool = True) -> Handoff:
        apply_nominal_outcome(world, instance, action, controller)
        return Handoff(action.name, action.args, True)

    return handle
