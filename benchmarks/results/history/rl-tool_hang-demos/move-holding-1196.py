"""Tool Hang seed 1196 with the scripted experts, the holding motions played at a given fraction
of the controller's speed (`ExecutionConfig.holding_speed`, 0.5 by default). A record of one
diagnosis, run from the repository root as

    PYTHONPATH=. python benchmarks/results/history/rl-tool_hang-demos/move-holding-1196.py SPEED
"""

import sys
from dataclasses import replace

from skills.episode import EpisodeConfig, run_task
from tamp.execution import RunConfig

speed = float(sys.argv[1])
run = RunConfig().counted()
run = replace(run, execution=replace(run.execution, holding_speed=speed))
_, report = run_task(EpisodeConfig(task="tool_hang", seed=1196, run=run))
print(speed, report.outcome.value, [f"{f.action}: {f.reason}" for f in report.failures])
