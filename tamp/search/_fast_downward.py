"""Fast Downward as an optional subprocess backend.

Fast Downward is GPLv3, so it is never imported: the task is written as PDDL into a private
temporary directory, the driver shipped in the ``up-fast-downward`` wheel runs on it with a time
limit, and the plan file is read back and checked against the parsed task.
"""

from __future__ import annotations

import importlib.util
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from tamp.errors import BackendUnavailableError, PlannerError
from tamp.language import Task, domain_to_pddl, problem_to_pddl, validate_plan
from tamp.search._config import PlannerConfig
from tamp.search._result import PlanResult, PlanStatistics, PlanStatus, PlanStep

_ALIASES = {"lazy-gbfs": "lama-first"}

_UNSOLVABLE = {
    10: "the translator proved the task unsolvable",
    11: "the search proved the task unsolvable",
    12: "the (incomplete) search found no plan",
    13: "no plan within the cost bound",
}
_OUT_OF_TIME = {21, 23, 24}


def driver_path() -> Path:
    """The Fast Downward driver script, or `BackendUnavailableError` if it is not installed."""
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        raise BackendUnavailableError(
            "Fast Downward is not installed: pip install 'spire-tamp[fd]' (up-fast-downward)"
        )
    driver = Path(next(iter(spec.submodule_search_locations))) / "downward" / "fast-downward.py"
    if not driver.exists():
        raise BackendUnavailableError(f"the Fast Downward driver is missing at {driver}")
    return driver


def _count(pattern: str, text: str) -> int:
    matches = re.findall(pattern, text)
    return int(matches[-1]) if matches else 0


def _seconds(pattern: str, text: str) -> float:
    matches = re.findall(pattern, text)
    return float(matches[-1]) if matches else 0.0


def solve_fast_downward(task: Task, config: PlannerConfig) -> PlanResult:
    driver = driver_path()
    search = _ALIASES.get(config.search, config.search)
    label = f"fd:{search}"
    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="tamp-fd-") as directory:
        folder = Path(directory)
        (folder / "domain.pddl").write_text(domain_to_pddl(task.domain))
        (folder / "problem.pddl").write_text(problem_to_pddl(task.problem))
        command = [sys.executable, str(driver), "--plan-file", "plan"]
        if config.timeout is not None:
            command += ["--overall-time-limit", f"{max(1, round(config.timeout))}s"]
        if "(" in search:
            command += ["domain.pddl", "problem.pddl", "--search", search]
        else:
            command += ["--alias", search, "domain.pddl", "problem.pddl"]
        try:
            completed = subprocess.run(
                command,
                cwd=folder,
                capture_output=True,
                text=True,
                timeout=None if config.timeout is None else config.timeout + 5,
                check=False,
            )
        except subprocess.TimeoutExpired:
            seconds = {"total": time.perf_counter() - start}
            return PlanResult(
                PlanStatus.TIMEOUT,
                (),
                None,
                PlanStatistics(seconds=seconds),
                label,
                f"Fast Downward did not finish within {config.timeout:g} s",
            )
        output = completed.stdout
        plan_file = folder / "plan"
        plan_text = plan_file.read_text() if plan_file.exists() else ""
    total = time.perf_counter() - start
    statistics = PlanStatistics(
        grounded_actions=_count(r"Translator operators: (\d+)", output),
        grounded_facts=_count(r"Translator facts: (\d+)", output),
        grounded_axioms=_count(r"Translator axioms: (\d+)", output),
        expansions=_count(r"Expanded (\d+) state", output),
        evaluations=_count(r"Evaluated (\d+) state", output),
        generated=_count(r"Generated (\d+) state", output),
        seconds={
            "translate": _seconds(r"Translator time: ([\d.]+)s", output)
            or _seconds(r"Done! \[[\d.]+s CPU, ([\d.]+)s wall-clock\]", output),
            "search": _seconds(r"Search time: ([\d.]+)s", output),
            "total": total,
        },
    )
    code = completed.returncode
    if code in (0, 1, 2, 3) and plan_text:
        plan = tuple(
            PlanStep(parts[0], tuple(parts[1:]))
            for line in plan_text.splitlines()
            if line.strip().startswith("(")
            for parts in [line.strip().strip("()").lower().split()]
        )
        validation = validate_plan(task, plan)
        if not validation.valid:
            raise PlannerError(
                f"Fast Downward returned a plan that does not validate: {validation.message}"
            )
        return PlanResult(PlanStatus.SOLVED, plan, validation.cost, statistics, label)
    if code in _UNSOLVABLE:
        return PlanResult(PlanStatus.UNSOLVABLE, (), None, statistics, label, _UNSOLVABLE[code])
    if code in _OUT_OF_TIME:
        return PlanResult(
            PlanStatus.TIMEOUT,
            (),
            None,
            statistics,
            label,
            f"Fast Downward reached the time limit of {config.timeout:g} s"
            if config.timeout
            else "out of time",
        )
    tail = "\n".join((completed.stderr or output).strip().splitlines()[-5:])
    raise PlannerError(f"Fast Downward failed with exit code {code}:\n{tail}")
