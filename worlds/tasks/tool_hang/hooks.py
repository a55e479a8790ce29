"""Tool Hang's tests that the task file's conditions cannot say: robosuite's frame-between-walls
and tool-on-arm checks."""

from __future__ import annotations

import numpy as np

from tamp.tasks.hooks import State

BAR_AXIS = (np.array([0.0, 0.0, 0.00375]), np.array([1.0, 0.0, 0.0]))
"""A point on the frame's bar's axis and its direction, in the frame's frame (the origin is on
the bar's face)."""

WALL_PAIRS = (("wall_px", "wall_nx"), ("wall_py", "wall_ny"))
"""The stand's opposite socket walls (parts of its base link, world.yaml)."""

ARM_START, ARM_END = np.array([0.18, 0.0, 0.00375]), np.array([0.18, 0.095, 0.00375])
"""The frame's arm's axis, in the frame's frame."""

RING_INNER, FRAME_THICKNESS = 0.0105, 0.0075


def bar_between_walls(state: State) -> bool:
    """robosuite's test that the frame is between the stand's walls: the line of its bar passes
    between the centres of each pair of opposite walls. A bar leaning on one wall passes: let
    go, an inserted bar leans 7-9 degrees in its socket."""
    X_SF = state.pose("stand").inverse() @ state.pose("frame")
    point = X_SF.transform(BAR_AXIS[0])
    direction = X_SF.rotation() @ BAR_AXIS[1]
    centres = {a: np.array(state.part("stand", a).pose.xyz) for pair in WALL_PAIRS for a in pair}
    return all(
        float(np.cross(centres[a] - point, direction) @ np.cross(centres[b] - point, direction))
        < 0.0
        for a, b in WALL_PAIRS
    )


def tool_on_arm(state: State) -> bool:
    """The tool's ring around the frame's arm: its centre within (r_inner - t/2) of the arm's
    line, 5-100 % of the way along it."""
    X_frame_tool = state.pose("frame").inverse() @ state.pose("tool")
    centre = np.array(X_frame_tool.xyz)
    axis = ARM_END - ARM_START
    along = float((centre - ARM_START) @ axis / (axis @ axis))
    distance = float(np.linalg.norm(centre - ARM_START - along * axis))
    return distance < RING_INNER - FRAME_THICKNESS / 2 and 0.05 <= along <= 1.0
