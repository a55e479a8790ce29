"""Every task's full TAMP plan executed open loop in PyBullet with the learned actions skipped
(their nominal outcomes set), 20 seeds per task, two worker processes.

    python benchmarks/execution.py [--seeds 20]     (the same as `tamp bench execution --out ...`)

Goal (issue 5): the classical part (moves, picks, places) succeeds in at least 95 % of the
seeds of every task. Results: benchmarks/results/execution.json.
"""

from __future__ import annotations

import sys
from pathlib import Path

from tamp.cli import main

ROOT = Path(__file__).resolve().parent.parent

if __name__ == "__main__":
    out = ["--out", str(ROOT / "benchmarks" / "results" / "execution.json")]
    sys.exit(main(["bench", "execution", *sys.argv[1:], *out]))
