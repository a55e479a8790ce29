"""What a solve did, step by step, in a form a notebook can draw and JSON can hold."""

from __future__ import annotations

import enum
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np


class SolveStatus(enum.Enum):
    SOLVED = "solved"
    INFEASIBLE = "infeasible"
    """No plan exists with the streams as far as they could be explored within the limits."""
    TIMEOUT = "timeout"
    SEARCH_LIMIT = "search limit"
    """`SolveConfig.max_searches` optimistic searches were made without a plan."""
    BINDING_ERROR = "binding error"
    """No plan, and every stream call that failed raised: the bindings are broken."""


@dataclass(frozen=True)
class StreamCall:
    """One call of a stream instance (or a function or external predicate evaluation)."""

    stream: str
    inputs: tuple[str, ...]
    outputs: tuple[tuple[str, ...], ...]
    """The output tuples this call produced (object names); empty if it produced nothing."""
    seconds: float
    error: str = ""
    """The exception the binding raised, if any."""
    exhausted: bool = False

    @property
    def failed(self) -> bool:
        return not self.outputs


@dataclass
class SkeletonTrace:
    """An optimistic plan and its stream plan, and how far binding got."""

    index: int
    iteration: int
    actions: tuple[str, ...]
    stream_plan: tuple[str, ...]
    bound: int = 0
    """The most stream plan steps any of its bindings reached."""
    attempts: int = 0
    outcome: str = "queued"
    deferred: tuple[str, ...] = ()
    """The stream plan entries taken on trust (`SolveConfig.deferred_streams`)."""


@dataclass
class IterationTrace:
    index: int
    complexity_limit: int
    optimistic_facts: int
    optimistic_plan: tuple[str, ...] | None
    """None when the optimistic problem had no plan."""
    search_seconds: float
    grounded_actions: int = 0
    expansions: int = 0
    skeleton: int | None = None


@dataclass
class Trace:
    iterations: list[IterationTrace] = field(default_factory=list)
    skeletons: list[SkeletonTrace] = field(default_factory=list)
    calls: list[StreamCall] = field(default_factory=list)
    solutions: list[tuple[float, float]] = field(default_factory=list)
    """Each plan better than the ones before: (seconds into the solve, cost)."""
    seconds: dict[str, float] = field(default_factory=dict)
    """Wall time per phase: "instantiate", "search", "retrace", "sample", "validate", "total"."""

    def add_time(self, phase: str, seconds: float) -> None:
        self.seconds[phase] = self.seconds.get(phase, 0.0) + seconds

    def to_json(self) -> dict[str, Any]:
        return {
            "iterations": [
                vars(i) | {"optimistic_plan": i.optimistic_plan and list(i.optimistic_plan)}
                for i in self.iterations
            ],
            "skeletons": [
                vars(s)
                | {
                    "actions": list(s.actions),
                    "stream_plan": list(s.stream_plan),
                    "deferred": list(s.deferred),
                }
                for s in self.skeletons
            ],
            "calls": [
                {
                    "stream": c.stream,
                    "inputs": list(c.inputs),
                    "outputs": [list(o) for o in c.outputs],
                    "seconds": round(c.seconds, 6),
                    "error": c.error,
                    "exhausted": c.exhausted,
                }
                for c in self.calls
            ],
            "solutions": [[round(t, 6), c] for t, c in self.solutions],
            "seconds": {k: round(v, 6) for k, v in self.seconds.items()},
        }


@dataclass(frozen=True)
class Deferred:
    """The value of a stream output left uncomputed (`SolveConfig.deferred_streams`): only
    steps after an action the plan's user replans after needed it."""

    stream: str
    inputs: tuple[str, ...]
    """The instance's input objects, as the solve that deferred it named them."""
    output: str
    """The output parameter it stands for (``?t``)."""

    def __str__(self) -> str:
        return f"deferred {self.output} of {self.stream}({' '.join(self.inputs)})"


@dataclass(frozen=True)
class PlanAction:
    """An action of a solution: its arguments as object names and as their Python values."""

    name: str
    args: tuple[str, ...]
    values: tuple[Any, ...]

    def __str__(self) -> str:
        return f"({' '.join((self.name, *self.args))})"


@dataclass(frozen=True)
class SolveResult:
    status: SolveStatus
    plan: tuple[PlanAction, ...]
    cost: float | None
    trace: Trace
    reason: str = ""
    values: Mapping[str, Any] = field(default_factory=dict)
    """The value of every stream-made object in the plan, by name."""

    @property
    def solved(self) -> bool:
        return self.status is SolveStatus.SOLVED

    def to_json(self) -> dict[str, Any]:
        return {
            "status": self.status.value,
            "reason": self.reason,
            "cost": None if self.cost is None or math.isinf(self.cost) else self.cost,
            "plan": [{"action": a.name, "args": list(a.args)} for a in self.plan],
            "values": {name: jsonable(value) for name, value in self.values.items()},
            "trace": self.trace.to_json(),
        }


def jsonable(value: Any) -> Any:
    """A JSON-friendly rendering of a Python value (arrays and tuples become lists)."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, tuple | list):
        return [jsonable(v) for v in value]
    if isinstance(value, Mapping):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, str | int | float | bool) or value is None:
        return value
    return repr(value)
