"""Command-line flags made from config dataclasses.

A flag's name, type, default and help all come from its field: the default is the one written in
the config (the parser leaves an option it was not given out, so the config's own default
applies), and the help is the first sentence of the field's docstring. Refusals are worded with
the flag the user typed (`refusal`).
"""

from __future__ import annotations

import argparse
import ast
import dataclasses
import functools
import inspect
import re
import textwrap
import types
import typing
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from tamp.errors import ConfigError


def seed(text: str) -> int:
    """A seed: a whole number, 0 or more (what numpy's generators take)."""
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        raise argparse.ArgumentTypeError(f"{text!r}: a whole number, 0 or more")
    return value


@functools.cache
def field_docs(config: type) -> dict[str, str]:
    """The docstring written under each field of dataclass `config` (and of its bases)."""
    docs: dict[str, str] = {}
    for cls in reversed(config.__mro__):
        if not dataclasses.is_dataclass(cls):
            continue
        body = ast.parse(textwrap.dedent(inspect.getsource(cls))).body[0]
        assert isinstance(body, ast.ClassDef)
        for node, after in zip(body.body, body.body[1:], strict=False):
            if (
                isinstance(node, ast.AnnAssign)
                and isinstance(node.target, ast.Name)
                and isinstance(after, ast.Expr)
                and isinstance(after.value, ast.Constant)
                and isinstance(after.value.value, str)
            ):
                docs[node.target.id] = inspect.cleandoc(after.value.value)
    return docs


def summary(doc: str) -> str:
    """The first sentence of a docstring, on one line, its markup dropped."""
    text = " ".join(doc.split("\n\n")[0].split())
    text = re.sub(r"``?([^`]+)``?", r"\1", text)
    depth = 0
    for index, char in enumerate(text):
        depth += {"(": 1, ")": -1}.get(char, 0)
        ends = index + 1 == len(text) or text[index + 1] == " "
        if depth == 0 and char in ".;" and ends and not text[:index].endswith(("e.g", "i.e")):
            return text[:index]
    return text


def _default(field: dataclasses.Field[Any]) -> Any:
    if field.default is not dataclasses.MISSING:
        return field.default
    if field.default_factory is not dataclasses.MISSING:
        return field.default_factory()
    return dataclasses.MISSING


def _shown(value: Any) -> str:
    if isinstance(value, tuple):
        return ",".join(map(str, value)) if value else "none"
    return "none" if value is None else str(value)


def comma_list(item: Callable[[str], Any]) -> Callable[[str], tuple[Any, ...]]:
    """A flag's type for a comma-separated list (``--workers 1,2,4``)."""

    def parse(text: str) -> tuple[Any, ...]:
        try:
            return tuple(item(part) for part in text.split(",") if part)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r}: comma-separated values") from None

    return parse


class ConfigFlags:
    """The flags one command takes from its configs: adds them to its parser, and gives back
    each config's keyword arguments from the parsed flags."""

    def __init__(self, parser: argparse.ArgumentParser) -> None:
        self.parser = parser
        self.flags: dict[str, str] = {}
        """Field name -> the flag that sets it."""
        parser.set_defaults(flags=self.flags)

    def add(
        self,
        config: type,
        *names: str,
        rename: Mapping[str, str] | None = None,
        choices: Mapping[str, Sequence[str]] | None = None,
        helps: Mapping[str, str] | None = None,
        required: Sequence[str] = (),
    ) -> None:
        """Flags for the fields `names` of dataclass `config`: ``--field-name`` unless
        `rename`d; a boolean that defaults to false is a switch, one that defaults to true a
        ``--no-field-name`` switch; a tuple of paths takes several values, a tuple of anything
        else a comma-separated list."""
        fields = {f.name: f for f in dataclasses.fields(config)}
        hints = typing.get_type_hints(config)
        docs = field_docs(config)
        for name in names:
            if name in self.flags:
                raise ValueError(f"field {name!r} has a flag already")
            default = _default(fields[name])
            kind = hints[name]
            optional = typing.get_origin(kind) in (typing.Union, types.UnionType)
            if optional:
                kind = next(a for a in typing.get_args(kind) if a is not type(None))
            flag = (rename or {}).get(name)
            if kind is bool and flag is None:
                flag = "--no-" + name.replace("_", "-") if default else None
            flag = flag or "--" + name.replace("_", "-")
            help_text = (helps or {}).get(name) or summary(docs.get(name, ""))
            options: dict[str, Any] = {"dest": name, "default": argparse.SUPPRESS}
            if name in required:
                options["required"] = True
            elif kind is not bool and default is not dataclasses.MISSING:
                help_text += f" (default: {_shown(default)})"
            if kind is bool:
                options["action"] = "store_false" if default else "store_true"
            elif typing.get_origin(kind) is tuple:
                item = typing.get_args(kind)[0]
                if item is Path:
                    options |= {"type": Path, "nargs": "+"}
                else:
                    options["type"] = comma_list(item)
            elif name == "seed" or name.endswith("_seed"):
                options["type"] = seed
            else:
                options["type"] = kind
            if choices and name in choices:
                options["choices"] = tuple(choices[name])
            # argparse %-formats every help string: a docstring's "10 %" would break --help
            self.parser.add_argument(flag, help=help_text.replace("%", "%%"), **options)
            self.flags[name] = flag


def given(args: argparse.Namespace, *names: str) -> dict[str, Any]:
    """The flags among the fields `names` that were given, by field name: those not given are
    left out, so that the config's own defaults apply."""
    values = vars(args)
    return {name: values[name] for name in names if name in values}


def refusal(error: Exception, args: argparse.Namespace) -> str:
    """A config's refusal in the words the user typed: the flag and its value when the refused
    option is a flag of the command (the config's name for it otherwise)."""
    flags: dict[str, str] = getattr(args, "flags", {})
    if not isinstance(error, ConfigError) or error.option not in flags:
        return str(error)
    flag = flags[error.option]
    value = error.value
    if isinstance(value, tuple):
        value = ",".join(map(str, value))
    given = flag if value is None or isinstance(value, bool) else f"{flag} {value}"
    requirement = error.requirement
    if requirement.endswith(", or None"):  # None is the flag left out, which cannot be typed
        requirement = requirement[: -len(", or None")] + f" (leave {flag} out for none)"
    return f"{given}: {requirement}"
