"""Motion planning on free and holding queries from the task scenes, OMPL's RRT-Connect and
the plain RRT-Connect side by side on the same queries, in one process.

    python benchmarks/motion.py [--queries 50]      (the same as `tamp bench motion --out ...`)

Goal (issue 5): every query solved within 5 s, median under 50 ms, no verified path in
collision when re-checked at 2 mm of sweep. Results: benchmarks/results/motion.json.
"""

from __future__ import annotations

import sys
from pathlib import Path

from tamp.cli import main

ROOT = Path(__file__).resolve().parent.parent

if __name__ == "__main__":
    out = ["--out", str(ROOT / "benchmarks" / "results" / "motion.json")]
    sys.exit(main(["bench", "motion", *sys.argv[1:], *out]))
