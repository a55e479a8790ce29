"""Place-on section starts of Three Piece: the demos' (benchmarks/data/three_piece/demos-*.hdf5)
against 40 the scheduler delivers now; mean and deviation of each observation key."""

import h5py
import numpy as np

from learning.scheduler import SchedulerConfig, TampScheduler


def demo_starts(files: list[str]) -> list[dict[str, np.ndarray]]:
    starts = []
    for name in files:
        with h5py.File(name) as file:
            for episode in file["data"].values():
                if episode.attrs["action"] == "place-on":
                    starts.append({key: episode["obs"][key][0] for key in episode["obs"]})
    return starts


def main() -> None:
    demos = demo_starts([f"benchmarks/data/three_piece/demos-{k}.hdf5" for k in (0, 100)])
    config = SchedulerConfig(
        task="three_piece", action="place-on", fill="benchmarks/data/three_piece/bc-all"
    )
    now = []
    with TampScheduler(config) as env:
        for _ in range(40):
            observation, _ = env.reset()
            now.append({key: np.asarray(value) for key, value in observation.items()})
    for key in demos[0]:
        a, b = np.array([x[key] for x in demos]), np.array([x[key] for x in now])
        print(key, "demo mean", a.mean(0).round(3), "std", a.std(0).round(3))
        print(" " * len(key), "now  mean", b.mean(0).round(3), "std", b.std(0).round(3))


if __name__ == "__main__":
    main()
