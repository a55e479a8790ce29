"""Every task samples collision-free scenes from a seed, plans with real values, and its success
test answers from the physics state."""

from __future__ import annotations

import dataclasses
import importlib.util
import itertools
import math
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest

from tamp.errors import SpecError
from tamp.kinematics._grasps import Grasp
from tamp.streams import SolveConfig, solve
from tamp.tasks import BUILTIN, TaskDefinition, builtin_tasks, copy_task, load_task, sample_task
from tamp.tasks._instance import _unreachable
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld


@pytest.mark.parametrize("name", builtin_tasks())
def test_initial_states_are_seeded_and_free(name: str) -> None:
    first = sample_task(load_task(name), 7)
    again = sample_task(load_task(name), 7)
    other = sample_task(load_task(name), 8)
    assert first.poses == again.poses and first.poses != other.poses
    with PyBulletWorld(first.spec) as world:
        for body, pose in first.poses.items():
            world.set_pose(body, pose)
        for body in first.poses:
            assert all(
                d > -0.002
                for other, d in world.body_distances(body, 0.0).items()
                if other != "table"
            ), body


@pytest.mark.integration
def test_a_draw_with_a_piece_out_of_reach_is_drawn_again() -> None:
    # Seed 1021's first draw puts piece 2 where the base blocks every grasp; 1020's passes.
    definition = load_task("three_piece")
    unchecked = dataclasses.replace(definition, picked=())
    kept, blocked = (sample_task(definition, seed, "broad") for seed in (1020, 1021))
    assert kept.poses == sample_task(unchecked, 1020, "broad").poses
    first = sample_task(unchecked, 1021, "broad")
    assert blocked.poses != first.poses
    check = np.random.default_rng(0)
    assert _unreachable(first, ("piece_1", "piece_2"), check) == ["piece_2"]
    assert _unreachable(blocked, ("piece_1", "piece_2"), check) == []


def test_a_picked_object_must_be_a_movable_one() -> None:
    definition = dataclasses.replace(load_task("three_piece"), picked=("piece_9",))
    with pytest.raises(SpecError, match="piece_9") as error:
        sample_task(definition, 0)
    assert error.value.key == "piece_9"


@pytest.mark.integration
def test_no_draw_in_reach_is_an_error() -> None:
    # Allowed one draw, seed 1021 has only the draw that leaves piece 2 out of reach.
    with pytest.raises(
        SpecError, match="seed 1021 left piece_2 with no reachable grasp in each of 1 draws"
    ):
        sample_task(load_task("three_piece"), 1021, "broad", draws=1)


@pytest.mark.parametrize("variant", ["default", "broad"])
@pytest.mark.parametrize("name", builtin_tasks())
def test_every_task_plans_with_real_grasps_configurations_and_poses(
    name: str, variant: str
) -> None:
    instance = sample_task(load_task(name), 0, variant)
    result = solve(instance.stream_problem(instance.scene()), SolveConfig(timeout=60, seed=0))
    assert result.solved, result.reason
    names = [a.name for a in result.plan]
    for learned in load_task(name).learned:
        assert learned in names
    if name == "tool_hang":  # the tool hangs on a standing frame only
        assert names.index("insert") < names.index("hang")
    if name == "coffee_preparation":  # the lid opens from a planned start, not from qhat
        lid = next(a for a in result.plan if a.name == "open-lid")
        assert "qhat" not in lid.args and names[names.index("open-lid") - 1] == "move"
    for action in result.plan:
        for value in action.values:
            assert not (isinstance(value, str) and value.startswith("#"))
        if action.name == "pick":
            _, pose, grasp, q, approach = action.values
            assert isinstance(pose, Pose) and isinstance(grasp, Grasp) and len(q) == 7
            assert approach.path[0] == q and len(approach.path[-1]) == 7
        if action.name in ("move", "move_holding") and not action.values[1].unknown_start:
            q1, trajectory, q2 = action.values[:3]
            assert trajectory.path[0] == q1 and trajectory.path[-1] == q2


