"""Coffee Preparation: mug onto the machine, lid open; drawer open; pod in, lid closed (mimicgen)."""

from __future__ import annotations

import math
from pathlib import Path

from tamp.kinematics._streams import PreActionSpec
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.tasks._task import TaskDefinition
from worlds.tasks.coffee.task import FINGERS_DOWN, HOLDER, LID_PUSH, pod_in_machine

MUG_SPOT = Pose((0.11, 0.0, 0.0201))
"""The mug on the machine's base, in front of the holder, in the machine frame."""

LID_LIFT = Pose.from_rpy((0.085, 0.04, 0.005), (math.pi / 2, 0.0, 0.0))
"""Where the hand pinches a closed lid to lift it, in the lid's frame: at its side edge near the
front, pointing across the lid (lid -y), the fingers above and below the plate. The lid turns
about its y axis, so the hand rolls about its own axis as it lifts (the front edge faces away
from the robot, and from above the fingers found nothing to hold)."""

KNOB = Pose.from_rpy((-0.102, 0.0, 0.045), (0.0, math.pi / 2, 0.0))
"""The drawer's knob, approached from the front: the grasp frame in the drawer link's frame,
its z axis into the drawer, 5 mm out from the knob's middle. At the middle Drake passed the
classical move there and Bullet blocked it with a finger 4-5 mm into the drawer beside the
knob, on every sample (two episodes of 20 ended at the replan limit). The section starts 1 cm
further out (`PreActionSpec.standoff`): from 5 mm, the fingertips were 3.7-4.7 mm off the drawer's
face, and seed 8's moves there brushed it and stuck, ten plans running
(docs/experiments.md, coffee-prep-8)."""


def mug_placed(world: PyBulletWorld) -> bool:
    mug = world.pose("machine").inverse() @ world.pose("mug")
    upright = mug.rotation()[2, 2] > math.cos(math.radians(15))
    return upright and math.hypot(mug.xyz[0] - MUG_SPOT.xyz[0], mug.xyz[1] - MUG_SPOT.xyz[1]) < 0.03


def lid_open(world: PyBulletWorld) -> bool:
    # Open enough for the pod to pass: at 60 degrees, where the skill used to stop, the lid
    # still leaned over the holder and no pre-insertion configuration was free.
    return world.joint("machine", "lid_joint") > math.radians(80)


def drawer_open(world: PyBulletWorld) -> bool:
    # Out far enough to pick the pod from above (the drawer's full 16 cm, world.yaml): at 10
    # cm, where the skill used to stop, and at 14.8, every grasp met the cabinet's top.
    return world.joint("cabinet", "drawer_joint") > 0.155


def lid_closed_on_pod(world: PyBulletWorld) -> bool:
    return world.joint("machine", "lid_joint") < math.radians(15) and pod_in_machine(world)


def success(world: PyBulletWorld) -> bool:
    """docs/tasks.md: Coffee's success (lid closed, pod in the holder) and the mug placed."""
    return (
        world.joint("machine", "lid_joint") < math.radians(15)
        and pod_in_machine(world)
        and mug_placed(world)
    )


DEFINITION = TaskDefinition(
    name="coffee_preparation",
    folder=Path(__file__).parent,
    goal=(
        "(and (Stacked mug machine place-policy) (DrawerOpen cabinet drawer-policy)"
        " (Inserted pod machine insert-policy) (Closed machine close-policy))"
    ),
    description="place the mug on the machine and open the lid, open the drawer, insert the pod, close the lid",
    learned=("place-on", "open-lid", "open-drawer", "insert", "close"),
    success=success,
    static_facts=(
        "(Stacks mug machine)",
        "(Lidded machine)",
        "(Inserts pod machine)",
        "(Drawer cabinet)",
        "(InDrawer pod cabinet)",
    ),
    pre_actions={
        "place-on": PreActionSpec(
            MUG_SPOT, height=(0.02, 0.04), radius=0.005, yaw_noise=math.pi, outcome=MUG_SPOT
        ),
        "open-lid": PreActionSpec(
            LID_LIFT, height=(0.0, 0.002), radius=0.002, link="lid", holding=False, pinch=True
        ),
        "open-drawer": PreActionSpec(
            KNOB,
            height=(0.0, 0.005),
            radius=0.002,
            link="drawer",
            holding=False,
            pinch=True,
            standoff=0.01,
        ),
        "insert": PreActionSpec(
            HOLDER, height=(0.07, 0.09), radius=0.003, yaw_noise=math.pi, outcome=HOLDER
        ),
        "close": PreActionSpec(
            LID_PUSH, height=(0.0, 0.02), link="lid", holding=False, base_rotation=FINGERS_DOWN
        ),
    },
    grasp_parts={"mug": "body"},
    picked=("mug",),
    achievements={
        "(Stacked mug machine place-policy)": mug_placed,
        "(LidOpen machine open-policy)": lid_open,
        "(DrawerOpen cabinet drawer-policy)": drawer_open,
        "(Inserted pod machine insert-policy)": pod_in_machine,
        "(Closed machine close-policy)": lid_closed_on_pod,
    },
    fluent_joints={
        "lidopen": ("lid_joint", 1.7),
        "closed": ("lid_joint", 0.0),
        "draweropen": ("drawer_joint", 0.16),
    },
    pre_streams={
        "sample-pre-place": "place-on",
        "sample-pre-open-lid": "open-lid",
        "sample-pre-open-drawer": "open-drawer",
        "sample-pre-insert": "insert",
        "sample-pre-close": "close",
    },
    outcome_streams={"predict-placing": "place-on", "predict-insertion": "insert"},
)
