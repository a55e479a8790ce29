"""PDDLStream's 2-D kitchen, in this project's format, with its debug streams.

PDDLStream runs this example with ``SHARED_DEBUG`` streams: every call of a stream returns the
same value for each output, whatever the inputs. The bindings here do the same, so the problem is
the example's: long plans (fill, pour, scoop, dump, stir, stack) over shared stream outputs.
``PROBLEMS['coffee']`` is its run.py's problem.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from tamp.streams import GeneratedProblem, from_fn

OUTPUTS = {
    "sample-motion": ("?u",),
    "sample-push": ("?p", "?p2", "?u"),
    "sample-pour": ("?g", "?p", "?u"),
    "sample-stack": ("?p",),
    "sample-grasp-ctrl": ("?p", "?u"),
    "sample-grasp-stirrer": ("?g",),
    "sample-grasp-cup": ("?g",),
    "sample-fill": ("?p",),
    "sample-scoop": ("?p", "?p2", "?g", "?u"),
    "sample-dump": ("?p", "?p3", "?u"),
    "sample-stir": ("?p", "?u"),
}


def shared(stream: str) -> Callable[..., tuple[str, ...]]:
    """The debug binding: one value per output of `stream`, the same on every call."""
    values = tuple(f"@{stream}{output}" for output in OUTPUTS[stream])

    def binding(*inputs: Any, fluents: Any = ()) -> tuple[str, ...]:
        return values

    return binding


STREAMS = {name: from_fn(shared(name)) for name in OUTPUTS}


def coffee() -> GeneratedProblem:
    """Coffee, cream and sugar in the cup, stirred, the cup on the coaster (block), which has to
    be at (-25, 0, 0), and the gripper empty."""
    poses = {
        "gripper": (0.0, 15.0, 0.0),
        "cup": (7.5, 0.0, 0.0),
        "sugar_cup": (-10.0, 0.0, 0.0),
        "cream_cup": (15.0, 0.0, 0.0),
        "spoon": (0.5, 0.5, 0.0),
        "stirrer": (20.0, 0.5, 0.0),
        "block": (-20.0, 0.0, 0.0),
    }
    kinds = {
        "gripper": ["IsGripper"],
        "cup": ["IsCup"],
        "sugar_cup": ["IsCup"],
        "cream_cup": ["IsCup"],
        "spoon": ["IsSpoon", "IsStirrer"],
        "stirrer": ["IsStirrer"],
        "block": ["IsBlock"],
    }
    init = [
        "(IsPose block goal-block)",
        "(Empty gripper)",
        "(CanMove gripper)",
        "(HasSugar sugar_cup)",
        "(HasCream cream_cup)",
        "(IsPourable cream_cup)",
        "(Stackable cup block)",
        "(Clear block)",
    ]
    for name in poses:
        init += [f"({kind} {name})" for kind in kinds[name]]
        init += [
            f"(IsPose {name} at-{name})",
            f"(AtPose {name} at-{name})",
            f"(TableSupport at-{name})",
        ]
    goal = [
        "(AtPose block goal-block)",
        "(On cup block)",
        "(HasCoffee cup)",
        "(HasCream cup)",
        "(HasSugar cup)",
        "(Mixed cup)",
        "(Empty gripper)",
    ]
    objects = [*poses, "goal-block", *(f"at-{n}" for n in poses)]
    values: dict[str, object] = {f"at-{n}": p for n, p in poses.items()}
    values["goal-block"] = (-25.0, 0.0, 0.0)
    return GeneratedProblem(
        "(define (problem coffee) (:domain kitchen2d)\n"
        f"  (:objects {' '.join(objects)})\n"
        f"  (:init {' '.join(init)} (= (total-cost) 0))\n"
        f"  (:goal (and {' '.join(goal)}))\n"
        "  (:metric minimize (total-cost)))\n",
        values,
    )


PROBLEMS = {"coffee": coffee}
VALUES = coffee().values
