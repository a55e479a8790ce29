"""Coffee's close under BC: constant against cosine learning rate, over training seeds.

    python benchmarks/results/history/bc-coffee-schedule/sweep.py DEMO.hdf5 ... [--episodes 100]

Trains only the close (the insert is benchmarks/data/coffee/bc-all's, which `benchmarks/bc.py
--tasks coffee` leaves there) for each schedule and seed, evaluates `--episodes` rollouts on
seeds 1000.. with two workers, and writes `sweep.json` beside this file.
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
    parser.add_argument("--runs", default="constant:10000,cosine:10000,cosine:20000")
    args = parser.parse_args()
    rows = []
    for run in args.runs.split(","):
        schedule, steps = run.split(":")
        for seed in (int(s) for s in args.seeds.split(",")):
            out = DATA / f"sweep-{schedule}-{steps}-{seed}"
            out.mkdir(parents=True, exist_ok=True)
            shutil.copy(DATA / "bc-all" / "insert.pt", out / "insert.pt")
            config = BCConfig(
                task="coffee",
                action="close",
                data=tuple(args.data),
                out=out,
                steps=int(steps),
                lr_schedule=schedule,
                seed=seed,
            )
            trained = train_bc(config)
            result = evaluate(
                EvalConfig(task="coffee", skills=str(out), episodes=args.episodes, workers=2)
            )
            close = result.sections["close"]
            row = {
                "schedule": schedule,
                "steps": int(steps),
                "seed": seed,
                "final_loss": round(trained.final_loss, 3),
                "success_rate": result.success_rate,
                "close": f"{close.successes}/{close.attempts}",
                "failed_seeds": [r["seed"] for r in result.runs if not r["success"]],
            }
            rows.append(row)
            print(row, flush=True)
            (HERE / "sweep.json").write_text(json.dumps(rows, indent=2) + "\n")
