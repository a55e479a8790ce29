"""Robot tasks as folders: ``world.yaml``, ``domain.pddl``, ``stream.pddl`` and ``task.yaml``
(and a ``hooks.py`` for what the task file's vocabulary cannot say), loaded by one loader.

    definition = load_task("square")            # a built-in task, by name
    definition = load_task("./my_task")         # any folder
    instance = sample_task(definition, seed=0)  # one seeded scene
    problem = instance.stream_problem(instance.scene())

The built-in tasks are folders too (`builtin_tasks`); copying one (`copy_task`) and editing its
files makes a new task. The task file's format is in `tamp.tasks._file`; its conditions in
`tamp.tasks._conditions`; what hooks may use in `tamp.tasks.hooks`.
"""

from tamp.tasks._definition import SAMPLERS, Binding, TaskDefinition
from tamp.tasks._file import FILES
from tamp.tasks._instance import REACH_GRASPS, TaskInstance, sample_task
from tamp.tasks._load import BUILTIN, VARIANTS, builtin_tasks, copy_task, load_task

__all__ = [
    "BUILTIN",
    "FILES",
    "REACH_GRASPS",
    "SAMPLERS",
    "VARIANTS",
    "Binding",
    "TaskDefinition",
    "TaskInstance",
    "builtin_tasks",
    "copy_task",
    "load_task",
    "sample_task",
]
