"""Three Piece broad, seed 1021: whether the arm can take piece_2 at its start pose, and at
the pose observed after BC's insert; for each of 12 grasps the IK status and, when it fails,
the body without which it solves.

    PYTHONPATH=. python benchmarks/results/history/blocked-piece/blocked_grasps.py
"""

from __future__ import annotations

import numpy as np

from tamp.kinematics._streams import RobotStreams
from worlds.pose import Pose
from worlds.tasks import TASKS
from worlds.tasks._task import sample_task

# Observed at the replan after BC's insert (`replan-1021.log`'s episode, printed by a probe).
AFTER_INSERT = {
    "base": Pose((0.002273, -0.089018, -1e-05), (0.931949937061229, 0.0, 0.0, 0.3625869755128707)),
    "piece_1": Pose(
        (-1.8e-05, -0.08875, -1e-05), (0.3634749839269548, 0.0, 0.0, -0.931603958804008)
    ),
    "piece_2": Pose(
        (-0.074312, -0.196735, -1e-05), (0.9780662489252275, 0.0, 0.0, -0.2082940530124054)
    ),
}


def main() -> None:
    instance = sample_task(TASKS["three_piece"], 1021, "broad")
    for label, poses in (("start", dict(instance.poses)), ("after the insert", AFTER_INSERT)):
        scene = instance.scene()
        scene.set_poses(poses)
        rng = np.random.default_rng(0)
        grasps = RobotStreams(scene).sample_grasp("piece_2", rng)
        ignore = scene.pick_ignores.get("piece_2", ())
        X_WO = scene.world.pose("piece_2")
        rows = []
        for _ in range(12):
            (grasp,) = next(grasps)
            X_WG = X_WO @ grasp.X_GO.inverse()
            result = scene.kinematics.solve(X_WG, rng, ignore=ignore, config=scene.ik)
            row = result.status.value
            if not result.solved:
                for other in ("piece_1", "base"):
                    with scene.kinematics.checker.without([other]):
                        freed = scene.kinematics.solve(X_WG, rng, ignore=ignore, config=scene.ik)
                    if freed.solved:
                        row += f" (solves without {other})"
                        break
            rows.append(row)
        print(f"{label}: piece_2 at {poses['piece_2'].xyz}, base at {poses['base'].xyz}")
        print("  " + "; ".join(rows), flush=True)


if __name__ == "__main__":
    main()
