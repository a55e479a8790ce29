"""Run one episode with the scripted experts; print how it ended and its failed actions, the
state its last plan started from (as PDDL and as the observed `SymbolicState`), then solve
from that state again for 30 s and print what the planner did: its status, the stream calls
(and which failed), its skeletons and its optimistic iterations.

    PYTHONPATH=. python benchmarks/results/history/no-plans/last-plan.py TASK SEED
"""

from __future__ import annotations

import sys
from collections import Counter

from replay import last_plan_state

from tamp.streams import SolveConfig, solve

if __name__ == "__main__":
    instance, report, state = last_plan_state(sys.argv[1], int(sys.argv[2]))
    print(report.outcome.value, report.reason)
    print("failures:", [str(failure) for failure in report.failures])
    print(instance.problem_text(state))
    print(state)
    result = solve(instance.stream_problem(instance.scene(), state), SolveConfig(max_time=30))
    print(result.status.value, result.reason)
    print("calls (stream, failed):", Counter((c.stream, c.failed) for c in result.trace.calls))
    print("skeletons:", len(result.trace.skeletons))
    for skeleton in result.trace.skeletons[:5]:
        bound = f"{skeleton.bound}/{len(skeleton.stream_plan)}"
        print(
            f"  {skeleton.actions[:3]} bound {bound}, {skeleton.attempts} attempts, {skeleton.outcome}"
        )
    for iteration in result.trace.iterations[:10]:
        print(
            f"  iteration {iteration.index}: complexity {iteration.complexity_limit},"
            f" {iteration.optimistic_facts} facts, plan {iteration.optimistic_plan}"
        )
