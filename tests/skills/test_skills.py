"""Skills: the 20 Hz control, observations, sections and their success, the registry, and the
Algorithm-1 loop around them (a failed section leads to a replan from what really happened)."""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np
import pytest

from skills import ControlConfig, ObservationSpec, Section, SectionStatus, SkillRegistry
from skills.control import apply_action, rotation_vector
from skills.experts import ExpertConfig, ServoExpert
from skills.experts.scripted import scripted_skills
from skills.observation import observe, rotation_6d
from skills.skill import SectionResult
from tamp.errors import SkillError
from tamp.execution import Outcome, RunConfig, nominal_outcomes, run_episode
from tamp.kinematics._streams import STREAM_MOTION
from tamp.streams import PlanAction
from tamp.tasks import TaskInstance, load_task
from worlds.pose import Pose
from worlds.pybullet_world import PyBulletWorld


def test_an_action_moves_the_grasp_frame_by_its_scaled_delta(world: PyBulletWorld) -> None:
    config = ControlConfig()
    start = np.array(world.grasp_pose().xyz)
    for _ in range(5):
        apply_action(world, np.array([0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0]), config)
    moved = np.array(world.grasp_pose().xyz) - start
    assert moved[2] == pytest.approx(-5 * config.max_translation, abs=0.01)
    assert np.linalg.norm(moved[:2]) < 0.01
    assert world.gripper_width() < 0.005  # grip > 0 closes


def test_letting_go_opens_the_fingers_and_backs_off_along_the_approach(
    world: PyBulletWorld,
) -> None:
    from skills.control import let_go

    config = ControlConfig()
    for _ in range(3):
        apply_action(world, np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), config)
    X_WG = world.grasp_pose()
    let_go(world, 0.05, config)
    moved = np.array(world.grasp_pose().xyz) - np.array(X_WG.xyz)
    assert moved @ X_WG.rotation()[:, 2] == pytest.approx(-0.05, abs=0.006)
    assert world.gripper_width() > 0.07


def test_rotation_vectors_round_trip() -> None:
    for rpy in [(0.3, -0.2, 0.5), (0.0, 0.0, 3.1), (3.0, 0.1, 0.0), (0.0, 0.0, 0.0)]:
        R = Pose.from_rpy(rpy=rpy).rotation()
        vector = rotation_vector(R)
        angle = np.linalg.norm(vector)
        axis = vector / angle if angle > 0 else np.zeros(3)
        K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        again = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
        assert np.allclose(again, R, atol=1e-6)


def test_observations_are_object_centric(world: PyBulletWorld) -> None:
    spec = ObservationSpec(("o", "h"))
    observation = observe(world, spec, {"o": "nut", "h": "peg"})
    X_GO = world.grasp_pose().inverse() @ world.pose("nut")
    assert np.allclose(observation["o_pos"], X_GO.xyz, atol=1e-5)
    assert observation["o_quat"][0] >= 0 and observation["eef_quat"][0] >= 0
    assert spec.flatten(observation).shape == (3 + 6 + 1 + 2 * 9,)
    with pytest.raises(ValueError, match="camera"):
        ObservationSpec(("o",), camera="ceiling")
    images = observe(world, ObservationSpec(("o",), camera="wrist"), {"o": "nut"})
    assert images["wrist_image"].shape == (84, 84, 3) and images["wrist_image"].dtype == np.uint8


def test_a_relative_spec_adds_the_held_object_in_the_holders_frame(world: PyBulletWorld) -> None:
    spec = ObservationSpec(("o", "h"), relative=True)
    observation = observe(world, spec, {"o": "nut", "h": "peg"})
    flat = spec.flatten(observation)
    X_HO = world.pose("peg").inverse() @ world.pose("nut")
    assert flat.shape == (3 + 6 + 1 + 3 * 9,) == (sum(n for _, n in spec.low_dim_keys({})),)
    assert np.allclose(flat[-9:-6], X_HO.xyz, atol=1e-5)
    assert np.allclose(flat[-6:], rotation_6d(np.array(X_HO.wxyz)), atol=1e-5)
    assert np.array_equal(flat[:-9], ObservationSpec(("o", "h")).flatten(observation))


