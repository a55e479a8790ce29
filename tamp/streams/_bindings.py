"""Python bindings of streams, and the adapters that make them from ordinary functions.

A stream's binding maps its input values to output tuples. Calling an instance of the stream
once gives a *batch*: zero, one or several output tuples; an instance is exhausted when its
binding has nothing more to give. The adapters say how a function turns into batches:

- `from_gen_fn`: a generator function; each ``yield`` is one call's output tuple (``yield None``
  for a call that found nothing but may find something later). A plain generator function in
  ``STREAMS`` is taken as this.
- `from_fn`: a function returning one output tuple, or None; called once.
- `from_sampler`: a function returning one output tuple or None, called again on every call;
  never exhausted.
- `from_list_fn`: a function returning a list of output tuples, called once.
- `from_test`: a predicate; true certifies the stream's facts; called once. A plain function
  bound to a test stream (no outputs) or to an external predicate is taken as this.

Every adapter takes ``eager=True`` for streams cheap enough to call as soon as their inputs are
real objects, rather than planning optimistically with them (collision tests, region tests), and
``optimistic=False`` (with ``eager``) for one never assumed to succeed on inputs that are not
real yet: its facts come only from its calls on real values (PDDLStream's ``p_success=0``). That
suits a test that rarely holds on another stream's samples when a sampler certifies the same
fact directly, and lets a problem it can never satisfy be found infeasible.

A binding that has an ``rng`` parameter receives the solve's seeded ``numpy.random.Generator``
as ``rng=``; a fluent stream's binding receives ``fluents=``, the list of the current state's
facts of its fluent predicates as ``(predicate, value, ...)`` tuples.
"""

from __future__ import annotations

import enum
import inspect
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any

from tamp.errors import SourceLocation

Batch = list[tuple[Any, ...]]


class Kind(enum.Enum):
    GENERATOR = "generator"
    FUNCTION = "function"
    SAMPLER = "sampler"
    LIST = "list"
    TEST = "test"


@dataclass(frozen=True)
class Binding:
    """A user function with the way it produces outputs (see the module docstring)."""

    function: Callable[..., Any]
    kind: Kind
    eager: bool = False
    """Call it as soon as an instance's inputs are all real, instead of assuming it succeeds:
    right for cheap tests (collision checks), whose answers then guide the optimistic planner."""
    optimistic: bool = True
    """Assume it succeeds on inputs not real yet; False: its facts come only from eager calls."""

    def __post_init__(self) -> None:
        if not self.optimistic and not self.eager:
            raise ValueError(
                f"{self.name}: a binding that is not optimistic must be eager, or it is never called"
            )

    @property
    def name(self) -> str:
        return getattr(self.function, "__qualname__", repr(self.function))

    @property
    def location(self) -> SourceLocation | None:
        """Where the function is defined, for error messages."""
        try:
            file = inspect.getsourcefile(self.function)
            _, line = inspect.getsourcelines(self.function)
        except (OSError, TypeError):
            return None
        return SourceLocation(file or "<unknown>", line, 1)

    def _parameters(self) -> Sequence[inspect.Parameter]:
        try:
            return list(inspect.signature(self.function).parameters.values())
        except (TypeError, ValueError):
            return []

    @cached_property
    def wants_rng(self) -> bool:
        return any(p.name == "rng" for p in self._parameters())

    @cached_property
    def wants_fluents(self) -> bool:
        return any(p.name == "fluents" for p in self._parameters())

    def accepts(self, count: int) -> bool:
        """Whether it can be called with `count` positional inputs."""
        parameters = [p for p in self._parameters() if p.name not in ("rng", "fluents")]
        if not parameters and not self._parameters():
            return True  # no signature to check (a builtin or C function)
        if any(p.kind is inspect.Parameter.VAR_POSITIONAL for p in parameters):
            return True
        positional = [
            p
            for p in parameters
            if p.kind
            in (inspect.Parameter.POSITIONAL_ONLY, inspect.Parameter.POSITIONAL_OR_KEYWORD)
        ]
        required = [p for p in positional if p.default is inspect.Parameter.empty]
        return len(required) <= count <= len(positional)

    def positional_count(self) -> str:
        parameters = [p for p in self._parameters() if p.name not in ("rng", "fluents")]
        return str(len(parameters))

    def open(self, inputs: Sequence[Any], keywords: dict[str, Any]) -> Iterator[Batch]:
        """The batches of one instance: each ``next()`` is one call."""
        function, kind = self.function, self.kind
        if kind is Kind.GENERATOR:
            for output in function(*inputs, **keywords):
                yield [] if output is None else [output]
        elif kind is Kind.FUNCTION:
            output = function(*inputs, **keywords)
            yield [] if output is None else [output]
        elif kind is Kind.SAMPLER:
            while True:
                output = function(*inputs, **keywords)
                yield [] if output is None else [output]
        elif kind is Kind.LIST:
            yield list(function(*inputs, **keywords) or [])
        else:
            yield [()] if function(*inputs, **keywords) else []


def from_gen_fn(
    function: Callable[..., Iterator[Any]], *, eager: bool = False, optimistic: bool = True
) -> Binding:
    return Binding(function, Kind.GENERATOR, eager, optimistic)


def from_fn(
    function: Callable[..., Any], *, eager: bool = False, optimistic: bool = True
) -> Binding:
    return Binding(function, Kind.FUNCTION, eager, optimistic)


def from_sampler(
    function: Callable[..., Any], *, eager: bool = False, optimistic: bool = True
) -> Binding:
    return Binding(function, Kind.SAMPLER, eager, optimistic)


def from_list_fn(
    function: Callable[..., Any], *, eager: bool = False, optimistic: bool = True
) -> Binding:
    return Binding(function, Kind.LIST, eager, optimistic)


def from_test(
    function: Callable[..., Any], *, eager: bool = False, optimistic: bool = True
) -> Binding:
    return Binding(function, Kind.TEST, eager, optimistic)


def as_binding(value: object, *, test: bool) -> Binding | None:
    """`value` as a binding: a `Binding` as is, a generator function as `from_gen_fn`, a plain
    function as `from_test` for tests; None if it cannot be taken as one without an adapter."""
    if isinstance(value, Binding):
        return value
    if inspect.isgeneratorfunction(value):
        return from_gen_fn(value)
    if test and callable(value):
        return from_test(value)
    return None
