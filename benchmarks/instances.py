"""Seeded generators for the benchmark instances (blocksworld, gripper, logistics).

    python benchmarks/instances.py OUTDIR     # writes the instances the symbolic benchmark uses

Each generator returns problem text for the matching domain in examples/pddl/.
"""

from __future__ import annotations

import itertools
import random
import sys
from pathlib import Path


def _towers(blocks: list[str], rng: random.Random) -> list[list[str]]:
    """A random arrangement of `blocks` into towers (bottom first)."""
    order = blocks[:]
    rng.shuffle(order)
    towers: list[list[str]] = []
    for block in order:
        if towers and rng.random() < 0.6:
            rng.choice(towers).append(block)
        else:
            towers.append([block])
    return towers


def blocksworld(n: int, seed: int) -> str:
    rng = random.Random(seed)
    blocks = [f"b{i}" for i in range(1, n + 1)]
    init = ["(handempty)"]
    for tower in _towers(blocks, rng):
        init.append(f"(ontable {tower[0]})")
        init += [f"(on {upper} {lower})" for lower, upper in itertools.pairwise(tower)]
        init.append(f"(clear {tower[-1]})")
    goal = []
    for tower in _towers(blocks, rng):
        goal += [f"(on {upper} {lower})" for lower, upper in itertools.pairwise(tower)]
    return (
        f"(define (problem bw-{n}-{seed}) (:domain blocksworld)\n"
        f"  (:objects {' '.join(blocks)})\n"
        f"  (:init {' '.join(init)})\n"
        f"  (:goal (and {' '.join(goal)})))\n"
    )


def gripper(n: int, seed: int) -> str:
    del seed  # the standard instances are fixed: every ball starts in room a
    balls = [f"ball{i}" for i in range(1, n + 1)]
    init = [
        "(room rooma)",
        "(room roomb)",
        "(gripper left)",
        "(gripper right)",
        "(at-robby rooma)",
        "(free left)",
        "(free right)",
    ]
    init += [f"(ball {b})" for b in balls] + [f"(at {b} rooma)" for b in balls]
    goal = [f"(at {b} roomb)" for b in balls]
    return (
        f"(define (problem gripper-{n}) (:domain gripper)\n"
        f"  (:objects rooma roomb left right {' '.join(balls)})\n"
        f"  (:init {' '.join(init)})\n"
        f"  (:goal (and {' '.join(goal)})))\n"
    )


def logistics(
    cities: int, packages: int, seed: int, locations_per_city: int = 3, airplanes: int = 2
) -> str:
    rng = random.Random(seed)
    city_names = [f"c{i}" for i in range(1, cities + 1)]
    locations = {c: [f"{c}-l{j}" for j in range(1, locations_per_city + 1)] for c in city_names}
    airports = {c: f"{c}-l1" for c in city_names}
    trucks = [f"t{i}" for i in range(1, cities + 1)]
    planes = [f"a{i}" for i in range(1, airplanes + 1)]
    pkgs = [f"p{i}" for i in range(1, packages + 1)]
    every_location = [loc for c in city_names for loc in locations[c]]
    init = []
    for c in city_names:
        init += [f"(in-city {loc} {c})" for loc in locations[c]]
    for truck, c in zip(trucks, city_names, strict=True):
        init.append(f"(at {truck} {rng.choice(locations[c])})")
    for plane in planes:
        init.append(f"(at {plane} {airports[rng.choice(city_names)]})")
    goal = []
    for pkg in pkgs:
        start = rng.choice(every_location)
        end = rng.choice([loc for loc in every_location if loc != start])
        init.append(f"(at {pkg} {start})")
        goal.append(f"(at {pkg} {end})")
    ordinary = [loc for loc in every_location if loc not in airports.values()]
    return (
        f"(define (problem logistics-{cities}-{packages}-{seed}) (:domain logistics)\n"
        f"  (:objects {' '.join(city_names)} - city {' '.join(airports.values())} - airport\n"
        f"            {' '.join(ordinary)} - location {' '.join(trucks)} - truck\n"
        f"            {' '.join(planes)} - airplane {' '.join(pkgs)} - package)\n"
        f"  (:init {' '.join(init)})\n"
        f"  (:goal (and {' '.join(goal)})))\n"
    )


SUITE: dict[str, list[tuple[str, str]]] = {
    "blocksworld": [(f"bw-{n}-s{s}", blocksworld(n, s)) for n in (8, 12, 16) for s in (1, 2, 3)],
    "gripper": [(f"gripper-{n}", gripper(n, 0)) for n in (8, 12, 16)],
    "logistics": [
        (f"logistics-{c}-{p}-s{s}", logistics(c, p, s))
        for c, p in ((2, 4), (3, 5), (4, 6))
        for s in (1, 2, 3)
    ],
}


def write(directory: Path) -> None:
    for domain, instances in SUITE.items():
        folder = directory / domain
        folder.mkdir(parents=True, exist_ok=True)
        for name, text in instances:
            (folder / f"{name}.pddl").write_text(text)


if __name__ == "__main__":
    write(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent / "instances")
