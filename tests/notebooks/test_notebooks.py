"""Every notebook runs top to bottom, produces its figures, and is committed without outputs."""

from __future__ import annotations

import re
from pathlib import Path

import nbclient
import nbformat
import pytest

pytestmark = pytest.mark.integration  # workers, or whole notebooks: the full run only

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"


def _run(name: str, tmp_path: Path) -> nbformat.NotebookNode:
    notebook = nbformat.read(NOTEBOOKS / name, as_version=4)
    client = nbclient.NotebookClient(
        notebook, timeout=120, kernel_name="python3", resources={"metadata": {"path": tmp_path}}
    )
    client.execute()  # a cell that raises, unless tagged raises-exception, fails the test
    return notebook


def _outputs(notebook: nbformat.NotebookNode, kind: str) -> list[nbformat.NotebookNode]:
    return [
        o
        for c in notebook.cells
        if c.cell_type == "code"
        for o in c.outputs
        if kind in o.get("data", {})
    ]


@pytest.mark.parametrize("path", sorted(NOTEBOOKS.glob("*.ipynb")), ids=lambda p: p.name)
def test_committed_without_outputs(path: Path) -> None:
    notebook = nbformat.read(path, as_version=4)
    nbformat.validate(notebook)
    for cell in notebook.cells:
        if cell.cell_type == "code":
            assert not cell.outputs and cell.execution_count is None, path.name


def test_compose_a_task(tmp_path: Path) -> None:
    notebook = _run("01_compose_a_task.ipynb", tmp_path)
    assert len(_outputs(notebook, "image/png")) == 3  # the trace, the states, the scene
    errors = [o for c in notebook.cells for o in c.get("outputs", []) if o.output_type == "error"]
    assert [e.ename for e in errors] == ["UndeclaredNameError", "StreamBindingError"]
    for error in errors:  # one readable line naming the file, line and column
        (line,) = error.traceback
        assert "garden-typo/" in line and ".pddl:" in line, line
    assert (
        "domain.pddl:15:" in errors[0].traceback[0]
        and "did you mean 'watered'" in errors[0].traceback[0]
    )
    text = "".join(
        o.text for c in notebook.cells for o in c.get("outputs", []) if o.output_type == "stream"
    )
    assert "(insert nut2 g-" in text and "(insert nut g-" in text  # the two-nut task is solved
    assert "http://localhost:" in text


def test_debug_a_plan(tmp_path: Path) -> None:
    notebook = _run("02_debug_a_plan.ipynb", tmp_path)
    assert len(_outputs(notebook, "image/png")) == 4
    text = "".join(
        o.text for c in notebook.cells for o in c.get("outputs", []) if o.output_type == "stream"
    )
    assert "timeout" in text and "sample-pre-insert" in text and "solved in" in text


def test_train_a_skill(tmp_path: Path) -> None:
    notebook = _run("03_train_a_skill.ipynb", tmp_path)
    assert len(_outputs(notebook, "image/png")) == 2  # the BC and the RL curves
    text = "".join(
        o.text for c in notebook.cells for o in c.get("outputs", []) if o.output_type == "stream"
    )
    trained = re.search(r"(\d+) frames, (\d+) sections", text)
    assert trained is not None and int(trained[1]) >= 300  # the last section is played out
    assert "Handoff(action='insert'" in text


def test_new_task(tmp_path: Path) -> None:
    """The tutorial writes the shipped example's files, reads them, shows a typo as one line,
    runs the task with the scripted skills, and trains and evaluates a BC policy for it."""
    notebook = _run("04_new_task.ipynb", tmp_path)
    example = NOTEBOOKS.parent / "examples" / "tasks" / "peg_in_drawer"
    written = [
        c.source for c in notebook.cells if c.cell_type == "code" and ".write_text" in c.source
    ]
    for name in ("world.yaml", "domain.pddl", "stream.pddl", "task.yaml"):
        (cell,) = [c for c in written if f'"{name}").write_text("""' in c]
        assert (example / name).read_text() in cell, name
    errors = [o for c in notebook.cells for o in c.get("outputs", []) if o.output_type == "error"]
    assert [e.ename for e in errors] == ["SpecError"]
    (line,) = errors[0].traceback
    assert "task.yaml:" in line and "has no body 'pag'" in line, line
    assert len(_outputs(notebook, "image/png")) == 1  # the sampled scene
    text = "".join(
        o.text for c in notebook.cells for o in c.get("outputs", []) if o.output_type == "stream"
    )
    assert "success - plans: [['go', 'take', 'carry', 'stow']]" in text
    assert "300 steps on " in text and "| peg_in_drawer |" in text
