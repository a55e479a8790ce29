"""Where TAMP workers run: local processes (the default) or Ray tasks on a cluster.

A backend starts workers and gives each one a link to the scheduler: a two-way message channel
with exactly one process at each end. There is no queue shared between workers, on purpose: a
worker killed while writing to a shared `multiprocessing.Queue` leaves its lock taken, and every
other worker blocks on it for ever; a killed worker can only break its own link. The scheduler
keeps the status queue itself, from what the links deliver. Workers are processes, never
threads: the planner holds the GIL.

    LocalBackend()                  # multiprocessing, spawned processes, nothing to set up
    RayBackend(address="auto")      # joins a running cluster; pip install '.[ray]'
"""

from __future__ import annotations

import multiprocessing
import time
from collections.abc import Callable, Sequence
from multiprocessing.connection import wait
from typing import Any, Protocol


class LinkBroken(Exception):
    """The other end of a link is gone (its process died)."""


class WorkerEnd(Protocol):
    def send(self, message: Any) -> None: ...

    def recv(self) -> Any:
        """The next message, waiting for it as long as it takes."""
        ...


class SchedulerEnd(Protocol):
    def send(self, message: Any) -> None: ...

    def recv(self, timeout: float) -> Any | None:
        """The next message, or None after `timeout` seconds; `LinkBroken` if the worker
        is gone."""
        ...


class WorkerHandle(Protocol):
    def alive(self) -> bool: ...

    def kill(self) -> None:
        """Stop the worker now (it holds nothing worth saving)."""


class Backend(Protocol):
    name: str

    def link(self) -> tuple[WorkerEnd, SchedulerEnd]: ...

    def start(self, target: Callable[..., None], args: tuple[Any, ...]) -> WorkerHandle:
        """Run `target(*args)` in a new worker."""
        ...

    def wait(self, ends: Sequence[SchedulerEnd], timeout: float) -> list[SchedulerEnd]:
        """The ends with a message waiting (or whose worker is gone), after at most
        `timeout` seconds."""
        ...

    def close(self) -> None: ...


class _PipeEnd:
    """One end of a `multiprocessing.Pipe` (for either side)."""

    def __init__(self, connection: Any) -> None:
        self.connection = connection

    def send(self, message: Any) -> None:
        try:
            self.connection.send(message)
        except (BrokenPipeError, ConnectionResetError, OSError) as error:
            raise LinkBroken(str(error)) from error

    def recv(self, timeout: float | None = None) -> Any | None:
        try:
            if timeout is not None and not self.connection.poll(timeout):
                return None
            return self.connection.recv()
        except (EOFError, ConnectionResetError, OSError) as error:
            raise LinkBroken(str(error) or "the other end closed") from error


class _LocalWorker:
    def __init__(self, process: Any) -> None:
        self._process = process

    @property
    def pid(self) -> int:
        return int(self._process.pid)

    def alive(self) -> bool:
        return bool(self._process.is_alive())

    def kill(self) -> None:
        self._process.kill()
        self._process.join(timeout=10)


class LocalBackend:
    """Workers as spawned processes of this machine (spawn, not fork: PyBullet and Drake do not
    survive a fork), linked by pipes."""

    name = "local"

    def __init__(self) -> None:
        self._context = multiprocessing.get_context("spawn")

    def link(self) -> tuple[WorkerEnd, SchedulerEnd]:
        worker, scheduler = self._context.Pipe(duplex=True)
        return _PipeEnd(worker), _PipeEnd(scheduler)

    def start(self, target: Callable[..., None], args: tuple[Any, ...]) -> WorkerHandle:
        process = self._context.Process(target=target, args=args, daemon=True)
        process.start()
        return _LocalWorker(process)

    def wait(self, ends: Sequence[SchedulerEnd], timeout: float) -> list[SchedulerEnd]:
        by_connection = {id(end.connection): end for end in ends if isinstance(end, _PipeEnd)}
        ready = wait([end.connection for end in ends if isinstance(end, _PipeEnd)], timeout)
        return [by_connection[id(connection)] for connection in ready]

    def close(self) -> None:
        pass


class _RayEnd:
    """One end of a pair of Ray queues (actors): messages in on one, out on the other."""

    def __init__(self, incoming: Any, outgoing: Any) -> None:
        self.incoming, self.outgoing = incoming, outgoing

    def send(self, message: Any) -> None:
        self.outgoing.put(message)

    def recv(self, timeout: float | None = None) -> Any | None:
        from ray.util.queue import Empty

        try:
            if timeout is not None and timeout <= 0:
                return self.incoming.get(block=False)
            return self.incoming.get(block=True, timeout=timeout)
        except Empty:
            return None

    def pending(self) -> bool:
        return not self.incoming.empty()


class _RayWorker:
    def __init__(self, ref: Any) -> None:
        self._ref = ref

    def alive(self) -> bool:
        import ray

        done, _ = ray.wait([self._ref], timeout=0)
        return not done

    def kill(self) -> None:
        import ray

        ray.cancel(self._ref, force=True)


class RayBackend:
    """Workers as Ray tasks, one CPU each by default, linked by Ray queues. Joins the cluster at
    `address`, or starts a local Ray with `num_cpus` when none is running and no address is
    given; a Ray it started, it shuts down on `close`."""

    name = "ray"

    def __init__(
        self, address: str | None = None, num_cpus: int | None = None, cpus_per_worker: float = 1.0
    ) -> None:
        try:
            import ray
        except ImportError as error:
            from tamp.errors import SchedulerError

            raise SchedulerError("the Ray backend needs Ray: pip install '.[ray]'") from error
        self._started = not ray.is_initialized()
        if self._started:
            ray.init(
                address=address,
                num_cpus=num_cpus,
                include_dashboard=False,
                log_to_driver=False,
                configure_logging=False,
            )
        self._cpus = cpus_per_worker
        self._queues: list[Any] = []

    def link(self) -> tuple[WorkerEnd, SchedulerEnd]:
        from ray.util.queue import Queue

        # Queue actors hold no CPU while they run, so they fit beside workers on every CPU.
        to_worker = Queue(actor_options={"num_cpus": 0})
        to_scheduler = Queue(actor_options={"num_cpus": 0})
        self._queues += [to_worker, to_scheduler]
        return _RayEnd(to_worker, to_scheduler), _RayEnd(to_scheduler, to_worker)

    def start(self, target: Callable[..., None], args: tuple[Any, ...]) -> WorkerHandle:
        import ray

        task = ray.remote(num_cpus=self._cpus, max_retries=0)(target)
        return _RayWorker(task.remote(*args))

    def wait(self, ends: Sequence[SchedulerEnd], timeout: float) -> list[SchedulerEnd]:
        deadline = time.monotonic() + timeout
        while True:
            ready = [end for end in ends if isinstance(end, _RayEnd) and end.pending()]
            if ready or time.monotonic() >= deadline:
                return list(ready)
            time.sleep(0.005)

    def close(self) -> None:
        import ray

        for queue in self._queues:  # a cluster that outlives us keeps no stray queue actors
            ray.kill(queue.actor)
        self._queues.clear()
        if self._started and ray.is_initialized():
            ray.shutdown()


BACKENDS = ("local", "ray")


def make_backend(name: str) -> Backend:
    if name == "local":
        return LocalBackend()
    if name == "ray":
        return RayBackend()
    raise ValueError(f"backend {name!r}: expected one of {', '.join(BACKENDS)}")
