"""The bindings and problems of PDDLStream's continuous_tamp example, in this project's format.

The world is PDDLStream's: blocks BLOCK wide lie on the line y = 0; a region is an interval
``(lower, upper)`` of it; a robot's configuration is the point its hand hovers at; a grasp holds a
block from straight above at a fixed offset; a trajectory goes up to the carry height, across and
down. Values are tuples of floats, so equal poses are one object.

``PROBLEMS`` are PDDLStream's problem generators (its ``primitives.py`` is the specification),
plus three it does not have: ``two_routes`` (a pose in a region can be sampled there or tested),
``unsolvable`` (the goal region is narrower than a block) and ``unreliable`` (``tight`` with an
inverse kinematics that succeeds once in a hundred calls, PDDLStream's ``unreliable_ik_fn``).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence

import numpy as np

from tamp.streams import GeneratedProblem, from_fn, from_gen_fn, from_test

Point = tuple[float, float]
Interval = tuple[float, float]

BLOCK = 2.0
"""Width (and height) of every block."""
SUCTION = 1.0
GRASP: Point = (0.0, -(BLOCK + SUCTION / 2))
"""The block's pose minus the hand's, for the one top grasp."""
CARRY = 2 * BLOCK + SUCTION
"""Height at which the hand carries a block."""
APPROACH: Point = (0.0, -CARRY - GRASP[1])
MOVE_COST = 10.0
"""Every move costs this plus its L1 distance."""
HOME: Point = (-5.0, CARRY + 1)
"""Where the first robot starts (the second mirrored)."""
GROUND = (-10.0, 10.0)


def interval(pose: Point) -> Interval:
    return (pose[0] - BLOCK / 2, pose[0] + BLOCK / 2)


def contains(region: Interval, pose: Point) -> bool:
    lower, upper = interval(pose)
    return region[0] <= lower and upper <= region[1]


def collides(block1: str, pose1: Point, block2: str, pose2: Point) -> bool:
    if block1 == block2:
        return False
    (lower1, upper1), (lower2, upper2) = interval(pose1), interval(pose2)
    return lower2 <= upper1 and lower1 <= upper2


def sample_region(block: str, region: Interval, rng: np.random.Generator) -> Iterator[tuple[Point]]:
    """Poses drawn uniformly among those inside `region`; none if it is narrower than a block."""
    lower, upper = region[0] + BLOCK / 2, region[1] - BLOCK / 2
    while lower <= upper:
        yield ((float(rng.uniform(lower, upper)), 0.0),)


def inverse_kinematics(block: str, pose: Point, grasp: Point) -> tuple[Point]:
    hand = (pose[0] - grasp[0], pose[1] - grasp[1])
    return ((hand[0] - APPROACH[0], hand[1] - APPROACH[1]),)


def unreliable_kinematics(
    block: str, pose: Point, grasp: Point, rng: np.random.Generator
) -> Iterator[tuple[Point] | None]:
    """`inverse_kinematics`, found on one call in a hundred (PDDLStream's ``unreliable_ik_fn``)."""
    while rng.random() > 0.01:
        yield None
    yield inverse_kinematics(block, pose, grasp)


def plan_motion(q1: Point, q2: Point) -> tuple[tuple[Point, ...]]:
    return ((q1, (q1[0], CARRY), (q2[0], CARRY), q2),)


def _contained(block: str, pose: Point, region: Interval) -> bool:
    return contains(region, pose)


def distance(q1: Point, q2: Point) -> float:
    return MOVE_COST + abs(q2[0] - q1[0]) + abs(q2[1] - q1[1])


STREAMS = {
    "sample-region": from_gen_fn(sample_region),
    "sample-grasp": from_fn(lambda block: (GRASP,)),
    "inverse-kinematics": from_fn(inverse_kinematics),
    "plan-motion": from_fn(plan_motion),
    "test-cfree": from_test(lambda b1, p1, b2, p2: not collides(b1, p1, b2, p2)),
    # As in PDDLStream's run.py: region tests are cheap, so they run on every new pose at once,
    # and a pose in a region comes from sampling there, never from hoping another one is in it.
    "test-region": from_test(_contained, eager=True, optimistic=False),
}
FUNCTIONS = {"dist": distance}


# -- problems --


def _blocks(count: int) -> list[str]:
    return [chr(ord("A") + i) for i in range(count)]


def _problem(
    name: str,
    regions: Mapping[str, Interval],
    poses: Mapping[str, Point],
    goal_regions: Mapping[str, Sequence[str]],
    *,
    robots: int = 1,
    cooked: Sequence[str] = (),
    stoves: Sequence[str] = (),
    goal_poses: Mapping[str, Point] | None = None,
    environment: Sequence[str] = ("grey",),
) -> GeneratedProblem:
    """The problem PDDLStream's ``create_problem`` makes of a state and goals, as PDDL text.

    A goal region list is a disjunction: the block ends in any of them. Every robot returns to its
    start; a block may go on the environment regions, on its goal regions and, if it is to be
    cooked, on the stoves.
    """
    blocks = sorted(poses)
    names = [f"r{i}" for i in range(robots)]
    starts = {r: (HOME if i == 0 else (-HOME[0], HOME[1])) for i, r in enumerate(names)}
    goal_poses = dict(goal_poses or {})
    init = ["(= (ManipulateCost) 1)", "(= (total-cost) 0)"]
    init += [f"(Stove {s})" for s in stoves]
    for block in blocks:
        init += [f"(Block {block})", f"(Pose {block} p-{block})", f"(AtPose {block} p-{block})"]
        allowed = [r for r in environment if r in regions]
        allowed += [s for s in stoves if block in cooked]
        allowed += list(goal_regions.get(block, ()))
        init += [f"(Placeable {block} {r})" for r in dict.fromkeys(allowed)]
    goals = [f"(Cooked {b})" for b in cooked]
    for block, targets in goal_regions.items():
        init += [f"(Region {r})" for r in targets if f"(Region {r})" not in init]
        goals.append(f"(or {' '.join(f'(In {block} {r})' for r in targets)})")
    for block in goal_poses:
        init.append(f"(Pose {block} goal-{block})")
        goals.append(f"(AtPose {block} goal-{block})")
    for robot in names:
        init += [
            f"(Robot {robot})",
            f"(CanMove {robot})",
            f"(HandEmpty {robot})",
            f"(Conf q-{robot})",
            f"(AtConf {robot} q-{robot})",
        ]
        goals.append(f"(AtConf {robot} q-{robot})")
    objects = [
        f"{' '.join(names)} - robot",
        f"{' '.join(blocks)} - block",
        f"{' '.join(regions)} - region",
        f"{' '.join(f'p-{b}' for b in blocks)} {' '.join(f'goal-{b}' for b in goal_poses)} - pose",
        f"{' '.join(f'q-{r}' for r in names)} - conf",
    ]
    text = (
        f"(define (problem {name}) (:domain continuous-tamp)\n"
        f"  (:objects\n    {chr(10).join('    ' + o for o in objects).strip()})\n"
        f"  (:init\n    {' '.join(init)})\n"
        f"  (:goal (and {' '.join(goals)}))\n"
        "  (:metric minimize (total-cost)))\n"
    )
    values: dict[str, object] = dict(regions)
    values.update({f"p-{b}": p for b, p in poses.items()})
    values.update({f"goal-{b}": p for b, p in goal_poses.items()})
    values.update({f"q-{r}": q for r, q in starts.items()})
    return GeneratedProblem(text, values)


def _row(count: int, start: float = 0.0) -> list[Point]:
    """`count` poses leftwards from `start`, one unit apart."""
    return [(start - (BLOCK + 1) * i, 0.0) for i in range(count)]


def mirror(blocks: int = 1) -> GeneratedProblem:
    """Two robots; each block moves to its mirror image (an exact goal pose)."""
    poses = dict(zip(_blocks(blocks), _row(blocks, -BLOCK), strict=True))
    goals = {b: (-p[0], p[1]) for b, p in poses.items()}
    return _problem(f"mirror-{blocks}", {"grey": GROUND}, poses, {}, robots=2, goal_poses=goals)


def tight(blocks: int = 2, goals: int = 2) -> GeneratedProblem:
    """`goals` of the blocks into the red region, which is just wide enough for two."""
    poses = dict(zip(_blocks(blocks), _row(blocks), strict=True))
    targets = {b: ["red"] for b in list(poses)[:goals]}
    return _problem(f"tight-{blocks}", {"grey": GROUND, "red": (5.0, 10.0)}, poses, targets)


def blocked(blocks: int = 3) -> GeneratedProblem:
    """A into red, where B sits in the way."""
    names = _blocks(blocks)
    rest = [(GROUND[0] + BLOCK / 2 + (BLOCK + 1) * i, 0.0) for i in range(blocks - 2)]
    poses = dict(zip(names, [(0.0, 0.0), (7.5, 0.0), *rest], strict=True))
    return _problem(
        f"blocked-{blocks}", {"grey": GROUND, "red": (5.0, 10.0)}, poses, {names[0]: ["red"]}
    )


def blocked_cost(blocks: int = 2) -> GeneratedProblem:
    """A and B into a wide red region that B already stands in."""
    names = _blocks(blocks)
    red = (2.0, 10.0)
    rest = [(GROUND[0] + BLOCK / 2 + (BLOCK + 1) * i, 0.0) for i in range(blocks - 2)]
    poses = dict(zip(names, [(0.0, 0.0), (red[0] + 3 * BLOCK / 2, 0.0), *rest], strict=True))
    targets = {b: ["red"] for b in names[:2]}
    return _problem(f"blocked-cost-{blocks}", {"grey": GROUND, "red": red}, poses, targets)


def dual(blocks: int = 2, goals: int = 2) -> GeneratedProblem:
    """Each block into red or green; red is narrower than a block, so only green can do."""
    poses = dict(zip(_blocks(blocks), _row(blocks), strict=True))
    regions = {"grey": GROUND, "red": (-10.0, -8.5), "green": (5.0, 10.0)}
    targets = {b: ["red", "green"] for b in list(poses)[:goals]}
    return _problem(f"dual-{blocks}", regions, poses, targets)


def _placed(
    regions: Mapping[str, Interval], wanted: Mapping[str, str], rng: np.random.Generator
) -> dict[str, Point]:
    """Blocks placed at random in their regions, clear of each other (rejection sampling)."""
    for _ in range(100):
        placed: dict[str, Point] = {}
        for block in rng.permutation(sorted(wanted)):
            region = regions[wanted[str(block)]]
            for _ in range(10):
                (pose,) = next(sample_region(str(block), region, rng))
                if not any(collides(str(block), pose, b, p) for b, p in placed.items()):
                    placed[str(block)] = (round(pose[0], 6), 0.0)
                    break
            else:
                break
        else:
            return placed
    raise RuntimeError("cannot place the blocks clear of each other")


def cook(blocks: int = 2, goals: int = 1, seed: int = 0) -> GeneratedProblem:
    """Cook `goals` blocks, which start on the shelf, and leave them on the table, where the
    others start; initial poses at random (`seed`)."""
    regions = {"grey": (-10.0, -5.0), "table": (-2.0, 2.0), "stove": (5.0, 10.0)}
    names = _blocks(blocks)
    wanted = {b: ("grey" if i < goals else "table") for i, b in enumerate(names)}
    poses = _placed(regions, wanted, np.random.default_rng(seed))
    return _problem(
        f"cook-{blocks}-{seed}",
        regions,
        poses,
        {b: ["table"] for b in names[:goals]},
        cooked=names[:goals],
        stoves=["stove"],
    )


def two_routes(blocks: int = 3) -> GeneratedProblem:
    """A and B into the narrow red region, C cooked; A may end in red or green. Here the region
    test is optimistic, as a user who wrote no stream information would have it: a pose in red
    can be sampled there, or sampled on the ground and tested, which holds about once in
    twelve; the planner has to learn to take the first route."""
    names = _blocks(blocks)
    regions = {"grey": GROUND, "red": (2.0, 5.5), "green": (-4.5, -1.0), "stove": (6.0, 9.0)}
    poses = dict(zip(names, _row(blocks, -5.0), strict=True))
    targets = {names[0]: ["red", "green"], names[1]: ["red"]}
    problem = _problem(
        f"two-routes-{blocks}", regions, poses, targets, cooked=names[2:3], stoves=["stove"]
    )
    streams = {"test-region": from_test(_contained, eager=True)}
    return GeneratedProblem(problem.pddl, problem.values, streams)


def unsolvable(blocks: int = 2) -> GeneratedProblem:
    """`tight` with a red region narrower than a block: no pose is ever inside it."""
    poses = dict(zip(_blocks(blocks), _row(blocks), strict=True))
    targets = {b: ["red"] for b in list(poses)[:1]}
    return _problem(f"unsolvable-{blocks}", {"grey": GROUND, "red": (5.0, 6.5)}, poses, targets)


def unreliable(blocks: int = 2) -> GeneratedProblem:
    """`tight` whose inverse kinematics fails on 99 calls in 100."""
    problem = tight(blocks)
    streams = {"inverse-kinematics": from_gen_fn(unreliable_kinematics)}
    return GeneratedProblem(
        problem.pddl.replace("tight-", "unreliable-", 1), problem.values, streams
    )


PROBLEMS = {
    "mirror": mirror,
    "tight": tight,
    "blocked": blocked,
    "blocked_cost": blocked_cost,
    "dual": dual,
    "cook": cook,
    "two_routes": two_routes,
    "unsolvable": unsolvable,
    "unreliable": unreliable,
}

# problem.pddl is tight(2); its values:
VALUES = tight(2).values
