"""Animations of a rollout: frames rendered headless (PyBullet's TinyRenderer) as the physics
runs, written as a GIF."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import imageio.v2 as imageio
import numpy as np
from numpy.typing import NDArray

from worlds.pybullet_world import Camera, PyBulletWorld


class FrameRecorder:
    """Renders `world` every `every` physics steps while attached."""

    def __init__(
        self, world: PyBulletWorld, *, fps: float = 10.0, width: int = 320, height: int = 240
    ) -> None:
        self.world = world
        self.every = max(1, round(240.0 / fps))
        self.fps = fps
        self.camera = Camera(width=width, height=height)
        self.frames: list[NDArray[np.uint8]] = []

    def __call__(self, world: PyBulletWorld) -> None:
        if world.steps % self.every == 0:
            self.frames.append(world.render(self.camera))

    def __enter__(self) -> FrameRecorder:
        self.world.step_hooks.append(self)
        return self

    def __exit__(self, *exc: object) -> None:
        self.world.step_hooks.remove(self)

    def save(self, path: Path | str) -> Path:
        """Write the frames as a looping GIF at `fps`."""
        if not self.frames:
            raise ValueError("no frames were recorded")
        out = Path(path)
        out.parent.mkdir(parents=True, exist_ok=True)
        imageio.mimsave(out, list[Any](self.frames), duration=1000.0 / self.fps, loop=0)
        return out