def test_flattened_orientations_are_continuous_where_the_quaternion_flips() -> None:
    # A top-down gripper: w is near 0, so w >= 0 picks q or -q by the sign of a tiny number.
    q = np.array([0.002, 0.0, 1.0, 0.007])
    flipped = -np.array([-0.002, 0.0, 1.0, 0.007])
    assert np.allclose(rotation_6d(q / np.linalg.norm(q)), rotation_6d(-q), atol=1e-6)
    assert np.allclose(rotation_6d(q), rotation_6d(flipped), atol=0.02)
    R = Pose((0, 0, 0), tuple(q / np.linalg.norm(q))).rotation()
    assert np.allclose(rotation_6d(q), R[:, :2].T.ravel(), atol=1e-6)


def test_a_section_succeeds_when_the_effects_hold(
    world: PyBulletWorld, square: TaskInstance, insert: PlanAction
) -> None:
    section = Section.of(square, insert, square.section_steps)
    assert section.facts == ("(Inserted nut peg insert-policy)",)
    assert section.releases and section.step_limit == 100
    assert section.bound == {"o": "nut", "h": "peg"}
    assert not section.succeeded(world)
    nominal_outcomes(square)(world, insert)
    assert section.succeeded(world)


def test_the_step_limit_is_honoured(
    world: PyBulletWorld, square: TaskInstance, insert: PlanAction
) -> None:
    class Idle:
        def reset(self, section: Section, rng: np.random.Generator) -> None:
            pass

        def act(self, observation: object, world: PyBulletWorld) -> np.ndarray:
            return np.zeros(7)

    registry = SkillRegistry()
    skill = registry.register("insert", lambda section: Idle())
    section = Section.of(square, insert, 7)
    result = skill.run(world, section, np.random.default_rng(0))
    assert result.status is SectionStatus.STEP_LIMIT and result.steps == 7
    assert "step limit of 7" in result.reason


def test_the_servo_expert_turns_no_faster_than_its_cap(
    world: PyBulletWorld, square: TaskInstance, insert: PlanAction
) -> None:
    section = Section.of(square, insert, square.section_steps)
    spec = square.definition.pre_actions["insert"]
    observation = observe(world, ObservationSpec(("o", "h")), section.bound)
    turns = []
    for turn_speed in (1.0, 0.2):
        expert = ServoExpert(spec, ExpertConfig(noise=0.0, turn_speed=turn_speed))
        expert.reset(section, np.random.default_rng(0))
        # The nut lies on the table, far from lined up over the peg: a large turn is due.
        turns.append(float(np.linalg.norm(expert.act(observation, world)[3:6])))
    assert turns[0] > 0.2 and turns[1] == pytest.approx(0.2)


@pytest.mark.parametrize("options", [{"gain": 0.0}, {"turn_speed": 1.5}, {"speed": -0.1}])
def test_bad_expert_options_are_refused(options: dict[str, float]) -> None:
    with pytest.raises(ValueError, match=next(iter(options))):
        ExpertConfig(**options)  # type: ignore[arg-type]


def test_the_registry_says_what_is_missing(square: TaskInstance) -> None:
    registry = SkillRegistry()
    with pytest.raises(SkillError, match="no skill is registered for learned action 'insert'"):
        registry.handler(square, np.random.default_rng(0))
    registry.register("insert", lambda section: None)  # type: ignore[arg-type, return-value]
    registry.register("pick", lambda section: None)  # type: ignore[arg-type, return-value]
    with pytest.raises(SkillError, match="'pick' is a classical action"):
        registry.handler(square, np.random.default_rng(0))  # which the task says, not the name


