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
