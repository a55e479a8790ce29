"""The scheduler (the paper's Algorithm 2): TAMP workers plan side by side and queue up at
handoff sections; the scheduler pops the status queue, asks its strategy whether to take the
section, and either sends the worker back to plan or lets the learner play the section. To the
learner it is one Gymnasium environment, single-threaded on its side:

    with TampScheduler(SchedulerConfig(task="square", workers=2)) as env:
        observation, info = env.reset()
        while ...:
            observation, reward, terminated, truncated, info = env.step(policy(observation))

An episode is one handoff section. A worker that crashes or hangs is replaced; the episode it
was playing ends truncated with ``info["discarded"]`` set, and holds no usable transitions
(`learning.scheduler.rollout` leaves such episodes out of the replay buffer).
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from learning.scheduler.backend import (
    Backend,
    LinkBroken,
    SchedulerEnd,
    WorkerHandle,
    make_backend,
)
from learning.scheduler.config import SchedulerConfig
from learning.scheduler.messages import (
    Abandon,
    Accept,
    Act,
    Command,
    Reject,
    SectionReady,
    Transition,
    WorkerError,
)
from learning.scheduler.strategy import SamplingStrategy, make_strategy
from learning.scheduler.worker import run_worker
from skills.control import ACTION_DIM
from skills.observation import Observation
from tamp.errors import SchedulerError, TampError
from tamp.tasks import load_task

_POLL = 0.5
"""Seconds between liveness checks while waiting on a queue."""


@dataclass
class SchedulerStats:
    """What the scheduler has done so far."""

    accepted: Counter[int] = field(default_factory=Counter)
    """Section id -> sections the learner got."""
    rejected: Counter[int] = field(default_factory=Counter)
    solved: Counter[int] = field(default_factory=Counter)
    frames: int = 0
    """Learner steps."""
    crashed: int = 0
    """Workers that died or reported an error."""
    hung: int = 0
    """Workers that stopped answering and were killed."""
    replaced: int = 0
    discarded: int = 0
    """Learner episodes cut short by a failed worker."""
    planning_seconds: list[float] = field(default_factory=list)
    """Each accepted section's T: the worker's time from its last command to the section."""
    errors: list[str] = field(default_factory=list)
    """The failed workers' last words (tracebacks or what was seen)."""


@dataclass
class _Slot:
    number: int
    handle: WorkerHandle
    link: SchedulerEnd
    deadline: float
    """When the worker counts as hung if it has not answered."""


