"""A stream problem: a task, its stream declarations, and the Python that implements them.

    problem = load_task_directory("examples/continuous_2d")
    problem = load_task_directory("examples/pddlstream/continuous_tamp", problem="tight",
                                  arguments={"blocks": 4})

A task directory holds ``domain.pddl``, ``stream.pddl``, ``problem.pddl`` and ``streams.py``;
``streams.py`` defines ``STREAMS`` (stream or external predicate name -> binding), optionally
``FUNCTIONS`` (function name -> callable returning a number) and ``VALUES`` (object name in the
problem -> its Python value). It may also define ``PROBLEMS``: generators of problems by name,
each a function of keyword arguments (sizes, a ``seed``) returning a `GeneratedProblem`, the
problem's PDDL text and its values. Every mismatch between the files is an error with a location.
"""

from __future__ import annotations

import importlib.util
import inspect
import sys
import traceback
import types
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tamp.errors import ParseError, SourceLocation
from tamp.language import (
    StreamFile,
    Task,
    load_domain,
    load_problem,
    load_streams,
    parse_problem,
    parse_streams,
)
from tamp.streams._bindings import Binding, Kind, as_binding, from_test


class StreamBindingError(ParseError):
    """The Python bindings do not match the stream declarations."""


@dataclass(frozen=True)
class GeneratedProblem:
    """What a problem generator of ``streams.py`` (``PROBLEMS``) returns."""

    pddl: str
    """The problem's text, ``(define (problem ...) ...)``."""
    values: Mapping[str, Any] = field(default_factory=dict)
    """The Python value of each object that stands for more than its name."""
    streams: Mapping[str, object] = field(default_factory=dict)
    """Bindings that replace those of ``STREAMS`` in this problem (as PDDLStream passes each
    problem its own stream map), by stream name."""


@dataclass(frozen=True)
class StreamProblem:
    task: Task
    streams: StreamFile
    bindings: Mapping[str, Binding]
    """Every stream and external predicate of `streams`, by name."""
    functions: Mapping[str, Callable[..., Any]] = field(default_factory=dict)
    values: Mapping[str, Any] = field(default_factory=dict)
    """Python values of problem objects; an object without one stands for its own name."""

    def __post_init__(self) -> None:
        check_bindings(self)

    @classmethod
    def create(
        cls,
        task: Task,
        streams: StreamFile | str,
        bindings: Mapping[str, object],
        functions: Mapping[str, Callable[..., Any]] | None = None,
        values: Mapping[str, Any] | None = None,
    ) -> StreamProblem:
        """Build from Python objects (stream text or a parsed `StreamFile`), adapting plain
        generator functions and tests as `as_binding` does."""
        stream_file = parse_streams(streams, task.domain) if isinstance(streams, str) else streams
        return cls(
            Task(stream_file.extend(task.domain), task.problem),
            stream_file,
            _adapt(stream_file, bindings, None),
            dict(functions or {}),
            dict(values or {}),
        )


def _always(*_inputs: object) -> bool:
    """The binding of a ``:rule``: its certified facts follow from its domain."""
    return True


RULE = from_test(_always, eager=True)


def _adapt(
    streams: StreamFile, bindings: Mapping[str, object], module: str | None
) -> dict[str, Binding]:
    tests = {s.name for s in streams.streams if s.is_test} | {p.name for p in streams.predicates}
    result = {s.name: RULE for s in streams.streams if s.rule}
    for name, value in bindings.items():
        key = name.lower()
        binding = as_binding(value, test=key in tests)
        if binding is None:
            declaration = next((s for s in streams.streams if s.name == key), None)
            where = f" in {module}" if module else ""
            raise StreamBindingError(
                f"the binding of stream '{key}'{where} is a plain function: wrap it to say how it "
                "produces outputs (from_fn, from_sampler, from_list_fn or from_gen_fn)",
                declaration.location if declaration else None,
            )
        result[key] = binding
    return result


