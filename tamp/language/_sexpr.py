"""Reading text into s-expressions that remember where every token came from."""

from __future__ import annotations

import bisect
import re
from dataclasses import dataclass

from tamp.errors import PddlSyntaxError, SourceLocation

# One alternation, one pass: comments are skipped, parentheses and runs of other characters become
# tokens. Linear in the text, so no input can make the reader hang.
_MAX_DEPTH = 200
"""Deeper nesting is rejected: no real PDDL file comes close, and later stages recurse."""

_TOKEN = re.compile(r";[^\n]*|(\()|(\))|([^\s();]+)")


@dataclass(frozen=True, slots=True)
class Symbol:
    """A token: a name, keyword, variable or number, lower-cased as PDDL compares names."""

    text: str
    location: SourceLocation


@dataclass(frozen=True, slots=True)
class SList:
    """A parenthesised list; `location` is its opening parenthesis."""

    items: tuple[SExpr, ...]
    location: SourceLocation


SExpr = Symbol | SList


def read_sexprs(text: str, file: str = "<string>") -> list[SExpr]:
    """Read every top-level s-expression in `text`.

    Raises `PddlSyntaxError` at the offending parenthesis for unbalanced input. A UTF-8
    byte-order mark before the text (some Windows editors write one) is not part of it.
    """
    text = text.removeprefix("\ufeff")
    line_starts = [0] + [m.end() for m in re.finditer("\n", text)]

    def locate(offset: int) -> SourceLocation:
        line = bisect.bisect_right(line_starts, offset)
        return SourceLocation(file, line, offset - line_starts[line - 1] + 1)

    stack: list[tuple[int, list[SExpr]]] = [(-1, [])]
    for match in _TOKEN.finditer(text):
        if match.group(1) is not None:
            if len(stack) > _MAX_DEPTH:
                raise PddlSyntaxError(
                    f"parentheses nested more than {_MAX_DEPTH} deep", locate(match.start())
                )
            stack.append((match.start(), []))
        elif match.group(2) is not None:
            if len(stack) == 1:
                raise PddlSyntaxError("unexpected ')' with no matching '('", locate(match.start()))
            start, items = stack.pop()
            stack[-1][1].append(SList(tuple(items), locate(start)))
        elif match.group(3) is not None:
            stack[-1][1].append(Symbol(match.group(3).lower(), locate(match.start())))
    if len(stack) > 1:
        raise PddlSyntaxError("'(' is never closed (the file ends first)", locate(stack[-1][0]))
    return stack[0][1]


def describe(expr: SExpr) -> str:
    """A short rendering of an s-expression for error messages."""
    if isinstance(expr, Symbol):
        return f"'{expr.text}'"
    text = render(expr)
    return f"'{text[:57]}...'" if len(text) > 60 else f"'{text}'"


def render(expr: SExpr) -> str:
    if isinstance(expr, Symbol):
        return expr.text
    return "(" + " ".join(render(item) for item in expr.items) + ")"
