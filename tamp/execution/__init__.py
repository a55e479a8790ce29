"""Execution in PyBullet: trajectories followed under position control, grasps by friction,
and the loop of the paper's Algorithm 1 (plan, run classical actions, hand off learned ones,
replan).

    with PyBulletWorld(instance.spec) as world:
        for name, pose in instance.poses.items():
            world.set_pose(name, pose)
        report = run_episode(world, instance, nominal_outcomes(instance))
"""

from tamp.execution._actions import (
    ExecutionConfig,
    StepReport,
    StepStatus,
    execute_classical,
)
from tamp.execution._controller import ControllerConfig, Tracking, follow
from tamp.execution._effects import GroundEffect, ground_effects
from tamp.execution._loop import (
    Failure,
    Handoff,
    LearnedHandler,
    Outcome,
    RunConfig,
    RunReport,
    nominal_outcomes,
    plan_seed,
    run_episode,
)
from tamp.execution._task import (
    ROLE_ARITY,
    ROLES,
    RobotTask,
    RobotTaskInstance,
    SymbolicState,
    Test,
    Vocabulary,
)

__all__ = [
    "ROLES",
    "ROLE_ARITY",
    "ControllerConfig",
    "ExecutionConfig",
    "Failure",
    "GroundEffect",
    "Handoff",
    "LearnedHandler",
    "Outcome",
    "RobotTask",
    "RobotTaskInstance",
    "RunConfig",
    "RunReport",
    "StepReport",
    "StepStatus",
    "SymbolicState",
    "Test",
    "Tracking",
    "Vocabulary",
    "execute_classical",
    "follow",
    "ground_effects",
    "nominal_outcomes",
    "plan_seed",
    "run_episode",
]
