"""Kinematics as streams: inverse kinematics, collision checks, grasps, placements, and the robot
stream bindings of a task's ``stream.pddl`` (`RobotStreams` on a `Scene`).

All of them work on a `worlds.drake_world.DrakeWorld` and leave its state as they found it;
samplers take an explicit `numpy.random.Generator`.
"""

from tamp.kinematics._collisions import Attachment, CollisionChecker
from tamp.kinematics._grasps import Grasp, sample_grasps
from tamp.kinematics._ik import IkConfig, IkResult, IkStatus, Kinematics
from tamp.kinematics._motion import arm_motion_problem, end_clearance
from tamp.kinematics._placements import resting_pose, sample_above, sample_placements
from tamp.kinematics._streams import (
    STREAM_MOTION,
    UNKNOWN_CONF,
    Conf,
    PreActionSpec,
    RobotStreams,
    Scene,
    Trajectory,
    yaw_symmetries,
)

__all__ = [
    "STREAM_MOTION",
    "UNKNOWN_CONF",
    "Attachment",
    "CollisionChecker",
    "Conf",
    "Grasp",
    "IkConfig",
    "IkResult",
    "IkStatus",
    "Kinematics",
    "PreActionSpec",
    "RobotStreams",
    "Scene",
    "Trajectory",
    "arm_motion_problem",
    "end_clearance",
    "resting_pose",
    "sample_above",
    "sample_grasps",
    "sample_placements",
    "yaw_symmetries",
]
