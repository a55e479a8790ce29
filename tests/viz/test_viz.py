"""The debugging pictures: the trace, the symbolic states, the keyframes, the still and the 3-D
view (checked in headless Chromium against a local Meshcat server)."""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from tamp.streams import SolveConfig, SolveResult, StreamProblem, load_task_directory, solve
from tamp.tasks import TaskInstance
from tamp.viz import (
    MeshcatView,
    draw_scene,
    draw_states,
    draw_trace,
    plan_keyframes,
    plan_states,
    stream_graph,
    stream_summaries,
)
from worlds.pose import Pose
from worlds.pybullet_world import Camera, PyBulletWorld

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def kitchen() -> tuple[StreamProblem, SolveResult]:
    problem = load_task_directory(ROOT / "examples" / "continuous_2d")
    result = solve(problem, SolveConfig(seed=0))
    assert result.solved, result.reason
    return problem, result


@pytest.fixture(scope="module")
def square_plan(square: TaskInstance) -> tuple[object, StreamProblem, SolveResult]:
    scene = square.scene()
    problem = square.stream_problem(scene)
    result = solve(problem, SolveConfig(timeout=60, seed=0))
    assert result.solved, result.reason
    return scene, problem, result


def test_stream_summaries_count_every_call(kitchen: tuple[StreamProblem, SolveResult]) -> None:
    _, result = kitchen
    rows = stream_summaries(result.trace)
    assert sum(r.calls for r in rows) == len(result.trace.calls)
    assert sum(r.produced for r in rows) == sum(not c.failed for c in result.trace.calls)
    assert {r.stream for r in rows} == {c.stream for c in result.trace.calls}


def test_stream_graph_puts_every_output_after_its_inputs(
    kitchen: tuple[StreamProblem, SolveResult],
) -> None:
    _, result = kitchen
    graph = stream_graph(result.trace)
    assert len(graph.instances) == len({(c.stream, c.inputs) for c in result.trace.calls})
    for key, layer in graph.instances.items():
        assert all(graph.objects[name] < layer for name in key[1])
        assert all(graph.objects[name] == layer + 1 for name in graph.outputs.get(key, ()))
    made = {name for c in result.trace.calls for output in c.outputs for name in output}
    assert made and all(graph.objects[name] > 0 for name in made)
    assert graph.objects["b0"] == 0  # the problem's own objects


def test_draw_trace_draws_every_panel(kitchen: tuple[StreamProblem, SolveResult]) -> None:
    _, result = kitchen
    figure = draw_trace(result)
    titles = [ax.get_title() for ax in figure.axes]
    assert len(figure.axes) == 5
    assert f"calls: {len(result.trace.calls)}" in titles[0]
    distinct = [s for s in result.trace.skeletons if s.outcome != "duplicate"]
    assert titles[1].startswith(f"skeletons: {len(distinct)}")
    figure.canvas.draw()  # renders without error


def test_a_long_trace_shows_its_last_iterations(kitchen: tuple[StreamProblem, SolveResult]) -> None:
    from dataclasses import replace

    from tamp.viz import draw_iterations

    _, result = kitchen
    trace = replace(result.trace, iterations=result.trace.iterations * 30)
    figure = draw_iterations(trace, rows=24)
    (ax,) = figure.axes
    assert ax.get_title() == f"iterations: {len(trace.iterations)} (the last 24)"
    assert len(ax.tables[0].get_celld()) == 25 * 8  # the header and 24 rows of 8 columns


def test_draw_trace_of_a_failed_solve_says_so(kitchen: tuple[StreamProblem, SolveResult]) -> None:
    problem, _ = kitchen
    result = solve(problem, SolveConfig(seed=0, timeout=1e-4))
    assert not result.solved
    figure = draw_trace(result)
    assert figure.get_suptitle().startswith(result.status.value)
    figure.canvas.draw()


def test_plan_states_follow_the_effects(
    square_plan: tuple[object, StreamProblem, SolveResult],
) -> None:
    _, problem, result = square_plan
    states = plan_states(problem, result)
    assert len(states.states) == len(result.plan) + 1
    assert "(atconf q0)" in states.states[0] and "(handempty)" in states.states[0]
    assert "(inserted nut peg insert-policy)" in states.states[-1]
    pick = next(k for k, a in enumerate(result.plan) if a.name == "pick")
    added, deleted = states.changes(pick)
    assert any(f.startswith("(atgrasp nut") for f in added)
    assert "(handempty)" in deleted
    figure = draw_states(states, predicates=["AtConf", "HandEmpty"])
    assert figure.axes[0].get_yticklabels()[0].get_text().startswith("(atconf")


