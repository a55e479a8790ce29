"""Tool Hang: insert the frame into the stand, then hang the tool on the frame (robosuite)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from tamp.kinematics._streams import PreActionSpec
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks._success import grasped, touching
from worlds.tasks._task import TaskDefinition

SOCKET = Pose((0.00375, 0.0, 0.162), (math.cos(-math.pi / 4), 0.0, math.sin(-math.pi / 4), 0.0))
"""The frame in the stand's frame once inserted: its bar's end in the socket, the bar upright
(the frame's x axis turned up, its z axis to the stand's -x), the arm along the stand's y axis.
The frame's origin is on the bar's bottom face, 3.75 mm off the bar's axis: shifted by as much,
the axis is the socket's."""

# The tool on the arm, 60 % of the way out: its ring's axis along the arm (the frame's y), its
# handle hanging down (the frame's -x, once the frame stands in the stand), the ring centred on
# the arm and the hook under its end together (x 0.172 to 0.18375), so that it slides over both.
_HUNG_ROTATION = np.array([[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]])
HUNG = Pose.from_matrix(
    np.block(
        [
            [_HUNG_ROTATION, np.array([[0.1775], [0.057], [0.00375]])],
            [np.zeros((1, 3)), np.ones((1, 1))],
        ]
    )
)
"""The tool in the frame's frame once hung."""

PRE_HANG = Pose((HUNG.xyz[0], 0.13, HUNG.xyz[2]), HUNG.wxyz)
"""The tool just beyond the arm's tip, its ring lined up with the arm."""

ARM_START, ARM_END = np.array([0.18, 0.0, 0.00375]), np.array([0.18, 0.095, 0.00375])
"""The arm's axis, in the frame's frame."""

RING_INNER, FRAME_THICKNESS = 0.0105, 0.0075

FRAME_LEVER = 0.03
"""Metres a grasp of the frame's bar may be from the frame's centre of mass (12.3 cm up the
bar): held nearer the bar's end, the frame pivots between the fingers on the way to the stand.
Of 30 scripted episodes it turned 20 degrees or more, or fell, in 4, all from grasps 1.4-4.7 cm
up the bar; a frame that fell can lie upside down, which no pre-insert configuration can take
(docs/experiments.md, grasp-lever). Within 3 cm of the centre the most it turned was 8 degrees."""

TOOL_LEVER = 0.035
"""Metres a grasp of the tool's handle may be from the tool's centre of mass (8.5 cm out from
the ring's centre). With grasps anywhere on the handle, BC failed 5 of the 19 episodes
that held the tool more than 12 cm out (one of them after the tool turned 31 degrees in the
hand), and 2 of the 30 that held it nearer (docs/experiments.md, grasp-lever)."""


SEATED = 0.01
"""Metres the frame's end may stand above the socket's floor once inserted: 3 of the socket's 4
cm hold it. `success` allows docs/tasks.md's 5 cm, which a frame resting on the socket's rim, 3.8 cm
up, also met; the insert section ended there and the frame fell at the next touch."""


IN_SOCKET = 0.025
"""Metres the frame's end may stand above the socket's floor and still count as inserted when
replanning (`TaskDefinition.kept`): a tool left on the arm by a failed hang tilts the frame in
its socket and lifts its end 1.2-1.5 cm, and a replan that had to take the frame out again,
with the tool on it, found no plan in 120 s. The rim, 3.8 cm up, stays out."""


def frame_inserted(world: PyBulletWorld, height: float = SEATED, wall: float = 0.006) -> bool:
    """The stand upright and the frame's end down in its socket: within `height` of its floor
    and `wall` of its axis (the first half of `success`, held to `SEATED`). The frame's origin
    is on the bar's face, so up to 6 mm off the axis between the walls."""
    stand, frame = world.pose("stand"), world.pose("frame")
    if stand.rotation()[2, 2] < math.cos(math.radians(10)):
        return False
    end = stand.inverse() @ frame
    return (
        abs(end.xyz[2] - SOCKET.xyz[2]) < height and max(abs(end.xyz[0]), abs(end.xyz[1])) <= wall
    )


