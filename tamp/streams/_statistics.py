"""What the solve has learnt about each stream, and the effort that makes of an instance.

A stream's record counts its calls, the calls that gave something (a new output tuple, or a test
that held), the output tuples, the seconds and the errors. Its success rate is estimated with one
imagined success (PDDLStream's prior): an unknown stream is assumed to work, and each failure
lowers the estimate. An instance's own record refines its stream's rate, which counts as two
calls of prior: a sampler that has failed ten times on these inputs is unlikely to succeed on the
eleventh, whatever the stream does elsewhere.

The *effort* of an optimistic instance is what using it is expected to cost beyond one call: the
expected number of calls until it succeeds, each weighed by its time against an optimistic
search's, minus one. It is 0 for a stream that always succeeds at no cost, (1 - p) / p for one
that succeeds with probability p, and it grows as an instance keeps failing (`instance_effort`).
The optimistic planner pays it as a cost; the binding queue orders skeletons by what remains.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

PRIOR_CALLS = 2.0
"""How many calls of its stream's rate an instance's estimate starts from."""


@dataclass
class StreamStatistics:
    """One stream's record in one solve."""

    calls: int = 0
    successes: int = 0
    """Calls that gave at least one new output tuple (for a test: calls that held)."""
    outputs: int = 0
    seconds: float = 0.0
    errors: int = 0
    """Calls whose binding raised."""

    def record(self, produced: int, seconds: float, error: bool) -> None:
        self.calls += 1
        self.successes += produced > 0
        self.outputs += produced
        self.seconds += seconds
        self.errors += error

    @property
    def p_success(self) -> float:
        """The estimated chance that a call gives something (one imagined success as prior)."""
        return (self.successes + 1) / (self.calls + 1)

    @property
    def mean_seconds(self) -> float:
        return self.seconds / self.calls if self.calls else 0.0

    def to_json(self) -> dict[str, float]:
        return {
            "calls": self.calls,
            "successes": self.successes,
            "outputs": self.outputs,
            "seconds": round(self.seconds, 6),
            "errors": self.errors,
            "p_success": round(self.p_success, 4),
        }


def instance_effort(
    stream: StreamStatistics, calls: int, successes: int, search_seconds: float
) -> float:
    """The effort of an instance called `calls` times, `successes` of them with a result, of a
    stream with record `stream`, when an optimistic search takes `search_seconds`."""
    p = (successes + PRIOR_CALLS * stream.p_success) / (calls + PRIOR_CALLS)
    if p <= 0:
        return math.inf
    # Searches of a few milliseconds would make every call's overhead look like a failure.
    per_call = 1.0 + stream.mean_seconds / max(search_seconds, 0.01)
    return max(per_call / p - 1.0, 0.0)
