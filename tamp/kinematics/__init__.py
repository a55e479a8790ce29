"""Kinematics as streams: inverse kinematics, collision checks, grasps and placements.

All of them work on a `worlds.drake_world.DrakeWorld` and leave its state as they found it;
samplers take an explicit `numpy.random.Generator`.
"""

from tamp.kinematics._collisions import Attachment, CollisionChecker
from tamp.kinematics._ik import IkConfig, IkResult, IkStatus, Kinematics

__all__ = ["Attachment", "CollisionChecker", "IkConfig", "IkResult", "IkStatus", "Kinematics"]
