"""Everything one solve knows: objects and their values, stream instances, certified facts.

Nothing here outlives a solve or is shared between solves: two problems solved in one process (or
in two threads) each have their own `SolveContext`.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tamp.deadline import Deadline
from tamp.language import OBJECT, GroundAtom, Parameter, StreamDeclaration
from tamp.search import PlanStep
from tamp.streams._bindings import Binding, Kind
from tamp.streams._guard import GRACE, HardStop, IsolatedCalls
from tamp.streams._problem import StreamBindingError, StreamProblem
from tamp.streams._statistics import StreamStatistics, instance_effort
from tamp.streams._trace import StreamCall, Trace

OPTIMISTIC_PREFIX = "#"
"""Placeholder objects of optimistic stream outputs are named ``#p3`` and the like."""


def _value_key(value: Any) -> object:
    """Equal values share one object: a hashable value by itself, an array by its bytes."""
    if isinstance(value, np.ndarray):
        return ("ndarray", value.dtype.str, value.shape, value.tobytes())
    try:
        hash(value)
    except TypeError:
        return ("id", id(value))
    return (type(value).__name__, value)


class _Raised(Exception):
    """An error the isolated worker reported, as its text."""


def describe(error: BaseException) -> str:
    """An exception as ``Type: message`` (``SystemExit: 3`` for a binding's ``sys.exit(3)``)."""
    return f"{type(error).__name__}: {error}"


@dataclass
class StreamResult:
    """One output tuple of one stream instance (real), or its placeholder (optimistic)."""

    instance: StreamInstance
    outputs: tuple[str, ...]
    certified: tuple[GroundAtom, ...]
    complexity: int
    optimistic: bool = False

    def __hash__(self) -> int:
        return id(self)

    def __eq__(self, other: object) -> bool:
        return self is other

    def __str__(self) -> str:
        outputs = f" -> ({' '.join(self.outputs)})" if self.outputs else ""
        return f"{self.instance}{outputs}"


@dataclass
class StreamInstance:
    """A stream applied to concrete input objects (and, for fluent streams, a state's facts)."""

    stream: StreamDeclaration
    inputs: tuple[str, ...]
    fluent_facts: frozenset[GroundAtom] = frozenset()
    results: list[StreamResult] = field(default_factory=list)
    calls: int = 0
    successes: int = 0
    """Calls that gave at least one new output tuple (a test: held)."""
    exhausted: bool = False
    input_complexity: int = -1
    """The complexity of its domain facts, once computed (they never change)."""
    _batches: Any = None
    _placeholders: tuple[str, ...] = ()

    def __hash__(self) -> int:
        return id(self)

    def __eq__(self, other: object) -> bool:
        return self is other

    def __str__(self) -> str:
        return f"{self.stream.name}({' '.join(self.inputs)})"


def later(instance: StreamInstance) -> int:
    """How far back a new result of `instance` goes: one step per earlier result. Failed calls
    count in its effort instead (a generator that yields nothing 99 times in 100 must stay in
    the optimistic problem, where it only grows expensive: counted here, it left at the
    complexity limit, and a solvable problem was reported infeasible). A fluent stream's
    optimistic instance is never called itself: its calls are the times it was planned again
    where it is known to have nothing more (`advance`), and they count."""
    return instance.calls if instance.stream.fluents else instance.successes


@dataclass
class FunctionValue:
    name: str
    inputs: tuple[str, ...]
    value: float | None = None
    evaluated: bool = False


