"""RL on Three Piece place-on from the 10-demo BC policy, then a whole-task evaluation:

python ab.py WARMUP FRAMES NAME
"""

import shutil
import sys
import time
from pathlib import Path

from learning.eval import EvalConfig, evaluate
from learning.rl import AgentConfig, RLConfig, train_rl


def main() -> None:
    warmup, frames, name = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    bc = Path("/work/main/benchmarks/data/three_piece/bc-10")
    out = Path(f"/tmp/ab/{name}")
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    shutil.copy(bc / "insert.pt", out / "insert.pt")  # insert keeps its BC policy
    config = RLConfig(
        task="three_piece",
        action="place-on",
        bc=bc,
        out=out,
        agent=AgentConfig(mode="init", critic_warmup=warmup),
        frames=frames,
        workers=2,
        repeats=4,
    )
    start = time.perf_counter()
    result = train_rl(config)
    seconds = time.perf_counter() - start
    print(
        name,
        "train",
        round(seconds, 1),
        "fps",
        round(result.frames / seconds, 1),
        "episodes",
        result.episodes,
        "last-window",
        result.success_rate,
        flush=True,
    )
    evaluation = evaluate(
        EvalConfig(task="three_piece", skills=str(out), episodes=50, workers=2, fill_scripted=True)
    ).to_json()
    sections = {k: (v["success_rate"], v["mean_steps"]) for k, v in evaluation["sections"].items()}
    print(name, "eval", evaluation["success_rate"], sections, flush=True)


if __name__ == "__main__":
    main()
