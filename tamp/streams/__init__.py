"""Stream planning: PDDL actions whose continuous arguments come from Python samplers.

    problem = load_task_directory("examples/continuous_2d")
    result = solve(problem, SolveConfig(algorithm="adaptive", timeout=10, seed=0))
    for action in result.plan:
        print(action, action.values)

The symbolic contract of each sampler (inputs, domain, outputs, certified facts) lives in
``stream.pddl``, PDDLStream's format; the Python bindings live in ``streams.py``.
"""

from tamp.streams._algorithms import solve
from tamp.streams._bindings import (
    Binding,
    Kind,
    from_fn,
    from_gen_fn,
    from_list_fn,
    from_sampler,
    from_test,
)
from tamp.streams._config import ALGORITHMS, SolveConfig
from tamp.streams._problem import (
    GeneratedProblem,
    StreamBindingError,
    StreamProblem,
    load_task_directory,
    problem_names,
)
from tamp.streams._trace import (
    Deferred,
    IterationTrace,
    PlanAction,
    SkeletonTrace,
    SolveResult,
    SolveStatus,
    StreamCall,
    Trace,
    jsonable,
)

__all__ = [
    "ALGORITHMS",
    "Binding",
    "Deferred",
    "GeneratedProblem",
    "IterationTrace",
    "Kind",
    "PlanAction",
    "SkeletonTrace",
    "SolveConfig",
    "SolveResult",
    "SolveStatus",
    "StreamBindingError",
    "StreamCall",
    "StreamProblem",
    "Trace",
    "from_fn",
    "from_gen_fn",
    "from_list_fn",
    "from_sampler",
    "from_test",
    "jsonable",
    "load_task_directory",
    "problem_names",
    "solve",
]
