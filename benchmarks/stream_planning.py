"""Stream planning on the 2-D kitchen: every algorithm, 2..8 blocks, 20 seeds each.

    python benchmarks/stream_planning.py [--blocks 2,3,4,5,6,7,8] [--seeds 20] [--max-time 30]
                                         [--algorithms adaptive,focused,incremental]
                                         [--out benchmarks/results/stream_planning.json]

The instances come from `examples/continuous_2d/streams.py:generate` (cook half of the blocks,
others in the way, some on the stove); each solve runs in this process, one after the other, with
the sampler seed equal to the instance seed. Every plan found is checked against the geometry
(each placement collision-free and cooked blocks placed inside the stove) by this script, apart
from the planner. Goal (issue 3): adaptive solves every instance with up to 5 blocks, median
under 0.5 s, and at least 95 % of the 8-block instances within 30 s.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import statistics
import time
from pathlib import Path
from typing import Any

from provenance import table, write_result

ROOT = Path(__file__).resolve().parent.parent
FOLDER = ROOT / "examples" / "continuous_2d"

from tamp.language import Task, parse_domain, parse_problem  # noqa: E402
from tamp.streams import SolveConfig, SolveResult, StreamProblem, solve  # noqa: E402


def _world() -> Any:
    spec = importlib.util.spec_from_file_location("kitchen_2d_streams", FOLDER / "streams.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def check_geometry(world: Any, values: dict[str, Any], result: SolveResult) -> str:
    """Replay the plan on poses: '' if every place is collision-free and every cook happens with
    the block inside the stove, else what went wrong."""
    poses = {name[2:]: pose for name, pose in values.items() if name.startswith("p-")}
    holding = None
    for action in result.plan:
        if action.name == "pick":
            holding = action.args[0]
            poses.pop(holding)
        elif action.name == "place":
            block, pose = action.args[0], action.values[1]
            if block != holding:
                return f"{action}: not holding {block}"
            for other, other_pose in poses.items():
                if not world.collision_free(block, pose, other, other_pose):
                    return f"{action}: collides with {other}"
            poses[block] = pose
            holding = None
        elif action.name == "cook":
            block = action.args[0]
            if block not in poses or not world.contained(block, poses[block], "stove"):
                return f"{action}: not on the stove"
    return ""


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--blocks", default="2,3,4,5,6,7,8")
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--max-time", type=float, default=30.0)
    parser.add_argument("--algorithms", default="adaptive,focused,incremental")
    parser.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks" / "results" / "stream_planning.json"
    )
    args = parser.parse_args()
    world = _world()
    domain = parse_domain((FOLDER / "domain.pddl").read_text(), str(FOLDER / "domain.pddl"))
    streams = (FOLDER / "stream.pddl").read_text()
    rows: list[dict[str, Any]] = []
    summary: dict[str, dict[str, Any]] = {}
    for algorithm in args.algorithms.split(","):
        summary[algorithm] = {}
        for blocks in (int(b) for b in args.blocks.split(",")):
            times, solved, invalid = [], 0, 0
            for seed in range(args.seeds):
                text, values = world.generate(blocks, seed)
                task = Task(domain, parse_problem(text, domain))
                problem = StreamProblem.create(
                    task, streams, world.STREAMS, world.FUNCTIONS, values
                )
                start = time.perf_counter()
                result = solve(
                    problem, SolveConfig(algorithm=algorithm, timeout=args.timeout, seed=seed)
                )
                seconds = time.perf_counter() - start
                problem_found = check_geometry(world, values, result) if result.solved else ""
                invalid += bool(problem_found)
                solved += result.solved and not problem_found
                times.append(seconds)
                rows.append(
                    {
                        "algorithm": algorithm,
                        "blocks": blocks,
                        "seed": seed,
                        "status": result.status.value,
                        "seconds": round(seconds, 4),
                        "cost": result.cost,
                        "length": len(result.plan),
                        "stream_calls": len(result.trace.calls),
                        "iterations": len(result.trace.iterations),
                        "phases": {k: round(v, 4) for k, v in result.trace.seconds.items()},
                        "geometry_error": problem_found,
                    }
                )
            summary[algorithm][str(blocks)] = {
                "instances": args.seeds,
                "solved": solved,
                "success_rate": solved / args.seeds,
                "median_seconds": round(statistics.median(times), 4),
                "max_seconds": round(max(times), 4),
                "invalid_plans": invalid,
            }
            line = summary[algorithm][str(blocks)]
            print(
                f"{algorithm:12s} {blocks} blocks: {solved}/{args.seeds} solved, median {line['median_seconds']:.3f} s,"
                f" max {line['max_seconds']:.3f} s, invalid {invalid}",
                flush=True,
            )
    adaptive = summary.get("adaptive", {})
    small = [adaptive[k] for k in adaptive if int(k) <= 5]
    goals = {
        "adaptive_solves_every_instance_up_to_5_blocks": all(
            s["solved"] == s["instances"] for s in small
        ),
        "adaptive_median_under_0.5_s_up_to_5_blocks": all(s["median_seconds"] < 0.5 for s in small),
        "adaptive_8_blocks_success_rate": adaptive.get("8", {}).get("success_rate"),
        "adaptive_8_blocks_at_least_95_percent_in_30_s": (
            adaptive.get("8", {}).get("success_rate") or 0
        )
        >= 0.95
        and args.timeout <= 30,
    }
    output = {
        "benchmark": "stream_planning",
        "timeout": args.timeout,
        "seeds": args.seeds,
        "goals": goals,
        "summary": summary,
        "instances": rows,
    }
    lines = [
        (a, n, f"{s['solved']}/{s['instances']}", s["median_seconds"], s["max_seconds"])
        for a, by_size in summary.items()
        for n, s in by_size.items()
    ]
    markdown = table(("algorithm", "blocks", "solved", "median s", "max s"), lines)
    write_result(args.out, output, markdown, seeds=f"samplers 0-{args.seeds - 1} per size")
    print(json.dumps(goals, indent=2))


if __name__ == "__main__":
    main()
