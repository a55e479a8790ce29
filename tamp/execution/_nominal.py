"""A learned action's nominal outcome, set directly in the world: the stand-in for a skill
while none is trained (measuring the classical part alone), read off the action's PDDL effects.

Added at-pose facts (`Vocabulary.at_pose`, ``AtPose ?o ?p``) put the object at its predicted pose; added facts of a predicate
the task maps to a fixture joint position (``LidOpen``, ``Closed``) put the joint there;
the fingers open when the action leaves the hand empty. The arm goes back to its home
configuration, out of the way of what moved (where a learned action ends is unknown to the
planner anyway: ``qhat``).
"""

from __future__ import annotations

from tamp.execution._controller import ControllerConfig, hold
from tamp.execution._effects import ground_effects
from tamp.execution._task import RobotTaskInstance
from tamp.streams import PlanAction
from worlds.pybullet_world import PyBulletWorld
from worlds.robot import MAX_FINGER_WIDTH


def apply_nominal_outcome(
    world: PyBulletWorld,
    instance: RobotTaskInstance,
    action: PlanAction,
    controller: ControllerConfig,
) -> None:
    """Make `action`'s effects true in `world` as the plan predicted them."""
    definition = instance.definition
    joints = definition.fluent_joints
    at_pose = definition.vocabulary.at_pose.lower()
    hand_empty = definition.vocabulary.hand_empty.lower()
    movable = {b.name for b in instance.spec.objects}
    release = False
    for effect in ground_effects(definition.domain, action):
        predicate, added, values = effect.predicate, effect.added, effect.values
        if predicate == at_pose and added and values[0] in movable:
            world.set_pose(values[0], values[1])
        elif predicate in joints and added:
            joint, position = joints[predicate]
            world.set_joint(values[0], joint, position)
        elif predicate == hand_empty and added:
            release = True
    world.set_arm(instance.spec.robot.home)
    if release:
        world.set_gripper(MAX_FINGER_WIDTH)
    # Let what moved settle, the arm holding still.
    gripper = (MAX_FINGER_WIDTH if release else world.gripper_width(), controller.grip_force)
    hold(world, controller, controller.settle_steps, gripper)
