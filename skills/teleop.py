"""Keyboard teleoperation: a person drives the gripper through a handoff section, one key per
control step, while the terminal shows the state and `view.png` the scene.

Keys: ``w``/``s`` +x/-x, ``a``/``d`` +y/-y, ``r``/``f`` up/down, ``q``/``e`` turn about the
vertical, ``space`` toggles the gripper, ``.`` waits a step. Each key moves at `speed` of the
top speed.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import TextIO

import imageio.v2 as imageio
import numpy as np
from numpy.typing import NDArray

from skills.observation import Observation, render
from skills.section import Section
from worlds.pybullet_world import PyBulletWorld

KEYS = {
    "w": (0, 1.0),
    "s": (0, -1.0),
    "a": (1, 1.0),
    "d": (1, -1.0),
    "r": (2, 1.0),
    "f": (2, -1.0),
    "q": (5, 1.0),
    "e": (5, -1.0),
}


class KeyboardPolicy:
    def __init__(
        self,
        keys: TextIO | None = None,
        *,
        speed: float = 0.5,
        view: Path | None = Path("view.png"),
        show: Callable[[str], None] | None = None,
    ) -> None:
        self.keys = keys or sys.stdin
        self.speed = speed
        self.view = view
        self.show = show or (lambda line: print(line, file=sys.stderr))
        self.closed = True

    def reset(self, section: Section, rng: np.random.Generator) -> None:
        spec = section.instance.definition.pre_actions.get(section.name)
        self.closed = spec is not None and spec.holding  # holding what it carries
        self.show(f"section: {section.action} (keys: w s a d r f q e, space grip, . wait)")

    def act(self, observation: Observation, world: PyBulletWorld) -> NDArray[np.float64]:
        if self.view is not None:
            imageio.imwrite(self.view, render(world, "front", 256))
        position = ", ".join(f"{v:+.3f}" for v in observation["eef_pos"])
        self.show(f"gripper at ({position}), {'closed' if self.closed else 'open'}")
        key = self.keys.read(1)
        if key == "":
            raise EOFError("the keyboard input ended")
        action = np.zeros(7)
        if key == " ":
            self.closed = not self.closed
        elif key in KEYS:
            index, sign = KEYS[key]
            action[index] = sign * self.speed
        action[6] = 1.0 if self.closed else -1.0
        return action
