"""Kinematics figures on the task scenes: IK, collision checks, grasp and placement samples.

    python benchmarks/kinematics.py [--targets 200] [--out benchmarks/results/kinematics.json]

- IK: targets are the grasp-frame poses of random collision-free arm configurations (so every
  target is reachable); each is solved from the home configuration with the minimum-distance
  constraint and up to 16 random restarts (`--restarts`; the planner's default is 8, which
  reaches 98.5-100 %: the misses are contorted configurations beside the robot's base). Success rate, median and 90th percentile time.
- Collision checks: random arm configurations against each task's scene, one core; checks/s.
- Samplers: grasps and stable placements of every movable object, samples/s.
Goals (issue 4): IK >= 99 % success, median under 10 ms with the collision constraint; >= 25k
collision checks/s for the arm against a task scene.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import time
from pathlib import Path

import numpy as np
from provenance import table, write_result

from tamp.kinematics import IkConfig, sample_grasps, sample_placements
from tamp.tasks import builtin_tasks, load_task, sample_task

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--targets", type=int, default=200, help="IK targets per task")
    parser.add_argument("--restarts", type=int, default=16, help="IK random restarts")
    parser.add_argument("--checks", type=int, default=20000, help="collision checks per task")
    parser.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks" / "results" / "kinematics.json"
    )
    args = parser.parse_args()
    rows = []
    for name in builtin_tasks():
        definition = load_task(name)
        instance = sample_task(definition, 0)
        scene = instance.scene()
        kinematics, checker, world = scene.kinematics, scene.checker, scene.world
        rng = np.random.default_rng(0)
        home = instance.spec.robot.home
        # Collision checks: random configurations, the same ones for every repetition.
        configurations = [
            rng.uniform(kinematics.lower, kinematics.upper) for _ in range(args.checks)
        ]
        with world.preserved():
            start = time.perf_counter()
            colliding = sum(checker.colliding(q) for q in configurations)
            check_seconds = time.perf_counter() - start
        # IK targets from collision-free configurations whose hand is above the table.
        targets = []
        with world.preserved():
            for q in configurations:
                if len(targets) == args.targets:
                    break
                X_WG = checker.grasp_pose(q)
                # Reachable with the clearance IK demands (2 mm): 5 mm clear at the source.
                if X_WG.xyz[2] > 0.03 and not checker.colliding(q, padding=0.005):
                    targets.append(X_WG)
        times, solved = [], 0
        for target in targets:
            result = kinematics.solve(
                target, rng, seed=home, config=IkConfig(restarts=args.restarts)
            )
            times.append(result.seconds)
            solved += result.solved
        times_sorted = sorted(times)
        # Samplers.
        grasp_count = placement_count = 0
        start = time.perf_counter()
        for body in instance.spec.objects:
            grasps = sample_grasps(
                body,
                rng,
                kind="top",
                part=definition.grasp_parts.get(body.name),
                lever=definition.grasp_levers.get(body.name, math.inf),
            )
            for _, _ in zip(grasps, range(500), strict=False):
                grasp_count += 1
        grasp_seconds = time.perf_counter() - start
        start = time.perf_counter()
        for body in instance.spec.objects:
            assert body.region is not None
            for _, _ in zip(sample_placements(body, body.region, rng), range(500), strict=False):
                placement_count += 1
        placement_seconds = time.perf_counter() - start
        row = {
            "task": name,
            "ik_targets": len(targets),
            "ik_success_rate": solved / max(1, len(targets)),
            "ik_median_ms": round(1000 * statistics.median(times), 3),
            "ik_p90_ms": round(1000 * times_sorted[int(0.9 * (len(times_sorted) - 1))], 3),
            "collision_checks_per_second": round(args.checks / check_seconds),
            "colliding_fraction": round(colliding / args.checks, 3),
            "grasps_per_second": round(grasp_count / grasp_seconds),
            "placements_per_second": round(placement_count / placement_seconds),
        }
        rows.append(row)
        print(row, flush=True)
    goals = {
        "ik_success_at_least_99_percent": all(r["ik_success_rate"] >= 0.99 for r in rows),
        "ik_median_under_10_ms": all(r["ik_median_ms"] < 10 for r in rows),
        "collision_checks_at_least_25k_per_second": all(
            r["collision_checks_per_second"] >= 25000 for r in rows
        ),
    }
    result = {
        "benchmark": "kinematics",
        "ik_restarts": args.restarts,
        "goals": goals,
        "tasks": rows,
    }
    keys = ("task", "ik_success_rate", "ik_median_ms", "ik_p90_ms", "collision_checks_per_second")
    write_result(args.out, result, table(keys, ([r[k] for k in keys] for r in rows)), seeds="0")
    print(json.dumps(goals, indent=2))


if __name__ == "__main__":
    main()
