from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from tamp.kinematics import (
    Attachment,
    CollisionChecker,
    IkConfig,
    IkResult,
    IkStatus,
    Kinematics,
)
from tamp.kinematics._grasps import sample_grasps
from tamp.kinematics._placements import resting_pose, sample_placements
from worlds.drake_world import DrakeWorld
from worlds.pose import Pose
from worlds.robot import FINGERTIP_REACH, MAX_FINGER_WIDTH
from worlds.spec import parse_world

SPEC = parse_world("""
name: kinematics
robot: {base: {xyz: [-0.5, 0, 0]}}
fixtures:
  wall:
    pose: {xyz: [0.1, 0.25, 0.15]}
    parts: [{box: [0.2, 0.01, 0.15]}]
objects:
  block:
    mass: 0.1
    region: {x: [-0.1, 0.1], y: [-0.2, -0.1], yaw: [-3.14, 3.14]}
    parts: [{box: [0.02, 0.03, 0.025], at: {xyz: [0, 0, 0.025]}}]
  can:
    mass: 0.1
    region: {x: [0.0, 0.1], y: [0.0, 0.1]}
    parts: [{cylinder: [0.03, 0.05], at: {xyz: [0, 0, 0.05]}}]
""")


@pytest.fixture(scope="module")
def kinematics() -> Kinematics:
    world = DrakeWorld(SPEC)
    world.set_pose("block", resting_pose(SPEC.body("block"), 0.0, -0.15, 0.3))
    world.set_pose("can", resting_pose(SPEC.body("can"), 0.05, 0.05, 0.0))
    return Kinematics(CollisionChecker(world))


DOWN = (math.pi, 0.0, 0.0)


def test_ik_reaches_targets_and_fk_agrees(kinematics: Kinematics) -> None:
    rng = np.random.default_rng(0)
    for xyz in [(0.0, -0.15, 0.2), (0.15, 0.0, 0.3), (-0.1, 0.1, 0.15)]:
        target = Pose.from_rpy(xyz, DOWN)
        result = kinematics.solve(target, rng)
        assert result.solved, xyz
        reached = kinematics.forward(result.q)
        assert reached.distance_to(target) < 2e-3 and reached.angle_to(target) < 0.02
        assert all(
            lo - 1e-6 <= v <= hi + 1e-6
            for v, lo, hi in zip(result.q, kinematics.lower, kinematics.upper, strict=True)
        )


