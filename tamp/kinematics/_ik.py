"""Inverse kinematics of the Panda's grasp frame with Drake's `InverseKinematics` and SNOPT.

A target is a grasp-frame pose X_WG. Each attempt solves position and orientation constraints
(within tolerances), the joint limits, and optionally a minimum distance to everything the
collision filters keep; the first attempt starts from the seed, later ones from random
configurations. Each attempt solves the plain problem first: if that fails the attempt is
over, and if its solution puts the gripper or the held object into the environment, the
target is blocked for every configuration and the call is over. A solution is accepted only
if the collision checker agrees (with the held object attached, which the optimisation does
not move).
"""

from __future__ import annotations

import enum
import functools
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from pydrake.math import RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.solvers import SnoptSolver, SolverOptions

from tamp.errors import require
from tamp.kinematics._collisions import Attachment, CollisionChecker
from tamp.kinematics._spheres import SphereArm
from worlds.pose import Pose
from worlds.robot import HAND_LINK, X_HandGrasp


class IkStatus(enum.Enum):
    SOLVED = "solved"
    NO_SOLUTION = "no solution"
    """No attempt (seed and restarts) gave a collision-free solution."""
    BLOCKED = "blocked"
    """The gripper, or the held object, at the target reaches into the environment: no arm
    configuration can help, so no more attempts are made."""


@dataclass(frozen=True)
class IkConfig:
    restarts: int = 8
    """Random initial guesses after the seed."""
    position_tolerance: float = 1e-3
    """Metres, per axis."""
    angle_tolerance: float = 0.01
    """Radians."""
    min_distance: float | None = 0.002
    """Minimum distance from the arm to the environment inside the optimisation; None for none."""
    padding: float = 0.0
    """Clearance the final collision check demands."""
    distance_iterations: int | None = 50
    """SNOPT's major iteration limit for the solve with the minimum-distance constraint; None
    for SNOPT's own (1000). Most of these solves fail, and without the limit a failure took up
    to 0.7 s; the successes nearly all take under 20 ms
    (docs/experiments.md, ik-iteration-limit)."""
    limit_margin: float = 0.0
    """Radians the solution keeps from every arm joint's limits (more than half a joint's range
    leaves nothing to solve in, and every solve fails)."""
    blocked_depth: float = 0.005
    """Metres the gripper or held object may reach into the environment at a reached target
    before the target counts as blocked. Above what the tolerances can shift them by (1 mm per
    axis and 0.01 rad at up to 20 cm from the grasp frame)."""

    def __post_init__(self) -> None:
        require(self.restarts >= 0, self, "restarts", "not negative")
        require(self.limit_margin >= 0, self, "limit_margin", "not negative")
        iterations = self.distance_iterations
        require(iterations is None or iterations >= 1, self, "distance_iterations", "at least 1")


@dataclass(frozen=True)
class IkResult:
    status: IkStatus
    q: tuple[float, ...]
    """The arm's seven joint positions (empty without a solution)."""
    attempts: int
    seconds: float

    @property
    def solved(self) -> bool:
        return self.status is IkStatus.SOLVED


