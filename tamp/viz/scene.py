"""A robot task's scene and its planned motions, in 3-D (Drake's Meshcat, a web page served on
localhost, offline) or as a still image (PyBullet's TinyRenderer, for CI and static notebooks).

`plan_keyframes` turns a solved plan into what the arm and the objects do, one keyframe per small
joint step; `MeshcatView` plays the keyframes as an animation and draws the gripper's path;
`draw_scene` paints that path over a PyBullet image of the start.

    view = MeshcatView(instance.spec)
    view.show(instance.initial_state())
    view.animate(plan_keyframes(scene.world, problem.task.domain, state, result))
    print(view.url)          # open it in a browser
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import NDArray
from pydrake.geometry import Meshcat, MeshcatAnimation, MeshcatParams, Rgba
from pydrake.multibody.tree import RigidBody

from tamp.execution import SymbolicState, ground_effects
from tamp.kinematics import Grasp, Trajectory
from tamp.language import Domain
from tamp.streams import PlanAction, SolveResult
from tamp.tasks import TaskInstance
from tamp.viz._figures import axes_on
from worlds.drake_world import DrakeWorld
from worlds.pose import Pose
from worlds.pybullet_world import Camera, PyBulletWorld
from worlds.robot import HAND_LINK, X_HandGrasp
from worlds.spec import WorldSpec

_PATH_COLOURS = ((0.16, 0.44, 0.78), (0.85, 0.37, 0.01), (0.3, 0.6, 0.3), (0.55, 0.3, 0.7))


@dataclass(frozen=True)
class Keyframe:
    """The arm and the movable objects at one instant of a plan."""

    action: int
    """The index of the plan action this instant belongs to."""
    q: tuple[float, ...]
    """The arm's joint positions."""
    X_WG: Pose
    """The grasp frame (between the fingertips)."""
    poses: Mapping[str, Pose]
    """X_WO of every movable object, held ones included."""


def plan_keyframes(
    world: DrakeWorld,
    domain: Domain,
    state: SymbolicState,
    result: SolveResult,
    *,
    step: float = 0.05,
) -> tuple[Keyframe, ...]:
    """What `result`'s plan does from `state`: the arm along each trajectory (joint steps of at
    most `step` radians), a held object carried in its grasp, and a learned action's object
    put where its effects say (its end configuration is unknown, so the arm waits). `world` is
    left as it was found."""
    poses = dict(state.poses)
    held: tuple[str, Grasp] | None = state.held
    frames: list[Keyframe] = []
    with world.preserved():
        for name, pose in poses.items():
            world.set_pose(name, pose)

        def keep(index: int, path: Sequence[Sequence[float]]) -> None:
            for conf in path:
                world.set_arm(conf)
                X_WG = world.link_pose(HAND_LINK) @ X_HandGrasp
                if held is not None:
                    poses[held[0]] = X_WG @ held[1].X_GO
                frames.append(Keyframe(index, tuple(conf), X_WG, dict(poses)))

        keep(-1, [state.conf])
        for index, action in enumerate(result.plan):
            if action.name in ("move", "move_holding"):
                keep(index, _dense(action.values[1], step))
            elif action.name in ("pick", "place"):
                obj, X_WO, grasp = action.values[:3]
                approach = _dense(action.values[4], step)
                keep(index, approach)  # in, the fingers close or open, and back out
                if action.name == "pick":
                    held = (obj, grasp)
                else:
                    held, poses[obj] = None, X_WO
                keep(index, approach[::-1])
            else:  # a learned action: its nominal outcome, the arm where it was
                held = None
                poses.update(_placed(domain, action))
                keep(index, [frames[-1].q])
    return tuple(frames)


def _dense(trajectory: Trajectory, step: float) -> tuple[tuple[float, ...], ...]:
    path = [np.asarray(c, dtype=float) for c in trajectory.path]
    dense = [tuple(path[0])]
    for a, b in itertools.pairwise(path):
        count = max(1, int(np.ceil(np.max(np.abs(b - a)) / step)))
        dense += [tuple(a + (b - a) * (k / count)) for k in range(1, count + 1)]
    return tuple(dense)


def _placed(domain: Domain, action: PlanAction) -> dict[str, Pose]:
    """The objects `action`'s effects put at a pose, and where."""
    return {
        effect.values[0]: effect.values[1]
        for effect in ground_effects(domain, action)
        if effect.added and effect.predicate == "atpose" and isinstance(effect.values[1], Pose)
    }


