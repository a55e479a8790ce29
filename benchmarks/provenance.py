"""Which code a benchmark result was measured on, recorded in every result file."""

from __future__ import annotations

import subprocess
from pathlib import Path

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
