"""``tamp show TASK``: a task's sampled initial scene, rendered headless to an image."""

from __future__ import annotations

import argparse
from pathlib import Path

from tamp.cli._flags import seed
from tamp.cli._outputs import BAD_INPUT, refuse, writable
from tamp.cli._tasks import task_named

IMAGES = (".png", ".jpg", ".jpeg")
LARGEST = 4096
"""Pixels an image may have on a side."""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from worlds.pybullet_world import Camera

    parser.add_argument("task", help="the task's name (tamp tasks lists them)")
    parser.add_argument("--variant", default="default", help="placement ranges (the world's)")
    parser.add_argument("--seed", type=seed, default=0, help="the initial state's seed")
    parser.add_argument("--out", type=Path, default=Path("scene.png"), help="the image (PNG, JPEG)")
    camera = Camera()
    parser.add_argument("--width", type=int, default=camera.width, help="pixels across")
    parser.add_argument("--height", type=int, default=camera.height, help="pixels down")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    import imageio.v3 as iio

    from tamp.errors import SpecError
    from tamp.tasks import sample_task
    from worlds.pybullet_world import Camera, PyBulletWorld

    definition = task_named("show", args.task, args.variant)
    if definition is None:
        return BAD_INPUT
    for option in ("width", "height"):  # pybullet aborts the process on a negative size
        size = getattr(args, option)
        if not 1 <= size <= LARGEST:
            return refuse("show", f"--{option} {size}: from 1 to {LARGEST}")
    if not writable("show", args.out, suffixes=IMAGES):
        return BAD_INPUT
    try:
        instance = sample_task(definition, args.seed, args.variant)
    except SpecError as error:
        return refuse("show", str(error))
    with PyBulletWorld(instance.spec) as world:
        for name, pose in instance.poses.items():
            world.set_pose(name, pose)
        image = world.render(Camera(width=args.width, height=args.height))
    iio.imwrite(args.out, image)
    print(f"{args.out}: {instance.spec.name}, seed {args.seed}")
    return 0
