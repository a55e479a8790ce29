"""One episode with the scripted experts, as `tamp run TASK --seed SEED --json` reports it:
outcome, plans, handoffs, failures and planning seconds (run on a copy of the code with one of
this folder's diffs applied, for the logs here).

    PYTHONPATH=. python benchmarks/results/history/grown-copies/episode.py TASK SEED
"""

from __future__ import annotations

import json
import sys

from skills.episode import EpisodeConfig, report_json, run_task

if __name__ == "__main__":
    instance, report = run_task(EpisodeConfig(task=sys.argv[1], seed=int(sys.argv[2])))
    row = report_json(instance, report)
    print(row["outcome"], row["reason"])
    for key in ("plans", "handoffs", "failures", "planning_seconds"):
        print(key, json.dumps(row.get(key)))
