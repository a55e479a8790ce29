"""Where objects can rest: stable placements on surfaces and inside regions, and the poses that
start the learned actions (above a peg, in front of a hook).
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from worlds.mass import lowest_point
from worlds.pose import Pose
from worlds.spec import Body, Region

CLEARANCE = 1e-4
"""A placed object floats this far above its surface, so that resting is not touching."""


def resting_pose(body: Body, x: float, y: float, yaw: float, surface_z: float = 0.0) -> Pose:
    """X_WO of `body` upright at (x, y) with `yaw`, its lowest point just above `surface_z`."""
    z = surface_z - lowest_point(body.base.parts) + CLEARANCE
    return Pose.from_rpy((x, y, z), (0.0, 0.0, yaw))


def sample_placements(body: Body, region: Region, rng: np.random.Generator) -> Iterator[Pose]:
    """Upright resting poses of `body` with its frame's (x, y) and yaw drawn uniformly from
    `region`, forever."""
    while True:
        yield resting_pose(
            body,
            float(rng.uniform(*region.x)),
            float(rng.uniform(*region.y)),
            float(rng.uniform(*region.yaw)),
            region.z,
        )


def sample_above(
    X_WF: Pose,
    rng: np.random.Generator,
    *,
    height: tuple[float, float],
    radius: float,
    yaw: tuple[float, float],
) -> Iterator[Pose]:
    """Poses near the frame `X_WF` (a peg's top, a socket, a hook's tip): within `radius` of it
    horizontally, `height` above it and turned by `yaw`, all about the world's vertical (so a
    frame tilted on its side is still approached from above)."""
    while True:
        angle = rng.uniform(-np.pi, np.pi)
        distance = radius * np.sqrt(rng.uniform())
        offset = np.array(
            [distance * np.cos(angle), distance * np.sin(angle), rng.uniform(*height)]
        )
        turn = Pose.from_rpy(rpy=(0.0, 0.0, rng.uniform(*yaw)))
        rotated = turn @ Pose((0.0, 0.0, 0.0), X_WF.wxyz)
        yield Pose(tuple(float(v) for v in np.array(X_WF.xyz) + offset), rotated.wxyz)  # type: ignore[arg-type]
