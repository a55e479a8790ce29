"""Collision checks per second: the batched sphere check against today's exact checker (Drake's
`HasCollisions`, one configuration at a time), side by side in one process, per hard scene.

    python benchmarks/collision_checking.py [--configurations 4000] [--seed 0]

Configurations are drawn uniformly in the joint limits, as the planners sample them. Per scene
and per kind (free hand, holding the scene's block), it reports the exact checker's rate, the
spheres' rate in one batch of all configurations and in batches of 20 (a planning edge's
samples), the rate of the screen planners use (spheres, then the exact check where they cannot
tell), and how sure the spheres are. Single-threaded (BLAS held to one thread), so a rate is
per core. Goal (issue 49): 200k configurations per second free and 100k holding.
Results: benchmarks/results/collision_checking.json.
"""

from __future__ import annotations

import os

# BLAS held to one thread before NumPy is first imported: the rates are per core.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from provenance import table, write_result

from tamp.bench.hard_scenes import HELD, build, load_scene, scene_names
from tamp.kinematics import Attachment
from tamp.kinematics._spheres import SphereChecker
from worlds.pose import Pose

OUT = Path(__file__).resolve().parent / "results" / "collision_checking.json"
EDGE = 20


def _rate(count: int, seconds: float) -> int:
    return round(count / max(seconds, 1e-9))


def measure(name: str, count: int, seed: int) -> dict[str, Any]:
    scene = build(load_scene(name))
    k, checker = scene.kinematics, scene.checker
    qs = np.random.default_rng(seed).uniform(k.lower, k.upper, size=(count, 7))
    rows = {}
    for kind, attachment in (("free", None), ("holding", Attachment(HELD, Pose()))):
        spheres = SphereChecker(k.spheres, checker, attachment)
        spheres.classify(qs[:EDGE])
        start = time.perf_counter()
        free, hit = spheres.classify(qs)
        batch = time.perf_counter() - start
        start = time.perf_counter()
        for first in range(0, count, EDGE):
            spheres.classify(qs[first : first + EDGE])
        edges = time.perf_counter() - start
        with scene.world.preserved(), checker.holding(attachment):
            start = time.perf_counter()
            exact = np.array([checker.colliding(q, attachment) for q in qs])
            drake = time.perf_counter() - start
            unsure = np.flatnonzero(~free & ~hit)
            start = time.perf_counter()
            for q in qs[unsure]:
                checker.colliding(q, attachment)
            resolving = time.perf_counter() - start
        rows[kind] = {
            "exact_per_second": _rate(count, drake),
            "spheres_per_second": _rate(count, batch),
            "spheres_per_second_in_edges": _rate(count, edges),
            "screen_per_second": _rate(count, batch + resolving),
            "sure_free": round(float(np.mean(free)), 3),
            "sure_colliding": round(float(np.mean(hit)), 3),
            "colliding": round(float(np.mean(exact)), 3),
            "sure_free_but_colliding": int(np.sum(free & exact)),
            "sure_colliding_but_free": int(np.sum(hit & ~exact)),
        }
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--configurations", type=int, default=4000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--scenes", default=",".join(scene_names()))
    args = parser.parse_args()
    scenes = {
        name: measure(name, args.configurations, args.seed) for name in args.scenes.split(",")
    }
    result = {
        "benchmark": "collision_checking",
        "configurations": args.configurations,
        "edge_batch": EDGE,
        "scenes": scenes,
    }
    rows = [
        (
            scene,
            kind,
            r["exact_per_second"],
            r["spheres_per_second"],
            r["spheres_per_second_in_edges"],
            r["screen_per_second"],
            r["sure_free"],
            r["sure_colliding"],
            r["colliding"],
            r["sure_free_but_colliding"],
        )
        for scene, kinds in scenes.items()
        for kind, r in kinds.items()
    ]
    headers = (
        "scene",
        "kind",
        "exact /s",
        "spheres /s (one batch)",
        f"spheres /s (batches of {EDGE})",
        "screen /s",
        "sure free",
        "sure colliding",
        "colliding",
        "sure free but colliding",
    )
    write_result(OUT, result, table(headers, rows), seeds=f"{args.seed} (uniform configurations)")
    print(table(headers, rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
