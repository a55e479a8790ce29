"""The pybullet module, imported once without its banner: everything in the stack that talks to
Bullet imports `p` from here."""

from __future__ import annotations

import os
import sys
from types import ModuleType


def _import_quietly() -> ModuleType:
    """pybullet, imported without its banner (its build time, which it prints on stderr): a
    command's output stays what the command says."""
    sys.stderr.flush()
    saved = os.dup(2)
    try:
        with open(os.devnull, "wb") as devnull:
            os.dup2(devnull.fileno(), 2)
            import pybullet
    finally:
        os.dup2(saved, 2)
        os.close(saved)
    module: ModuleType = pybullet
    return module


p = _import_quietly()
"""The pybullet module."""
