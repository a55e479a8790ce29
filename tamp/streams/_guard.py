"""Keeping a solve to its time limit whatever the bindings do.

The planner checks its deadline between steps, but a binding that sleeps or loops never gives
it the chance. `hard_limit` stops the solve anyway, shortly after the limit: in the main thread
with a timer signal (which also wakes a sleeping binding), in another thread by raising
`HardStop` asynchronously in it (which a busy loop sees at once, a sleep only when it wakes).
Neither reaches native code that holds the interpreter: for bindings that call such code for long,
`SolveConfig.isolate_bindings` runs every binding in a forked worker process (`IsolatedCalls`),
which is killed at the limit.

`HardStop` derives from `BaseException`, so that no ``except Exception`` of the planner or of a
binding catches it on the way out; `solve` turns it into a timeout that names the binding it
interrupted.
"""

from __future__ import annotations

import ctypes
import multiprocessing
import os
import signal
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from multiprocessing.connection import Connection
from typing import Any

GRACE = 0.5
"""Seconds past the time limit before the solve is stopped from outside: the planner's own
checks come first when they can."""


class HardStop(BaseException):
    """The time limit passed while the solve was not looking (a binding that did not return)."""


@contextmanager
def hard_limit(seconds: float) -> Iterator[None]:
    """Raise `HardStop` in this thread `seconds` from now unless the block has ended."""
    if threading.current_thread() is threading.main_thread() and hasattr(signal, "setitimer"):
        with _alarm(seconds):
            yield
    else:
        with _watchdog(seconds):
            yield


@contextmanager
def _alarm(seconds: float) -> Iterator[None]:
    def stop(signum: int, frame: object) -> None:
        raise HardStop

    previous = signal.signal(signal.SIGALRM, stop)
    earlier = signal.setitimer(signal.ITIMER_REAL, max(seconds, 1e-3))
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        if earlier[0] > 0:  # someone else's timer was running: give it back
            signal.setitimer(signal.ITIMER_REAL, *earlier)


@contextmanager
def _watchdog(seconds: float) -> Iterator[None]:
    target = threading.get_ident()
    done = threading.Event()

    def watch() -> None:
        if not done.wait(seconds):
            ctypes.pythonapi.PyThreadState_SetAsyncExc(
                ctypes.c_ulong(target), ctypes.py_object(HardStop)
            )

    watcher = threading.Thread(target=watch, name="tamp-solve-watchdog", daemon=True)
    watcher.start()
    try:
        yield
    finally:
        done.set()
        watcher.join()


class IsolatedCalls:
    """Binding calls run in a forked worker process, so that the parent can stop one at any
    time (`SolveConfig.isolate_bindings`). The worker holds each instance's generator; inputs
    and outputs cross the pipe pickled."""

    def __init__(self, open_batches: Callable[[str, Any, Any], Iterator[Any]]) -> None:
        """`open_batches(stream, inputs, keywords)` opens an instance's batches; it runs in the
        worker, which has everything the parent had at the fork (the bindings, the rng)."""
        try:
            context = multiprocessing.get_context("fork")
        except ValueError:
            raise RuntimeError(
                "SolveConfig.isolate_bindings needs the fork start method (Linux)"
            ) from None
        self._parent, child = context.Pipe()
        self._process = context.Process(
            target=_serve, args=(child, open_batches), name="tamp-bindings", daemon=True
        )
        self._process.start()
        child.close()

    def call(
        self, stream: str, key: int, inputs: Any, keywords: Any, timeout: float
    ) -> tuple[str, Any]:
        """One call of instance `key` of `stream` (opened with `inputs` and `keywords` on its
        first call): ``("batch", outputs)``, ``("stop", None)``, or ``("error", text)``. Raises
        `HardStop` if `timeout` seconds pass first, having killed the worker."""
        self._parent.send((stream, key, inputs, keywords))
        if not self._parent.poll(max(timeout, 0.0)):
            self.close()
            raise HardStop
        kind, value = self._parent.recv()
        return kind, value

    def close(self) -> None:
        if self._process.is_alive():
            self._process.kill()
        self._process.join()
        self._parent.close()


def _serve(connection: Connection, open_batches: Callable[[str, Any, Any], Iterator[Any]]) -> None:
    batches: dict[int, Iterator[Any]] = {}
    while True:
        try:
            stream, key, inputs, keywords = connection.recv()
        except EOFError:
            os._exit(0)
        try:
            if key not in batches:
                batches[key] = open_batches(stream, inputs, keywords)
            reply: tuple[str, Any] = ("batch", next(batches[key]))
        except StopIteration:
            reply = ("stop", None)
        except BaseException as error:  # the user's code, even sys.exit: report it to the parent
            reply = ("error", f"{type(error).__name__}: {error}")
        try:
            connection.send(reply)
        except Exception as error:  # an output that does not pickle
            connection.send(("error", f"its output cannot be sent back: {error}"))
