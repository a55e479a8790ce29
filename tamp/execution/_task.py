"""What Algorithm 1 needs of a task: the protocol the executor, the skills and the learners run
against. `tamp.tasks` implements it for task folders; nothing here knows where a task comes from.

A task (`RobotTask`) says which of its domain's actions are classical, and in which role (the
executor follows a move's trajectory, works the gripper on a pick), which are learned, what the
learned actions start from and lead to, and how its facts are tested on the physics state. An
instance of it (`RobotTaskInstance`) is one seeded scene: it reads the physics state into the
planner's facts (`observe`) and makes the planning problem from them (`stream_problem`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Protocol

from tamp.kinematics import Grasp, IkConfig, PreActionSpec, Scene
from tamp.language import Domain, StreamFile
from tamp.motion import MotionConfig
from tamp.streams import StreamProblem
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld
from worlds.spec import WorldSpec

ROLES = ("move", "move_holding", "pick", "place")
"""What a classical action does, each with a parameter layout the executor reads:
``move (?q1 ?t ?q2)``, ``move_holding (?q1 ?t ?q2 ?o ?g)``, ``pick (?o ?p ?g ?q ?t)`` and
``place (?o ?p ?g ?q ?t)``; ``?t`` a trajectory, ``?g`` a grasp, ``?p`` the object's pose."""

ROLE_ARITY = {"move": 3, "move_holding": 5, "pick": 5, "place": 5}

Test = Callable[[PyBulletWorld], bool]
"""A test of the physics state (a fact of the task, its success)."""


@dataclass(frozen=True)
class Vocabulary:
    """The predicate and type names a task's initial state is written with, and which the
    executor reads in effects: each field's default is the built-in tasks' name."""

    at_conf: str = "AtConf"
    """``(AtConf ?q)``: the arm is at configuration ``?q``."""
    conf: str = "Conf"
    """``(Conf ?q)``: ``?q`` is a configuration."""
    can_move: str = "CanMove"
    """``(CanMove)``: the arm may move (no move follows a move)."""
    pose: str = "Pose"
    """``(Pose ?o ?p)``: ``?p`` is a pose of ``?o``."""
    at_pose: str = "AtPose"
    """``(AtPose ?o ?p)``: ``?o`` is at ``?p``; an added one puts the object there in a nominal
    outcome, and fluent streams see the objects where these facts put them."""
    hand_empty: str = "HandEmpty"
    """``(HandEmpty)``: nothing is held; an action that adds it leaves the hand open."""
    grasp: str = "Grasp"
    """``(Grasp ?o ?g)``: ``?g`` is a grasp of ``?o``."""
    at_grasp: str = "AtGrasp"
    """``(AtGrasp ?o ?g)``: ``?o`` is held with ``?g``."""
    movable: str = "Movable"
    """``(Movable ?o)``: ``?o`` is one of the world's movable objects."""
    placement: str = "Placement"
    """``(Placement ?o ?p)``: ``?o`` may be put down at ``?p``."""
    unknown_conf: str = "qhat"
    """The constant (of the configuration type) a learned action ends in: where the arm will be
    is unknown until the action runs, and the executor replans from where it is then."""
    object_type: str = "obj"
    conf_type: str = "conf"
    pose_type: str = "pose"
    grasp_type: str = "grasp"


@dataclass(frozen=True)
class SymbolicState:
    """The state of a task as the planner sees it: the arm's configuration, where the objects
    are, what the hand holds, and which of the learned actions' facts hold."""

    conf: tuple[float, ...]
    poses: Mapping[str, Pose]
    """X_WO of every movable object not held."""
    held: tuple[str, Grasp] | None = None
    achieved: tuple[str, ...] = ()
    joints: Mapping[tuple[str, str], float] = field(default_factory=dict)
    """(fixture, joint) -> position, as observed (empty: the spec's initial positions). A
    section that fails leaves a lid half shut; planning with it where the spec starts it put
    the arm, still beside the real lid, inside the model's."""


class RobotTask(Protocol):
    """A task as the executor and the skills see it (its definition, the same for every seed)."""

    @property
    def name(self) -> str:
        """Its name, which policies and demonstrations record."""

    @property
    def domain(self) -> Domain:
        """Its PDDL domain, parsed."""

    @property
    def streams(self) -> StreamFile:
        """Its stream declarations, parsed."""

    @property
    def learned(self) -> tuple[str, ...]:
        """The learned actions, in the order a plan meets them."""

    @property
    def classical(self) -> Mapping[str, str]:
        """Each classical action's name -> its role (`ROLES`)."""

    @property
    def vocabulary(self) -> Vocabulary:
        """The predicate names its initial state is written with."""

    @property
    def pre_actions(self) -> Mapping[str, PreActionSpec]:
        """Each learned action's start and nominal end (the scripted experts' targets)."""

    @property
    def fluent_joints(self) -> Mapping[str, tuple[str, float]]:
        """A predicate (lower case) -> the joint of the fixture it is about and the position a
        fact of it means (``closed`` -> the lid at 0)."""

    @property
    def achievements(self) -> Mapping[str, Test]:
        """Each fact its learned actions achieve -> its test on the physics state."""

    def success(self, world: PyBulletWorld) -> bool:
        """The task's own success test."""


class RobotTaskInstance(Protocol):
    """One seeded scene of a task."""

    @property
    def definition(self) -> RobotTask: ...

    @property
    def spec(self) -> WorldSpec:
        """The world, in the instance's variant."""

    @property
    def seed(self) -> int: ...

    @property
    def variant(self) -> str: ...

    @property
    def poses(self) -> Mapping[str, Pose]:
        """X_WO of every movable object at the start."""

    @property
    def section_steps(self) -> int:
        """The control steps a learned action may take."""

    def observe(self, world: PyBulletWorld) -> SymbolicState:
        """The symbolic state of the physics state."""

    def scene(self, ik: IkConfig | None = None, motion: MotionConfig | None = None) -> Scene:
        """The kinematic scene its streams plan in (None: the defaults)."""

    def stream_problem(self, scene: Scene, state: SymbolicState | None = None) -> StreamProblem:
        """The planning problem from `state` (the initial state by default)."""
