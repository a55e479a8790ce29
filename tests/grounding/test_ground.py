from __future__ import annotations

import itertools
import random

import pytest

from tamp.grounding import AxiomEvaluator, GroundTask, bits, ground
from tamp.language import Task, load_task, parse_problem
from tamp.language._semantics import Semantics, State
from tests.helpers import EXAMPLES, example, task_from


def test_static_facts_are_compiled_away() -> None:
    task = ground(example("gripper"))
    predicates = {atom[0] for atom in task.atoms}
    assert predicates == {"at-robby", "at", "free", "carry"}
    assert task.statistics.static_predicates == 3


def test_only_reachable_actions_are_instantiated() -> None:
    task = ground(example("logistics"))
    names = {a.name for a in task.actions}
    assert names == {
        "load-truck",
        "unload-truck",
        "load-airplane",
        "unload-airplane",
        "drive-truck",
        "fly-airplane",
    }
    # Airplanes only load at airports, trucks only drive within their city.
    for action in task.actions:
        if action.name == "load-airplane":
            assert action.args[2].endswith("-l1")
        if action.name == "drive-truck":
            assert action.args[1].split("-")[0] == action.args[2].split("-")[0] == action.args[3]
    # Far fewer than the typed cross product of parameters.
    objects = example("logistics")
    product = sum(
        _product(len(objects.objects_of(p.types)) for p in a.parameters)
        for a in objects.domain.actions
    )
    assert len(task.actions) < product / 2


def _product(sizes: object) -> int:
    total = 1
    for size in sizes:  # type: ignore[attr-defined]
        total *= size
    return total


def test_unreachable_goal_is_detected_while_grounding() -> None:
    circuit = example("circuit")
    problem = (
        "(define (problem p) (:domain circuit) (:objects gen lamp - node s - switch)"
        " (:init (source gen) (lamp lamp)) (:goal (lit lamp)))"
    )
    task = Task(circuit.domain, parse_problem(problem, circuit.domain))
    assert ground(task).relaxed_unsolvable


def test_derived_facts_follow_the_strata() -> None:
    task = ground(example("circuit"))
    extended = AxiomEvaluator(task)(task.initial_state)
    true = set(task.describe(extended))
    assert {"(powered gen)", "(powered a)", "(powered b)", "(powered lamp1)"} <= true
    assert "(powered lamp2)" not in true and "(safe lamp2)" in true
    assert "(safe lamp1)" not in true
    assert not any(f.startswith("(lit") for f in true)  # both lamps are broken


def test_disjunctive_and_universal_preconditions_compile() -> None:
    domain = """(define (domain d) (:requirements :adl) (:constants a b)
      (:predicates (p ?x) (q ?x) (done))
      (:action finish :parameters ()
        :precondition (and (or (p a) (q a)) (or (p b) (q b)) (forall (?x) (imply (q ?x) (p ?x))))
        :effect (done)))"""
    base = "(define (problem x) (:domain d) (:init {}) (:goal (done)))"
    assert not ground(task_from(domain, base.format("(p a) (p b)"))).relaxed_unsolvable
    solvable = ground(task_from(domain, base.format("(p a) (q b) (p b)")))
    unsolvable_now = ground(task_from(domain, base.format("(q a) (p b)")))
    evaluator = AxiomEvaluator(solvable)
    assert any(a.applicable(evaluator(solvable.initial_state)) for a in solvable.actions)
    evaluator = AxiomEvaluator(unsolvable_now)
    assert not any(
        a.applicable(evaluator(unsolvable_now.initial_state)) for a in unsolvable_now.actions
    )


def test_many_disjunctions_do_not_explode() -> None:
    n = 12
    domain = f"""(define (domain d) (:requirements :adl) (:constants {" ".join(f"o{i}" for i in range(n))})
      (:predicates (p ?x) (q ?x) (done))
      (:action finish :parameters () :precondition (and {" ".join(f"(or (p o{i}) (q o{i}))" for i in range(n))})
        :effect (done)))"""
    problem = f"(define (problem x) (:domain d) (:init {' '.join(f'(q o{i})' for i in range(n))}) (:goal (done)))"
    task = ground(task_from(domain, problem))
    assert len(task.actions) <= 16  # not 2**12 variants
    evaluator = AxiomEvaluator(task)
    assert any(a.applicable(evaluator(task.initial_state)) for a in task.actions)


# --- the grounded task agrees with the lifted semantics, state by state -----------------------


def _semantic_state(task: Task, ground_task: GroundTask, state: int) -> State:
    fluents = {ground_task.atoms[i] for i in bits(state)}
    static = {
        (a.predicate, *a.args)
        for a in task.problem.init
        if (a.predicate, *a.args) not in fluents and not _is_fluent(ground_task, a.predicate)
    }
    return frozenset(fluents | static)


def _is_fluent(ground_task: GroundTask, predicate: str) -> bool:
    return any(atom[0] == predicate for atom in ground_task.atoms[: ground_task.num_fluents])


def _lifted_successors(
    task: Task, semantics: Semantics, state: State
) -> dict[tuple[str, tuple[str, ...]], State]:
    result = {}
    for action in task.domain.actions:
        pools = [task.objects_of(p.types) for p in action.parameters]
        for args in itertools.product(*pools):
            outcome = semantics.step(state, action.name, args)
            if not isinstance(outcome, str):
                result[(action.name, tuple(args))] = outcome[0]
    return result


@pytest.mark.parametrize(
    "name", ["briefcase", "circuit", "kitchen", "logistics-costs", "blocksworld", "gripper"]
)
def test_ground_successors_match_the_lifted_semantics(name: str) -> None:
    if name == "blocksworld":
        task = load_task(
            EXAMPLES / "blocksworld" / "domain.pddl", EXAMPLES / "blocksworld" / "p04.pddl"
        )
    else:
        task = example(name)
    ground_task = ground(task)
    semantics = Semantics(task)
    evaluator = AxiomEvaluator(ground_task)
    rng = random.Random(name)
    fluent_predicates = {atom[0] for atom in ground_task.atoms[: ground_task.num_fluents]}
    state = ground_task.initial_state
    for _ in range(30):
        extended = evaluator(state)
        lifted_state = _semantic_state(task, ground_task, state)
        derived = semantics.derive(lifted_state) - lifted_state
        # Generated derived facts (``@forall.N`` and the like) exist only in the grounded task.
        assert {
            ground_task.atoms[i]
            for i in bits(extended & ~state)
            if not ground_task.atoms[i][0].startswith("@")
        } == derived
        lifted = _lifted_successors(task, semantics, lifted_state)
        grounded = {}
        for action in ground_task.actions:
            if action.applicable(extended):
                successor = action.apply(state, extended)
                grounded[(action.name, action.args)] = successor
        # Every applicable ground action is applicable lifted, with the same successor...
        for key, successor in grounded.items():
            assert key in lifted, key
            expected = frozenset(a for a in lifted[key] if a[0] in fluent_predicates)
            assert frozenset(ground_task.atoms[i] for i in bits(successor)) == expected, key
        # ...and the lifted ones the grounder left out change nothing.
        for key, successor in lifted.items():
            if key not in grounded:
                assert successor == lifted_state, key
        if not grounded:
            break
        state = grounded[rng.choice(sorted(grounded))]
