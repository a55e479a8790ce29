"""Small builders shared by the tests."""

from __future__ import annotations

from pathlib import Path

from tamp.language import Task, load_task, parse_task

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples" / "pddl"

EXAMPLE_TASKS = {
    "blocksworld": ("blocksworld", "p10.pddl"),
    "gripper": ("gripper", "p04.pddl"),
    "logistics": ("logistics", "p01.pddl"),
    "logistics-costs": ("logistics-costs", "p01.pddl"),
    "briefcase": ("briefcase", "p01.pddl"),
    "circuit": ("circuit", "p01.pddl"),
    "kitchen": ("kitchen", "p01.pddl"),
}


def example(name: str) -> Task:
    folder, problem = EXAMPLE_TASKS[name]
    return load_task(EXAMPLES / folder / "domain.pddl", EXAMPLES / folder / problem)


def example_domain_text(folder: str) -> str:
    return (EXAMPLES / folder / "domain.pddl").read_text()


def task_from(domain: str, problem: str) -> Task:
    return parse_task(domain, problem)
