"""The arm as spheres: forward kinematics as Drake's, spheres that cover what they stand for,
and a three-way verdict that is never wrong where it is sure."""

from __future__ import annotations

import numpy as np
import pytest

from tamp.bench.hard_scenes import HELD, build, load_scene
from tamp.kinematics import Attachment, Scene, arm_motion_problem
from tamp.kinematics._spheres import SphereChecker, fit_spheres
from tamp.motion import MotionConfig, plan_motion
from worlds.pose import Pose

pytestmark = pytest.mark.integration  # the sphere model's fit and compile take seconds


@pytest.fixture(scope="module")
def scene() -> Scene:
    return build(load_scene("boxes"))


def _configurations(scene: Scene, count: int) -> np.ndarray:
    k = scene.kinematics
    return np.random.default_rng(0).uniform(k.lower, k.upper, size=(count, 7))


def test_forward_kinematics_is_drakes(scene: Scene) -> None:
    qs = _configurations(scene, 10)
    R, p = scene.kinematics.spheres.link_frames(qs)
    for n, q in enumerate(qs):
        with scene.world.preserved():
            scene.world.set_arm(q)
            for link in range(7):
                X = scene.world.link_pose(f"panda_link{link + 1}").matrix()
                np.testing.assert_allclose(R[n, link], X[:3, :3], atol=1e-9)
                np.testing.assert_allclose(p[n, link], X[:3, 3], atol=1e-9)


def test_fitted_spheres_cover_every_point() -> None:
    points = np.random.default_rng(1).uniform(-1, 1, size=(500, 3)) * (0.2, 0.05, 0.05)
    centres, radii = fit_spheres(points, 0.06)
    assert radii.max() <= 0.06
    gaps = np.linalg.norm(points[:, None] - centres[None], axis=2) - radii[None]
    assert np.all(gaps.min(axis=1) <= 1e-12)


@pytest.mark.parametrize("holding", [False, True])
def test_the_verdict_is_right_where_it_is_sure(scene: Scene, holding: bool) -> None:
    attachment = Attachment(HELD, Pose()) if holding else None
    spheres = SphereChecker(scene.kinematics.spheres, scene.checker, attachment)
    qs = _configurations(scene, 300)
    free, hit = spheres.classify(qs)
    assert not np.any(free & hit)
    assert 0.5 < np.mean(free | hit) < 1.0  # sure of most, not of all
    with scene.world.preserved(), scene.checker.holding(attachment):
        for q, sure_free, sure_hit in zip(qs, free, hit, strict=True):
            scene.checker.place(q, attachment)
            if sure_hit:
                assert scene.checker.touching()
            if sure_free:
                assert not scene.checker.touching()


def test_a_screened_query_returns_a_path_verified_exactly(scene: Scene) -> None:
    rng = np.random.default_rng(0)
    k = scene.kinematics
    start, goal = (
        k.solve(Pose.from_rpy((0.2, y, 0.12), (np.pi, 0, 0)), rng) for y in (-0.17, 0.17)
    )
    assert start.solved and goal.solved
    config = MotionConfig(screen=True, try_direct=False, max_checks=20000)
    with arm_motion_problem(k) as problem:
        result = plan_motion(problem, start.q, goal.q, rng, config)
        assert result.solved
        assert problem.first_invalid_segment(result.path, 0.002) is None