def test_a_plain_solution_already_clear_skips_the_constrained_solve(
    kinematics: Kinematics, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Out in the open the plain solve's answer keeps `min_distance` anyway: the constrained
    solve, 15 times dearer, is not run. Beside the wall it is, when the plain one is too near."""
    constrained: list[float | None] = []
    attempt = Kinematics._attempt

    def counted(self: Kinematics, *args: object) -> object:
        constrained.append(args[-1])  # type: ignore[arg-type]
        return attempt(self, *args)  # type: ignore[arg-type]

    monkeypatch.setattr(Kinematics, "_attempt", counted)
    config = IkConfig()
    assert config.min_distance is not None
    result = kinematics.solve(Pose.from_rpy((0.15, 0.0, 0.3), DOWN), np.random.default_rng(0))
    assert result.solved and constrained == [None]
    with kinematics.world.preserved():  # the next solve starts where the arm is
        assert not kinematics.checker.colliding(result.q, padding=config.min_distance)
    # A finger beside the wall, under 2 mm from it: the plain answer is too near.
    constrained.clear()
    beside = kinematics.solve(Pose.from_rpy((0.1, 0.23, 0.264), DOWN), np.random.default_rng(0))
    assert config.min_distance in constrained
    # Within the constrained solve's iteration limit.
    assert config.distance_iterations is not None and beside.solved


def test_a_limit_margin_keeps_every_joint_off_its_limits(kinematics: Kinematics) -> None:
    # Turned so that the first solution found has the last joint at its limit.
    target = Pose.from_rpy((0.15, 0.0, 0.3), (math.pi, 0.0, -2.5))

    def margin(q: tuple[float, ...]) -> float:
        return float(np.minimum(np.array(q) - kinematics.lower, kinematics.upper - q).min())

    plain = kinematics.solve(target, np.random.default_rng(0))
    assert plain.solved and margin(plain.q) < 0.01
    kept = kinematics.solve(target, np.random.default_rng(0), config=IkConfig(limit_margin=0.3))
    assert kept.solved and margin(kept.q) >= 0.3 - 1e-6
    assert kinematics.forward(kept.q).distance_to(target) < 2e-3


@pytest.mark.parametrize(
    "options", [{"restarts": -1}, {"distance_iterations": 0}, {"limit_margin": -0.1}]
)
def test_bad_ik_options_are_refused(options: dict[str, int]) -> None:
    with pytest.raises(ValueError, match=next(iter(options))):
        IkConfig(**options)  # type: ignore[arg-type]


def test_unreachable_targets_give_no_solution_after_the_restarts(kinematics: Kinematics) -> None:
    rng = np.random.default_rng(1)
    result = kinematics.solve(
        Pose.from_rpy((1.5, 0.0, 0.3), DOWN), rng, config=IkConfig(restarts=4)
    )
    assert not result.solved and result.q == () and result.attempts == 5


def test_a_target_whose_gripper_or_held_object_is_in_the_wall_is_blocked_at_once(
    kinematics: Kinematics,
) -> None:
    rng = np.random.default_rng(1)
    config = IkConfig(restarts=4)
    inside_wall = kinematics.solve(Pose.from_rpy((0.1, 0.25, 0.15), DOWN), rng, config=config)
    assert inside_wall.status is IkStatus.BLOCKED and inside_wall.attempts == 1
    # The hand above the wall is free; the block it holds 15 cm below the fingers is not.
    above_wall = Pose.from_rpy((0.1, 0.25, 0.42), DOWN)
    assert kinematics.solve(above_wall, rng, config=config).solved
    deep = Attachment("block", Pose((0.0, 0.0, 0.15)))
    held_in_wall = kinematics.solve(above_wall, rng, attachment=deep, config=config)
    assert held_in_wall.status is IkStatus.BLOCKED
    # A touch shallower than `blocked_depth` is left to the restarts and the checker.
    grazing = replace(config, blocked_depth=1.0)
    graze = kinematics.solve(above_wall, rng, attachment=deep, config=grazing)
    assert graze.status is IkStatus.NO_SOLUTION and graze.attempts == 5


def test_solving_leaves_the_world_as_it_was(kinematics: Kinematics) -> None:
    world = kinematics.world
    before = world.plant.GetPositions(world.plant_context).copy()
    kinematics.solve(
        Pose.from_rpy((0.0, -0.15, 0.2), DOWN),
        np.random.default_rng(2),
        attachment=Attachment("block", Pose((0, 0, 0.05))),
    )
    assert np.array_equal(before, world.plant.GetPositions(world.plant_context))


def test_collision_checks_with_and_without_a_held_object(kinematics: Kinematics) -> None:
    checker = kinematics.checker
    home = SPEC.robot.home
    with kinematics.world.preserved():
        assert not checker.colliding(home)
        into_table = kinematics.solve(
            Pose.from_rpy((0.2, -0.1, 0.08), DOWN), np.random.default_rng(3)
        )
        assert into_table.solved
        assert not checker.colliding(into_table.q)
        # Held 10 cm below the fingertips, the block goes through the table.
        held = Attachment("block", Pose((0.0, 0.0, 0.1)))
        with checker.holding(held):
            assert checker.colliding(into_table.q, held)
        with checker.holding(Attachment("block", Pose((0.0, 0.0, 0.01)))):
            assert not checker.colliding(into_table.q, Attachment("block", Pose((0.0, 0.0, 0.01))))
        assert checker.colliding(into_table.q, padding=0.1)  # the table is within 10 cm


def test_placing_the_arm_puts_the_held_object_in_the_hand(kinematics: Kinematics) -> None:
    checker, world = kinematics.checker, kinematics.world
    held = Attachment("block", Pose((0.01, -0.02, 0.05), Pose.from_rpy(rpy=(0.3, 0.0, 1.0)).wxyz))
    q = np.array(SPEC.robot.home) + 0.2
    with world.preserved():
        p_WO = checker.place(q, held)
        X_WO = checker.grasp_pose(q) @ held.X_GO
        assert p_WO is not None and np.allclose(p_WO, X_WO.xyz, atol=1e-9)
        assert world.pose("block").distance_to(X_WO) < 1e-9
        assert world.pose("block").angle_to(X_WO) < 1e-9
        assert checker.place(q) is None  # without a held object, the arm alone


def test_grasps_fit_the_gripper_and_point_into_the_object() -> None:
    rng = np.random.default_rng(4)
    for name in ("block", "can"):
        body = SPEC.body(name)
        for grasp, _ in zip(sample_grasps(body, rng, kind="any"), range(30), strict=False):
            assert 0 < grasp.width <= MAX_FINGER_WIDTH
            X_OG = grasp.X_GO.inverse()
            # The grasp frame sits inside the object's bounding box, approaching it along G's z.
            assert all(abs(v) < 0.06 for v in X_OG.xyz[:2]) and -0.01 < X_OG.xyz[2] < 0.1
    wide = parse_world(
        "name: w\nobjects:\n  slab:\n    mass: 1\n    region: {x: [0, 0], y: [0, 0]}\n    parts: [{box: [0.2, 0.2, 0.02]}]\n"
    )
    assert next(sample_grasps(wide.body("slab"), rng, kind="top"), None) is None


@pytest.mark.parametrize(
    "rpy", [(math.pi / 2, 0.0, 0.3), (0.0, -math.pi / 2, 0.0), (math.pi, 0.0, 0.0), (0.0, 0.0, 0.0)]
)
def test_top_grasps_come_from_above_whichever_face_is_up(rpy: tuple[float, float, float]) -> None:
    """Three Piece's bar fell on its side: the grasps from its own frame's top pointed along
    the table and none could be reached."""
    bar = parse_world(
        "name: w\nobjects:\n  bar:\n    mass: 0.05\n    region: {x: [0, 0], y: [0, 0]}\n"
        "    parts: [{box: [0.04, 0.02, 0.02], at: {xyz: [0, 0, 0.02]}}]\n"
    ).body("bar")
    X_WO = Pose((0.1, 0.0, 0.02), Pose.from_rpy(rpy=rpy).wxyz)
    centre = X_WO @ Pose((0.0, 0.0, 0.02))
    rng = np.random.default_rng(0)
    grasps = sample_grasps(bar, rng, kind="top", R_WO=X_WO.rotation())
    for grasp, _ in zip(grasps, range(20), strict=False):
        X_WG = X_WO @ grasp.X_GO.inverse()
        assert X_WG.rotation()[2, 2] == pytest.approx(-1.0)  # G's z straight down
        assert grasp.width == pytest.approx(0.04)  # across a 4 cm side, never the 8 cm one
        # G between the fingertips, just under the top face: within the bar
        assert np.linalg.norm(np.array(X_WG.xyz) - np.array(centre.xyz)) < 0.04
        assert X_WG.xyz[2] > centre.xyz[2]


@pytest.mark.parametrize(
    "rpy", [(math.pi / 2, 0.0, 0.4), (0.0, math.pi / 2, 0.0), (1.4, 0.0, -1.0)]
)
def test_a_cylinder_on_its_side_is_grasped_from_above_across_its_body(
    rpy: tuple[float, float, float], kinematics: Kinematics
) -> None:
    """Coffee Preparation's pod, dropped on its side: grasped from its end, the hand had to come
    in along the table, and every IK call failed."""
    can = SPEC.body("can")  # radius 3 cm, 10 cm long, its axis the object's z
    X_WO = Pose((0.1, 0.0, 0.03), Pose.from_rpy(rpy=rpy).wxyz)
    axis = X_WO.rotation()[:, 2]
    centre = np.array((X_WO @ Pose((0.0, 0.0, 0.05))).xyz)
    grasps = sample_grasps(can, np.random.default_rng(1), kind="top", R_WO=X_WO.rotation())
    along = []
    for grasp, _ in zip(grasps, range(30), strict=False):
        X_WG = X_WO @ grasp.X_GO.inverse()
        R = X_WG.rotation()
        assert R[2, 2] == pytest.approx(-1.0)  # straight down, however the body rolled
        assert abs(float(R[:, 1] @ axis)) < 1e-9  # the fingers close across the axis
        assert grasp.width == pytest.approx(0.06)
        offset = np.array(X_WG.xyz) - centre
        along.append(float(offset @ axis))
        assert abs(along[-1]) <= 0.04 + 1e-9 and X_WG.xyz[2] > centre[2]
    assert max(along) - min(along) > 0.03  # spread along the body, not at one spot
    world, rng = kinematics.world, np.random.default_rng(2)
    with world.preserved():
        world.set_pose("can", X_WO)
        grasps = sample_grasps(can, rng, kind="top", R_WO=X_WO.rotation())
        reached = [
            kinematics.solve(X_WO @ g.X_GO.inverse(), rng, ignore=("can",)).solved
            for g, _ in zip(grasps, range(5), strict=False)
        ]
    assert any(reached)  # and the arm can take them


def test_placements_rest_on_their_surface() -> None:
    body = SPEC.body("can")
    region = body.region
    assert region is not None
    for pose, _ in zip(
        sample_placements(body, region, np.random.default_rng(5)), range(20), strict=False
    ):
        assert (
            region.x[0] <= pose.xyz[0] <= region.x[1] and region.y[0] <= pose.xyz[1] <= region.y[1]
        )
        assert pose.xyz[2] == pytest.approx(1e-4)


def test_a_lever_keeps_grasps_near_the_centre_of_mass() -> None:
    """Tool Hang's frame, held by its bar near the end, pivoted between the fingers and fell."""
    ell = parse_world(
        "name: w\nobjects:\n  ell:\n    mass: 0.1\n    region: {x: [0, 0], y: [0, 0]}\n"
        "    parts:\n"
        "      - {name: bar, box: [0.09, 0.004, 0.004], at: {xyz: [0.09, 0, 0.004]}}\n"
        "      - {name: arm, box: [0.004, 0.05, 0.004], at: {xyz: [0.18, 0.05, 0.004]}}\n"
    ).body("ell")
    # x, by volume (one cross-section): the 18 cm bar centred at 9 cm, the 10 cm arm at 18
    centre = (0.18 * 0.09 + 0.10 * 0.18) / (0.18 + 0.10)

    def along(lever: float, seed: int = 0) -> list[float]:
        grasps = sample_grasps(
            ell, np.random.default_rng(seed), kind="top", part="bar", lever=lever
        )
        return [g.X_GO.inverse().xyz[0] for g, _ in zip(grasps, range(200), strict=False)]

    anywhere, near = along(math.inf), along(0.03)
    assert min(anywhere) < 0.03 and max(anywhere) > 0.15  # the whole bar but its last 1 cm
    assert all(abs(x - centre) <= 0.03 + 1e-9 for x in near)
    assert max(near) - min(near) > 0.05  # spread over the window, not at one spot
    # No lever is the whole part: a lever longer than the part draws the same grasps.
    assert along(math.inf, 3) == along(1e9, 3)
    # A window off the part ends at the part's nearest end to the centre of mass: a handle
    # sticking out of a heavy hub is held by its root.
    hub = parse_world(
        "name: w\nobjects:\n  hub:\n    mass: 0.1\n    region: {x: [0, 0], y: [0, 0]}\n"
        "    parts:\n"
        "      - {name: body, box: [0.03, 0.03, 0.01], at: {xyz: [0, 0, 0.01]}}\n"
        "      - {name: handle, box: [0.05, 0.01, 0.01], at: {xyz: [0.08, 0, 0.01]}}\n"
    ).body("hub")
    grasps = sample_grasps(hub, np.random.default_rng(1), kind="top", part="handle", lever=0.01)
    xs = {round(g.X_GO.inverse().xyz[0], 9) for g, _ in zip(grasps, range(20), strict=False)}
    assert xs == {0.04}  # the handle's slide runs 4-12 cm out; the centre of mass 2.9 cm


def test_top_grasps_keep_the_fingertips_off_the_table() -> None:
    thin = parse_world(
        "name: w\nobjects:\n  plate:\n    mass: 0.05\n    region: {x: [0, 0], y: [0, 0]}\n"
        "    parts: [{box: [0.08, 0.009, 0.003], at: {xyz: [0, 0, 0.003]}}]\n"
    ).body("plate")
    rng = np.random.default_rng(0)
    for grasp, _ in zip(sample_grasps(thin, rng, kind="top"), range(20), strict=False):
        X_OG = grasp.X_GO.inverse()
        tip = X_OG.xyz[2] - FINGERTIP_REACH  # G's z points straight down for a top grasp
        assert X_OG.rotation()[2, 2] == pytest.approx(-1.0)
        assert 0.0 < tip < 0.006 - 0.002  # above the table, yet the pads still cover the plate
    too_thin = parse_world(
        "name: w\nobjects:\n  foil:\n    mass: 0.01\n    region: {x: [0, 0], y: [0, 0]}\n"
        "    parts: [{box: [0.08, 0.009, 0.0005], at: {xyz: [0, 0, 0.0005]}}]\n"
    ).body("foil")
    assert next(sample_grasps(too_thin, rng, kind="top"), None) is None


def test_a_pick_whose_arm_cannot_back_off_from_the_grasp_solves_from_above_first() -> None:
    from tamp.kinematics._streams import RobotStreams, Scene

    scene = Scene.build(SPEC)
    scene.set_poses({"can": resting_pose(SPEC.body("can"), 0.05, 0.05, 0.0)})
    streams = RobotStreams(scene)
    rng = np.random.default_rng(0)
    (grasp,) = next(streams.sample_grasp("can", rng))
    solve = scene.kinematics.solve
    seeded: list[bool] = []
    refuse: set[int] = set()

    def refusing(X_WG: Pose, rng: np.random.Generator, **options: object) -> IkResult:
        result = solve(X_WG, rng, **options)  # type: ignore[arg-type]
        seeded.append(options.get("seed") is not None)
        return replace(result, status=IkStatus.NO_SOLUTION) if len(seeded) in refuse else result

    scene.kinematics.solve = refusing  # type: ignore[method-assign]
    X_WO = scene.world.pose("can")
    refuse.add(2)  # the approach from the grasp's configuration
    picked = streams.inverse_kinematics("can", X_WO, grasp, rng)
    assert picked is not None
    # grasp, approach from it (refused), approach from where the arm is, grasp from it
    assert seeded == [False, True, False, True]
    approach, path = picked
    assert path.path[0] == approach
    assert scene.kinematics.forward(path.path[-1]).distance_to(X_WO @ grasp.X_GO.inverse()) < 2e-3
    seeded.clear()
    refuse.add(4)  # and the grasp from the approach's
    assert streams.inverse_kinematics("can", X_WO, grasp, rng) is None
