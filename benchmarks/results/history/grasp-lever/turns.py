"""How far each held object turned in the hand over each holding motion of Tool Hang's scripted
episodes, against where on the object it was grasped.

    python benchmarks/results/history/grasp-lever/turns.py 1000 1030 OUT.json

Episodes run counted (`RunConfig.counted()`), at most 3 plans each. Each row is one holding
motion (the grasp point in the object's frame, the turn in degrees, the failure it gave) or
one episode's outcome.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

from holding_log import holding_motions

from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig


def main() -> None:
    first, last, out = int(sys.argv[1]), int(sys.argv[2]), Path(sys.argv[3])
    rows: list[dict[str, Any]] = []
    with holding_motions() as holds:
        for seed in range(first, last):
            config = EpisodeConfig(
                task="tool_hang", seed=seed, skills="scripted", run=RunConfig(max_plans=3).counted()
            )
            _, report = run_task(config)
            rows += [{"seed": seed, **hold} for hold in holds]
            holds.clear()
            rows.append({"seed": seed, "outcome": report.outcome.value})
            print(json.dumps(rows[-1]), flush=True)
    out.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
