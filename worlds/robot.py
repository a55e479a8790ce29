"""The Franka Panda as both engines load it: file, joint names, and its gripper frames."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import pybullet_data

from worlds.pose import Pose

ARM_JOINTS = tuple(f"panda_joint{i}" for i in range(1, 8))
FINGER_JOINTS = ("panda_finger_joint1", "panda_finger_joint2")
HAND_LINK = "panda_hand"
FINGER_LINKS = ("panda_leftfinger", "panda_rightfinger")

X_HandGrasp = Pose((0.0, 0.0, 0.1034))
"""The grasp frame G between the fingertips, in the hand frame: a grasped object's pose in the
gripper is given in G (z out of the palm, y along the finger motion)."""

FINGERTIP_REACH = 0.0135
"""How far the finger pads reach past G along its z (measured on the Panda's collision meshes):
a grasp frame closer than this to the surface an object rests on drives the fingertips into it."""

MAX_FINGER_WIDTH = 0.08
"""The widest the fingers open, in metres (each finger travels 0.04)."""


@dataclass(frozen=True)
class RobotModel:
    urdf: Path

    @property
    def meshes(self) -> Path:
        return self.urdf.parent / "meshes"


def panda_model(urdf: str = "franka_panda/panda.urdf") -> RobotModel:
    path = Path(urdf) if os.path.isabs(urdf) else Path(pybullet_data.getDataPath()) / urdf
    if not path.exists():
        raise FileNotFoundError(f"no robot model at {path}")
    return RobotModel(path)