@pytest.mark.integration
def test_a_failed_section_is_replanned_from_what_really_happened(
    world: PyBulletWorld, square: TaskInstance
) -> None:
    """The first insert lets go of the nut above the table (it falls); the replan picks it up
    again and the second insert, the expert's, succeeds."""
    expert = scripted_skills(load_task("square"))
    calls: list[int] = []

    class DropThenExpert:
        def __init__(self, section: Section) -> None:
            self.expert = expert.learned("insert").policy(section)
            self.dropping = not calls
            self.steps = 0
            calls.append(1)

        def reset(self, section: Section, rng: np.random.Generator) -> None:
            self.expert.reset(section, rng)

        def act(self, observation: object, world: PyBulletWorld) -> np.ndarray:
            if self.dropping:  # off to the side of the peg, then let go
                self.steps += 1
                grip = 1.0 if self.steps < 12 else -1.0
                return np.array([-0.7, -0.7, 0.0, 0.0, 0.0, 0.0, grip])
            return self.expert.act(observation, world)  # type: ignore[arg-type]

    registry = SkillRegistry()
    registry.register("insert", DropThenExpert)
    config = RunConfig(max_plans=4)
    report = run_episode(world, square, registry.handler(square, np.random.default_rng(0)), config)
    assert report.outcome is Outcome.SUCCESS, report.reason
    assert [h.success for h in report.handoffs] == [False, True]
    assert report.failures[0].action == "insert" and not report.failures[0].classical
    assert report.plans[1][:2] == ("move", "pick")  # picked up again from where it fell
    assert not world.pinched("nut")


@pytest.mark.integration
def test_a_policy_that_raises_fails_its_section_only(
    world: PyBulletWorld, square: TaskInstance
) -> None:
    class Broken:
        def reset(self, section: Section, rng: np.random.Generator) -> None:
            pass

        def act(self, observation: object, world: PyBulletWorld) -> np.ndarray:
            raise RuntimeError("the network is on fire")

    registry = SkillRegistry()
    registry.register("insert", lambda section: Broken())
    report = run_episode(
        world, square, registry.handler(square, np.random.default_rng(0)), RunConfig(max_plans=2)
    )
    assert report.outcome is Outcome.REPLAN_LIMIT
    assert "RuntimeError: the network is on fire" in report.reason
    assert [h.steps for h in report.handoffs] == [0, 0]
    # Scoring one attempt per section (an evaluation), the failure ends the episode.
    world.set_arm(square.spec.robot.home)
    for name, pose in square.poses.items():
        world.set_pose(name, pose)
    once = RunConfig(max_plans=2, retry_learned=False)
    report = run_episode(world, square, registry.handler(square, np.random.default_rng(0)), once)
    assert report.outcome is Outcome.ACTION_FAILED and len(report.plans) == 1
    assert "the network is on fire" in report.reason


def test_the_hand_backs_away_from_what_it_let_go_of_unless_a_learned_action_follows(
    world: PyBulletWorld, square: TaskInstance, insert: PlanAction
) -> None:
    """An insert that let go with the fingers still round the nut's handle: the next motion
    starts from there, so the hand backs off along its approach axis first; when another
    learned action follows in the section, or the task is done, it stays."""

    registry = SkillRegistry()
    section = Section.of(square, insert, 100)
    done = SectionResult(SectionStatus.SUCCESS, 10)
    _, grasp, q1, *_ = insert.values
    world.set_arm(q1)
    world.set_gripper(0.08)
    world.set_pose("nut", world.grasp_pose() @ grasp.X_GO)
    X_WG = world.grasp_pose()
    control = ControlConfig()
    registry.leave(world, section, done, control, last=False)
    assert world.grasp_pose().distance_to(X_WG) < 0.002
    assert world.touching("robot", "nut", registry.clearance)
    registry.leave(world, section, done, control, last=True)
    backed = np.array(world.grasp_pose().xyz) - np.array(X_WG.xyz)
    assert backed @ X_WG.rotation()[:, 2] == pytest.approx(-registry.retreat, abs=0.006)
    # The same state but the task already done (the nut set on its peg): nothing moves.
    world.set_arm(q1)
    world.set_pose("nut", insert.values[5])
    assert square.definition.success(world)
    X_WG = world.grasp_pose()
    registry.leave(world, section, done, control, last=True)
    assert world.grasp_pose().distance_to(X_WG) < 0.002


