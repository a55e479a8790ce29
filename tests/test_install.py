"""The install in parts: the planning core runs on numpy alone, each extra brings a layer."""

from __future__ import annotations

import json
import subprocess
import sys
import venv
from pathlib import Path

import pytest

from tests.helpers import EXAMPLES

ROOT = Path(__file__).resolve().parent.parent
CORE = ("tamp.language", "tamp.grounding", "tamp.search", "tamp.streams", "tamp.cli.plan")
CORE += ("tamp.cli.solve",)
EXTRAS = ("pydrake", "pybullet", "ompl", "trimesh", "fcl", "torch", "h5py", "gymnasium", "ray")
EXTRAS += ("yaml", "matplotlib", "imageio", "PIL", "tqdm", "worlds", "skills", "learning")


def test_the_core_imports_no_extras_package() -> None:
    """In a fresh interpreter (this one has imported everything already)."""
    code = (
        "import json, sys\n"
        f"for name in {CORE!r}: __import__(name)\n"
        "print(json.dumps(sorted({m.split('.')[0] for m in sys.modules})))"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    loaded = set(json.loads(run.stdout))
    assert not loaded & set(EXTRAS), sorted(loaded & set(EXTRAS))


@pytest.mark.integration
def test_pip_install_without_extras_plans_and_solves(tmp_path: Path) -> None:
    """`pip install .` into a new venv: numpy alone, and `tamp plan` and `tamp solve` work."""
    folder = tmp_path / "venv"
    venv.create(folder, with_pip=True)
    pip = [str(folder / "bin" / "python"), "-m", "pip", "install", "-q"]
    subprocess.run([*pip, "-c", str(ROOT / "constraints.txt"), str(ROOT)], check=True)
    listed = subprocess.run(
        [str(folder / "bin" / "python"), "-m", "pip", "list", "--format", "json"],
        capture_output=True,
        text=True,
        check=True,
    )
    names = {p["name"].lower() for p in json.loads(listed.stdout)}
    assert names <= {"numpy", "pip", "setuptools", "spire-tamp"}, names
    tamp = str(folder / "bin" / "tamp")
    blocks = EXAMPLES / "blocksworld"
    plan = [tamp, "plan", str(blocks / "domain.pddl"), str(blocks / "p04.pddl")]
    assert "; cost = " in subprocess.run(plan, capture_output=True, text=True, check=True).stdout
    solve = subprocess.run(
        [tamp, "solve", str(ROOT / "examples" / "continuous_2d")], capture_output=True, text=True
    )
    assert solve.returncode == 0 and "; cost = " in solve.stdout, solve.stderr
    robot = subprocess.run([tamp, "run", "square"], capture_output=True, text=True, cwd=tmp_path)
    assert robot.returncode == 2 and "pip install 'spire-tamp[robot]'" in robot.stderr