class MeshcatView:
    """A task's world in Drake's Meshcat: a page on localhost that any browser opens offline.
    The robot is drawn by its collision geometry (what the planner checks), the rest in colour."""

    def __init__(self, spec: WorldSpec, *, port: int | None = None, camera: Camera | None = None):
        self.meshcat = Meshcat(MeshcatParams(port=port))
        self.world = DrakeWorld(spec, meshcat=self.meshcat)
        camera = camera or Camera()
        # pydrake's stubs spell a float vector in a way no array matches
        self.meshcat.SetCameraPose(np.array(camera.eye), np.array(camera.target))  # type: ignore[arg-type]
        self.world.publish()

    @property
    def url(self) -> str:
        return str(self.meshcat.web_url())

    def show(self, state: SymbolicState) -> None:
        """Draw the arm and the objects in `state`."""
        for name, pose in state.poses.items():
            self.world.set_pose(name, pose)
        self.world.set_arm(state.conf)
        self.world.publish()

    def animate(self, keyframes: Sequence[Keyframe], *, fps: float = 30.0) -> None:
        """Play `keyframes` (looping) in the page, with the grasp frame's path as a line per
        action."""
        self.meshcat.Delete("/plan")
        for index, points in enumerate(_paths(keyframes)):
            colour = _PATH_COLOURS[index % len(_PATH_COLOURS)]
            self.meshcat.SetLine(
                f"/plan/{index:02d}",
                points.T,  # type: ignore[arg-type]
                3.0,
                Rgba(*colour, 1.0),
            )
        animation = MeshcatAnimation(fps)
        bodies = self._bodies()
        for frame, key in enumerate(keyframes):
            self.world.set_arm(key.q)
            for name, pose in key.poses.items():
                self.world.set_pose(name, pose)
            plant, context = self.world.plant, self.world.plant_context
            for path, body in bodies:
                animation.SetTransform(frame, path, plant.EvalBodyPoseInWorld(context, body))
        self.meshcat.SetAnimation(animation)

    def _bodies(self) -> list[tuple[str, RigidBody]]:
        plant = self.world.plant
        robot = [
            (f"/drake/proximity/panda/{plant.get_body(i).name()}", plant.get_body(i))
            for i in plant.GetBodyIndices(self.world.robot)
        ]
        objects = [
            (f"/drake/illustration/{b.name}/{b.base.name}", self.world.body(b.name))
            for b in self.world.spec.objects
        ]
        return robot + objects

    def close(self) -> None:
        """Stop the server (it also stops when the view is garbage-collected)."""
        self.meshcat.Delete()
        del self.meshcat


def _paths(keyframes: Sequence[Keyframe]) -> list[NDArray[np.float64]]:
    """The grasp frame's positions, one array (N x 3) per action that moves the arm."""
    by_action: dict[int, list[tuple[float, float, float]]] = {}
    for key in keyframes:
        by_action.setdefault(key.action, []).append(key.X_WG.xyz)
    return [np.array(points) for points in by_action.values() if len(points) > 1]


def draw_scene(
    instance: TaskInstance,
    state: SymbolicState | None = None,
    keyframes: Sequence[Keyframe] = (),
    *,
    camera: Camera | None = None,
    ax: Axes | None = None,
) -> Figure:
    """A still of the scene in `state` (the instance's start by default), rendered by PyBullet,
    with the grasp frame's path of each planned action drawn over it (the static fallback of
    `MeshcatView`)."""
    camera = camera or Camera()
    state = state or instance.initial_state()
    with PyBulletWorld(instance.spec) as world:
        for name, pose in state.poses.items():
            world.set_pose(name, pose)
        world.set_arm(state.conf)
        image = world.render(camera)
    figure, ax = axes_on(ax, (camera.width / 100, camera.height / 100))
    ax.imshow(image)
    for index, points in enumerate(_paths(keyframes)):
        u, v = camera.project(points).T
        ax.plot(u, v, color=_PATH_COLOURS[index % len(_PATH_COLOURS)], linewidth=2)
        ax.plot(u[-1], v[-1], "o", color=_PATH_COLOURS[index % len(_PATH_COLOURS)], markersize=4)
    ax.set_axis_off()
    return figure