class SolveContext:
    """Objects, instances, facts and the trace of one solve."""

    def __init__(
        self,
        problem: StreamProblem,
        seed: int,
        deadline: Deadline,
        *,
        timed: bool = True,
        isolate: bool = False,
        on_error: Callable[[str], None] | None = None,
        shared: bool = True,
    ) -> None:
        self.problem = problem
        self.rng = np.random.default_rng(seed)
        self.deadline = deadline
        self.started = time.perf_counter()
        self.trace = Trace()
        self.best: tuple[list[PlanStep], float] | None = None
        """The cheapest plan found so far and its cost: a deadline that interrupts a later
        search still returns it."""
        task = problem.task
        self.types: dict[str, str] = {o.name: o.type for o in task.objects}
        self.values: dict[str, Any] = {
            o.name: problem.values.get(o.name, o.name) for o in task.objects
        }
        self._by_value: dict[tuple[str, object], str] = {}
        """Objects by type and value: equal values of one type share an object."""
        for name, value in self.values.items():
            if name in problem.values:
                self._by_value.setdefault((self.types[name], _value_key(value)), name)
        self.new_objects: list[str] = []
        """Objects made by streams, in order of creation."""
        self._counters: dict[str, int] = {}
        self.facts: dict[GroundAtom, int] = {
            (a.predicate, *a.args): 0
            for a in sorted(task.problem.init, key=lambda a: (a.predicate, a.args))
        }
        """Real facts: the initial state and everything certified, with their complexity."""
        self.certifier: dict[GroundAtom, StreamResult] = {}
        self.instances: dict[
            tuple[str, tuple[str, ...], frozenset[GroundAtom]], StreamInstance
        ] = {}
        self.functions: dict[tuple[str, tuple[str, ...]], FunctionValue] = {}
        self.external: dict[GroundAtom, bool] = {}
        """Evaluated external predicate atoms."""
        self.bindings: Mapping[str, Binding] = problem.bindings
        self.statistics: dict[str, StreamStatistics] = {
            stream.name: StreamStatistics() for stream in problem.streams.streams
        }
        """Each stream's record in this solve (`tamp.streams._statistics`)."""
        self.search_seconds = 0.0
        """Seconds of optimistic search so far, and how many searches: what a replan costs."""
        self.searches = 0
        self.timed = timed
        self.unique_streams: set[str] = (
            set() if shared else {s.name for s in problem.streams.streams}
        )
        """Streams whose instances each have their own placeholders; the others share one set
        per stream (`tamp.streams._optimistic`)."""
        self._shared: dict[str, tuple[str, ...]] = {}
        self.calling: StreamInstance | None = None
        """The instance whose binding runs now (what a hard stop interrupted)."""
        self.failures = 0
        """Calls that gave nothing (a generator's end aside), and how many of them raised."""
        self.error_failures = 0
        self.errors: list[str] = []
        """Every binding error, as ``stream(inputs): last line``."""
        self._reported: set[tuple[str, str]] = set()
        self.on_error = on_error
        self.isolated = IsolatedCalls(self.open_batches) if isolate else None
        """The worker process that runs the bindings (`SolveConfig.isolate_bindings`)."""
        self.blocked: dict[tuple[str, tuple[str, ...]], set[frozenset[GroundAtom]]] = {}
        """Fluent stream instances (stream, inputs) with the states (their fluent facts) where
        they gave nothing (`tamp.streams._blocked`)."""
        """Whether efforts weigh call times (a counted solve, `SolveConfig.round_attempts`, must
        not read the clock into its decisions)."""

    def open_batches(self, stream: str, inputs: list[Any], keywords: dict[str, Any]) -> Any:
        """The batches of a new instance of `stream` (in the isolated worker, if there is one:
        it has this context's rng, as it was at the fork)."""
        binding = self.bindings[stream]
        if binding.wants_rng:
            keywords = {**keywords, "rng": self.rng}
        return binding.open(inputs, keywords)

    def report(self, name: str, inputs: tuple[str, ...], error: str) -> None:
        """Tell the user, once per distinct error, that their binding `name` raised."""
        last = error.strip().splitlines()[-1] if error.strip() else error
        self.errors.append(f"{name}({' '.join(inputs)}): {last}")
        if (name, last) in self._reported:
            return
        self._reported.add((name, last))
        if self.on_error is not None:
            self.on_error(
                f"tamp: the binding of '{name}' raised on ({' '.join(inputs)}): {last} "
                "(reported once; the planner goes on with other samples)"
            )

    def elapsed(self) -> float:
        return time.perf_counter() - self.started

    # -- objects --

    def _fresh_name(self, stem: str) -> str:
        while True:
            count = self._counters.get(stem, 0) + 1
            self._counters[stem] = count
            name = f"{stem}{count}"
            if name not in self.types:
                return name

    def intern(self, value: Any, parameter: Parameter) -> str:
        """The object standing for `value`, made (and named after `parameter`) if new."""
        kind = parameter.types[0] if len(parameter.types) == 1 else OBJECT
        key = (kind, _value_key(value))
        known = self._by_value.get(key)
        if known is not None:
            return known
        stem = parameter.name.lstrip("?").replace("#", "")
        name = self._fresh_name(f"{stem}-")
        self.types[name] = kind
        self.values[name] = value
        self._by_value[key] = name
        self.new_objects.append(name)
        return name

    def placeholder(self, parameter: Parameter, stem: str = "") -> str:
        name = self._fresh_name(OPTIMISTIC_PREFIX + (stem or parameter.name.lstrip("?")))
        self.types[name] = parameter.types[0] if len(parameter.types) == 1 else OBJECT
        return name

    @staticmethod
    def is_placeholder(name: str) -> bool:
        return name.startswith(OPTIMISTIC_PREFIX)

    # -- instances --

    def instance(
        self,
        stream: StreamDeclaration,
        inputs: tuple[str, ...],
        fluent_facts: frozenset[GroundAtom] = frozenset(),
    ) -> StreamInstance:
        key = (stream.name, inputs, fluent_facts)
        instance = self.instances.get(key)
        if instance is None:
            instance = StreamInstance(stream, inputs, fluent_facts)
            self.instances[key] = instance
        return instance

    def placeholders(self, instance: StreamInstance) -> tuple[str, ...]:
        """The instance's placeholder outputs, the same ones on every iteration: its stream's
        shared ones until the stream is made unique (`tamp.streams._optimistic`), then its own."""
        stream = instance.stream
        if stream.name not in self.unique_streams:
            shared = self._shared.get(stream.name)
            if shared is None:
                shared = self._shared[stream.name] = tuple(
                    self.placeholder(p, f"{p.name.lstrip('?')}-{stream.name}-")
                    for p in stream.outputs
                )
            return shared
        if not instance._placeholders and stream.outputs:
            instance._placeholders = tuple(self.placeholder(p) for p in stream.outputs)
        return instance._placeholders

    def effort(self, instance: StreamInstance) -> float:
        """What planning with a new result of `instance` is expected to cost beyond one call
        (`instance_effort`); rules cost nothing."""
        if instance.stream.rule:
            return 0.0
        return instance_effort(
            self.statistics[instance.stream.name],
            instance.calls,
            instance.successes,
            self._search_seconds(),
        )

    def fresh_effort(self, stream: StreamDeclaration) -> float:
        """The effort of an instance of `stream` never called yet."""
        if stream.rule:
            return 0.0
        return instance_effort(self.statistics[stream.name], 0, 0, self._search_seconds())

    def _search_seconds(self) -> float:
        """What an optimistic search takes, the unit of a call's time in its effort (infinite,
        so that time weighs nothing, in a counted solve)."""
        if not self.timed:
            return math.inf
        return self.search_seconds / self.searches if self.searches else 0.0

    def input_complexity(self, atoms: Iterable[GroundAtom]) -> int:
        return max((self.facts.get(a, 0) for a in atoms), default=0)

    def complexity(self, instance: StreamInstance) -> int:
        """What a new result of `instance` costs: its domain facts' complexity, plus one, plus
        one per earlier result (so a sampler's later samples come later)."""
        if instance.input_complexity < 0:
            stream = instance.stream
            mapping = dict(zip((p.name for p in stream.inputs), instance.inputs, strict=True))
            domain = ((a.predicate, *(mapping.get(t, t) for t in a.args)) for a in stream.domain)
            instance.input_complexity = self.input_complexity(domain)
        return instance.input_complexity + 1 + later(instance)

    def call(self, instance: StreamInstance) -> list[StreamResult]:
        """Call `instance` once; record the call; new real facts join `facts`."""
        if instance.exhausted:
            return []
        self.deadline.check()
        complexity = self.complexity(instance)
        stream = instance.stream
        binding = self.bindings[stream.name]
        inputs = [self.values[name] for name in instance.inputs]
        start = time.perf_counter()
        error = ""
        stopped = False
        batch: list[tuple[Any, ...]] = []
        keywords: dict[str, Any] = {}
        if stream.fluents:
            keywords["fluents"] = [
                (fact[0], *(self.values.get(a, a) for a in fact[1:]))
                for fact in sorted(instance.fluent_facts)
            ]
        self.calling = instance
        try:
            if self.isolated is not None:
                kind, value = self.isolated.call(
                    stream.name, id(instance), inputs, keywords, self.deadline.remaining() + GRACE
                )
                if kind == "stop":
                    raise StopIteration
                if kind == "error":
                    raise _Raised(value)
                batch = value
            else:
                if instance._batches is None:
                    instance._batches = self.open_batches(stream.name, inputs, keywords)
                batch = next(instance._batches)
        except StopIteration:
            instance.exhausted = True
            stopped = True
        except (KeyboardInterrupt, HardStop):
            raise
        except BaseException as exception:  # the user's code failed (even by sys.exit): go on
            instance.exhausted = True
            error = str(exception) if isinstance(exception, _Raised) else describe(exception)
            batch = []
            self.report(stream.name, instance.inputs, error)
        self.calling = None  # (left set when stopped from outside: what `solve` reports)
        for output in batch:
            if not isinstance(output, tuple | list) or len(output) != len(stream.outputs):
                raise StreamBindingError(
                    f"stream '{stream.name}': its binding {binding.name} gave {output!r} for "
                    f"({' '.join(instance.inputs)}); it must give a tuple of "
                    f"{len(stream.outputs)} value(s), for ({' '.join(p.name for p in stream.outputs)})",
                    binding.location or stream.location,
                )
        seconds = time.perf_counter() - start
        instance.calls += 1
        instance.successes += bool(batch)
        if not batch and not stopped:
            self.failures += 1
            self.error_failures += bool(error)
        if not stopped:  # finding out that a generator has ended is no failed attempt
            self.statistics[stream.name].record(len(batch), seconds, bool(error))
        if stream.is_test and not error:
            instance.exhausted = True
        results = []
        for output in batch:
            names = tuple(
                self.intern(value, p) for value, p in zip(output, stream.outputs, strict=True)
            )
            mapping = dict(zip((p.name for p in stream.inputs), instance.inputs, strict=True))
            mapping.update(zip((p.name for p in stream.outputs), names, strict=True))
            certified = tuple(
                (a.predicate, *(mapping.get(t, t) for t in a.args)) for a in stream.certified
            )
            result = StreamResult(instance, names, certified, complexity)
            instance.results.append(result)
            results.append(result)
            if not stream.fluents:  # a fluent stream's facts hold only in the state it was given
                for atom in certified:
                    if atom not in self.facts:
                        self.facts[atom] = complexity
                        self.certifier[atom] = result
        self.trace.calls.append(
            StreamCall(
                stream=stream.name,
                inputs=instance.inputs,
                outputs=tuple(r.outputs for r in results),
                seconds=seconds,
                error=error,
                exhausted=instance.exhausted,
            )
        )
        return results

    def evaluate_function(self, name: str, inputs: tuple[str, ...]) -> float | None:
        key = (name, inputs)
        entry = self.functions.get(key)
        if entry is None:
            entry = self.functions[key] = FunctionValue(name, inputs)
        if not entry.evaluated:
            entry.evaluated = True
            start = time.perf_counter()
            error = ""
            function = self.problem.functions[name]
            self.calling = None
            try:
                value = function(*(self.values[i] for i in inputs))
                entry.value = float(value)
            except (KeyboardInterrupt, HardStop):
                raise
            except BaseException as exception:  # the user's code: say so, and go on without it
                entry.value = None
                error = describe(exception)
                self.report(name, inputs, error)
            if entry.value is not None and not entry.value >= 0:  # negative, or NaN
                raise StreamBindingError(
                    f"cost function '{name}' returned {value!r} for ({' '.join(inputs)}); "
                    "costs must be numbers of at least 0",
                    Binding(function, Kind.FUNCTION).location,
                )
            self.trace.calls.append(
                StreamCall(
                    name,
                    inputs,
                    ((),) if entry.value is not None else (),
                    time.perf_counter() - start,
                    error,
                    True,
                )
            )
        return entry.value

    def evaluate_external(self, atom: GroundAtom) -> bool:
        known = self.external.get(atom)
        if known is None:
            start = time.perf_counter()
            error = ""
            try:
                known = bool(self.bindings[atom[0]].function(*(self.values[a] for a in atom[1:])))
            except (KeyboardInterrupt, HardStop):
                raise
            except BaseException as exception:  # unknown is unsafe: taken to hold
                known, error = True, describe(exception)
                self.report(atom[0], tuple(atom[1:]), error)
            self.external[atom] = known
            if known:
                self.facts.setdefault(atom, 0)
            self.trace.calls.append(
                StreamCall(
                    atom[0],
                    tuple(atom[1:]),
                    ((),) if known else (),
                    time.perf_counter() - start,
                    error,
                    True,
                )
            )
        return known

    def value_of(self, name: str) -> Any:
        return self.values.get(name, name)

    def describe_values(self, names: Sequence[str]) -> tuple[Any, ...]:
        return tuple(self.value_of(n) for n in names)