def test_keyframes_carry_the_held_object_and_leave_the_world_as_found(
    square: TaskInstance, square_plan: tuple[object, StreamProblem, SolveResult]
) -> None:
    scene, problem, result = square_plan
    world = scene.world  # type: ignore[attr-defined]
    before = world.plant.GetPositions(world.plant_context).copy()
    keys = plan_keyframes(world, problem.task.domain, square.initial_state(), result)
    np.testing.assert_array_equal(world.plant.GetPositions(world.plant_context), before)
    assert keys[0].q == tuple(square.spec.robot.home)
    holding = [k for k in keys if result.plan[k.action].name == "move_holding"]
    assert len(holding) > 2
    offsets = [(k.X_WG.inverse() @ k.poses["nut"]).xyz for k in holding]
    np.testing.assert_allclose(offsets, [offsets[0]] * len(offsets), atol=1e-9)
    insertion = result.plan[-1].values[5]  # the insert action's nominal end pose of the nut
    assert keys[-1].poses["nut"] == insertion
    assert keys[-1].poses["nut"].distance_to(square.poses["nut"]) > 0.2


def test_camera_projects_where_the_renderer_draws(square: TaskInstance) -> None:
    camera = Camera()
    with PyBulletWorld(square.spec) as world:
        for name, pose in square.poses.items():
            world.set_pose(name, pose)
        image = world.render(camera)
        handle = (world.pose("nut") @ Pose((0.054, 0.0, 0.0))).xyz  # world.yaml's handle part
    ((u, v),) = camera.project(np.array([handle]))
    r, g, b = image[round(v), round(u)].astype(int)
    assert r > 150 and r > b + 60, (u, v, r, g, b)  # the nut's orange handle


def test_draw_scene_paints_the_paths_over_the_render(
    square: TaskInstance, square_plan: tuple[object, StreamProblem, SolveResult]
) -> None:
    scene, problem, result = square_plan
    keys = plan_keyframes(scene.world, problem.task.domain, square.initial_state(), result)  # type: ignore[attr-defined]
    figure = draw_scene(square, keyframes=keys)
    ax = figure.axes[0]
    lines = ax.get_lines()
    assert len(lines) == 2 * 3  # move, pick, move_holding: a path and an end marker each
    width, height = Camera().width, Camera().height
    for line in lines:
        assert np.all((line.get_xdata() >= 0) & (line.get_xdata() <= width))
        assert np.all((line.get_ydata() >= 0) & (line.get_ydata() <= height))


def _chromium() -> str:
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path is None:
        pytest.fail("Chromium is missing: `make test` installs it (apt-get install chromium)")
    return path


@pytest.fixture
def meshcat_view(
    square: TaskInstance, square_plan: tuple[object, StreamProblem, SolveResult]
) -> Iterator[MeshcatView]:
    scene, problem, result = square_plan
    view = MeshcatView(square.spec)
    view.show(square.initial_state())
    view.animate(plan_keyframes(scene.world, problem.task.domain, square.initial_state(), result))  # type: ignore[attr-defined]
    yield view
    view.close()


@pytest.mark.integration
def test_meshcat_page_shows_the_scene_in_headless_chromium(
    meshcat_view: MeshcatView, tmp_path: Path
) -> None:
    from playwright.sync_api import sync_playwright

    flags = [
        "--no-sandbox",
        "--disable-gpu",
        "--use-angle=swiftshader",  # WebGL on the CPU
        "--enable-unsafe-swiftshader",
        "--disable-background-networking",
        "--disable-component-update",
        "--no-first-run",
    ]
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=_chromium(), args=flags)
        page = browser.new_page(viewport={"width": 640, "height": 480})
        page.goto(meshcat_view.url)
        page.wait_for_function(  # the meshes, and the plan drawn after them (it comes last)
            "() => { let n = 0, plan = false; viewer.scene.traverse(o => { if (o.isMesh) n++;"
            " if (o.name === 'plan') plan = true; }); return n > 15 && plan; }",
            timeout=60_000,
        )
        names = page.evaluate(
            "() => { const names = []; viewer.scene.traverse(o => names.push(o.name)); return names; }"
        )
        page.wait_for_timeout(500)  # a few frames of the animation
        shot = tmp_path / "meshcat.png"
        page.screenshot(path=str(shot))
        browser.close()
    assert {"nut", "peg", "table", "panda_hand", "plan"} <= set(names)
    from PIL import Image

    pixels = np.asarray(Image.open(shot).convert("RGB"), dtype=int)
    assert pixels.std() > 20  # a scene, not a blank page
    orange = (pixels[..., 0] > 150) & (pixels[..., 0] - pixels[..., 2] > 80)
    assert orange.sum() > 200  # the table top (and the nut) drawn in colour
