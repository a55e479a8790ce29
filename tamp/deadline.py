"""Time limits that every stage checks cooperatively."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from tamp.errors import DeadlineExceeded


@dataclass(frozen=True)
class Deadline:
    """A point in `time.monotonic()` time after which work must stop."""

    at: float = math.inf

    @classmethod
    def after(cls, seconds: float | None) -> Deadline:
        return cls(math.inf if seconds is None else time.monotonic() + seconds)

    def remaining(self) -> float:
        return self.at - time.monotonic()

    def expired(self) -> bool:
        return time.monotonic() >= self.at

    def check(self) -> None:
        """Raise `DeadlineExceeded` if the time is up."""
        if time.monotonic() >= self.at:
            raise DeadlineExceeded("the time limit was reached")
