"""Convex decompositions of meshes, for collision with non-convex objects.

Both engines collide a mesh by its convex hull; a mesh marked ``decompose: true`` is split into
convex pieces by V-HACD (shipped in PyBullet), each written to its own .obj file so that Drake,
which hulls a whole file, sees the same pieces. Results are cached by the mesh's content.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

_CACHE = Path(tempfile.gettempdir()) / "spire-tamp-decompositions"


def _split_obj(text: str) -> list[str]:
    """The objects (``o`` sections) of an .obj file as separate files, indices renumbered."""
    vertices: list[str] = []
    pieces: list[list[str]] = []
    for line in text.splitlines():
        if line.startswith("o "):
            pieces.append([])
        elif line.startswith("v "):
            vertices.append(line)
        elif line.startswith("f ") and pieces:
            pieces[-1].append(line)
    files = []
    for faces in pieces:
        used: dict[int, int] = {}
        lines = []
        for face in faces:
            indices = [int(token.split("/")[0]) for token in face.split()[1:]]
            for index in indices:
                used.setdefault(index, len(used) + 1)
            lines.append("f " + " ".join(str(used[i]) for i in indices))
        header = [vertices[i - 1] for i in used]
        files.append("\n".join(header + lines) + "\n")
    return files


def convex_pieces(file: str) -> list[str]:
    """The paths of the convex pieces of the mesh in `file` (computed once per content)."""
    from worlds.bullet import p  # deferred: a spec that has no mesh never loads Bullet

    content = Path(file).read_bytes()
    folder = _CACHE / hashlib.sha256(content).hexdigest()[:16]
    done = folder / "pieces.txt"
    if done.exists():
        return [str(folder / name) for name in done.read_text().split()]
    folder.mkdir(parents=True, exist_ok=True)
    output = folder / "vhacd.obj"
    p.vhacd(file, str(output), str(folder / "vhacd.log"))
    names = []
    for index, piece in enumerate(_split_obj(output.read_text())):
        name = f"piece_{index}.obj"
        (folder / name).write_text(piece)
        names.append(name)
    partial = folder / f"pieces.{os.getpid()}.tmp"
    partial.write_text(" ".join(names))
    partial.replace(done)  # atomic: a concurrent reader sees all the pieces or none
    return [str(folder / name) for name in names]