INSERTED = "(Inserted frame stand insert-policy)"


def _hooks(task: str) -> ModuleType:
    """A built-in task folder's hooks.py, as a module."""
    path = BUILTIN / task / "hooks.py"
    spec = importlib.util.spec_from_file_location(f"hooks_of_{task}", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _socket(definition: TaskDefinition) -> Pose:
    """Tool Hang's frame in the stand's frame once inserted (its insert's outcome)."""
    outcome = definition.pre_actions["insert"].outcome
    assert outcome is not None
    return outcome


def _goal_state(name: str, world: PyBulletWorld) -> None:
    """Put the objects where the task's goal has them (the nominal end states)."""
    definition = load_task(name)
    specs = definition.pre_actions
    if name == "square":
        world.set_pose("nut", world.pose("peg") @ specs["insert"].outcome)  # type: ignore[operator]
    elif name == "three_piece":
        one = world.pose("base") @ specs["insert"].outcome  # type: ignore[operator]
        world.set_pose("piece_1", one)
        world.set_pose("piece_2", one @ specs["place-on"].outcome)  # type: ignore[operator]
    elif name == "tool_hang":
        frame = world.pose("stand") @ specs["insert"].outcome  # type: ignore[operator]
        world.set_pose("frame", frame)
        world.set_pose("tool", frame @ specs["hang"].outcome)  # type: ignore[operator]
        # hang the ring on the arm: its top touching the arm's top (the tool's x points down)
        hooks = _hooks("tool_hang")
        hung = specs["hang"].outcome
        assert hung is not None
        resting = hooks.ARM_START[0] + hooks.FRAME_THICKNESS / 2 - hooks.RING_INNER + 0.0005
        world.set_pose("tool", world.pose("tool") @ Pose((hung.xyz[0] - resting, 0.0, 0.0)))
    elif name in ("coffee", "coffee_preparation"):
        world.set_pose("pod", world.pose("machine") @ specs["insert"].outcome)  # type: ignore[operator]
        world.set_joint("machine", "lid_joint", 0.0)
        if name == "coffee_preparation":
            world.set_pose("mug", world.pose("machine") @ specs["place-on"].outcome)  # type: ignore[operator]
            world.set_joint("cabinet", "drawer_joint", 0.16)


@pytest.mark.parametrize("name", builtin_tasks())
def test_success_is_false_at_the_start_and_true_at_the_goal(name: str) -> None:
    instance = sample_task(load_task(name), 0)
    with PyBulletWorld(instance.spec) as world:
        for body, pose in instance.poses.items():
            world.set_pose(body, pose)
        assert not load_task(name).success(world)
        _goal_state(name, world)
        world.set_arm((0.0, -1.2, 0.0, -2.8, 0.0, 1.6, 0.785))  # out of the way
        assert load_task(name).success(world)
        if name in ("coffee", "coffee_preparation"):
            world.set_joint("machine", "lid_joint", math.radians(40))
            assert not load_task(name).success(world)


@pytest.mark.parametrize("name", builtin_tasks())
def test_the_symbolic_state_is_read_back_from_physics(name: str) -> None:
    instance = sample_task(load_task(name), 0)
    with PyBulletWorld(instance.spec) as world:
        for body, pose in instance.poses.items():
            world.set_pose(body, pose)
        start = instance.observe(world)
        assert start.held is None and start.achieved == ()
        assert start.conf == pytest.approx(instance.spec.robot.home, abs=1e-6)
        for body, pose in instance.poses.items():
            assert start.poses[body].distance_to(pose) < 1e-5
        _goal_state(name, world)
        world.set_arm((0.0, -1.2, 0.0, -2.8, 0.0, 1.6, 0.785))
        done = instance.observe(world)
        assert set(done.achieved) >= {
            f for f in load_task(name).achievements if f in load_task(name).goal
        }
    # From the goal state the plan is empty: the goal already holds.
    result = solve(instance.stream_problem(instance.scene(), done), SolveConfig(timeout=10))
    assert result.solved and result.plan == ()


def test_a_held_object_is_read_as_a_grasp() -> None:
    instance = sample_task(load_task("square"), 0)
    scene = instance.scene()
    plan = solve(instance.stream_problem(scene), SolveConfig(timeout=30)).plan
    pick = next(a for a in plan if a.name == "pick")
    _, _, grasp, q, _ = pick.values
    # As a pick leaves it: lifted back to the approach configuration, the nut in hand.
    with PyBulletWorld(instance.spec) as world:
        world.set_arm(q)
        world.set_gripper(grasp.width)
        world.set_pose("nut", scene.kinematics.forward(q) @ grasp.X_GO)
        state = instance.observe(world)
    assert state.held is not None and state.held[0] == "nut"
    assert state.held[1].X_GO.distance_to(grasp.X_GO) < 2e-3
    replanned = solve(instance.stream_problem(instance.scene(), state), SolveConfig(timeout=30))
    assert replanned.solved and replanned.plan[0].name == "move_holding"


def test_a_copied_task_reads_its_edited_files(tmp_path: Path) -> None:
    square = load_task("square")
    folder = copy_task("square", tmp_path / "moved")
    task_file = folder / "task.yaml"
    task_file.write_text(task_file.read_text().replace("name: square", "name: moved"))
    world = folder / "world.yaml"
    world.write_text(world.read_text().replace("xyz: [0.23, 0.1, 0.1]", "xyz: [0.2, -0.1, 0.1]"))
    copy = load_task(folder)
    assert copy.folder == folder.resolve() and copy.name == "moved"
    assert copy.learned == square.learned
    assert copy.world.body("peg").pose.xyz == (0.2, -0.1, 0.1)
    assert square.world.body("peg").pose.xyz == (0.23, 0.1, 0.1)
    with pytest.raises(SpecError, match="exists already"):
        copy_task("square", folder)


def test_observe_keeps_the_arm_within_its_limits() -> None:
    """Bullet lets a joint pushed against its stop pass it by a hair; the planner must still
    start from a configuration it accepts."""
    instance = sample_task(load_task("square"), 0)
    with PyBulletWorld(instance.spec) as world:
        lower, upper = world.arm_limits()
        q = list(instance.spec.robot.home)
        q[6] = float(upper[6]) + 1.5e-5
        world.set_arm(q)
        state = instance.observe(world)
    assert state.conf[6] == float(upper[6])
    assert all(lo <= v <= hi for lo, v, hi in zip(lower, state.conf, upper, strict=True))


def test_observe_keeps_fixture_joints_within_their_limits() -> None:
    """A drawer pulled to its end was seen at 0.16011 m against a limit of 0.16; with the
    joint out of its bounds every IK problem of the replan was infeasible."""
    instance = sample_task(load_task("coffee_preparation"), 0)
    with PyBulletWorld(instance.spec) as world:
        world.set_joint("cabinet", "drawer_joint", 0.16011)
        world.set_joint("machine", "lid_joint", -0.001)
        state = instance.observe(world)
    assert state.joints[("cabinet", "drawer_joint")] == 0.16
    assert state.joints[("machine", "lid_joint")] == 0.0


def test_a_joint_fact_observed_keeps_the_joint_where_it_was_seen() -> None:
    """A lid a skill left open at 67 degrees is modelled there, not at the nominal 97 (which
    swung it into the hand); a lid the plan opens is modelled at the nominal value."""
    from tamp.streams import from_fn
    from tamp.tasks._instance import _with_fluents

    definition = load_task("coffee_preparation")
    instance = sample_task(definition, 0)
    scene = instance.scene()
    scene.world.set_joint("machine", "lid_joint", 1.17)
    lid = scene.world.plant.GetJointByName("lid_joint", scene.world.instances["machine"])
    seen: list[float] = []

    def record() -> tuple[float]:
        seen.append(lid.get_angle(scene.world.plant_context))
        return (0.0,)

    fact = ("lidopen", "machine", "open-policy")
    for observed in (("(LidOpen machine open-policy)",), ()):
        joints = definition.fluent_joints
        binding = _with_fluents(from_fn(record), scene, joints, observed, "atpose")
        binding.function(fluents=[fact], rng=np.random.default_rng(0))
    assert lid.get_angle(scene.world.plant_context) == 1.17  # restored afterwards
    assert seen == [1.17, 1.7]


def test_a_held_object_can_go_back_where_the_episode_started_it() -> None:
    """After a grasp went wrong (a frame turned in the hand), the plan may put the object down
    and pick it again: its start pose is a placement, and p0 means that pose."""
    from tamp.execution import SymbolicState

    instance = sample_task(load_task("tool_hang"), 0)
    grasp = Grasp(Pose((0.0, 0.0, 0.05)), 0.0075, "observed")
    poses = {name: pose for name, pose in instance.poses.items() if name != "frame"}
    state = SymbolicState(tuple(instance.spec.robot.home), poses, ("frame", grasp))
    text = instance.problem_text(state)
    assert "(Placement frame p0-frame)" in text and "(AtPose frame p0-frame)" not in text
    assert "(Placement tool p0-tool)" in text
    problem = instance.stream_problem(instance.scene(), state)
    assert problem.values["p0-frame"] == instance.poses["frame"]


def test_tool_hang_grasps_its_frame_and_tool_near_their_centres_of_mass() -> None:
    """Held near the bar's end, the frame pivoted between the fingers and fell upside down."""
    from tamp.kinematics import RobotStreams
    from worlds.mass import mass_properties

    definition = load_task("tool_hang")
    instance = sample_task(definition, 0)
    streams = RobotStreams(instance.scene())
    for name, lever in definition.grasp_levers.items():
        centre = mass_properties(instance.spec.body(name).base).center[0]
        grasps = streams.sample_grasp(name, np.random.default_rng(0))
        window = streams.scene.lever_patience  # then the whole part (the next test)
        along = [g.X_GO.inverse().xyz[0] for (g,), _ in zip(grasps, range(window), strict=False)]
        assert all(abs(x - centre) <= lever + 1e-9 for x in along), name
        assert max(along) - min(along) > lever / 2, name  # spread over the window


def test_a_grasp_window_that_yields_no_plan_gives_way_to_the_whole_part() -> None:
    """On Tool Hang broad the window of the frame's bar can lie where no pick reaches: after
    `lever_patience` grasps within it, the rest of the bar is drawn too."""
    from tamp.kinematics import RobotStreams
    from worlds.mass import mass_properties

    FRAME_LEVER = load_task("tool_hang").grasp_levers["frame"]
    instance = sample_task(load_task("tool_hang"), 0)
    scene = instance.scene()
    centre = mass_properties(instance.spec.body("frame").base).center[0]
    grasps = RobotStreams(scene).sample_grasp("frame", np.random.default_rng(0))
    along = [g.X_GO.inverse().xyz[0] for (g,), _ in zip(grasps, range(60), strict=False)]
    patience = scene.lever_patience
    assert all(abs(x - centre) <= FRAME_LEVER + 1e-9 for x in along[:patience])
    assert any(abs(x - centre) > FRAME_LEVER for x in along[patience:])


def test_a_tool_hang_frame_resting_on_the_socket_rim_is_not_inserted() -> None:
    definition = load_task("tool_hang")
    SOCKET, frame_inserted = _socket(definition), definition.achievements[INSERTED]
    instance = sample_task(definition, 0)
    with PyBulletWorld(instance.spec) as world:
        for body, pose in instance.poses.items():
            world.set_pose(body, pose)
        X_WS = world.pose("stand")
        world.set_pose("frame", X_WS @ SOCKET)
        assert frame_inserted(world)
        world.set_pose("frame", Pose((0.0, 0.0, 0.038)) @ X_WS @ SOCKET)  # on the rim (seed 12)
        assert not frame_inserted(world)  # within docs/tasks.md's 5 cm, yet not in the socket


def test_a_tool_hang_frame_leaning_on_its_socket_wall_is_between_the_walls() -> None:
    """robosuite's test: the bar's line between opposite walls. Let go, an inserted bar
    leans about 9 degrees onto a wall, which puts the bar's face 6.1 mm off the socket's axis;
    the test of that face point to 6 mm failed 5 of BC's 8 failed hangs on tools hanging
    still. Shifted 1.5 cm, the bar is outside the socket."""
    from tamp.tasks.hooks import State

    definition = load_task("tool_hang")
    SOCKET, success = _socket(definition), definition.success
    bar_between_walls = _hooks("tool_hang").bar_between_walls
    instance = sample_task(definition, 0)
    with PyBulletWorld(instance.spec) as world:
        for body, pose in instance.poses.items():
            world.set_pose(body, pose)
        _goal_state("tool_hang", world)
        world.set_arm((0.0, -1.2, 0.0, -2.8, 0.0, 1.6, 0.785))
        X_WS, X_WT = world.pose("stand"), world.pose("tool")
        X_FT = world.pose("frame").inverse() @ X_WT
        # as seed 1065 left it: the bar's face 6.1 mm off the socket's axis, its top leaning
        # 9 degrees to the stand's -x
        turn = Pose.from_rpy(rpy=(0.0, math.radians(-9), 0.0)) @ Pose((0.0, 0.0, 0.0), SOCKET.wxyz)
        leaning = Pose((0.0061, -0.0023, 0.1613)) @ turn
        for shift, between in ((0.0, True), (0.015, False)):
            world.set_pose("frame", X_WS @ Pose((shift, 0.0, 0.0)) @ leaning)
            world.set_pose("tool", world.pose("frame") @ X_FT)
            assert bar_between_walls(State(world)) is between
            assert success(world) is between


def test_a_tool_hang_frame_pulled_up_in_its_socket_stays_inserted_for_the_replan() -> None:
    """The insert section must seat the frame; a replan after a failed hang, which lifted it
    1.5 cm, must not take it out again (with the tool hanging on it)."""
    definition = load_task("tool_hang")
    SOCKET, frame_inserted = _socket(definition), definition.achievements[INSERTED]
    fact = INSERTED
    instance = sample_task(definition, 0)
    with PyBulletWorld(instance.spec) as world:
        for body, pose in instance.poses.items():
            world.set_pose(body, pose)
        X_WS = world.pose("stand")
        for lift, seated, observed in (
            (0.0, True, True),
            (0.015, False, True),
            (0.038, False, False),
        ):
            world.set_pose("frame", Pose((0.0, 0.0, lift)) @ X_WS @ SOCKET)
            assert frame_inserted(world) is seated, lift
            assert (fact in instance.observe(world).achieved) is observed, lift


def test_the_drawer_is_taken_from_a_start_that_keeps_the_fingertips_off_its_face() -> None:
    from tamp.kinematics import RobotStreams
    from worlds.robot import MAX_FINGER_WIDTH

    KNOB = load_task("coffee_preparation").pre_actions["open-drawer"].X_HT

    instance = sample_task(load_task("coffee_preparation"), 8)
    scene = instance.scene()
    standoff = load_task("coffee_preparation").pre_actions["open-drawer"].standoff
    sample = RobotStreams(scene).pre_action("open-drawer")
    X_WK = scene.world.link_pose("drawer", "cabinet") @ KNOB
    samples = sample("cabinet", scene.world.pose("cabinet"), np.random.default_rng(0))
    starts = [s for s in itertools.islice(samples, 8) if s]
    assert len(starts) >= 4
    for (q,) in starts:
        X_KG = X_WK.inverse() @ scene.checker.grasp_pose(q)
        assert X_KG.xyz[2] < -standoff / 2  # backed off along G's z (sampled 2 mm about it)
        scene.world.set_gripper(MAX_FINGER_WIDTH)  # open, as the move there has them
        assert scene.world.robot_distances(0.02).get("cabinet", 0.02) > 0.008
