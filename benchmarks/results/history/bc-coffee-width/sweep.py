"""Coffee's close under BC: the MLP's width and depth, over training seeds.

    python benchmarks/results/history/bc-coffee-width/sweep.py DEMO.hdf5 ... \
        [--runs 1024x2:0,256x2:0] [--episodes 150]

Trains only the close (the insert is benchmarks/data/coffee/bc-all's) for each run
(hidden units x layers : training seed), evaluates `--episodes` counted rollouts on seeds 1000.. with two workers, and appends
each row to `sweep.json` beside this file.
"""

from __future__ import annotations

import argparse
import json
import shutil
import time
from pathlib import Path

from learning.bc import BCConfig, train_bc
from learning.bc.network import NetworkConfig
from learning.eval import EvalConfig, evaluate

HERE = Path(__file__).parent
DATA = HERE.parents[2] / "data" / "coffee"

if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("data", type=Path, nargs="+")
    parser.add_argument("--runs", default="1024x2:0,256x2:0,1024x2:1,256x2:1")
    parser.add_argument("--episodes", type=int, default=150)
    args = parser.parse_args()
    path = HERE / "sweep.json"
    rows = json.loads(path.read_text()) if path.exists() else []
    for run in args.runs.split(","):
        net, seed_text = run.split(":")
        hidden, layers = (int(v) for v in net.split("x"))
        seed = int(seed_text)
        out = DATA / f"width-{hidden}x{layers}-{seed}"
        out.mkdir(parents=True, exist_ok=True)
        shutil.copy(DATA / "bc-all" / "insert.pt", out / "insert.pt")
        config = BCConfig(
            task="coffee",
            action="close",
            data=tuple(args.data),
            out=out,
            network=NetworkConfig(hidden=hidden, layers=layers),
            seed=seed,
        )
        started = time.perf_counter()
        trained = train_bc(config)
        seconds = time.perf_counter() - started
        result = evaluate(
            EvalConfig(task="coffee", skills=str(out), episodes=args.episodes, workers=2)
        )
        close = result.sections["close"]
        row = {
            "hidden": hidden,
            "layers": layers,
            "seed": seed,
            "final_loss": round(trained.final_loss, 3),
            "train_seconds": round(seconds),
            "episodes": f"1000..{999 + args.episodes}",
            "mean_steps": result.mean_steps,
            "success_rate": result.success_rate,
            "close": f"{close.successes}/{close.attempts}",
            "failed_seeds": [r["seed"] for r in result.runs if not r["success"]],
        }
        rows.append(row)
        print(row, flush=True)
        path.write_text(json.dumps(rows, indent=2) + "\n")
