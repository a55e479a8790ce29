"""Which code a benchmark result was measured on, recorded in every result file."""

from __future__ import annotations

import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def code_version() -> str:
    """The checkout's short commit, with "+dirty" when tracked files other than the results
    differ from it (a benchmark run rewrites its own result files)."""

    def git(*args: str) -> str:
        run = subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True)
        return run.stdout.strip() if run.returncode == 0 else ""

    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    return commit + (
        "+dirty"
        if git("status", "--porcelain", "--untracked-files=no", "--", ".", ":!benchmarks/results")
        else ""
    )


PACKAGES = ("tamp", "skills", "learning", "worlds", "constraints.txt")
"""What an evaluation's outcome depends on: the packages and the pinned dependencies."""


def package_version() -> str | None:
    """The git trees of `PACKAGES` at HEAD, None when any of them differs from HEAD: two
    checkouts with the same trees evaluate alike, whatever their benchmarks and docs."""
    status = subprocess.run(
        ["git", "status", "--porcelain", "--untracked-files=no", "--", *PACKAGES],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    trees = subprocess.run(
        ["git", "rev-parse", *(f"HEAD:{p}" for p in PACKAGES)],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    if status.returncode or status.stdout or trees.returncode:
        return None
    return ",".join(line[:12] for line in trees.stdout.split())
