"""Load-time checks between stream.pddl and streams.py, each an error naming the location."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from tamp.errors import ParseError
from tamp.streams import (
    StreamBindingError,
    StreamProblem,
    from_fn,
    from_sampler,
    load_task_directory,
)
from tests.helpers import ROOT

EXAMPLES = ROOT / "examples"


def copy_example(tmp_path: Path, name: str) -> Path:
    folder = tmp_path / name
    shutil.copytree(EXAMPLES / name, folder)
    return folder


def test_every_example_loads() -> None:
    for name in ("continuous_1d", "continuous_2d", "discrete"):
        problem = load_task_directory(EXAMPLES / name)
        assert set(problem.bindings) == {s.name for s in problem.streams.streams} | {
            p.name for p in problem.streams.predicates
        }


def test_a_declared_stream_without_binding(tmp_path: Path) -> None:
    folder = copy_example(tmp_path, "continuous_2d")
    source = folder / "streams.py"
    source.write_text(source.read_text().replace('    "plan-motion": from_fn(plan_motion),\n', ""))
    with pytest.raises(StreamBindingError) as caught:
        load_task_directory(folder)
    assert "stream 'plan-motion' has no binding" in caught.value.message
    location = caught.value.location
    assert location is not None and location.file.endswith("stream.pddl") and location.line == 12


def test_a_binding_without_declaration(tmp_path: Path) -> None:
    folder = copy_example(tmp_path, "continuous_2d")
    source = folder / "streams.py"
    source.write_text(
        source.read_text().replace(
            '    "test-cfree": from_test(collision_free, eager=True),\n',
            '    "test-cfree": from_test(collision_free, eager=True),\n    "test-cfre": from_test(collision_free),\n',
        )
    )
    with pytest.raises(StreamBindingError) as caught:
        load_task_directory(folder)
    assert "STREAMS binds 'test-cfre'" in caught.value.message
    location = caught.value.location
    assert location is not None and location.file.endswith("streams.py")
    lines = source.read_text().splitlines()
    assert location.line == next(
        i for i, line in enumerate(lines, 1) if line.startswith("def collision_free(")
    )


def test_arity_mismatch_names_both_sides(tmp_path: Path) -> None:
    folder = copy_example(tmp_path, "continuous_2d")
    source = folder / "streams.py"
    text = source.read_text()
    start = text.index("def plan_motion(")
    end = text.index(")", start)
    source.write_text(text[:start] + "def plan_motion(q1" + text[end:])
    with pytest.raises(StreamBindingError) as caught:
        load_task_directory(folder)
    message = caught.value.message
    assert (
        "'plan-motion' has 2 input(s)" in message
        and "plan_motion" in message
        and "takes 1" in message
    )
    assert caught.value.location is not None and caught.value.location.file.endswith("stream.pddl")


def test_plain_functions_need_an_adapter_but_tests_and_generators_do_not(tmp_path: Path) -> None:
    task_dir = EXAMPLES / "continuous_1d"
    problem = load_task_directory(task_dir)

    def poses(block: str, region: str):  # type: ignore[no-untyped-def]
        yield (12.0,)

    bindings = dict(problem.bindings)
    bindings["sample-pose"] = poses  # type: ignore[assignment]
    bindings["test-cfree"] = lambda b1, p1, b2, p2: True  # type: ignore[assignment]
    StreamProblem.create(problem.task, problem.streams, bindings, values=problem.values)
    bindings["sample-pose"] = lambda block, region: (12.0,)  # type: ignore[assignment]
    with pytest.raises(StreamBindingError, match="wrap it"):
        StreamProblem.create(problem.task, problem.streams, bindings, values=problem.values)


def test_fluent_streams_need_a_fluents_parameter() -> None:
    problem = load_task_directory(EXAMPLES / "continuous_2d")
    text = (
        (EXAMPLES / "continuous_2d" / "stream.pddl")
        .read_text()
        .replace(":outputs (?t - traj)", ":fluents (AtPose) :outputs (?t - traj)")
    )
    with pytest.raises(StreamBindingError, match="'fluents' parameter"):
        StreamProblem.create(
            problem.task, text, problem.bindings, problem.functions, problem.values
        )
    bindings = dict(problem.bindings)
    bindings["plan-motion"] = from_fn(lambda q1, q2, fluents: ((q1, q2),))
    StreamProblem.create(problem.task, text, bindings, problem.functions, problem.values)


def test_functions_and_values_are_checked() -> None:
    problem = load_task_directory(EXAMPLES / "continuous_2d")
    with pytest.raises(StreamBindingError, match="function 'distance' has no binding"):
        StreamProblem.create(problem.task, problem.streams, problem.bindings, {}, problem.values)
    with pytest.raises(StreamBindingError, match="declares no ':function'"):
        StreamProblem.create(
            problem.task,
            problem.streams,
            problem.bindings,
            {**problem.functions, "cost": len},
            problem.values,
        )
    with pytest.raises(StreamBindingError, match="'q9', which is not an object"):
        StreamProblem.create(
            problem.task, problem.streams, problem.bindings, problem.functions, {"q9": (0, 0)}
        )
    with pytest.raises(StreamBindingError, match="cannot be a sampler"):
        bindings = {**problem.bindings, "test-cfree": from_sampler(lambda a, b, c, d: ())}
        StreamProblem.create(
            problem.task, problem.streams, bindings, problem.functions, problem.values
        )


def test_errors_in_streams_py_point_into_it(tmp_path: Path) -> None:
    folder = copy_example(tmp_path, "continuous_1d")
    source = folder / "streams.py"
    original = source.read_text()
    source.write_text(original.replace("WIDTH = 1.0", "WIDTH = 1.0 +"))
    with pytest.raises(StreamBindingError) as caught:
        load_task_directory(folder)
    assert caught.value.location is not None and caught.value.location.line == 9
    source.write_text(original.replace("WIDTH = 1.0", "WIDTH = 1.0 / 0"))
    with pytest.raises(StreamBindingError, match="ZeroDivisionError") as caught:
        load_task_directory(folder)
    assert caught.value.location is not None and caught.value.location.line == 9
    source.write_text(original.replace("STREAMS = {", "STREAMZ = {"))
    with pytest.raises(StreamBindingError, match="must define STREAMS"):
        load_task_directory(folder)
    (folder / "stream.pddl").unlink()
    with pytest.raises(ParseError, match=r"has no stream\.pddl"):
        load_task_directory(folder)


# -- generated problems (PROBLEMS in streams.py) --


def _generators(tmp_path: Path, body: str) -> Path:
    folder = copy_example(tmp_path, "continuous_2d")
    source = folder / "streams.py"
    source.write_text(source.read_text() + "\n" + body)
    return folder


def test_a_generated_problem_loads_with_its_values_and_streams(tmp_path: Path) -> None:
    folder = _generators(
        tmp_path,
        "from tamp.streams import GeneratedProblem\n"
        "def two(blocks=2, seed=0):\n"
        "    text, values = generate(blocks, seed)\n"
        "    return GeneratedProblem(text, values, {'plan-motion': from_fn(plan_motion)})\n"
        "PROBLEMS = {'two': two}\n",
    )
    problem = load_task_directory(folder, problem="two", arguments={"blocks": 4, "seed": 1})
    assert len([o for o in problem.task.objects if o.type == "block"]) == 4
    assert problem.task.problem.source.endswith("PROBLEMS['two'](blocks=4, seed=1)")
    assert "p-b3" in problem.values


def test_generated_problem_errors_name_the_generator(tmp_path: Path) -> None:
    folder = _generators(
        tmp_path,
        "from tamp.streams import GeneratedProblem\n"
        "def broken(size=1):\n"
        "    raise ValueError('no room')\n"
        "def wrong():\n"
        "    return 'text'\n"
        "PROBLEMS = {'broken': broken, 'wrong': wrong}\n",
    )
    with pytest.raises(ParseError, match=r"no problem 'three'.*problem\.pddl.*broken, wrong"):
        load_task_directory(folder, problem="three")
    with pytest.raises(StreamBindingError, match=r"cannot take \(blocks=2\).*it takes \(size=1\)"):
        load_task_directory(folder, problem="broken", arguments={"blocks": 2})
    with pytest.raises(StreamBindingError, match="raised ValueError: no room") as raised:
        load_task_directory(folder, problem="broken")
    assert raised.value.location is not None and raised.value.location.line > 1
    with pytest.raises(StreamBindingError, match="returned str"):
        load_task_directory(folder, problem="wrong")
    with pytest.raises(ParseError, match=r"problem\.pddl is a problem file: it takes no arguments"):
        load_task_directory(folder, problem="problem.pddl", arguments={"blocks": 2})
