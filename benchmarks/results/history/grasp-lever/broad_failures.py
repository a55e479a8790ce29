"""Tool Hang broad under the scripted experts, one try per section, counted: each episode's
outcome, its holding motions (object, grasp point along its x, turn in degrees, failure) and
handoffs (action, success, steps).

    python benchmarks/results/history/grasp-lever/broad_failures.py 0 22 26 3 10
"""

from __future__ import annotations

import sys
from dataclasses import replace

from holding_log import holding_motions

from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig


def main() -> None:
    run = replace(RunConfig(), retry_learned=False).counted()
    with holding_motions() as holds:
        for seed in map(int, sys.argv[1:]):
            config = EpisodeConfig(
                task="tool_hang", seed=seed, variant="broad", skills="scripted", run=run
            )
            _, report = run_task(config)
            rows = [(h["obj"], h["grasp_in_obj"][0], h["turn"], h["reason"]) for h in holds]
            holds.clear()
            handoffs = [(h.action, h.success, h.steps) for h in report.handoffs]
            print(seed, report.outcome.value, rows, handoffs, flush=True)


if __name__ == "__main__":
    main()
