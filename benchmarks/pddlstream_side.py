"""PDDLStream itself on one problem of the suite: the anchor's side of benchmarks/pddlstream_suite.py.

    ANCHOR/.venv/bin/python benchmarks/pddlstream_side.py '{"example": "continuous_tamp",
        "problem": "tight", "arguments": {"blocks": 2}, "algorithm": "adaptive", "seed": 0,
        "timeout": 60}'

It runs under the anchor's Python (PYTHONPATH at the unpacked PDDLStream, see
../shared/anchors/pddlstream/README.md) in a scratch working directory, as pddlstream_suite.py
starts it; it imports PDDLStream and its examples, never this project. (PDDLStream keeps stream statistics
in ``statistics/`` under the working directory and reads them back on the next run: each run
needs a fresh directory, or seeds learn from each other.) Each problem is built the
way the example's run.py builds it (the stream maps, the stream info, the planner and the solve
options are that file's), from PDDLStream's own problem generators where it has them; the suite's
problems it lacks (two_routes, unsolvable, unreliable, the larger blocksworld) are built here from
the same numbers as this project's task folders. A random instance (cook) takes the initial poses
this project's generator drew (``"poses"``), so that both planners solve the same instance.
Prints one JSON line: solved, seconds (solve() alone), cost, plan length.
"""

from __future__ import annotations

import contextlib
import io
import itertools
import json
import random
import sys
import time
from typing import Any


def _seed(seed: int) -> None:
    import numpy as np

    random.seed(seed)
    np.random.seed(seed)


