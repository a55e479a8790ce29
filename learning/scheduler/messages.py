"""What the scheduler and its TAMP workers say to each other.

Each worker has its own link to the scheduler. The worker sends `SectionReady` (or `WorkerError`);
the scheduler answers `Accept` or `Reject`, then, section accepted, one `Act` per control step,
each answered with a `Transition`. Every message names the worker that sent it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from skills.observation import Observation


@dataclass(frozen=True)
class SectionReady:
    """A worker has planned its way to a handoff section of the trained action and waits."""

    worker: int
    """The worker's number (unique among every worker the scheduler started)."""
    section: int
    """Which handoff of the episode this is (0 for the first learned section the plan meets,
    counting the sections of other actions too)."""
    episode: int
    """The worker's episode count."""
    seed: int
    """The episode's seed (its initial state and the other skills' noise)."""
    observation: Observation
    planning_seconds: float
    """Wall time since the worker was last told what to do: planning, classical execution and
    other actions' sections (the T of the paper's efficiency remark)."""
    sent: float
    """`time.time()` when it was sent: the status queue is first come, first served."""
    play: int = 0
    """Which play of this start it is (0: as TAMP delivered it; `SchedulerConfig.repeats`)."""


@dataclass(frozen=True)
class WorkerError:
    """A worker failed outside anything the learner did (a planner exception, a physics
    blow-up) and is exiting."""

    worker: int
    error: str
    """The traceback."""


@dataclass(frozen=True)
class Transition:
    """The answer to one `Act`."""

    worker: int
    observation: Observation
    reward: float
    """1.0 exactly when the action's effects hold after the step (sparse)."""
    terminated: bool
    """The effects hold: the section is solved."""
    truncated: bool
    """The section stopped unsolved: its step limit, or an action that is not finite 7-D."""
    reason: str = ""


@dataclass(frozen=True)
class Accept:
    """Run the section with the learner's actions."""


@dataclass(frozen=True)
class Reject:
    """Drop the section and start a new episode."""


@dataclass(frozen=True)
class Abandon:
    """The learner stopped mid-section (a reset): end the episode, answer nothing."""


@dataclass(frozen=True)
class Act:
    action: NDArray[np.float64] = field(repr=False)


Command = Accept | Reject | Abandon | Act
