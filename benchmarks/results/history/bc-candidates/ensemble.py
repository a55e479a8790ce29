"""Prototype: the coffee close policy as the mean of the 3 candidates' means."""
import json, sys
from pathlib import Path
import torch
from torch import nn
from learning.bc import policy as P
from learning.eval import EvalConfig, evaluate

ROOT = Path("/tmp/bcE/benchmarks/data/coffee/bc-all")
members = [P.TrainedPolicy.load(ROOT / "close" / f"seed-{k}" / "close.pt") for k in range(3)]

class Mean(nn.Module):
    def __init__(self, nets):
        super().__init__(); self.nets = nn.ModuleList(nets)
    def forward(self, low_dim, images=None):
        outs = [n(low_dim, images) for n in self.nets]
        return torch.stack([o[0] for o in outs]).mean(0), torch.stack([o[1] for o in outs]).mean(0)

original = P.TrainedPolicy.load.__func__
def load(cls, path, **kw):
    p = original(cls, path, **kw)
    if p.action == "close":
        for m in members:
            assert torch.equal(torch.from_numpy(m.observations.mean), torch.from_numpy(p.observations.mean))
        p.network = Mean([m.network for m in members])
    return p
P.TrainedPolicy.load = classmethod(load)
seed = int(sys.argv[1]); n = int(sys.argv[2])
r = evaluate(EvalConfig(task="coffee", skills=str(ROOT), episodes=n, seed=seed, fill_scripted=True))
d = r.to_json(); del d["runs"]; print(json.dumps(d)); json.dump(d, open(f"/tmp/ens/ens-{seed}.json", "w"))
