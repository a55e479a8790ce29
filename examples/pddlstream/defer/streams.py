"""The bindings and problem of PDDLStream's advanced/defer example, in this project's format.

``test-pose`` never holds (its run.py binds PDDLStream's ``empty_test``), so the planner has to
find that the pose it samples in the region is the way; ``motion`` is deferred past the pick
(solve with ``deferred_streams={'motion'}``, ``replan_after={'pick'}``, as its run.py does).
"""

from __future__ import annotations

from tamp.streams import GeneratedProblem, from_fn, from_test

Point = tuple[float, float]
GRASP = (0.0, 1.0)


def inverse_kinematics(pose: Point) -> tuple[Point]:
    return ((pose[0] + GRASP[0], pose[1] + GRASP[1]),)


def motion(q1: Point, q2: Point) -> tuple[tuple[Point, Point]]:
    return ((q1, q2),)


STREAMS = {
    "test-pose": from_test(lambda pose, region: False),
    "sample-pose": from_fn(lambda region: ((2.0, 0.0),)),
    "inv-kin": from_fn(inverse_kinematics),
    "motion": from_fn(motion),
}


def into_region() -> GeneratedProblem:
    return GeneratedProblem(
        "(define (problem into-region) (:domain defer)\n"
        "  (:objects block1 region1 p0 q0)\n"
        "  (:init (Conf q0) (AtConf q0) (HandEmpty) (Block block1) (Pose p0) (AtPose block1 p0)\n"
        "         (Region region1))\n"
        "  (:goal (In block1 region1)))\n",
        {"p0": (1.0, 0.0), "q0": (0.0, 0.0)},
    )


PROBLEMS = {"into_region": into_region}
VALUES = into_region().values
