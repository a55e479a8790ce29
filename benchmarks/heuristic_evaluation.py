"""Milliseconds per heuristic evaluation on the benchmark's largest instances.

    python benchmarks/heuristic_evaluation.py [--out benchmarks/results/heuristic_evaluation.json]

The states are those of a seeded random walk from each initial state; every heuristic sees the
same states, and the best of five passes is kept (the machine is shared and noisy).
"""

from __future__ import annotations

import argparse
import random
import sys
import tempfile
import time
from pathlib import Path

from provenance import table, write_result

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from instances import SUITE  # noqa: E402

from tamp.grounding import AxiomEvaluator, ground  # noqa: E402
from tamp.language import load_task  # noqa: E402
from tamp.search import HEURISTICS, make_heuristic  # noqa: E402

INSTANCES = {"blocksworld": "bw-16-s1", "gripper": "gripper-16", "logistics": "logistics-4-6-s3"}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks" / "results" / "heuristic_evaluation.json"
    )
    parser.add_argument("--states", type=int, default=300)
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for domain, wanted in INSTANCES.items():
            text = dict(SUITE[domain])[wanted]
            problem = Path(folder) / f"{wanted}.pddl"
            problem.write_text(text)
            task = ground(load_task(ROOT / "examples" / "pddl" / domain / "domain.pddl", problem))
            extend = AxiomEvaluator(task)
            rng = random.Random(0)
            states, state = [], task.initial_state
            for _ in range(args.states):
                extended = extend(state)
                states.append(extended)
                applicable = [a for a in task.actions if a.applicable(extended)]
                if not applicable:
                    break
                state = rng.choice(applicable).apply(state, extended)
            costs = [1.0] * len(task.actions)
            row = {
                "instance": wanted,
                "actions": len(task.actions),
                "facts": len(task.facts),
                "states": len(states),
            }
            for name in HEURISTICS:
                heuristic = make_heuristic(name, task, costs)
                best = float("inf")
                for _ in range(5):
                    start = time.perf_counter()
                    for extended in states:
                        heuristic(extended)
                    best = min(best, (time.perf_counter() - start) / len(states))
                row[f"{name}_ms"] = round(best * 1000, 4)
            rows.append(row)
            print(row, flush=True)
    keys = ["instance", *(f"{name}_ms" for name in HEURISTICS)]
    markdown = table(keys, ([r[k] for k in keys] for r in rows))
    result = {"benchmark": "heuristic_evaluation", "instances": rows}
    write_result(args.out, result, markdown, seeds="random walks from seed 0")


if __name__ == "__main__":
    main()
