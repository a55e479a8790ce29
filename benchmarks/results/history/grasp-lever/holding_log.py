"""What the history scripts of this folder log of each holding motion: the object, the grasp
point in its frame (metres), how far it turned in the hand over the motion (degrees) and the
failure the motion gave."""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import tamp.execution._actions as actions


@contextmanager
def holding_motions() -> Iterator[list[dict[str, Any]]]:
    """Within the block, every holding motion the executor runs appends a row to the list."""
    rows: list[dict[str, Any]] = []
    plain = actions._move_holding

    def logged(world, values, config, tracking):  # type: ignore[no-untyped-def]
        reason = plain(world, values, config, tracking)
        _, _, _, obj, grasp = values
        X_GO = world.grasp_pose().inverse() @ world.pose(obj)
        rows.append(
            {
                "obj": obj,
                "grasp_in_obj": [round(v, 4) for v in grasp.X_GO.inverse().xyz],
                "turn": round(math.degrees(X_GO.angle_to(grasp.X_GO)), 1),
                "reason": reason,
            }
        )
        return reason

    actions._RUNNERS["move_holding"] = logged  # the executor looks its runners up here
    try:
        yield rows
    finally:
        actions._RUNNERS["move_holding"] = plain
