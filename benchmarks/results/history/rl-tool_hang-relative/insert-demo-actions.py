"""The size of the scripted expert's commands in Tool Hang's insert demos. From the root:

python benchmarks/results/history/rl-tool_hang-relative/insert-demo-actions.py DEMOS...
"""

import sys

import numpy as np

from learning.bc.data import select_sections

demos = select_sections(sys.argv[1:], "insert")
actions = np.concatenate([d.actions for d in demos])
first = np.stack([d.actions[0] for d in demos])
print(f"{len(demos)} sections, {len(actions)} steps; per axis (x y z rx ry rz grip):")
print("95th percentile of |command|:", np.round(np.percentile(np.abs(actions), 95, axis=0), 2))
print("largest |first command|:     ", np.round(np.abs(first).max(axis=0), 2))
