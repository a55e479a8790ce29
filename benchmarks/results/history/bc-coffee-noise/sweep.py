"""Coffee's close under BC with and without observation noise, over training seeds.

    PYTHONPATH=. python benchmarks/results/history/bc-coffee-noise/sweep.py DEMO.hdf5 ... \
        [--noise 0,0.05] [--seeds 0,1] [--episodes 100]

Trains only the close (the insert is benchmarks/data/coffee/bc-all's, which `benchmarks/bc.py
--tasks coffee` leaves there) for each `BCConfig.obs_noise` and training seed, evaluates
`--episodes` whole-task rollouts on seeds 1000.. with two workers, and appends each row to
`sweep.json` beside this file.
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

from learning.bc import BCConfig, train_bc
from learning.eval import EvalConfig, evaluate

HERE = Path(__file__).parent
DATA = HERE.parents[2] / "data" / "coffee"

if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("data", type=Path, nargs="+")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--seeds", default="0,1")
    parser.add_argument("--noise", default="0,0.05")
    args = parser.parse_args()
    results = HERE / "sweep.json"
    rows = json.loads(results.read_text()) if results.is_file() else []
    for noise in (float(n) for n in args.noise.split(",")):
        for seed in (int(s) for s in args.seeds.split(",")):
            out = DATA / f"noise-{noise}-{seed}"
            shutil.rmtree(out, ignore_errors=True)  # trained afresh, not resumed
            out.mkdir(parents=True)
            shutil.copy(DATA / "bc-all" / "insert.pt", out / "insert.pt")
            config = BCConfig(
                task="coffee",
                action="close",
                data=tuple(args.data),
                out=out,
                obs_noise=noise,
                seed=seed,
            )
            trained = train_bc(config)
            result = evaluate(
                EvalConfig(task="coffee", skills=str(out), episodes=args.episodes, workers=2)
            )
            close = result.sections["close"]
            row = {
                "obs_noise": noise,
                "seed": seed,
                "final_loss": round(trained.final_loss, 3),
                "train_seconds": round(trained.seconds),
                "success_rate": result.success_rate,
                "close": f"{close.successes}/{close.attempts}",
                "failed_seeds": [r["seed"] for r in result.runs if not r["success"]],
            }
            rows.append(row)
            print(row, flush=True)
            results.write_text(json.dumps(rows, indent=2) + "\n")
