"""PDDLStream's advanced/adl example: no streams. (imply (A) (B)) holds with B true; the goal is
Goal or Unachievable."""

from __future__ import annotations

from tamp.streams import GeneratedProblem

STREAMS: dict[str, object] = {}


def imply() -> GeneratedProblem:
    return GeneratedProblem(
        "(define (problem imply) (:domain debug)\n"
        "  (:objects ten)\n"
        "  (:init (B) (P1 ten))\n"
        "  (:goal (or (Goal) (Unachievable))))\n",
        {"ten": 10},
    )


PROBLEMS = {"imply": imply}
VALUES = imply().values