class Kinematics:
    """IK and FK for one `DrakeWorld`, sharing its collision checker."""

    def __init__(self, checker: CollisionChecker) -> None:
        self.checker = checker
        self.world = checker.world
        plant = self.world.plant
        self._hand = plant.GetFrameByName(HAND_LINK, self.world.robot)
        self._arm = self.world.arm_indices()
        lower = plant.GetPositionLowerLimits()
        upper = plant.GetPositionUpperLimits()
        self.lower = np.array([lower[i] for i in self._arm])
        self.upper = np.array([upper[i] for i in self._arm])
        self._solver = SnoptSolver()
        self._X_BW = self.world.spec.robot.base.inverse()

    @functools.cached_property
    def spheres(self) -> SphereArm:
        """The arm as spheres, for batched collision checks (fitted on first use: seconds)."""
        return SphereArm(self.checker)

    def forward(self, q: Sequence[float]) -> Pose:
        """X_WG: the grasp frame at arm configuration `q` (world state restored)."""
        with self.world.preserved():
            return self.checker.grasp_pose(q)

    def solve(
        self,
        X_WG: Pose,
        rng: np.random.Generator,
        *,
        seed: Sequence[float] | None = None,
        attachment: Attachment | None = None,
        ignore: Sequence[str] = (),
        config: IkConfig | None = None,
    ) -> IkResult:
        """An arm configuration putting the grasp frame at `X_WG`, free of collisions while
        holding `attachment` and ignoring `ignore` against the gripper."""
        config = config or IkConfig()
        start = time.perf_counter()
        world, plant = self.world, self.world.plant
        held = [attachment.body] if attachment is not None else []
        with world.preserved():
            current = plant.GetPositions(world.plant_context).copy()
            initial = np.array(seed if seed is not None else current[self._arm], dtype=float)
            for attempt in range(config.restarts + 1):
                guess = current.copy()
                guess[self._arm] = initial if attempt == 0 else self._restart(X_WG, attempt, rng)
                # The optimiser cannot carry the held object: it ignores it, and the check after
                # carries it along.
                with self.checker.without(held), self.checker.holding(None, ignore):
                    plain = self._attempt(X_WG, current, guess, config, None)
                plant.SetPositions(world.plant_context, current)
                if plain is None:
                    # Out of reach from this guess even without obstacles, so (nearly always)
                    # with them: the constrained solve failed in 85 ms, the plain one in 5 ms.
                    # It costs 1 % of reachable targets (benchmarks/kinematics.py) and saves
                    # 15-30 % of Coffee Preparation's first plans.
                    continue
                with self.checker.holding(attachment, ignore):
                    if not self.checker.colliding(q=plain, attachment=attachment):
                        depth = 0.0
                    else:
                        depth = self.checker.gripper_penetration(plain, attachment)
                plant.SetPositions(world.plant_context, current)
                if depth > config.blocked_depth:
                    return IkResult(IkStatus.BLOCKED, (), attempt + 1, time.perf_counter() - start)
                if depth == 0.0 and config.min_distance is not None:
                    # Already clear by the distance the constrained solve would impose: that
                    # solve (85 ms, against 5 ms for the plain one) has nothing to add.
                    with self.checker.holding(attachment, ignore):
                        clear = not self.checker.colliding(
                            plain, attachment, max(config.padding, config.min_distance)
                        )
                    plant.SetPositions(world.plant_context, current)
                    if clear:
                        return IkResult(
                            IkStatus.SOLVED, plain, attempt + 1, time.perf_counter() - start
                        )
                # The distance constraint keeps a clearance the plain solution may lack, and
                # sometimes stalls SNOPT from a colliding guess where the plain problem converges
                # to a free solution; the checker judges both.
                candidates = [plain]
                if config.min_distance is not None:
                    with self.checker.without(held), self.checker.holding(None, ignore):
                        q = self._attempt(X_WG, current, guess, config, config.min_distance)
                    plant.SetPositions(world.plant_context, current)
                    if q is not None:
                        candidates.insert(0, q)
                for q in candidates:
                    with self.checker.holding(attachment, ignore):
                        free = not self.checker.colliding(q, attachment, config.padding)
                    plant.SetPositions(world.plant_context, current)
                    if free:
                        return IkResult(
                            IkStatus.SOLVED, q, attempt + 1, time.perf_counter() - start
                        )
        return IkResult(IkStatus.NO_SOLUTION, (), config.restarts + 1, time.perf_counter() - start)

    def _restart(self, X_WG: Pose, attempt: int, rng: np.random.Generator) -> np.ndarray:
        """A random guess; every other one turns the base joint towards the target, where
        uniform guesses rarely look for targets behind the robot."""
        guess = rng.uniform(self.lower, self.upper)
        if attempt % 2 == 1:
            x, y, _ = self._X_BW.transform(X_WG.xyz)
            azimuth = math.atan2(y, x) + rng.normal(0.0, 0.2)
            guess[0] = float(np.clip(azimuth, self.lower[0], self.upper[0]))
        return guess

    def _attempt(
        self,
        X_WG: Pose,
        current: np.ndarray,
        guess: np.ndarray,
        config: IkConfig,
        min_distance: float | None,
    ) -> tuple[float, ...] | None:
        world, plant = self.world, self.world.plant
        ik = InverseKinematics(plant, world.plant_context, with_joint_limits=True)
        variables = ik.q()
        target = np.array(X_WG.xyz)
        tolerance = np.full(3, config.position_tolerance)
        ik.AddPositionConstraint(
            self._hand,
            np.array(X_HandGrasp.xyz),
            plant.world_frame(),
            target - tolerance,
            target + tolerance,
        )
        ik.AddOrientationConstraint(
            self._hand,
            RotationMatrix(),
            plant.world_frame(),
            RotationMatrix(X_WG.rotation()),
            config.angle_tolerance,
        )
        if min_distance is not None:
            ik.AddMinimumDistanceLowerBoundConstraint(min_distance, 0.01)
        program = ik.get_mutable_prog()
        others = [i for i in range(len(current)) if i not in self._arm]
        if config.limit_margin > 0:
            program.AddBoundingBoxConstraint(
                self.lower + config.limit_margin,
                self.upper - config.limit_margin,
                variables[self._arm],
            )
        if others:  # everything but the arm stays where it is
            program.AddBoundingBoxConstraint(current[others], current[others], variables[others])
        program.SetInitialGuess(variables, guess)
        options = SolverOptions()
        if min_distance is not None and config.distance_iterations is not None:
            options.SetOption(
                SnoptSolver.id(), "Major iterations limit", config.distance_iterations
            )
        result = self._solver.Solve(program, None, options)
        if not result.is_success():
            return None
        solution = result.GetSolution(variables)
        return tuple(float(solution[i]) for i in self._arm)
