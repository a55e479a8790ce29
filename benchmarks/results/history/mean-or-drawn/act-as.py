"""act-as.py SRC OUT STD ACTIONS: copy the policy folder SRC to OUT, the policies of ACTIONS
(comma-separated) acting with their mean (STD 0) or drawing from their Gaussian (none)."""

import shutil
import sys
from pathlib import Path

from learning.bc.policy import TrainedPolicy

src, out, std, actions = Path(sys.argv[1]), Path(sys.argv[2]), sys.argv[3], sys.argv[4]
out.mkdir(parents=True, exist_ok=True)
for path in src.glob("*.pt"):
    shutil.copy(path, out / path.name)
for action in actions.split(","):
    policy = TrainedPolicy.load(out / f"{action}.pt")
    policy.action_std = None if std == "none" else float(std)
    policy.save(out / f"{action}.pt")
    print(out, action, policy.action_std)