def check_bindings(problem: StreamProblem) -> None:
    """Every declaration has a binding of the right arity and kind, and the other way round."""
    declared = {s.name: s for s in problem.streams.streams}
    externals = {p.name: p for p in problem.streams.predicates}
    for name, stream in declared.items():
        binding = problem.bindings.get(name)
        if binding is None:
            raise StreamBindingError(f"stream '{name}' has no binding in STREAMS", stream.location)
        _check_arity(name, len(stream.inputs), binding, stream.location)
        if stream.fluents and not binding.wants_fluents:
            raise StreamBindingError(
                f"stream '{name}' declares :fluents, so its binding {binding.name} needs a "
                "'fluents' parameter",
                stream.location,
            )
        if stream.is_test and binding.kind not in (
            Kind.TEST,
            Kind.FUNCTION,
            Kind.GENERATOR,
            Kind.LIST,
        ):
            raise StreamBindingError(f"test stream '{name}' cannot be a sampler", stream.location)
    for name, predicate in externals.items():
        binding = problem.bindings.get(name)
        if binding is None:
            raise StreamBindingError(
                f"external predicate '{name}' has no binding in STREAMS", predicate.location
            )
        _check_arity(name, len(predicate.inputs), binding, predicate.location)
    for name, binding in problem.bindings.items():
        if name in problem.streams.ignored:
            continue
        if name not in declared and name not in externals:
            raise StreamBindingError(
                f"STREAMS binds '{name}' ({binding.name}), but the stream file declares no "
                f"stream or predicate of that name (declared: {', '.join(problem.streams.names) or 'none'})",
                binding.location,
            )
    functions = {f.name: f for f in problem.streams.functions}
    for name, function in functions.items():
        if name not in problem.functions:
            raise StreamBindingError(
                f"function '{name}' has no binding in FUNCTIONS", function.location
            )
        _check_arity(
            name,
            len(function.inputs),
            Binding(problem.functions[name], Kind.FUNCTION),
            function.location,
        )
    for name, callable_ in problem.functions.items():
        if name not in functions and name not in problem.streams.ignored:
            raise StreamBindingError(
                f"FUNCTIONS binds '{name}', but the stream file declares no ':function' of that name",
                Binding(callable_, Kind.FUNCTION).location,
            )
    objects = {o.name for o in problem.task.objects}
    for named in problem.streams.objects:
        if named.name not in objects:
            raise StreamBindingError(
                f"the stream file names '{named.name}', which is neither a constant of the domain "
                "nor an object of the problem",
                named.location,
            )
    for name in problem.values:
        if name not in objects:
            raise StreamBindingError(
                f"VALUES gives a value to '{name}', which is not an object of the problem",
                SourceLocation(problem.task.problem.source, 1, 1),
            )


def _check_arity(name: str, inputs: int, binding: Binding, location: SourceLocation | None) -> None:
    if not binding.accepts(inputs):
        where = binding.location
        raise StreamBindingError(
            f"'{name}' has {inputs} input(s) but its binding {binding.name}"
            f"{f' ({where})' if where else ''} takes {binding.positional_count()} positional argument(s)",
            location,
        )


def _import(path: Path) -> types.ModuleType:
    """Import ``streams.py`` under a private name (no entry left in ``sys.modules``)."""
    name = f"_tamp_streams_{abs(hash(str(path.resolve())))}"
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise ParseError(f"cannot import {path}")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses and pickling look modules up while importing
    try:
        spec.loader.exec_module(module)
    except SyntaxError as error:
        raise StreamBindingError(
            f"{type(error).__name__}: {error.msg}",
            SourceLocation(str(path), error.lineno or 1, error.offset or 1),
        ) from None
    except Exception as error:  # the user's module raised while importing: say where
        frames = [f for f in traceback.extract_tb(error.__traceback__) if Path(f.filename) == path]
        line = frames[-1].lineno if frames else 1
        raise StreamBindingError(
            f"importing it raised {type(error).__name__}: {error}",
            SourceLocation(str(path), line or 1, 1),
        ) from None
    finally:
        sys.modules.pop(name, None)
    return module


def problem_names(directory: str | Path) -> tuple[list[str], list[str]]:
    """The problem files of a task folder and the generators its ``streams.py`` defines."""
    folder = Path(directory)
    files = sorted(
        p.name for p in folder.glob("*.pddl") if p.name not in ("domain.pddl", "stream.pddl")
    )
    generators = getattr(_import(folder / "streams.py"), "PROBLEMS", {})
    return files, sorted(generators) if isinstance(generators, Mapping) else []


