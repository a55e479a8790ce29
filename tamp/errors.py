"""The errors every stage of the stack raises, and where in a user's input they point.

Every error a user can cause by what they wrote carries a `SourceLocation`, so that the message
names the file, line and column. The hierarchy lets callers catch a whole stage at once:

    TampError
    ├── PddlError
    │   ├── ParseError             (a file could not be read into a domain, problem or stream set)
    │   │   ├── PddlSyntaxError    (the text is not well-formed: parentheses, keywords, shapes)
    │   │   ├── UndeclaredNameError
    │   │   ├── DuplicateNameError
    │   │   ├── ArityError
    │   │   ├── TypeMismatchError
    │   │   ├── RequirementError   (a feature used but not declared, under strict checking)
    │   │   └── UnsupportedFeatureError
    │   └── GroundingError         (the parsed task cannot be compiled for search)
    ├── SpecError                  (a world spec or task definition is malformed)
    ├── ConfigError                (an option of a config dataclass is out of range)
    ├── PlannerError
    │   └── BackendUnavailableError
    ├── DeadlineExceeded           (a time limit ran out; planners turn it into a status)
    ├── SkillError                 (a skill cannot be found, registered or loaded)
    ├── DatasetError               (a demo file is missing, malformed or lacks what is asked)
    ├── SeedError                  (seeds of one use asked for another: an evaluation on training seeds)
    └── SchedulerError             (the TAMP workers keep failing, or are asked the impossible)
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class SourceLocation:
    """A position in a text file: 1-based line and column."""

    file: str
    """The file's path as the user gave it, or a pseudo-name such as ``<string>``."""
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


class TampError(Exception):
    """Base class of every error raised by this stack."""


class _InputError(TampError):
    """An error in what the user wrote: its message names the place, which is all a notebook
    needs to show."""

    def _render_traceback_(self) -> list[str]:
        # IPython (Jupyter) shows these lines instead of the traceback.
        return [f"{type(self).__name__}: {self}"]


class PddlError(_InputError):
    """An error in PDDL input (domain, problem or stream files), with its location if known."""

    def __init__(self, message: str, location: SourceLocation | None = None) -> None:
        self.message = message
        self.location = location
        super().__init__(f"{location}: {message}" if location is not None else message)


class ParseError(PddlError):
    """A file could not be read into well-formed, consistent objects."""


class PddlSyntaxError(ParseError):
    """The text is not well-formed PDDL: unbalanced parentheses, a wrong keyword or shape."""


class UndeclaredNameError(ParseError):
    """A predicate, type, constant, object, function or variable used without a declaration."""


class DuplicateNameError(ParseError):
    """A name declared twice where PDDL requires it to be unique."""


class ArityError(ParseError):
    """A predicate or function applied to the wrong number of arguments."""


class TypeMismatchError(ParseError):
    """An argument whose type can never match the declared parameter type."""


class RequirementError(ParseError):
    """A feature used without its ``:requirements`` flag (an error only under strict checking)."""


class UnsupportedFeatureError(ParseError):
    """Valid PDDL that this stack does not implement (durative actions, numeric conditions)."""


class GroundingError(PddlError):
    """The parsed task cannot be compiled for search (e.g. derived predicates not stratifiable)."""


class SpecError(_InputError):
    """A world spec (YAML) is malformed: names the file, line, column and key path."""

    def __init__(self, message: str, location: SourceLocation | None = None, key: str = "") -> None:
        self.message = message
        self.location = location
        self.key = key
        where = f"{location}: " if location is not None else ""
        at = f"{key}: " if key else ""
        super().__init__(f"{where}{at}{message}")


class ConfigError(_InputError, ValueError):
    """An option of a config dataclass is out of range, or inconsistent with another: names the
    config, the option and its value. Also a `ValueError`, which is what Python's own argument
    checks raise, so code that catches that keeps working."""

    def __init__(self, config: str, option: str, value: object, requirement: str) -> None:
        self.config = config
        self.option = option
        self.value = value
        self.requirement = requirement
        super().__init__(f"{config}.{option} = {value!r}: {requirement}")

    def __reduce__(self) -> tuple[type[ConfigError], tuple[str, str, object, str]]:
        # Raised in a worker process, it crosses back whole.
        return type(self), (self.config, self.option, self.value, self.requirement)


def require(ok: bool, config: object, option: str, requirement: str) -> None:
    """Raise `ConfigError` for `config`'s `option` unless `ok`: one line per check in a config's
    ``__post_init__``."""
    if not ok:
        raise ConfigError(type(config).__name__, option, getattr(config, option), requirement)


def mismatches(recorded: Mapping[str, object], wanted: Mapping[str, object]) -> str:
    """The keys both hold with other values, as an error names them (``planning 'timed', not
    'counted'``; "" when none). A key only one side holds (recorded before it was) is not
    compared."""
    differ = sorted(k for k in recorded.keys() & wanted.keys() if recorded[k] != wanted[k])
    return ", ".join(f"{k} {recorded[k]!r}, not {wanted[k]!r}" for k in differ)


class PlannerError(TampError):
    """A planner failed for a reason other than the task having no plan."""


class BackendUnavailableError(PlannerError):
    """An optional planner backend (e.g. Fast Downward) is not installed."""


class DeadlineExceeded(TampError):
    """A time limit ran out. Planners catch it and report a timeout status."""


class SkillError(TampError):
    """A skill cannot be found, registered or loaded: names the action (and the file, when a
    policy is read from one)."""


class DatasetError(TampError):
    """A demonstration file cannot be read or written, or holds nothing of what was asked:
    names the file."""

    def __init__(self, message: str, path: str = "") -> None:
        self.message = message
        self.path = path
        super().__init__(f"{path}: {message}" if path else message)


class SeedError(_InputError):
    """Seeds asked for one use lie in another's range (`learning.seeds`): an evaluation on seeds
    a policy was trained or selected on. Names both ranges."""

    def __init__(self, message: str, range_: object = None) -> None:
        self.message = message
        self.range = range_
        super().__init__(message)


class SchedulerError(TampError):
    """The multi-worker scheduler cannot go on: its workers fail faster than they are replaced,
    or a worker was asked for something it does not have (names the worker and its last error)."""
