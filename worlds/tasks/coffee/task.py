"""Coffee: put the pod into the machine and close the lid (mimicgen)."""

from __future__ import annotations

import math
from pathlib import Path

from tamp.kinematics._streams import PreActionSpec
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks._task import TaskDefinition

HOLDER = Pose((0.02, 0.0, 0.0641))
"""The pod (its bottom's centre) in the machine frame, sitting in the holder's well."""

HOLDER_HALF, POD_RADIUS, POD_HEIGHT = 0.0295, 0.0243, 0.0462
HOLDER_BOTTOM, LID_BOTTOM = 0.064, 0.15
"""Heights in the machine frame."""

LID_PUSH = Pose.from_rpy((0.085, 0.0, 0.03), (math.pi, 0.0, 0.0))
"""Where the hand starts pushing a lid shut: above its front edge, in the lid's frame."""

FINGERS_DOWN = Pose.from_rpy(rpy=(math.pi, 0.0, 0.0))
"""The gripper pointing straight down, fingers across the machine: it pushes an open lid's back
(which faces backwards and down) with the side of its fingers."""


def pod_in_machine(world: PyBulletWorld) -> bool:
    """The pod within (r_holder - r_pod) of the holder's axis horizontally, its bottom above the
    holder's bottom and its top below the lid's bottom."""
    pod = world.pose("machine").inverse() @ world.pose("pod")
    x, y, z = pod.xyz
    return (
        math.hypot(x - HOLDER.xyz[0], y - HOLDER.xyz[1]) < HOLDER_HALF - POD_RADIUS
        and z > HOLDER_BOTTOM - 0.002
        and z + POD_HEIGHT < LID_BOTTOM
    )


def success(world: PyBulletWorld) -> bool:
    """docs/tasks.md: the lid's hinge angle below 15 degrees, and the pod in the holder."""
    return world.joint("machine", "lid_joint") < math.radians(15) and pod_in_machine(world)


DEFINITION = TaskDefinition(
    name="coffee",
    folder=Path(__file__).parent,
    goal="(and (Inserted pod machine insert-policy) (Closed machine close-policy))",
    description="insert the pod into the machine's holder and close the lid",
    learned=("insert", "close"),
    success=success,
    fluent_joints={"closed": ("lid_joint", 0.0)},
    # Closing follows inserting, from wherever it ended: the two form one handoff section.
    static_facts=(
        "(Inserts pod machine)",
        "(Lidded machine)",
    ),
    pre_actions={
        "insert": PreActionSpec(
            HOLDER,
            height=(0.07, 0.09),
            radius=0.003,
            yaws=(0.0,),
            yaw_noise=math.pi,
            outcome=HOLDER,
        ),
        "close": PreActionSpec(
            LID_PUSH, height=(0.0, 0.02), link="lid", holding=False, base_rotation=FINGERS_DOWN
        ),
    },
    grasp_parts={},
    picked=("pod",),
    achievements={
        "(Inserted pod machine insert-policy)": pod_in_machine,
        "(Closed machine close-policy)": success,
    },
    pre_streams={"sample-pre-insert": "insert", "sample-pre-close": "close"},
    outcome_streams={"predict-insertion": "insert"},
)