def load_task_directory(
    directory: str | Path,
    *,
    strict: bool = False,
    problem: str = "problem.pddl",
    arguments: Mapping[str, Any] | None = None,
) -> StreamProblem:
    """Read ``domain.pddl``, ``stream.pddl`` and ``streams.py`` from `directory`, and the problem:
    a file of the folder, or a generator of ``streams.py``'s ``PROBLEMS`` called with
    `arguments`."""
    folder = Path(directory)
    for required in ("domain.pddl", "stream.pddl", "streams.py"):
        if not (folder / required).exists():
            raise ParseError(
                f"{folder} has no {required}", SourceLocation(str(folder / required), 1, 1)
            )
    domain = load_domain(folder / "domain.pddl", strict=strict)
    streams = load_streams(str(folder / "stream.pddl"), domain, strict=strict)
    domain = streams.extend(domain)  # the problem may state facts only streams use
    module = _import(folder / "streams.py")
    path = str(folder / "streams.py")
    generated = _generate(folder, module, problem, arguments)
    if generated is None:
        task = Task(domain, load_problem(folder / problem, domain, strict=strict))
    else:
        source = f"{path}:PROBLEMS[{problem!r}]({_call_text(arguments)})"
        task = Task(domain, parse_problem(generated.pddl, domain, source, strict=strict))
    bindings = getattr(module, "STREAMS", None)
    if not isinstance(bindings, Mapping):
        raise StreamBindingError(
            "streams.py must define STREAMS, a dict from stream names to bindings",
            SourceLocation(path, 1, 1),
        )
    if generated is not None:
        bindings = {**bindings, **generated.streams}
    functions = getattr(module, "FUNCTIONS", {})
    values = getattr(module, "VALUES", {}) if generated is None else generated.values
    if not isinstance(functions, Mapping) or not isinstance(values, Mapping):
        raise StreamBindingError(
            "FUNCTIONS and VALUES in streams.py must be dicts", SourceLocation(path, 1, 1)
        )
    for name, function in functions.items():
        if not callable(function) or inspect.isclass(function):
            raise StreamBindingError(
                f"FUNCTIONS['{name}'] is not a function", SourceLocation(path, 1, 1)
            )
    return StreamProblem(
        task,
        streams,
        _adapt(streams, bindings, path),
        {k.lower(): v for k, v in functions.items()},
        {k.lower(): v for k, v in values.items()},
    )


def _call_text(arguments: Mapping[str, Any] | None) -> str:
    return ", ".join(f"{k}={v!r}" for k, v in (arguments or {}).items())


def _generate(
    folder: Path, module: types.ModuleType, problem: str, arguments: Mapping[str, Any] | None
) -> GeneratedProblem | None:
    """The generated problem named `problem`, or None if `problem` is one of the folder's files."""
    path = folder / "streams.py"
    generators = getattr(module, "PROBLEMS", {})
    if not isinstance(generators, Mapping):
        raise StreamBindingError(
            "PROBLEMS in streams.py must be a dict from problem names to generators",
            SourceLocation(str(path), 1, 1),
        )
    generator = generators.get(problem)
    if generator is None:
        if (folder / problem).is_file():
            if arguments:
                raise ParseError(
                    f"{problem} is a problem file: it takes no arguments (given: "
                    f"{_call_text(arguments)})",
                    SourceLocation(str(folder / problem), 1, 1),
                )
            return None
        files, names = problem_names(folder)
        raise ParseError(
            f"{folder} has no problem '{problem}': its problem files are "
            f"{', '.join(files) or 'none'}, its generators (PROBLEMS in streams.py) "
            f"{', '.join(names) or 'none'}",
            SourceLocation(str(folder / problem), 1, 1),
        )
    where = Binding(generator, Kind.FUNCTION).location or SourceLocation(str(path), 1, 1)
    try:
        signature = inspect.signature(generator)
        signature.bind(**(arguments or {}))
    except TypeError as error:
        accepted = ", ".join(
            f"{p.name}={p.default!r}" if p.default is not inspect.Parameter.empty else p.name
            for p in signature.parameters.values()
        )
        raise StreamBindingError(
            f"PROBLEMS[{problem!r}] cannot take ({_call_text(arguments)}): {error}; "
            f"it takes ({accepted})",
            where,
        ) from None
    try:
        generated = generator(**(arguments or {}))
    except Exception as error:
        frames = [f for f in traceback.extract_tb(error.__traceback__) if Path(f.filename) == path]
        at = SourceLocation(str(path), frames[-1].lineno or 1, 1) if frames else where
        raise StreamBindingError(
            f"PROBLEMS[{problem!r}]({_call_text(arguments)}) raised "
            f"{type(error).__name__}: {error}",
            at,
        ) from None
    if not isinstance(generated, GeneratedProblem):
        raise StreamBindingError(
            f"PROBLEMS[{problem!r}] returned {type(generated).__name__}; a generator returns a "
            "tamp.streams.GeneratedProblem(pddl, values)",
            where,
        )
    return generated
