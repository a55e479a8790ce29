"""PDDLStream itself on one problem of the suite: the anchor's side of benchmarks/pddlstream_suite.py.

    ANCHOR/.venv/bin/python benchmarks/pddlstream_side.py '{"example": "continuous_tamp",
        "problem": "tight", "arguments": {"blocks": 2}, "algorithm": "adaptive", "seed": 0,
        "timeout": 60}'

It runs under the anchor's Python (PYTHONPATH at the unpacked PDDLStream, see
../shared/anchors/pddlstream/README.md) in a scratch working directory, as pddlstream_suite.py
starts it; it imports PDDLStream and its examples, never this project. Each problem is built the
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


EXAMPLES = {"continuous_tamp": continuous_tamp}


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
                "plan": [f"{a.name} {' '.join(map(str, a.args))}" for a in plan] if solved else [],
            }
        )
    )


if __name__ == "__main__":
    main()
