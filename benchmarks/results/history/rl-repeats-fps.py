"""Frames per second of RL finetuning's workers on Three Piece place-on (no updates):

python rl-repeats-fps.py REPEATS FRAMES ACTION STD
"""

import sys
import time
from pathlib import Path

from learning.rl import AgentConfig, RLConfig, train_rl


def main() -> None:
    repeats, frames, action, std = (
        int(sys.argv[1]),
        int(sys.argv[2]),
        sys.argv[3],
        float(sys.argv[4]),
    )
    config = RLConfig(
        task="three_piece",
        action=action,
        bc=Path("benchmarks/data/three_piece/bc-all"),
        out=Path(f"/tmp/fps-{repeats}"),
        agent=AgentConfig(mode="init", std_start=std, std_end=std),
        frames=frames,
        repeats=repeats,
        seed_frames=10**6,
        checkpoint_every=10**6,
    )
    start = time.perf_counter()
    result = train_rl(config)
    seconds = time.perf_counter() - start
    print(
        f"repeats {repeats}: {result.frames} frames, {result.episodes} sections, "
        f"{seconds:.1f} s, {result.frames / seconds:.1f} frames/s"
    )


if __name__ == "__main__":
    main()