def continuous_tamp(job: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    import numpy as np
    from examples.continuous_tamp import primitives
    from examples.continuous_tamp.primitives import (
        GROUND_NAME,
        INITIAL_CONF,
        REGIONS,
        TAMPProblem,
        TAMPState,
        tight,
    )
    from examples.continuous_tamp.run import pddlstream_from_tamp
    from pddlstream.algorithms.downward import get_cost_scale
    from pddlstream.language.external import (
        defer_shared,
        get_defer_all_unbound,
        get_defer_any_unbound,
    )
    from pddlstream.language.function import FunctionInfo
    from pddlstream.language.generator import from_gen_fn
    from pddlstream.language.stream import StreamInfo

    name, arguments = job["problem"], dict(job.get("arguments", {}))
    arguments.pop("seed", None)
    count = next(iter(arguments.values()), None)
    generators = {fn.__name__: fn for fn in primitives.PROBLEMS}
    if name in generators:
        problem = generators[name](*([count] if count is not None else []))
    elif name == "two_routes":
        regions = {GROUND_NAME: (-10, 10), "red": (2, 5.5), "green": (-4.5, -1), "stove": (6, 9)}
        blocks = ["A", "B", "C"][: count or 3]
        poses = {b: np.array([-5.0 - 3 * i, 0.0]) for i, b in enumerate(blocks)}
        initial = TAMPState({"r0": INITIAL_CONF}, {}, poses)
        problem = TAMPProblem(
            initial, regions, INITIAL_CONF, {"A": ["red", "green"], "B": "red"}, {"C"}
        )
    elif name == "unsolvable":
        base = tight(count or 2)
        problem = base._replace(
            regions={GROUND_NAME: REGIONS[GROUND_NAME], "red": (5, 6.5)},
            goal_regions={"A": "red"},
        )
    elif name == "unreliable":
        problem = tight(count or 2)
    else:
        raise SystemExit(f"no continuous_tamp problem {name!r}")
    if "poses" in job:  # the instance this project's generator drew
        block_poses = {b: np.array(p, dtype=float) for b, p in job["poses"].items()}
        problem = problem._replace(initial=problem.initial._replace(block_poses=block_poses))
    pddlstream = pddlstream_from_tamp(problem)
    if name == "unreliable":
        stream_map = dict(pddlstream.stream_map)
        stream_map["s-ik"] = from_gen_fn(primitives.unreliable_ik_fn)
        pddlstream = pddlstream._replace(stream_map=stream_map)
    # run.py's options
    stream_info = {
        "s-region": StreamInfo(defer_fn=defer_shared),
        "s-grasp": StreamInfo(defer_fn=defer_shared),
        "s-ik": StreamInfo(defer_fn=get_defer_all_unbound(inputs="?g")),
        "s-motion": StreamInfo(defer_fn=get_defer_any_unbound()),
        "t-cfree": StreamInfo(defer_fn=get_defer_any_unbound(), eager=False, verbose=False),
        "t-region": StreamInfo(eager=True, p_success=0),
        "dist": FunctionInfo(
            eager=False,
            defer_fn=get_defer_any_unbound(),
            opt_fn=lambda q1, q2: primitives.MOVE_COST,
        ),
    }
    options = dict(
        stream_info=stream_info,
        planner="max-astar",
        max_planner_time=10,
        unit_efforts=True,
        effort_weight=1.0 / get_cost_scale(),
        search_sample_ratio=1,
        max_iterations=float("inf"),
    )
    return pddlstream, options


def discrete_tamp(job: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    from examples.discrete_tamp.primitives import get_shift_all_problem, get_shift_one_problem
    from examples.discrete_tamp.run import pddlstream_from_tamp

    arguments = dict(job.get("arguments", {}))
    blocks = arguments.get("blocks", 2)
    make = {
        "shift_one": lambda: get_shift_one_problem(blocks, arguments.get("cells", 9)),
        "shift_all": lambda: get_shift_all_problem(blocks, arguments.get("cells", 9)),
        "crowded": lambda: get_shift_one_problem(blocks, blocks),
    }[job["problem"]]
    return pddlstream_from_tamp(make()), {}


def _blocks_init(blocks: int, clear: bool) -> tuple[list[tuple[str, ...]], Any]:
    """The init and goal of this project's blocksworld tower problem, as PDDLStream tuples."""
    from pddlstream.language.constants import And

    names = [f"b{i}" for i in range(1, blocks + 1)]
    init = [("on", upper, lower) for upper, lower in itertools.pairwise(names)]
    init += [("on-table", names[-1]), ("arm-empty",)]
    if clear:
        init.append(("clear", names[0]))
    goal = And(*[("on", lower, upper) for upper, lower in itertools.pairwise(names)])
    return init, goal


def blocksworld(job: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    from examples.blocksworld.run import get_problem

    problem = get_problem()
    if job["problem"] == "tower":
        init, goal = _blocks_init(job.get("arguments", {}).get("blocks", 4), clear=True)
        problem = problem._replace(init=init, goal=goal)
    return problem, {"planner": "lmcut-astar"}


def blocksworld_derived(job: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    from examples.blocksworld.run_derived import get_problem

    problem = get_problem()
    if job["problem"] == "tower":
        init, goal = _blocks_init(job.get("arguments", {}).get("blocks", 4), clear=False)
        problem = problem._replace(init=init, goal=goal)
    return problem, {"unit_costs": True}


def kitchen(job: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    # Importing run.py sets its module flags (FD_INSTANTIATE, USE_RELATION, CONSTRAIN_PLANS).
    from examples.kitchen.run import COASTER, CUP, ROBOT, create_problem
    from pddlstream.language.stream import PartialInputs, StreamInfo

    poses = {
        ROBOT: (0.0, 15.0, 0.0),
        CUP: (7.5, 0.0, 0.0),
        "sugar_cup": (-10.0, 0.0, 0.0),
        "cream_cup": (15.0, 0, 0),
        "spoon": (0.5, 0.5, 0),
        "stirrer": (20, 0.5, 0),
        COASTER: (-20.0, 0, 0),
    }
    info = {"sample-grasp-ctrl": StreamInfo(opt_gen_fn=PartialInputs(unique=False))}
    options = dict(stream_info=info, planner="ff-eager", unit_efforts=True, effort_weight=1)
    return create_problem(poses), options


def motion(job: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    import numpy as np

    if not hasattr(np, "product"):  # removed in NumPy 2; the example's region sampler calls it
        np.product = np.prod  # type: ignore[attr-defined]
    from examples.motion.run import create_problem
    from examples.motion.viewer import create_box
    from pddlstream.algorithms.constraints import PlanConstraints

    obstacles = [create_box((0.5, 0.5), (0.2, 0.2))]
    regions = {"env": create_box((0.5, 0.5), (1, 1)), "green": create_box((0.8, 0.8), (0.4, 0.4))}
    problem, _, _ = create_problem("green", obstacles, regions, max_distance=0.25)
    # run.py's PlanConstraints(max_cost=1.25); the first plan under it ends the solve.
    return problem, {"constraints": PlanConstraints(max_cost=1.25)}


def defer(job: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    from examples.advanced.defer.run import get_pddlstream
    from pddlstream.language.external import defer_unique
    from pddlstream.language.stream import StreamInfo

    info = {"motion": StreamInfo(defer_fn=defer_unique)}
    return get_pddlstream(), {"stream_info": info, "replan_actions": {"pick"}}


def fluent(job: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    from examples.advanced.fluent.run import get_pddlstream_problem

    return get_pddlstream_problem(), {}


def adl(job: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    from examples.advanced.adl.run import get_problem1

    return get_problem1(), {}


def counting(job: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    from examples.advanced.counting.run import get_problem1
    from pddlstream.language.stream import StreamInfo

    info = {
        "increment": StreamInfo(p_success=0.01, overhead=1),
        "decrement": StreamInfo(p_success=1, overhead=1),
    }
    problem = get_problem1(job.get("arguments", {}).get("n", 5))
    return problem, {"stream_info": info, "planner": "max-astar", "effort_weight": 1}


def wild(job: dict[str, Any]) -> tuple[Any, dict[str, Any]]:
    from examples.advanced.wild.run import get_problem

    problem = get_problem(job.get("arguments", {}).get("count", 3))
    return problem, {"planner": "max-astar", "effort_weight": 1}


EXAMPLES = {
    "continuous_tamp": continuous_tamp,
    "discrete_tamp": discrete_tamp,
    "blocksworld": blocksworld,
    "blocksworld_derived": blocksworld_derived,
    "kitchen": kitchen,
    "motion": motion,
    "defer": defer,
    "fluent": fluent,
    "adl": adl,
    "counting": counting,
    "wild": wild,
}


def main() -> None:
    job = json.loads(sys.argv[1])
    _seed(job.get("seed", 0))
    from pddlstream.algorithms.meta import solve

    problem, options = EXAMPLES[job["example"]](job)
    start = time.perf_counter()
    with contextlib.redirect_stdout(io.StringIO()):
        plan, cost, _ = solve(
            problem,
            algorithm=job["algorithm"],
            max_time=job["timeout"],
            verbose=False,
            debug=False,
            **options,
        )
    seconds = time.perf_counter() - start
    solved = plan is not None
    print(
        json.dumps(
            {
                "solved": solved,
                "seconds": round(seconds, 4),
                "cost": float(cost) if solved else None,
                "length": len(plan) if solved else None,
                "plan": [str(a) for a in plan] if solved else [],
            }
        )
    )


if __name__ == "__main__":
    main()
