from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tamp.cli import main
from tests.helpers import EXAMPLES, synthetic_section
from tests.search.test_planners import HAVE_FD, UNSOLVABLE

BW = EXAMPLES / "blocksworld"


def run(capsys: pytest.CaptureFixture[str], *args: object) -> tuple[int, str, str]:
    code = main([str(a) for a in args])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_plan_prints_the_ipc_format(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    plan_file = tmp_path / "plan.txt"
    code, out, _ = run(
        capsys, "plan", BW / "domain.pddl", BW / "p04.pddl", "--plan-file", plan_file
    )
    assert code == 0
    lines = out.strip().splitlines()
    assert all(line.startswith("(") and line.endswith(")") for line in lines[:-1])
    assert lines[-1] == f"; cost = {len(lines) - 1}"
    assert plan_file.read_text() == out


def test_plan_json(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(
        capsys,
        "plan",
        EXAMPLES / "logistics-costs" / "domain.pddl",
        EXAMPLES / "logistics-costs" / "p01.pddl",
        "--search",
        "astar",
        "--json",
    )
    assert code == 0
    payload = json.loads(out)
    assert payload["status"] == "solved" and payload["cost"] == 35
    assert payload["planner"] == "python:astar(max)"
    stats = payload["statistics"]
    assert {"grounded_actions", "grounded_facts", "expansions", "evaluations", "seconds"} <= set(
        stats
    )
    assert {"parse", "ground", "search", "total"} <= set(stats["seconds"])


def test_no_plan_exits_1_with_the_reason(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    problem = tmp_path / "cycle.pddl"
    problem.write_text(UNSOLVABLE["blocksworld"])
    code, out, err = run(capsys, "plan", BW / "domain.pddl", problem)
    assert code == 1 and out == ""
    assert "no plan (unsolvable)" in err
    code, out, _ = run(capsys, "plan", BW / "domain.pddl", problem, "--json")
    assert code == 1 and json.loads(out)["status"] == "unsolvable"


def test_timeout_exits_1(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(
        capsys,
        "plan",
        BW / "domain.pddl",
        BW / "p10.pddl",
        "--search",
        "astar",
        "--heuristic",
        "blind",
        "--timeout",
        "0.2",
    )
    assert code == 1 and "no plan (timeout)" in err


def test_bad_input_exits_2_with_the_location(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    broken = tmp_path / "domain.pddl"
    broken.write_text(
        (BW / "domain.pddl").read_text().replace("(clear ?y))\n", "(clear ?y ?x))\n", 1)
    )
    code, _, err = run(capsys, "plan", broken, BW / "p04.pddl")
    assert code == 2
    assert f"{broken}:11:37: predicate 'clear' takes 1 argument(s), found 2" in err
    code, _, err = run(capsys, "plan", tmp_path / "missing.pddl", BW / "p04.pddl")
    assert code == 2 and "cannot read" in err
    code, _, err = run(capsys, "plan", BW / "domain.pddl", BW / "p04.pddl", "--search", "dfs")
    assert code == 2 and "--search dfs: one of lazy-gbfs" in err


def test_warnings_go_to_stderr_and_strict_turns_them_into_errors(
    capsys: pytest.CaptureFixture[str],
) -> None:
    kitchen = EXAMPLES / "kitchen"
    code, _, err = run(capsys, "plan", kitchen / "domain.pddl", kitchen / "p01.pddl")
    assert code == 0 and "warning: :derived-predicates is used but not declared" in err
    code, _, err = run(capsys, "plan", kitchen / "domain.pddl", kitchen / "p01.pddl", "--strict")
    assert code == 2 and "domain.pddl:17:19:" in err


@pytest.mark.skipif(not HAVE_FD, reason="Fast Downward is not installed")
def test_fast_downward_from_the_command_line(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(
        capsys, "plan", BW / "domain.pddl", BW / "p04.pddl", "--planner", "fd", "--json"
    )
    assert code == 0 and json.loads(out)["planner"] == "fd:lama-first"


def test_console_script_is_installed() -> None:
    tamp = Path(sys.executable).parent / "tamp"
    completed = subprocess.run(
        [str(tamp), "plan", BW / "domain.pddl", BW / "p04.pddl"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert completed.returncode == 0 and "; cost =" in completed.stdout


def test_solve_prints_the_plan_and_the_values(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "solve", EXAMPLES.parent / "discrete", "--algorithm", "focused")
    assert code == 0
    lines = out.splitlines()
    assert lines[0].startswith("(drive start p-")
    assert any(line.startswith("; cost = ") for line in lines)
    assert any(line.startswith("; p-1 = [[0, 0], ") for line in lines)


def test_solve_json_has_values_and_trace(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "solve", EXAMPLES.parent / "continuous_1d", "--json", "--seed", "2")
    assert code == 0
    payload = json.loads(out)
    assert payload["status"] == "solved"
    placed = [step["args"][1] for step in payload["plan"] if step["action"] == "place"]
    assert placed and all(isinstance(payload["values"][p], float) for p in placed)
    assert payload["trace"]["calls"] and payload["trace"]["iterations"]


def test_solve_a_generated_problem(capsys: pytest.CaptureFixture[str]) -> None:
    folder = EXAMPLES.parent / "pddlstream" / "blocksworld"
    code, out, _ = run(capsys, "solve", folder, "--problem", "tower", "--problem-args", "blocks=3")
    assert code == 0 and out.count("(stack ") == 2
    with pytest.raises(SystemExit) as exited:  # argparse refuses the flag
        run(capsys, "solve", folder, "--problem", "tower", "--problem-args", "blocks")
    assert exited.value.code == 2 and "'blocks': expected KEY=VALUE" in capsys.readouterr().err
    code, _, err = run(capsys, "solve", folder, "--problem", "towr")
    assert code == 2 and "no problem 'towr'" in err and "swap, tower" in err


def test_solve_exit_codes_for_no_plan_and_bad_input(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    import shutil

    folder = tmp_path / "grid"
    shutil.copytree(EXAMPLES.parent / "discrete", folder)
    problem = folder / "problem.pddl"
    problem.write_text(
        problem.read_text().replace("(ParcelAt letter office)", "(ParcelAt letter vault)")
    )
    code, _, err = run(capsys, "solve", folder, "--timeout", "20")
    assert code == 1 and "no plan (infeasible)" in err
    streams = folder / "streams.py"
    streams.write_text(
        streams.read_text().replace('STREAMS = {"find-path": from_fn(find_path)}', "STREAMS = {}")
    )
    code, _, err = run(capsys, "solve", folder)
    assert code == 2 and "stream.pddl:2:3: stream 'find-path' has no binding in STREAMS" in err


@pytest.mark.integration
def test_bench_motion_json_gives_each_planner_its_figures(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    out = tmp_path / "motion.json"
    code, text, _ = run(
        capsys, "bench", "motion", "--queries", "2", "--tasks", "square", "--json", "--out", out
    )
    assert code == 0
    payload = json.loads(text)
    assert json.loads(out.read_text()) == payload
    for planner in ("rrt-connect", "plain-rrt-connect"):
        row = payload["planners"][planner]["all"]
        assert row["queries"] == 4 and row["solved"] == 4 and row["in_collision"] == 0
        assert 0 < row["median_seconds"] <= row["max_seconds"] < 5


@pytest.mark.integration
def test_bench_execution_reports_each_episode(capsys: pytest.CaptureFixture[str]) -> None:
    args = ("bench", "execution", "--seeds", "1", "--tasks", "square", "--workers", "1")
    code, text, _ = run(capsys, *args, "--json")
    assert code == 0
    payload = json.loads(text)
    assert payload["tasks"]["square"]["episodes"] == 1
    (episode,) = payload["runs"]
    assert episode["outcome"] == "success" and episode["handoffs"] == 1
    assert episode["max_final_joint_error"] < 0.01


@pytest.mark.integration
def test_bench_scheduler_reports_fps_per_worker_count(
    capsys: pytest.CaptureFixture[str],
) -> None:
    args = ("bench", "scheduler", "--workers", "1,2", "--sections", "2", "--slow-delay", "0")
    code, text, _ = run(capsys, *args, "--json")
    assert code == 0
    real = json.loads(text)["real"]
    assert [row["workers"] for row in real["runs"]] == [1, 2]
    for row in real["runs"]:
        assert row["fps"] > 0 and row["frames"] >= 2 * 100 and row["crashed"] == 0
    assert real["single_worker_planning_seconds"] > 0 < real["single_worker_section_seconds"]
    assert real["formula_speedup"] == pytest.approx(real["k"] + 1, abs=0.01)
    assert real["runs"][1]["predicted_speedup"] == pytest.approx(min(2, real["k"] + 1), abs=0.01)


RL = ("train", "rl", "square", "--action", "insert", "--out", "o")
"""`tamp train rl` up to its options."""


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("motion", "--tasks", "sqaure"), "no task 'sqaure'"),
        (("motion", "--queries", "0"), "--queries 0: at least 1"),
        (("motion", "--planners", "nonsense"), "nonsense"),
        (("execution", "--seeds", "0"), "--seeds 0: at least 1"),
        (("motion", "--timeout", "-1"), "--timeout -1.0: positive"),
        (("scheduler", "--workers", "0,2"), "--workers 0,2: whole numbers, each at least 1"),
        (("scheduler", "--task", "sqaure"), "no task 'sqaure'"),
        (("scheduler", "--slow-delay", "-1"), "--slow-delay -1.0: 0 or more"),
        (("execution", "--workers", "0"), "--workers 0: at least 1"),
    ],
)
def test_bench_bad_input_exits_2(
    capsys: pytest.CaptureFixture[str], args: tuple[str, ...], message: str
) -> None:
    code, _, err = run(capsys, "bench", *args)
    assert code == 2 and message in err


@pytest.mark.integration
def test_run_prints_the_episode_as_json(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    gif = tmp_path / "square.gif"
    code, text, _ = run(capsys, "run", "square", "--seed", "0", "--json", "--gif", gif)
    assert code == 0
    payload = json.loads(text)
    assert payload["success"] and payload["outcome"] == "success"
    assert payload["plans"][0][-1] == "insert"
    (handoff,) = payload["handoffs"]
    assert handoff["action"] == "insert" and handoff["success"] and 0 < handoff["steps"] <= 100
    assert payload["total_planning_seconds"] > 0
    import imageio.v2 as imageio

    frames = imageio.mimread(gif)
    assert len(frames) > 10 and frames[0].shape[:2] == (240, 320)


@pytest.mark.parametrize(
    "args", [("run", "square"), ("collect", "square", "--episodes", "1", "--out", "d.hdf5")]
)
def test_counted_budgets_are_one_flag_on_run_and_collect(args: tuple[str, ...]) -> None:
    from tamp.cli import parser
    from tamp.cli.run import budgets
    from tamp.execution import RunConfig

    counted = parser(args).parse_args([*args, "--counted"])
    assert budgets(RunConfig(), counted) == RunConfig().counted()
    assert budgets(RunConfig(), parser(args).parse_args(list(args))) == RunConfig()


def test_run_lists_each_plans_handoffs_under_it() -> None:
    from tamp.cli.run import first_section as _first_section

    # Coffee Preparation's first plan hands off place-on only: the loop replans after it.
    plan = ("move", "pick", "move_holding", "place-on", "move", "open-drawer", "open-lid")
    classical = {"move", "move_holding", "pick", "place"}
    assert _first_section(plan, classical) == ["place-on"]
    assert _first_section(("move_holding", "insert", "close"), classical) == ["insert", "close"]
    assert _first_section(("move", "pick"), classical) == []


BC = ("train", "bc", "square", "--data", "x.hdf5", "--action", "insert", "--out", "o")


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("run", "sqaure"), "no task 'sqaure'"),
        (("run", "square", "--skills", "/no/such/folder"), "no such folder of trained policies"),
        (("eval", "square", "--skills", "/no/such/folder"), "no such folder of trained policies"),
        (("eval", "square", "--episodes", "0"), "--episodes 0: at least 1"),
        (
            ("train", "bc", "square", "--data", "x.hdf5", "--action", "hang", "--out", "o"),
            "square has no learned action 'hang' (learned: insert)",
        ),
        (
            ("train", "bc", "square", "--data", "/no/x.hdf5", "--action", "insert", "--out", "o"),
            "/no/x.hdf5: no such demo file",
        ),
        (
            (*BC, "--candidates", "0"),
            "--candidates 0: at least 1",
        ),
        (("run", "square", "--max-plans", "0"), "--max-plans 0: at least 1"),
        (("show", "square", "--width", "-5", "--out", "s.png"), "--width -5: from 1 to 4096"),
        (("show", "square", "--height", "0", "--out", "s.png"), "--height 0: from 1 to 4096"),
        (RL, "--bc: a BC policy folder, which mode 'init' starts from"),
        (
            (*RL, "--scratch", "--residual"),
            "--residual and --scratch exclude each other",
        ),
        (
            (*RL, "--bc", "b", "--workers", "0"),
            "--workers 0: at least 1",
        ),
        (
            (*RL, "--scratch", "--bc", "b"),
            "--scratch learns without BC: drop --bc",
        ),
        (
            (*RL, "--bc", "/no/bc"),
            "/no/bc: no BC policy for 'insert' (expected insert.pt)",
        ),
        (
            (*RL, "--scratch", "--kl-alpha", "1"),
            "--kl-alpha 1.0: 0 for RL from scratch, which has no BC policy to stay near",
        ),
        (
            (*RL, "--scratch", "--demos", "/no/d.hdf5"),
            "/no/d.hdf5: no such demo file",
        ),
        (
            (*RL, "--bc", "b", "--demo-fraction", "1"),
            "--demo-fraction 1.0: in [0, 1)",
        ),
        (
            (*RL, "--bc", "b", "--select-every", "4000", "--select-episodes", "0"),
            "--select-episodes 0: at least 1 when select_every is set",
        ),
        (("collect", "square", "--episodes", "0", "--out", "x.hdf5"), "--episodes 0: at least 1"),
    ],
)
def test_run_collect_train_and_eval_bad_input_exits_2(
    capsys: pytest.CaptureFixture[str], args: tuple[str, ...], message: str
) -> None:
    code, _, err = run(capsys, *args)
    assert code == 2 and message in err
    assert "%|" not in err  # refused before a progress bar was drawn


@pytest.mark.parametrize("command", ["run", "eval", "collect"])
def test_a_negative_seed_is_refused_by_the_parser(
    capsys: pytest.CaptureFixture[str], command: str
) -> None:
    with pytest.raises(SystemExit) as exit_:
        main([command, "square", "--seed", "-1"])
    assert exit_.value.code == 2
    assert "argument --seed: '-1': a whole number, 0 or more" in capsys.readouterr().err


@pytest.mark.parametrize(
    "args",
    [
        ("eval", "square", "--episodes", "1", "--out"),
        ("run", "square", "--gif"),
        ("show", "square", "--out"),
        ("bench", "motion", "--queries", "1", "--out"),
        ("plan", BW / "domain.pddl", BW / "p04.pddl", "--plan-file"),
    ],
)
def test_an_output_that_cannot_be_written_is_refused_before_any_work(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, args: tuple[object, ...]
) -> None:
    (tmp_path / "folder").write_text("a file, not a folder")
    out = tmp_path / "folder" / "out"
    code, text, err = run(capsys, *args, out)
    assert code == 2 and f"{out}: cannot be written: " in err
    assert text == "" and "seed" not in err  # nothing was run
    code, _, err = run(capsys, *args, tmp_path)
    assert code == 2 and f"{tmp_path}: cannot be written: a folder, not a file" in err


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (("run", "square", "--gif", "out.txt"), "the name must end in .gif"),
        (("show", "square", "--out", "noext"), "the name must end in .png or .jpg or .jpeg"),
    ],
)
def test_an_unsupported_extension_is_refused_before_any_work(
    capsys: pytest.CaptureFixture[str],
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    args: tuple[str, ...],
    expected: str,
) -> None:
    monkeypatch.chdir(tmp_path)
    code, text, err = run(capsys, *args)
    assert code == 2 and f"{args[-1]}: cannot be written: {expected}" in err
    assert text == "" and list(tmp_path.iterdir()) == []  # nothing run, nothing written


def test_train_refuses_an_out_that_is_a_file(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    (tmp_path / "file").write_text("")
    for method, options in (("bc", ("--data", tmp_path / "d.hdf5")), ("rl", ("--scratch",))):
        args = ("train", method, "square", *options, "--action", "insert")
        code, _, err = run(capsys, *args, "--out", tmp_path / "file")
        assert code == 2 and f"{tmp_path / 'file'}: cannot be written: a file, not a folder" in err


def test_collect_refuses_a_file_it_cannot_create(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    (tmp_path / "folder").write_text("a file, not a folder")
    out = tmp_path / "folder" / "demos.hdf5"
    code, _, err = run(capsys, "collect", "square", "--episodes", "1", "--out", out)
    assert code == 2 and f"tamp collect: {out}: cannot be written: " in err


def test_collect_refuses_a_file_of_another_setting_before_any_episode(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    from learning.datasets import DemoWriter

    data = tmp_path / "demos.hdf5"
    DemoWriter(data, {"env_name": "square", "planning": "timed"})
    before = data.read_bytes()
    code, _, err = run(capsys, "collect", "square", "--episodes", "1", "--counted", "--out", data)
    assert code == 2
    assert f"tamp collect: {data}: holds demos of another setting (planning 'timed'" in err
    assert data.read_bytes() == before


@pytest.mark.integration
def test_train_rl_from_the_command_line(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    from tests.helpers import untrained_square_policy

    untrained_square_policy().save(tmp_path / "bc" / "insert.pt")
    args = ("train", "rl", "square", "--action", "insert", "--bc", str(tmp_path / "bc"))
    args += ("--out", str(tmp_path / "rl"), "--residual", "--frames", "10", "--seed-frames", "4")
    args += ("--workers", "1", "--step-limit", "5", "--batch-size", "8", "--json")
    code, text, _ = run(capsys, *args)
    assert code == 0
    summary = json.loads(text)
    assert summary["frames"] >= 10 and summary["episodes"] >= 2
    assert summary["scheduler"]["crashed"] == 0
    assert (tmp_path / "rl" / "insert.pt").is_file()


@pytest.mark.integration
def test_train_then_evaluate_from_the_command_line(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    import numpy as np

    from learning.datasets import DemoWriter

    data = tmp_path / "demos.hdf5"
    writer = DemoWriter(data, {"env_name": "square"})
    rng = np.random.default_rng(0)
    for _ in range(3):
        writer.add(synthetic_section(rng, 12))
    out = tmp_path / "policies"
    args = ("train", "bc", "square", "--data", data, "--action", "insert", "--out", out)
    evaluating = ("--eval-every", "30", "--eval-episodes", "1")
    code, stdout, _ = run(capsys, *args, "--steps", "60", "--hidden", "16", *evaluating, "--json")
    summary = json.loads(stdout)
    assert code == 0 and summary["steps"] == 60 and summary["demos"] == 3
    # evaluated on whole-task episodes at steps 30 and 60, logged with the loss
    assert [e["step"] for e in summary["evaluations"]] == [30, 60]
    log = (out / "insert" / "log.csv").read_text().splitlines()
    assert log[0] == "step,loss,eval_success,eval_steps,seconds"
    assert sum(1 for row in log[1:] if row.split(",")[2] != "") == 2
    assert (out / "insert.pt").is_file() and (out / "insert" / "curves.png").is_file()
    code, stdout, _ = run(capsys, "eval", "square", "--skills", out, "--episodes", "1", "--json")
    payload = json.loads(stdout)
    # A policy cloned from noise does not insert the nut; what matters is that it ran.
    assert code == 0 and payload["episodes"] == 1
    assert payload["sections"]["insert"]["attempts"] == 1
    assert payload["runs"][0]["handoffs"][0]["steps"] > 0
    # Without --json: the table, then a line for each failed episode (counted: the same runs).
    code, text, _ = run(capsys, "eval", "square", "--skills", out, "--episodes", "1")
    runs = payload["runs"]
    failed = [f"seed {r['seed']}: {r['outcome']}: {r['reason']}" for r in runs if not r["success"]]
    assert code == 0 and text.startswith("| task | skills | success |")
    assert [line for line in text.splitlines() if line.startswith("seed ")] == failed


@pytest.mark.integration
def test_train_bc_without_the_relative_pose(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    import numpy as np

    from learning.datasets import DemoWriter
    from learning.policy import TrainedPolicy

    data = tmp_path / "demos.hdf5"
    writer = DemoWriter(data, {"env_name": "square"})
    writer.add(synthetic_section(np.random.default_rng(0), 12))
    out = tmp_path / "policies"
    args = ("train", "bc", "square", "--data", data, "--action", "insert", "--out", out)
    assert run(capsys, *args, "--steps", "5", "--hidden", "16", "--no-relative")[0] == 0
    assert not TrainedPolicy.load(out / "insert.pt", action="insert").spec.relative


def _command_parser(tokens: list[str]) -> argparse.ArgumentParser:
    """The (sub)parser that the command line `tokens` (after ``tamp``) ends up in."""
    from tamp.cli import parser

    current = parser(tokens)
    for token in tokens:
        commands = [a for a in current._actions if isinstance(a, argparse._SubParsersAction)]
        if not commands or token not in commands[0].choices:
            break
        current = commands[0].choices[token]
    return current


def _every_command() -> list[list[str]]:
    from tamp.cli import COMMANDS

    lines = [[name] for name in COMMANDS if name not in ("train", "bench")]
    return (
        lines
        + [["train", "bc"], ["train", "rl"]]
        + [["bench", b] for b in ("motion", "execution", "scheduler")]
    )


@pytest.mark.parametrize("tokens", _every_command(), ids=" ".join)
def test_every_flag_has_its_help(tokens: list[str]) -> None:
    actions = _command_parser(tokens)._actions
    for action in actions:
        assert action.help and action.help != argparse.SUPPRESS, (tokens, action.dest)


@pytest.mark.parametrize("tokens", _every_command(), ids=" ".join)
def test_every_command_prints_its_help(
    tokens: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    """Rendered, not only present: argparse %-formats each help text (a docstring's "40 %"
    once made `tamp train bc --help` a traceback)."""
    with pytest.raises(SystemExit) as exited:
        main([*tokens, "--help"])
    assert exited.value.code == 0 and "usage: tamp " in capsys.readouterr().out


def test_the_readmes_command_lines_name_flags_the_commands_have() -> None:
    """Every ``tamp ...`` line of the README's code blocks: its command exists and takes every
    flag the line gives it."""
    readme = (Path(__file__).parent.parent / "README.md").read_text()
    blocks = re.findall(r"```sh\n(.*?)```", readme, flags=re.S)
    lines = [
        line.split("#")[0] for block in blocks for line in block.replace("\\\n", " ").splitlines()
    ]
    checked = 0
    for line in lines:
        tokens = line.split()
        if not tokens or not tokens[0].endswith("tamp"):
            continue
        known = {o for a in _command_parser(tokens[1:])._actions for o in a.option_strings}
        for flag in (t for t in tokens if t.startswith("--")):
            assert flag in known, f"{line.strip()}: {flag}"
        checked += 1
    assert checked >= 20


def test_minor_refusals_say_what_to_type(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    """Issue 47's minor cases: each refused in one line, with nothing left behind."""
    code, _, err = run(capsys, "collect", "square", "--out", tmp_path)
    assert code == 2 and "is a folder; a demo file is one .hdf5 file" in err
    out = tmp_path / "new" / "policies"
    code, _, err = run(
        capsys,
        "train",
        "rl",
        "square",
        "--action",
        "insert",
        "--out",
        out,
        "--residual",
        "--scratch",
    )
    assert code == 2 and "exclude each other" in err and not (tmp_path / "new").exists()
    code, _, err = run(capsys, "plan", BW / "domain.pddl", BW / "p04.pddl", "--timeout", "-1")
    assert code == 2 and "None" not in err and "leave --timeout out for none" in err


def test_usage_errors_read_as_every_refusal_does(capsys: pytest.CaptureFixture[str]) -> None:
    """`tamp COMMAND: MESSAGE`, exit 2, whichever parser finds the error."""
    for argv, line in (
        (["run", "square", "--bogus"], "tamp run: unrecognized arguments: --bogus"),
        (["run", "square", "--seed", "x"], "tamp run: argument --seed: 'x'"),
        (["solve"], "tamp solve: the following arguments are required"),
    ):
        with pytest.raises(SystemExit) as stop:
            main(argv)
        assert stop.value.code == 2
        assert capsys.readouterr().err.splitlines()[-1].startswith(line)
