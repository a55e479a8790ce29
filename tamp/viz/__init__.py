"""Pictures for debugging plans in notebooks: the stream planner's trace, the symbolic state
along a plan, and the scene with its planned motions (Meshcat in 3-D, or a still image).

    result = solve(problem, SolveConfig(seed=0))
    draw_trace(result)                                   # a matplotlib Figure
    draw_states(plan_states(problem, result))

Every function returns a figure made without pyplot; nothing global changes.
"""

from tamp.viz.scene import Keyframe, MeshcatView, draw_scene, plan_keyframes
from tamp.viz.states import PlanStates, draw_states, plan_states
from tamp.viz.trace import (
    StreamGraph,
    StreamSummary,
    draw_calls,
    draw_iterations,
    draw_phases,
    draw_skeletons,
    draw_stream_graph,
    draw_trace,
    stream_graph,
    stream_summaries,
)

__all__ = [
    "Keyframe",
    "MeshcatView",
    "PlanStates",
    "StreamGraph",
    "StreamSummary",
    "draw_calls",
    "draw_iterations",
    "draw_phases",
    "draw_scene",
    "draw_skeletons",
    "draw_states",
    "draw_stream_graph",
    "draw_trace",
    "plan_keyframes",
    "plan_states",
    "stream_graph",
    "stream_summaries",
]
