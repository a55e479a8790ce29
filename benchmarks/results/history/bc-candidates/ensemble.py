"""Coffee with its close policy the mean of three BC candidates (tried and dropped):

    PYTHONPATH=. python ensemble.py BC_ALL SEED EPISODES OUT.json

BC_ALL is a `benchmarks/bc.py --candidates 3` folder (close/seed-K/close.pt beside insert.pt);
the close policy's mean and log deviation become the averages of the three networks'.
"""

import json
import sys
from pathlib import Path

import torch
from torch import nn

from learning.bc import policy
from learning.eval import EvalConfig, evaluate


class MeanOfNetworks(nn.Module):
    def __init__(self, networks: list[nn.Module]) -> None:
        super().__init__()
        self.networks = nn.ModuleList(networks)

    def forward(
        self, low_dim: torch.Tensor, images: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, torch.Tensor]:
        outputs = [network(low_dim, images) for network in self.networks]
        means = torch.stack([mean for mean, _ in outputs])
        log_stds = torch.stack([log_std for _, log_std in outputs])
        return means.mean(0), log_stds.mean(0)


def main() -> None:
    root, seed, episodes, out = Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
    members = [
        policy.TrainedPolicy.load(root / "close" / f"seed-{k}" / "close.pt") for k in range(3)
    ]
    load = policy.TrainedPolicy.load.__func__  # type: ignore[attr-defined]

    def load_mean(cls: type, path: Path, **kwargs: object) -> policy.TrainedPolicy:
        loaded: policy.TrainedPolicy = load(cls, path, **kwargs)
        if loaded.action == "close":  # same demos, so the same normalisation
            loaded.network = MeanOfNetworks([m.network for m in members])  # type: ignore[assignment]
        return loaded

    policy.TrainedPolicy.load = classmethod(load_mean)  # type: ignore[method-assign,assignment,arg-type]
    config = EvalConfig(task="coffee", skills=str(root), episodes=episodes, seed=seed)
    result = evaluate(config).to_json()
    del result["runs"]
    Path(out).write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
