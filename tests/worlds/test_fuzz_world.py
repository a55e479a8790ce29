"""Mangled world.yaml files: `parse_world` raises a `SpecError` that says where, or succeeds, and
whatever it accepts turns into URDF without crashing (issue 47). Seeded, so failures reproduce;
each failure names its trial."""

from __future__ import annotations

import math
import random
import re
from pathlib import Path

import pytest

from tamp.errors import SpecError
from worlds.spec import WorldSpec, parse_world
from worlds.urdf import body_urdf, table_body

pytestmark = pytest.mark.integration  # thousands of mangled files

TASKS = Path(__file__).resolve().parents[2] / "worlds" / "tasks"
TRIALS = 2000

_TOKENS = re.compile(r"[\[\]{}:,]|[^\s\[\]{}:,]+")
_ODD = [
    "nan",
    ".inf",
    "-.inf",
    "1e400",
    "-1",
    "0",
    "-0.0",
    "99999999999999999999",
    "true",
    "null",
    "~",
    "''",
    '"\\x00"',
    "[",
    "]",
    "{",
    "}",
    ":",
    ",",
    "-",
    "&a",
    "*a",
    "!!python/object:os.system",
    "\u00e9",
    "\t",
    "box",
    "cylinder",
    "mesh",
    "parts",
    "links",
    "joint",
    "parent",
    "region",
    "xyz",
    "rpy",
    "[1, 2]",
    "[0, 0, 0, 0]",
    "{}",
    "[]",
]


def mutate(text: str, rng: random.Random) -> str:
    """One damage: truncated, a token replaced, deleted or duplicated, lines shuffled,
    re-indented or duplicated, or bytes that are not text."""
    kind = rng.randrange(8)
    if kind == 0:
        return text[: rng.randrange(len(text))]
    lines = text.splitlines()
    if kind == 1:
        i = rng.randrange(len(lines))
        window = lines[i : i + rng.randint(2, 5)]
        rng.shuffle(window)
        lines[i : i + len(window)] = window
        return "\n".join(lines)
    if kind == 2:  # a line indented differently
        i = rng.randrange(len(lines))
        lines[i] = " " * rng.choice([0, 1, 2, 3, 4, 8]) + lines[i].lstrip()
        return "\n".join(lines)
    if kind == 3:  # a line twice: a key repeated
        i = rng.randrange(len(lines))
        lines.insert(i, lines[i])
        return "\n".join(lines)
    tokens = [(m.start(), m.end()) for m in _TOKENS.finditer(text)]
    start, end = rng.choice(tokens)
    if kind == 4:
        return text[:start] + rng.choice(_ODD) + text[end:]
    if kind == 5:
        return text[:start] + text[end:]
    if kind == 6:
        return text[:start] + text[start:end] * 2 + text[end:]
    return text[:start] + "\udcff" + text[end:]  # an unpaired surrogate: not encodable


@pytest.mark.parametrize("task", sorted(p.name for p in TASKS.iterdir() if p.is_dir()))
def test_mangled_world_files_raise_located_spec_errors_only(task: str) -> None:
    path = TASKS / task / "world.yaml"
    original = path.read_text()
    rng = random.Random(f"47-{task}")
    accepted = 0
    for trial in range(TRIALS // 5):
        text = mutate(original, rng)
        try:
            spec = parse_world(text, str(path), path.parent)
        except SpecError as error:
            assert str(error).startswith(f"{path}:"), (trial, str(error))
            continue
        except Exception as error:  # pragma: no cover - the failure being tested for
            pytest.fail(f"{task} trial {trial}: {type(error).__name__}: {error}\n{text}")
        accepted += 1
        _check_accepted(spec, f"{task} trial {trial}")
    assert accepted < TRIALS // 5  # the mutations do damage


def _check_accepted(spec: WorldSpec, trial: str) -> None:
    """An accepted spec has finite numbers and every body of it makes URDF."""
    for body in (*spec.fixtures, *spec.objects, table_body(spec.table)):
        try:
            urdf = body_urdf(body)
        except Exception as error:  # pragma: no cover - the failure being tested for
            pytest.fail(f"{trial}: body {body.name}: {type(error).__name__}: {error}")
        numbers = [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?|nan|inf", urdf)]
        assert all(math.isfinite(x) for x in numbers), (trial, body.name)
