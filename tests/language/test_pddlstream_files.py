"""PDDLStream's own example files parse unchanged.

They are not shipped here (read, never copied): point PDDLSTREAM_DIR at a checkout of
https://github.com/caelan/pddlstream to run this test.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from tamp.language import load_domain, load_streams

ROOT = os.environ.get("PDDLSTREAM_DIR")
pytestmark = pytest.mark.skipif(ROOT is None, reason="PDDLSTREAM_DIR is not set")


def _folders() -> list[Path]:
    if ROOT is None:
        return []
    return sorted(
        p.parent
        for p in Path(ROOT, "examples").rglob("domain.pddl")
        if (p.parent / "stream.pddl").exists()
    )


@pytest.mark.parametrize("folder", _folders(), ids=lambda p: str(p.relative_to(ROOT or "")))
def test_example_domain_and_streams_parse(folder: Path) -> None:
    domain = load_domain(folder / "domain.pddl")
    load_streams(str(folder / "stream.pddl"), domain)