@pytest.mark.integration
def test_the_scripted_experts_run_a_task_end_to_end() -> None:
    from learning.episode import EpisodeConfig, run_task

    instance, report = run_task(EpisodeConfig(task="square", seed=1))
    assert report.outcome is Outcome.SUCCESS, report.reason
    assert [h.action for h in report.handoffs] == ["insert"]
    assert all(h.success and 0 < h.steps <= instance.section_steps for h in report.handoffs)


@pytest.mark.integration
def test_a_counted_episode_plays_the_same_on_a_slow_machine(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from learning.episode import EpisodeConfig, report_json, run_task

    config = EpisodeConfig(task="tool_hang", seed=0, run=RunConfig().counted())

    def played() -> dict[str, object]:
        instance, report = run_task(config)
        row = report_json(instance, report)
        return {k: row[k] for k in ("outcome", "plans", "handoffs", "failures")}

    quiet = played()
    # Three times slower, as every timed budget sees it.
    start, clock = time.perf_counter(), time.perf_counter
    monkeypatch.setattr(time, "perf_counter", lambda: start + 3 * (clock() - start))
    assert played() == quiet
    counted = RunConfig().counted()
    assert counted.motion == replace(STREAM_MOTION, max_checks=20_000)
    assert (counted.solve.round_attempts, counted.solve.max_searches) == (4, 40)
    # The clock's limits stay only as safety stops, beyond where a loaded machine gets.
    assert counted.solve.timeout == 10 * RunConfig().solve.timeout
    assert counted.max_seconds == 10 * RunConfig().max_seconds
    assert counted.counted() == counted


def test_a_symmetric_piece_is_lined_up_with_its_nearest_symmetry() -> None:
    expert = ServoExpert(load_task("three_piece").pre_actions["place-on"])
    # Held a little past a half turn from the nominal outcome: turn a little, not back 190°.
    X_WO = Pose.from_rpy(rpy=(0.0, 0.0, np.pi + 0.2))
    turn = expert._nearest_symmetry(X_WO, Pose())
    assert np.allclose(turn.rotation(), Pose.from_rpy(rpy=(0.0, 0.0, np.pi)).rotation())


@pytest.mark.integration
def test_the_three_piece_experts_line_a_piece_up_with_its_nearest_symmetry() -> None:
    from learning.episode import EpisodeConfig, run_task

    # Seed 10's second plan lines piece 2 up 178 degrees from the nominal outcome (the wrist
    # stalled at its limit, turning it back, before the expert took the nearest symmetry).
    _, report = run_task(
        EpisodeConfig(task="three_piece", seed=10, run=RunConfig(retry_learned=False))
    )
    assert report.outcome is Outcome.SUCCESS, report.reason
    assert [(h.action, h.success) for h in report.handoffs] == [
        ("insert", True),
        ("place-on", True),
    ]
    assert all(h.steps < 50 for h in report.handoffs)


@pytest.mark.integration
def test_the_coffee_experts_insert_the_pod_and_close_the_lid_in_one_section() -> None:
    from learning.episode import EpisodeConfig, run_task

    _, report = run_task(EpisodeConfig(task="coffee", seed=1))
    assert report.outcome is Outcome.SUCCESS, report.reason
    assert [(h.action, h.success) for h in report.handoffs] == [("insert", True), ("close", True)]
    assert report.replans == 0


def test_a_lid_stays_where_it_was_left() -> None:
    # (that it yields to a push is the coffee episode above: the close expert shuts it)
    from tamp.tasks import load_task, sample_task

    instance = sample_task(load_task("coffee"), 0)
    with PyBulletWorld(instance.spec) as world:
        for angle in (2.0, 1.0):
            world.set_joint("machine", "lid_joint", angle)
            world.step(240)  # a second
            assert abs(world.joint("machine", "lid_joint") - angle) < 0.05


def test_joint_motions_follow_the_urdf_convention() -> None:
    from skills.experts.articulate import joint_motion
    from worlds.spec import Joint

    hinge = Joint("revolute", (0.0, -1.0, 0.0), Pose(), 0.0, 2.0)
    turned = joint_motion(hinge, np.pi / 2)
    assert np.allclose(turned.rotation() @ [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], atol=1e-9)
    slide = Joint("prismatic", (-1.0, 0.0, 0.0), Pose(), 0.0, 0.16)
    assert np.allclose(joint_motion(slide, 0.1).xyz, (-0.1, 0.0, 0.0))


def test_a_push_is_taken_the_way_round_nearer_the_hand() -> None:
    from skills.experts.articulate import ArticulateExpert
    from tamp.tasks import load_task, sample_task

    definition = load_task("coffee")
    instance = sample_task(definition, 0)
    expert = ArticulateExpert(definition.pre_actions["close"], definition.fluent_joints)
    expert.fixture, expert.link = "machine", "lid"
    half_turn = Pose.from_rpy(rpy=(0.0, 0.0, np.pi))
    with PyBulletWorld(instance.spec) as world:
        world.set_joint("machine", "lid_joint", 1.5)
        start = expert._start(world)
        for hand, flipped in ((start, False), (start @ half_turn, True)):
            expert._choose_flip(world, hand)
            assert (expert.flip.angle_to(half_turn) < 1e-9) is flipped
            # Either way the contact is the same point, with the fingers' axis the same.
            contact = expert._start(world)
            assert contact.distance_to(start) < 1e-9
            assert np.allclose(contact.rotation()[:, 2], start.rotation()[:, 2])
            assert contact.angle_to(hand) < 1e-6


def test_a_sideways_push_comes_in_the_way_the_contact_will_move() -> None:
    from skills.experts.articulate import ArticulateExpert
    from tamp.tasks import load_task, sample_task

    definition = load_task("coffee")
    instance = sample_task(definition, 0)
    expert = ArticulateExpert(definition.pre_actions["close"], definition.fluent_joints)
    lid = next(link for link in instance.spec.body("machine").links if link.name == "lid")
    assert lid.joint is not None
    expert.fixture, expert.link, expert.joint = "machine", "lid", lid.joint
    expert.joint_name, expert.goal = "lid_joint", 0.0
    with PyBulletWorld(instance.spec) as world:
        world.set_joint("machine", "lid_joint", 2.2)  # open to its stop
        start = expert._start(world)
        approach = expert._approach(world, start)
        # The contact's first step as the lid closes, against the hinge's axis.
        X_WL = world.link_pose("lid", "machine")
        world.set_joint("machine", "lid_joint", 2.19)
        moved = world.link_pose("lid", "machine") @ X_WL.inverse() @ start
        step = np.subtract(moved.xyz, start.xyz)
        assert np.arccos(approach @ step / np.linalg.norm(step)) < 0.03  # a chord of 0.05 rad
        # Coming in along it, the hand waits well behind the lid's top edge; coming down its
        # own axis it passed 1.5 cm from it.
        world.set_joint("machine", "lid_joint", 2.2)
        X_MW = world.pose("machine").inverse()
        edge = (X_MW @ world.link_pose("lid", "machine") @ Pose((0.1, 0.0, 0.01))).xyz
        backed = (X_MW @ Pose(tuple(np.array(start.xyz) - 0.05 * approach))).xyz
        down = (X_MW @ Pose(tuple(np.array(start.xyz) - 0.05 * start.rotation()[:, 2]))).xyz
        assert edge[0] - backed[0] > 0.035
        assert edge[0] - down[0] < 0.02
