"""OMPL's geometric planners through the ``ompl`` wheel (2.x, nanobind bindings).

OMPL plans in scaled coordinates (joint i times its weight), so its Euclidean metric and its
motion-checking resolution are the space's, in metres. Measured facts the code depends on: the
validity callback must return a Python ``bool`` (a NumPy bool crashes ``solve()``); ``solve()``
holds the GIL; segments are checked by a Python motion validator, the problem's way; OMPL's random generator is process-wide, so each query reseeds it from the
caller's generator (OMPL logs an error for that, which is silenced for the call).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from tamp.motion._budget import Budget
from tamp.motion._space import Array, MotionProblem

if TYPE_CHECKING:  # _backends imports this module when OMPL is asked for
    from tamp.motion._backends import Backend

_PLANNERS: dict[str, Callable[[Any], Any]] = {
    "rrt-connect": og.RRTConnect,
    "rrt": og.RRT,
    "rrt-star": og.RRTstar,
    "informed-rrt-star": og.InformedRRTstar,
    "bit-star": og.BITstar,
    "prm": og.PRM,
    "prm-star": og.PRMstar,
    "kpiece": og.KPIECE1,
    "bkpiece": og.BKPIECE1,
    "lbkpiece": og.LBKPIECE1,
    "fmt": og.FMT,
    "bfmt": og.BFMT,
}


@contextmanager
def _quiet() -> Iterator[None]:
    previous = ou.getLogLevel()
    ou.setLogLevel(ou.LogLevel.LOG_NONE)
    try:
        yield
    finally:
        ou.setLogLevel(previous)


def ompl_backend(name: str) -> Backend:
    make = _PLANNERS[name]

    def plan(
        problem: MotionProblem,
        start: Array,
        goal: Array,
        *,
        budget: Budget,
        max_step: float | None,
        resolution: float,
        rng: np.random.Generator,
    ) -> list[Array] | None:
        # Seeded before anything is built: the planner and its samplers and neighbour structures
        # draw their seeds from the process-wide generator when they are made.
        with _quiet():
            ou.RNG.setSeed(int(rng.integers(1, 2**31 - 1)))
        space = problem.space
        weights = np.array(space.weights)
        n = space.dimension
        state_space = ob.RealVectorStateSpace(n)
        bounds = ob.RealVectorBounds(n)
        for i in range(n):
            bounds.setLow(i, space.lower[i] * weights[i])
            bounds.setHigh(i, space.upper[i] * weights[i])
        state_space.setBounds(bounds)
        information = ob.SpaceInformation(state_space)

        def unscale(state: Any) -> Array:
            q: Array = np.fromiter((state[i] for i in range(n)), float, n) / weights
            return q

        def valid(state: Any) -> bool:
            return bool(problem.valid(unscale(state)))

        class Segments(ob.MotionValidator):  # type: ignore[misc]
            # OMPL checks segments the problem's way (steps in sweep), so a path planned at
            # the verification resolution passes verification unchanged.
            def checkMotion(self, a: Any, b: Any, *last_valid: Any) -> bool:
                return bool(problem.segment_valid(unscale(a), unscale(b), resolution))

        information.setStateValidityChecker(valid)
        validator = Segments(information)
        information.setMotionValidator(validator)
        information.setup()
        setup = og.SimpleSetup(information)
        endpoints = []
        for q in (start, goal):
            state = state_space.allocState()
            for i in range(n):
                state[i] = float(q[i] * weights[i])
            endpoints.append(state)
        setup.setStartAndGoalStates(endpoints[0], endpoints[1])
        planner = make(information)
        if max_step is not None and hasattr(planner, "setRange"):
            planner.setRange(max_step)
        setup.setPlanner(planner)
        # A budget in checks is asked at every iteration, so it stops at the same one each run;
        # one in seconds stays in C++ (PRM asks it from a second thread, which cannot call
        # Python while solve() holds the GIL).
        if budget.counted:
            condition = ob.PlannerTerminationCondition(budget.spent)
        else:
            condition = max(budget.seconds_left(), 1e-3)
        with _quiet():
            status = setup.solve(condition)
        if (
            status.getStatus() != ob.PlannerStatus.EXACT_SOLUTION
            or not setup.haveExactSolutionPath()
        ):
            return None
        path = setup.getSolutionPath()
        states = [path.getState(k) for k in range(path.getStateCount())]
        result = [unscale(state) for state in states]
        # The path's ends are the query's exactly (scaling round trips lose a few ulps).
        result[0], result[-1] = start.copy(), goal.copy()
        return result

    return plan
