"""The options of one stream-planning solve, in one place."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from tamp.errors import require
from tamp.search import PlannerConfig

ALGORITHMS = ("adaptive", "focused", "incremental")


@dataclass(frozen=True)
class SolveConfig:
    algorithm: str = "adaptive"
    """``adaptive`` (a queue of skeletons, search and sampling interleaved), ``focused`` (bind
    each optimistic plan once, then replan) or ``incremental`` (sample everything level by level,
    then plan on real values only)."""
    timeout: float = 60.0
    """Seconds for the whole solve."""
    max_skeletons: int | None = None
    """Most skeletons kept in the adaptive queue (the oldest are dropped); None for no limit."""
    search_sample_ratio: float = 1.0
    """Seconds of sampling queued skeletons per second of optimistic search (adaptive), for
    rounds in which no binding got further than before (after one that did, it samples on);
    in focused, seconds of calling again an instance that gave nothing but may give more."""
    round_attempts: int | None = None
    """Binding attempts per round of sampling in place of `search_sample_ratio`'s seconds
    (adaptive; in focused, calls again of an instance that gave nothing): the rounds then end at the same points on every run, so a seeded solve whose
    streams are deterministic (motion budgets in checks, `MotionConfig.max_checks`) gives the
    same plan however loaded the machine is; `timeout` stays a safety stop. None to time them."""
    max_searches: int | None = None
    """Optimistic searches for the whole solve, the counted counterpart of `timeout`: a solve
    that finds no plan stops after the same work on every run, however loaded the machine is
    (a solve that fails spends its time searching at ever higher complexities, a few binding
    attempts between searches). None to stop on `timeout` alone."""
    stall_attempts_per_stream: int = 20
    """Adaptive sets a skeleton aside after this many attempts per stream plan entry without any
    of its bindings getting further than before."""
    initial_complexity: int = 0
    """The first complexity limit of optimistic instantiation."""
    max_complexity: int = 64
    """The limit is not raised past this: beyond it the problem is reported infeasible."""
    unit_costs: bool = False
    """Plan for the fewest actions instead of the least cost."""
    success_cost: float = math.inf
    """Return the first plan whose cost is at most this; until then, keep improving while time
    remains (the default, infinity, returns the first plan found)."""
    effort_weight: float = 1.0
    """What one unit of stream effort (an expected failed call, `tamp.streams._statistics`) costs
    in the optimistic search, in action-cost units (in plan steps while searching by length);
    0 plans as if every stream always succeeded."""
    effort_threshold: float = 0.5
    """Optimistic results of less effort are free facts; the others are paid for by stream
    actions (a rate of success of 2/3 or less, for a stream whose calls are cheap)."""
    seed: int = 0
    """Seeds the ``numpy.random.Generator`` passed to bindings that take ``rng``."""
    shared_placeholders: bool = True
    """Begin with one set of optimistic outputs per stream, shared by all its instances (as
    PDDLStream does), which keeps the optimistic problem small; a stream whose shared outputs an
    optimistic plan uses for two things gets one set per instance from then on."""
    isolate_bindings: bool = False
    """Run the bindings in a forked worker process (Linux), killed at the time limit: needed
    only for bindings that spend long in native code holding the interpreter, which nothing
    else can interrupt (a Python binding that sleeps or loops is stopped anyway, shortly after
    `timeout`). Inputs and outputs must pickle; calls cost a round trip each."""
    report_binding_errors: bool = True
    """Print each distinct error a binding raises to stderr, the first time it occurs."""
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    """The symbolic planner used on the optimistic problems."""
    deferred_streams: frozenset[str] = frozenset()
    """Streams taken on trust where only the steps after the first `replan_after` action need
    their results (adaptive and focused): the outputs are `Deferred` values and the certified
    facts hold in that plan alone. Whoever runs the plan replans after that action, so those
    steps are never run as planned; a motion planned for them was wasted (PDDLStream defers
    streams so for online replanning). A result that a function, an external predicate or a
    computed stream reads is always computed; one read only by deferred results is deferred
    with them."""
    replan_after: frozenset[str] = frozenset()
    """Actions after which the plan's user plans again from what it observes (the learned,
    stochastic ones)."""

    def __post_init__(self) -> None:
        require(self.algorithm in ALGORITHMS, self, "algorithm", f"one of {', '.join(ALGORITHMS)}")
        require(self.timeout > 0, self, "timeout", "positive")
        require(self.search_sample_ratio >= 0, self, "search_sample_ratio", "not negative")
        require(self.effort_weight >= 0, self, "effort_weight", "not negative")
        require(self.effort_threshold >= 0, self, "effort_threshold", "not negative")
        for option in ("round_attempts", "max_searches", "max_skeletons"):
            value = getattr(self, option)
            require(value is None or value >= 1, self, option, "at least 1, or None")
