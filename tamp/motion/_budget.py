"""What a motion query may still spend: seconds on the clock, validity checks, or both."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace

from tamp.motion._space import MotionProblem


@dataclass(frozen=True)
class Budget:
    """Spent once `time.perf_counter()` reaches `deadline` or the problem's check count reaches
    `check_limit`, whichever comes first. A budget counted in checks alone
    (`deadline` infinite) ends at the same point of the same query on any machine under any
    load: with the same generator, the query returns the same path."""

    problem: MotionProblem
    deadline: float = math.inf
    check_limit: float = math.inf

    @classmethod
    def of(cls, problem: MotionProblem, seconds: float, checks: int | None) -> Budget:
        """`checks` validity checks from now if given (the clock then does not count), else
        `seconds` from now."""
        if checks is not None:
            return cls(problem, check_limit=problem.checks + checks)
        return cls(problem, deadline=time.perf_counter() + seconds)

    @property
    def counted(self) -> bool:
        """Whether the clock plays no part."""
        return math.isinf(self.deadline)

    def seconds_left(self) -> float:
        return self.deadline - time.perf_counter()

    def spent(self) -> bool:
        return self.problem.checks >= self.check_limit or time.perf_counter() >= self.deadline

    def at_most(self, checks: int) -> Budget:
        """This budget, also ending after `checks` more checks."""
        return replace(self, check_limit=min(self.check_limit, self.problem.checks + checks))