def frame_in_socket(world: PyBulletWorld) -> bool:
    """`frame_inserted` to `IN_SOCKET`, with 2 mm more off the axis for a tilted bar's end:
    what a replan takes as inserted."""
    return frame_inserted(world, IN_SOCKET, wall=0.008)


BAR_AXIS = (np.array([0.0, 0.0, 0.00375]), np.array([1.0, 0.0, 0.0]))
"""A point on the frame's bar's axis and its direction, in the frame's frame (the origin is on
the bar's face)."""

_WALL_PAIRS = (("wall_px", "wall_nx"), ("wall_py", "wall_ny"))
"""The stand's opposite socket walls (parts of its base link, world.yaml)."""


def bar_between_walls(world: PyBulletWorld) -> bool:
    """robosuite's test that the frame is between the stand's walls: the line of its bar passes
    between the centres of each pair of opposite walls. A bar leaning on one wall passes: let
    go, an inserted bar leans 7-9 degrees in its socket."""
    X_SF = world.pose("stand").inverse() @ world.pose("frame")
    point = X_SF.transform(BAR_AXIS[0])
    direction = X_SF.rotation() @ BAR_AXIS[1]
    centres = {p.name: np.array(p.pose.xyz) for p in world.spec.body("stand").base.parts}
    return all(
        float(np.cross(centres[a] - point, direction) @ np.cross(centres[b] - point, direction))
        < 0.0
        for a, b in _WALL_PAIRS
    )


def success(world: PyBulletWorld) -> bool:
    """docs/tasks.md, as robosuite tests it: the stand tilted less than 10 degrees; the frame's end
    within 5 cm of the stand base; its bar between the socket's walls (`bar_between_walls`); the
    tool not touching the gripper, its hole touching the arm, its centre within
    (r_inner - t/2) of the arm's line, 5-100 % of the way along it."""
    stand, frame, tool = (world.pose(n) for n in ("stand", "frame", "tool"))
    if stand.rotation()[2, 2] < math.cos(math.radians(10)):
        return False
    end = stand.inverse() @ frame
    if math.dist(end.xyz, (0.0, 0.0, 0.0)) > 0.05 + 0.162 or not bar_between_walls(world):
        return False
    if grasped(world, "tool") or not touching(world, "tool", "frame"):
        return False
    X_frame_tool = frame.inverse() @ tool
    centre = np.array(X_frame_tool.xyz)
    axis = ARM_END - ARM_START
    along = float((centre - ARM_START) @ axis / (axis @ axis))
    distance = float(np.linalg.norm(centre - ARM_START - along * axis))
    return distance < RING_INNER - FRAME_THICKNESS / 2 and 0.05 <= along <= 1.0


DEFINITION = TaskDefinition(
    name="tool_hang",
    folder=Path(__file__).parent,
    goal="(and (Inserted frame stand insert-policy) (Hung tool frame hang-policy))",
    description="insert the frame into the stand, then hang the tool on the frame's arm",
    learned=("insert", "hang"),
    section_steps={"default": 100, "broad": 200},
    success=success,
    static_facts=("(Inserts frame stand)", "(Hangs tool frame)"),
    pre_actions={
        "insert": PreActionSpec(SOCKET, height=(0.045, 0.06), radius=0.003, outcome=SOCKET),
        "hang": PreActionSpec(
            PRE_HANG, height=(0.0, 0.01), radius=0.003, yaw_noise=0.02, outcome=HUNG
        ),
    },
    grasp_parts={"frame": "bar", "tool": "handle"},
    picked=("frame", "tool"),
    grasp_levers={"frame": FRAME_LEVER, "tool": TOOL_LEVER},
    achievements={
        "(Inserted frame stand insert-policy)": frame_inserted,
        "(Hung tool frame hang-policy)": success,
    },
    kept={"(Inserted frame stand insert-policy)": frame_in_socket},
    pre_streams={"sample-pre-insert": "insert", "sample-pre-hang": "hang"},
    outcome_streams={"predict-insertion": "insert", "predict-hanging": "hang"},
)