class TampScheduler(gymnasium.Env[dict[str, Any], NDArray[np.float32]]):
    """One handoff section of `config.action` per episode, from whichever worker is ready first.

    The constructor starts the workers and waits for the first section, which fixes the
    observation space (a Dict of the skill's observation entries)."""

    metadata: dict[str, Any] = {"render_modes": []}  # noqa: RUF012 (gymnasium's attribute)

    def __init__(
        self,
        config: SchedulerConfig | None = None,
        strategy: SamplingStrategy | None = None,
        backend: Backend | None = None,
    ) -> None:
        self.config = config = config or SchedulerConfig()
        try:
            definition = load_task(config.task)
        except TampError as error:
            raise SchedulerError(str(error)) from None
        self.action = config.action or definition.learned[0]
        if self.action not in definition.learned:
            raise SchedulerError(
                f"{config.task} has no learned action {self.action!r} "
                f"(learned: {', '.join(definition.learned)})"
            )
        if config.fill != "scripted" and not Path(config.fill).is_dir():
            raise SchedulerError(
                f"fill {config.fill!r}: neither 'scripted' nor a folder of policies"
            )
        self.strategy = strategy or make_strategy(config.strategy, config.threshold, config.window)
        self.backend = backend or make_backend(config.backend)
        self.stats = SchedulerStats()
        self.action_space = spaces.Box(-1.0, 1.0, (ACTION_DIM,), np.float32)
        self._slots: dict[int, _Slot] = {}
        self._numbers = 0
        self._waiting: dict[int, SectionReady] = {}
        """The status queue: worker number -> the section it waits at (one each at most)."""
        self._current: SectionReady | None = None
        try:
            for index in range(config.workers):
                self._slots[index] = self._start(index)
            first = self._first_ready()
        except BaseException:
            self.close()
            raise
        self.observation_space = spaces.Dict(
            {key: _box(value) for key, value in first.observation.items()}
        )

    @property
    def workers(self) -> dict[int, WorkerHandle]:
        """Worker number -> its handle, for every live worker."""
        return {slot.number: slot.handle for slot in self._slots.values()}

    @property
    def current(self) -> SectionReady | None:
        """The section the learner is playing (None between sections)."""
        return self._current

    # --- the Gymnasium interface -----------------------------------------------------------

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Observation, dict[str, Any]]:
        """The next accepted section's first observation. A section in progress is abandoned
        (its worker starts a new episode). `seed` is ignored: the workers' episodes are seeded
        from the RL training range (`SchedulerConfig.first_episode`)."""
        if self._current is not None:
            self._command(self._current.worker, Abandon())
            self._current = None
        while True:
            ready = self._first_ready()
            del self._waiting[ready.worker]
            if not self.strategy.accepts(ready.section):
                self.stats.rejected[ready.section] += 1
                self._command(ready.worker, Reject())
            elif self._command(ready.worker, Accept()):
                break
        self.stats.accepted[ready.section] += 1
        self.stats.planning_seconds.append(ready.planning_seconds)
        self._current = ready
        return ready.observation, _info(ready)

    def step(self, action: NDArray[Any]) -> tuple[Observation, float, bool, bool, dict[str, Any]]:
        current = self._current
        if current is None:
            raise SchedulerError("step() before reset(), or after the section ended")
        self._command(current.worker, Act(np.asarray(action, dtype=np.float64)))
        self.stats.frames += 1
        answer = self._answer(current.worker)
        if answer is None:  # the worker failed: the episode is lost
            self._current = None
            self.stats.discarded += 1
            info = _info(current) | {"discarded": True, "reason": "the worker failed"}
            return current.observation, 0.0, False, True, info
        info = _info(current) | {"reason": answer.reason}
        if answer.terminated or answer.truncated:
            self._current = None
            self._expect(current.worker, self.config.section_timeout)  # it plans again
            self.strategy.record(current.section, answer.terminated)
            self.stats.solved[current.section] += answer.terminated
        return answer.observation, answer.reward, answer.terminated, answer.truncated, info

    def close(self) -> None:
        for slot in self._slots.values():
            slot.handle.kill()
        self._slots.clear()
        self.backend.close()

    # --- workers --------------------------------------------------------------------------

    def _start(self, index: int) -> _Slot:
        number, self._numbers = self._numbers, self._numbers + 1
        worker_end, scheduler_end = self.backend.link()
        handle = self.backend.start(run_worker, (number, self.config, worker_end))
        deadline = time.monotonic() + self.config.section_timeout
        return _Slot(number, handle, scheduler_end, deadline)

    def _slot(self, number: int) -> tuple[int, _Slot] | None:
        for index, slot in self._slots.items():
            if slot.number == number:
                return index, slot
        return None

    def _command(self, number: int, command: Command) -> bool:
        """Send `command` to worker `number`; False if the worker is gone (and replaced)."""
        found = self._slot(number)
        if found is None:
            return False
        try:
            found[1].link.send(command)
        except LinkBroken:
            self._fail(number, "the worker process died", hung=False)
            return False
        step = isinstance(command, Act)
        self._expect(number, self.config.step_timeout if step else self.config.section_timeout)
        return True

    def _expect(self, number: int, seconds: float) -> None:
        """Worker `number` counts as hung if it has not answered within `seconds`."""
        found = self._slot(number)
        if found is not None:
            found[1].deadline = time.monotonic() + seconds

    def _first_ready(self) -> SectionReady:
        """The section that has waited longest (first come, first served), once there is one."""
        while not self._waiting:
            self._poll(_POLL)
        return min(self._waiting.values(), key=lambda ready: ready.sent)

    def _poll(self, timeout: float) -> None:
        """Take in what the workers between sections have sent; check on the silent ones."""
        playing = self._current.worker if self._current is not None else None
        slots = [slot for slot in self._slots.values() if slot.number != playing]
        ready = self.backend.wait([slot.link for slot in slots], timeout)
        for slot in slots:
            if not any(end is slot.link for end in ready):
                continue
            try:
                message = slot.link.recv(0.0)
            except LinkBroken:
                self._fail(slot.number, "the worker process died", hung=False)
                continue
            if isinstance(message, WorkerError):
                self._fail(slot.number, message.error, hung=False)
            elif isinstance(message, SectionReady):
                self._waiting[slot.number] = message
                self._expect(slot.number, float("inf"))  # waiting on us, not hung
        self._check_workers()

    def _answer(self, number: int) -> Transition | None:
        """Worker `number`'s answer to the last step; None if it failed first."""
        while True:
            found = self._slot(number)
            if found is None:
                return None
            try:
                message = found[1].link.recv(_POLL)
            except LinkBroken:
                self._fail(number, "the worker process died", hung=False)
                return None
            if isinstance(message, Transition):
                return message
            if isinstance(message, WorkerError):
                self._fail(number, message.error, hung=False)
                return None
            self._check_workers()

    def _check_workers(self) -> None:
        now = time.monotonic()
        for slot in list(self._slots.values()):
            if not slot.handle.alive():
                self._fail(slot.number, "the worker process died", hung=False)
            elif now > slot.deadline:
                self._fail(slot.number, "the worker stopped answering", hung=True)

    def _fail(self, number: int, error: str, hung: bool) -> None:
        """Replace worker `number` (a no-op if it already was)."""
        found = self._slot(number)
        if found is None:
            return
        index, slot = found
        slot.handle.kill()
        self._waiting.pop(number, None)
        if hung:
            self.stats.hung += 1
        else:
            self.stats.crashed += 1
        self.stats.errors.append(f"worker {number}: {error}")
        if self.stats.replaced >= self.config.max_restarts:
            raise SchedulerError(
                f"{self.stats.replaced} workers replaced, the limit; "
                f"the last failure: worker {number}: {error}"
            )
        self.stats.replaced += 1
        self._slots[index] = self._start(index)


def _box(value: NDArray[Any]) -> spaces.Box:
    if value.dtype == np.uint8:
        return spaces.Box(0, 255, value.shape, np.uint8)
    return spaces.Box(-np.inf, np.inf, value.shape, np.float32)


def _info(ready: SectionReady) -> dict[str, Any]:
    return {
        "worker": ready.worker,
        "section": ready.section,
        "episode": ready.episode,
        "seed": ready.seed,
        "play": ready.play,
        "planning_seconds": ready.planning_seconds,
    }
