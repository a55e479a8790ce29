"""Collision-free joint-space motion: planners behind one protocol, shortcutting, verification
at a resolution with a physical meaning, and time parameterisation.

    problem = MotionProblem(space, validity)   # validity(q) -> bool, True when free
    result = plan_motion(problem, q_start, q_goal, rng, MotionConfig(planner="rrt-connect"))
    if result.solved:
        trajectory = retime(result.path)           # trapezoidal, rest to rest
        positions, velocities = trajectory.at_rate(240)

Nothing here knows about robots or worlds: `tamp.kinematics.arm_motion_problem` builds the
problem for the Panda in a Drake world.
"""

from tamp.motion._config import PLANNERS, MotionConfig
from tamp.motion._plan import MotionResult, MotionStatus, plan_motion
from tamp.motion._space import Array, Conf, JointSpace, MotionProblem, path_sweep
from tamp.motion._timing import JointLimits, TimedTrajectory, retime

__all__ = [
    "PLANNERS",
    "Array",
    "Conf",
    "JointLimits",
    "JointSpace",
    "MotionConfig",
    "MotionProblem",
    "MotionResult",
    "MotionStatus",
    "TimedTrajectory",
    "path_sweep",
    "plan_motion",
    "retime",
]
