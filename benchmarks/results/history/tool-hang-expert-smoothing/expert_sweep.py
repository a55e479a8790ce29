"""Scripted Tool Hang demonstrations under one expert setting: sections that succeeded per
action, and the 95th percentile of each |command| component over the successful ones.

    python expert_sweep.py TURN_SPEED EPISODES SEED GAIN   (TAG=... prefixes the file name)
"""

import os
import sys
from pathlib import Path

import numpy as np

from learning.bc.data import read_sections
from learning.datasets.collect import CollectConfig, collect
from skills.experts import ExpertConfig

turn, episodes, seed, gain = (
    float(sys.argv[1]),
    int(sys.argv[2]),
    int(sys.argv[3]),
    float(sys.argv[4]),
)
out = Path(f"sweep-{os.environ.get('TAG', '')}turn{turn:g}-gain{gain:g}-{seed}.hdf5")
out.unlink(missing_ok=True)
experts = ExpertConfig(turn_speed=turn, gain=gain)
collect(CollectConfig(task="tool_hang", episodes=episodes, out=out, seed=seed, experts=experts))
print("turn", turn, "gain", gain, "seed", seed, "episodes", episodes)
for action in ("insert", "hang"):
    sections = read_sections(out, action, False)
    ok = [s for s in sections if s.success]
    actions = np.concatenate([s.actions for s in ok]) if ok else np.zeros((0, 7))
    p95 = np.round(np.percentile(np.abs(actions), 95, axis=0), 2) if len(actions) else "-"
    steps = np.mean([len(s.actions) for s in ok]) if ok else "-"
    print(action, f"{len(ok)}/{len(sections)}", "p95", p95, "steps", steps)
