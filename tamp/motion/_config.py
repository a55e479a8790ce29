"""Options of `plan_motion`."""

from __future__ import annotations

from dataclasses import dataclass

from tamp.errors import require

PLANNERS = (
    "rrt-connect",
    "rrt",
    "rrt-star",
    "informed-rrt-star",
    "bit-star",
    "prm",
    "prm-star",
    "kpiece",
    "bkpiece",
    "lbkpiece",
    "fmt",
    "bfmt",
    "plain-rrt-connect",
)
"""Planner names: OMPL's (through the ``ompl`` wheel) and ``plain-rrt-connect``, this package's
own RRT-Connect in NumPy over the same injected functions (the comparison baseline, and the
baseline). Every backend returns the same path for the same generator when the budget is
counted in checks (`MotionConfig.max_checks`)."""

_THREADED = ("prm", "prm-star")
"""OMPL planners that check their termination condition from a thread of their own."""


@dataclass(frozen=True)
class MotionConfig:
    planner: str = "rrt-connect"
    """One of `PLANNERS`."""
    timeout: float = 5.0
    """Seconds for the whole query, planning and post-processing (unless `max_checks` is set)."""
    max_checks: int | None = None
    """Validity checks for the whole query in place of `timeout`'s seconds: the budget then
    runs out at the same point of the same query however loaded the machine is, so a seeded
    query returns the same path (or the same failure) on every run. None to count seconds."""
    range: float | None = 0.5
    """The planner's longest extension, in metres of sweep (None for the planner's default)."""
    resolution: float = 0.02
    """Checking step while planning and shortcutting, metres of sweep: fast, not exact."""
    verify_resolution: float = 0.01
    """Checking step of the final re-validation, metres of sweep: no robot point moves further
    between two checks, so nothing thicker is tunnelled through."""
    screen: bool = False
    """Plan on the problem's screen where it has one (the arm as spheres against the scene as
    boxes, checked in batches: `tamp.kinematics.SphereChecker`), then verify the path with
    the exact check, planning on that if the screened path does not verify."""
    try_direct: bool = True
    """Try the straight segment before calling the planner (most tabletop queries are one)."""
    shortcuts: int = 40
    """Random shortcut attempts after planning (0 for the planner's raw path)."""
    smoothing_ratio: float = 1.0
    """Shortcutting stops after this multiple of the validity checks the planner spent (or 500
    checks, if more): with a slow check (a holding motion's clearance) 40 attempts took 2 s
    after a 0.1 s plan. Counted in checks, not seconds, so a query gives the same path
    however loaded the machine is."""

    start_escape: float = 0.04
    """A start in collision may be left by one straight, unchecked segment to a free
    configuration at most this far in sweep (metres; 0 to refuse such a start), as MoveIt's
    FixStartStateCollision does. An arm that a blocked motion left touching what blocked it
    starts in collision; refusing it made every motion from there fail, and the planner
    sampled goals until its time ran out."""
    escape_attempts: int = 30
    """Random escape directions tried at each of a quarter, a half and all of `start_escape`,
    after each joint alone, both ways."""
    self_escape: float = 0.4
    """Metres of sweep a start that collides with the arm itself only may travel to a free
    configuration, along a segment checked against everything else (`MotionProblem.self_free`;
    0 to refuse). Closed-loop skills fold the wrist onto the forearm, which the simulator does
    not prevent; one joint frees it, often further than `start_escape` allows unchecked. A
    failed Tool Hang insertion left the wrist 4 cm into link 5, 0.3 m of sweep from free."""

    def __post_init__(self) -> None:
        for option in ("start_escape", "escape_attempts", "self_escape", "smoothing_ratio"):
            require(getattr(self, option) >= 0, self, option, "not negative")
        require(self.planner in PLANNERS, self, "planner", f"one of {', '.join(PLANNERS)}")
        checks = self.max_checks
        require(checks is None or checks >= 1, self, "max_checks", "at least 1, or None")
        require(
            checks is None or self.planner not in _THREADED,
            self,
            "max_checks",
            f"cannot stop {self.planner}: OMPL asks its termination from a second thread, which"
            " cannot call Python while solve() holds the GIL",
        )
        for option in ("timeout", "resolution", "verify_resolution"):
            require(getattr(self, option) > 0, self, option, "positive")
        require(self.range is None or self.range > 0, self, "range", "positive, or None")
