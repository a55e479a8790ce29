"""The bindings and problems of PDDLStream's discrete_tamp example, in this project's format.

Cells are integer points ``(x, 0)`` of a row; the hand reaches a cell from right above it (the
grasp offset is zero), so a configuration is the cell's point; a move costs its L1 length. The
poses a block may be put on are a fixed list (``sample-pose`` gives them one by one), so every
stream is finite: a problem with no plan is found infeasible.

``PROBLEMS``: PDDLStream's ``shift_one`` and ``shift_all`` (its ``primitives.py``), and
``crowded``, ``shift_one`` with no free cell, which has no plan.
"""

from __future__ import annotations

from tamp.streams import GeneratedProblem, from_fn, from_gen_fn, from_test

Cell = tuple[int, int]

START: Cell = (0, -1)
"""Where the hand starts, below the row."""
PARKED: Cell = (100, 100)
"""The configuration of the domain's constant q100 (PDDLStream's example of a constant)."""


def distance(q1: Cell, q2: Cell) -> float:
    return float(abs(q2[0] - q1[0]) + abs(q2[1] - q1[1]))


def _problem(name: str, blocks: int, cells: int, goals: dict[int, int]) -> GeneratedProblem:
    """`blocks` blocks on the first cells of a row of `cells`; the free cells are the sampled
    poses; `goals` sends block i to cell j."""
    assert 1 <= blocks <= cells
    names = [f"b{i}" for i in range(blocks)]
    known = sorted(set(range(blocks)) | set(goals.values()))
    free = list(range(blocks, cells))
    init = ["(CanMove)", "(HandEmpty)", "(Conf q100)", "(Conf q0)", "(AtConf q0)"]
    init += [f"(Block {b})" for b in names]
    init += [f"(Pose c{x})" for x in known]
    init += [f"(AtPose {b} c{i})" for i, b in enumerate(names)]
    goal = " ".join(f"(AtPose b{i} c{x})" for i, x in goals.items())
    text = (
        f"(define (problem {name}) (:domain discrete-tamp)\n"
        f"  (:objects {' '.join(names)} {' '.join(f'c{x}' for x in known)} q0)\n"
        f"  (:init {' '.join(init)} (= (total-cost) 0))\n"
        f"  (:goal (and {goal}))\n"
        "  (:metric minimize (total-cost)))\n"
    )
    values: dict[str, object] = {f"c{x}": (x, 0) for x in known}
    values.update({"q0": START, "q100": PARKED})
    streams = {"sample-pose": from_gen_fn(lambda: (((x, 0),) for x in free))}
    return GeneratedProblem(text, values, streams)


def shift_one(blocks: int = 2, cells: int = 9) -> GeneratedProblem:
    """b0 onto the next cell, where b1 stands."""
    return _problem(f"shift-one-{blocks}", blocks, cells, {0: 1})


def shift_all(blocks: int = 2, cells: int = 9) -> GeneratedProblem:
    """Every block one cell along."""
    return _problem(f"shift-all-{blocks}", blocks, cells, {i: i + 1 for i in range(blocks)})


def crowded(blocks: int = 2) -> GeneratedProblem:
    """`shift_one` on a row with no free cell: b1 has nowhere to go, and there is no plan."""
    return _problem(f"crowded-{blocks}", blocks, blocks, {0: 1})


STREAMS = {
    # Each problem gives its free cells (GeneratedProblem.streams); these are problem.pddl's.
    "sample-pose": shift_one(2).streams["sample-pose"],
    "inverse-kinematics": from_fn(lambda pose: (pose,)),
    "test-cfree": from_test(lambda p1, p2: p1 != p2),
}
FUNCTIONS = {"distance": distance}
PROBLEMS = {"shift_one": shift_one, "shift_all": shift_all, "crowded": crowded}

# problem.pddl is shift_one(2); its values:
VALUES = shift_one(2).values
