"""Which code a benchmark result was measured on, recorded in every result file."""

from __future__ import annotations

import json
import os
import platform
import shlex
import subprocess
import sys
from collections.abc import Iterable, Sequence
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent


def _git(*args: str) -> str | None:
    """`git ARGS`'s output in the checkout, None if it fails."""
    run = subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True)
    return run.stdout.strip() if run.returncode == 0 else None


def code_version() -> str:
    """The checkout's short commit, with "+dirty" when tracked files other than the results
    differ from it (a benchmark run rewrites its own result files)."""
    commit = _git("rev-parse", "--short", "HEAD") or "unknown"
    changed = _git(
        "status", "--porcelain", "--untracked-files=no", "--", ".", ":!benchmarks/results"
    )
    return commit + ("+dirty" if changed else "")


PACKAGES = ("tamp", "skills", "learning", "worlds", "constraints.txt")
"""What an evaluation's outcome depends on: the packages and the pinned dependencies."""


def package_version() -> str | None:
    """The git trees of `PACKAGES` at HEAD, None when any of them differs from HEAD: two
    checkouts with the same trees evaluate alike, whatever their benchmarks and docs."""
    changed = _git("status", "--porcelain", "--untracked-files=no", "--", *PACKAGES)
    trees = _git("rev-parse", *(f"HEAD:{p}" for p in PACKAGES))
    if changed is None or changed or trees is None:
        return None
    return ",".join(line[:12] for line in trees.split())


def machine() -> dict[str, Any]:
    """What the figures were measured on."""
    return {
        "python": platform.python_version(),
        "cpus": os.cpu_count(),
        "platform": platform.platform(),
    }


def provenance(seeds: str) -> dict[str, Any]:
    """Where a result comes from: the commit, the command, the machine, the day, the seeds."""
    return {
        "commit": code_version(),
        "command": " ".join(shlex.quote(a) for a in ["python", *sys.argv]),
        "machine": machine(),
        "date": datetime.now(UTC).strftime("%Y-%m-%d"),
        "seeds": seeds,
    }


def table(headers: Sequence[str], rows: Iterable[Sequence[object]]) -> str:
    """A Markdown table."""
    lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def write_result(path: Path, result: dict[str, Any], markdown: str, *, seeds: str) -> None:
    """Write a benchmark's `result` to `path` (JSON, its provenance first) and `markdown` beside
    it (``.md``), headed by the same provenance; each file whole or not at all."""
    stamp = provenance(seeds)
    payload = {"benchmark": result.get("benchmark", path.stem), "provenance": stamp, **result}
    payload.pop("machine", None)  # part of the provenance now
    head = (
        f"# {payload['benchmark']}\n\n"
        f"Commit {stamp['commit']}, {stamp['date']}, `{stamp['command']}`, on "
        f"{stamp['machine']['cpus']} cores ({stamp['machine']['platform']}); seeds: {seeds}. "
        f"The whole result: `{path.name}`.\n\n"
    )
    for target, text in (
        (path, json.dumps(payload, indent=2) + "\n"),
        (path.with_suffix(".md"), head + markdown),
    ):
        target.parent.mkdir(parents=True, exist_ok=True)
        partial = target.with_name(target.name + ".partial")
        partial.write_text(text)
        os.replace(partial, target)
