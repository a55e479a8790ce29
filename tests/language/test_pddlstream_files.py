"""Every domain and stream file of PDDLStream's examples that PDDLStream accepts parses unchanged.

The files are read from the anchor archive (`../shared/anchors/pddlstream/`, see its README),
never copied here: PDDLStream is GPLv3. Set ``TAMP_PDDLSTREAM_ARCHIVE`` to the archive's path
if it is elsewhere. What PDDLStream's own parser accepts was measured with the anchor
(`parse_domain` and `parse_stream_pddl` of commit 2c7d6f5): every pair but the four in
`REFUSED`, which are checked to fail here too, each for its written reason.
"""

from __future__ import annotations

import os
import tarfile
from functools import cache
from pathlib import PurePosixPath

import pytest

from tamp.errors import ParseError, PddlSyntaxError
from tamp.language import parse_domain, parse_problem, parse_streams
from tests.helpers import ROOT

_ARCHIVE = "anchors/pddlstream/pddlstream-src.tar.gz"
_PLACES = [
    os.environ.get("TAMP_PDDLSTREAM_ARCHIVE", ""),
    str(ROOT.parent / "shared" / _ARCHIVE),
    f"/work/shared/{_ARCHIVE}",
]

REFUSED: dict[str, tuple[type[ParseError], str]] = {
    # Temporal PDDL: PDDLStream hands these to Temporal Fast Downward (TFD_PATH), which is not
    # installed with it; without it PDDLStream refuses them too. Durative actions are out of scope.
    "continuous_tamp/temporal/domain.pddl": (PddlSyntaxError, "':durative-action'"),
    "pybullet/turtlebots/domain.pddl": (PddlSyntaxError, "':durative-action'"),
    "temporal/durative_domain.pddl": (PddlSyntaxError, "':durative-action'"),
    # A stray ':' between sections of its stream file: PDDLStream's parser raises ValueError(':').
    "pybullet/retired/pr2_frame/domain.pddl": (PddlSyntaxError, "found ':'"),
}


def _archive() -> str | None:
    return next((p for p in _PLACES if p and os.path.isfile(p)), None)


@cache
def _files() -> dict[str, str]:
    """The examples' .pddl files, by path under ``examples/``."""
    archive = _archive()
    assert archive is not None
    files = {}
    with tarfile.open(archive) as tar:
        for member in tar.getmembers():
            path = PurePosixPath(member.name)
            if member.isfile() and path.suffix == ".pddl" and "examples" in path.parts:
                relative = PurePosixPath(*path.parts[path.parts.index("examples") + 1 :])
                reader = tar.extractfile(member)
                assert reader is not None
                files[str(relative)] = reader.read().decode()
    return files


def _domains() -> list[str]:
    if _archive() is None:
        return []
    return sorted(p for p in _files() if "domain" in PurePosixPath(p).name)


def _problems() -> list[str]:
    if _archive() is None:
        return []
    # cashpoint's problem0.pddl states facts of undeclared objects and numbers; its run.py never
    # reads it (its solve_pddl is not called), so it is not a file PDDLStream is known to accept.
    return sorted(
        p
        for p in _files()
        if PurePosixPath(p).name.startswith("problem") and p != "cashpoint/problem0.pddl"
    )


pytestmark = pytest.mark.skipif(
    _archive() is None,
    reason=f"the PDDLStream anchor archive is not at any of {[p for p in _PLACES if p]}",
)


def _parse(domain_path: str) -> int:
    """Parse a domain and its folder's stream file, if any; the number of streams read."""
    files = _files()
    domain = parse_domain(files[domain_path], domain_path)
    stream_path = str(PurePosixPath(domain_path).parent / "stream.pddl")
    if stream_path not in files:
        return 0
    streams = parse_streams(files[stream_path], domain, stream_path)
    return len(streams.streams) + len(streams.functions) + len(streams.predicates)


def test_the_archive_holds_the_examples() -> None:
    domains = _domains()
    assert len(domains) >= 30, domains
    for name in ("continuous_tamp", "discrete_tamp", "blocksworld", "kitchen", "motion"):
        assert f"{name}/domain.pddl" in domains


@pytest.mark.parametrize("domain_path", _domains())
def test_an_example_parses_unless_pddlstream_refuses_it_too(domain_path: str) -> None:
    if domain_path in REFUSED:
        kind, says = REFUSED[domain_path]
        with pytest.raises(kind, match=says) as caught:
            _parse(domain_path)
        assert caught.value.location is not None
        return
    stream_path = PurePosixPath(domain_path).parent / "stream.pddl"
    declarations = _parse(domain_path)
    assert declarations > 0 or str(stream_path) not in _files()


@pytest.mark.parametrize("problem_path", _problems())
def test_an_example_problem_parses(problem_path: str) -> None:
    files = _files()
    folder = PurePosixPath(problem_path).parent
    domain = parse_domain(files[str(folder / "domain.pddl")])
    problem = parse_problem(files[problem_path], domain, problem_path)
    assert problem.objects and problem.init
