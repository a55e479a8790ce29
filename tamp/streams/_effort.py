"""What the optimistic planner pays for the stream results a plan relies on.

The planner minimises action cost plus `SolveConfig.effort_weight` times stream effort. A fact's
price is the effort of the result that certifies it plus the prices of that result's domain facts
(an IK solution for a sampled pose pays for the pose too); real facts cost nothing, and so does a
price below `SolveConfig.effort_threshold`, so that a problem whose streams have not failed is
searched as it always was. How the price is paid depends on where the domain uses the predicate:

- *charged*: a static predicate used only as an atom of an action's precondition conjunction (the
  ``Kin`` of a pick, the ``Motion`` of a move). The action pays for it: its cost gains the
  function ``(#effort-Kin ?b ?q ?p ?g)``, whose value is the fact's price. This is PDDLStream's
  way (Garrett et al., ICAPS 2020: each action instance's cost grows by the effort of the stream
  plan behind its preconditions), and it leaves the search space as it was.
- *certified by a stream action*: a static predicate used positively anywhere else, through an
  axiom or the goal (the ``Contain`` that ``In`` is derived from). Charging actions cannot reach
  it, so an expensive result's facts leave the initial state and a stream action ``#test-region``
  certifies them, at its price: the planner then pays for a route through a test that keeps
  failing wherever the plan needs the fact, and takes a route that does not.
- *free*: a predicate used negated or under ``forall``/``imply`` (the ``CFree`` of a placement
  clear of every block). A stream action there is one the relaxed heuristics cannot see the need
  for, and the search wanders (a forall over paid collision tests took 15 s and 48,000 expansions
  where the free ones took 0.03 s), so such facts stay free.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, replace

from tamp.language import (
    Action,
    AddEffect,
    And,
    Arithmetic,
    Atom,
    ConditionalEffect,
    ConjunctiveEffect,
    CostEffect,
    Domain,
    Effect,
    Exists,
    ForAll,
    Formula,
    Function,
    FunctionTerm,
    GroundAtom,
    Imply,
    Not,
    NumericConstant,
    NumericExpression,
    Or,
    Predicate,
    StreamDeclaration,
    Task,
    UniversalEffect,
)
from tamp.streams._context import SolveContext, StreamResult
from tamp.streams._optimistic import Optimistic, build_task

PREFIX = "#"
"""Stream actions, their facts and the effort functions are named ``#...``: no PDDL name starts
so, so they never clash with the domain's."""


def is_stream_action(name: str) -> bool:
    return name.startswith(PREFIX)


@dataclass(frozen=True)
class Uses:
    """How a domain uses each static predicate (see the module docstring)."""

    charged: frozenset[str]
    by_action: frozenset[str]
    free: frozenset[str]


def uses(task: Task) -> Uses:
    domain = task.domain
    static = {p.name for p in domain.predicates} - domain.fluent_predicates
    static -= domain.derived_predicates
    direct: set[str] = set()  # atoms of a precondition conjunction
    elsewhere: set[str] = set()  # used positively otherwise
    other: set[str] = set()  # negated, universal, or a condition of an effect

    def visit(formula: Formula, plain: bool, top: bool) -> None:
        if isinstance(formula, Atom):
            (direct if top else elsewhere if plain else other).add(formula.predicate)
        elif isinstance(formula, And):
            for operand in formula.operands:
                visit(operand, plain, top)
        elif isinstance(formula, Or):
            for operand in formula.operands:
                visit(operand, plain, False)
        elif isinstance(formula, Exists):
            visit(formula.body, plain, False)
        elif isinstance(formula, Not):
            visit(formula.operand, False, False)
        elif isinstance(formula, Imply):
            visit(formula.antecedent, False, False)
            visit(formula.consequent, False, False)
        elif isinstance(formula, ForAll):
            visit(formula.body, False, False)

    for action in domain.actions:
        visit(action.precondition, True, True)
        for condition in _effect_conditions(action.effect):
            visit(condition, False, False)
    for axiom in domain.axioms:
        visit(axiom.body, True, False)
    visit(task.problem.goal, True, False)
    free = frozenset(static & other)
    by_action = frozenset((static & elsewhere) - free)
    charged = frozenset((static & direct) - free - by_action)
    return Uses(charged, by_action, free)


def _effect_conditions(effect: Effect) -> Iterator[Formula]:
    if isinstance(effect, ConjunctiveEffect):
        for inner in effect.effects:
            yield from _effect_conditions(inner)
    elif isinstance(effect, ConditionalEffect):
        yield effect.condition
        yield from _effect_conditions(effect.effect)
    elif isinstance(effect, UniversalEffect):
        yield from _effect_conditions(effect.effect)


@dataclass
class Prices:
    """The optimistic problem's prices: each optimistic fact's, and the results paid for by
    stream actions."""

    facts: dict[GroundAtom, float]
    by_action: dict[StreamResult, float]
    """The results certified by stream actions, each with what its action costs."""

    @property
    def any(self) -> bool:
        return bool(self.by_action) or any(p > 0 for p in self.facts.values())


def prices(optimistic: Optimistic, table: Uses, weight: float, threshold: float) -> Prices:
    """Price every optimistic fact (see the module docstring)."""
    facts: dict[GroundAtom, float] = {}
    by_action: dict[StreamResult, float] = {}
    for result, effort in optimistic.efforts.items():  # every result after its inputs' results
        stream = result.instance.stream
        domain = _domain_facts(result)
        upstream = sum(facts.get(a, 0.0) for a in domain)
        price = weight * effort + upstream
        if price < threshold:
            price = 0.0
        certified = {a.predicate for a in stream.certified}
        needs_action = any(optimistic.facts.get(a) in by_action for a in domain)
        if (
            (price > 0 or needs_action)
            and certified & table.by_action
            and not certified & table.free
        ):
            # Its facts come from its stream action, which pays for it and for its inputs'
            # prices, less what their own stream actions pay.
            paid_upstream = sum(
                by_action[r] for a in domain if (r := optimistic.facts.get(a)) in by_action
            )
            by_action[result] = max(price - paid_upstream, 0.0)
            price = 0.0
        for atom in result.certified:
            if optimistic.facts.get(atom) is result:
                facts[atom] = price
    return Prices(facts, by_action)


def _domain_facts(result: StreamResult) -> list[GroundAtom]:
    stream = result.instance.stream
    mapping = dict(zip((p.name for p in stream.inputs), result.instance.inputs, strict=True))
    return [(a.predicate, *(mapping.get(t, t) for t in a.args)) for a in stream.domain]


def priced_task(
    context: SolveContext, optimistic: Optimistic, table: Uses, found: Prices, *, unit_costs: bool
) -> Task:
    """The optimistic problem with its prices: facts that stream actions certify left out of the
    initial state, each action's cost grown by its charged facts' prices, and, with
    `unit_costs`, every domain action costing 1 before that (a search by length still weighs
    effort)."""
    facts: dict[GroundAtom, object] = dict(optimistic.real)
    facts.update((a, r) for a, r in optimistic.facts.items() if r not in found.by_action)
    values = dict(optimistic.function_values)
    for atom in (*optimistic.real, *optimistic.facts):  # a stream action may add a charged fact
        if atom[0] in table.charged:
            values[(f"{PREFIX}effort-{atom[0]}", tuple(atom[1:]))] = found.facts.get(atom, 0.0)
    streams: dict[str, StreamDeclaration] = {}
    for result, price in found.by_action.items():
        stream = result.instance.stream
        streams[stream.name] = stream
        args = (*result.instance.inputs, *result.outputs)
        facts[(PREFIX + stream.name, *args)] = result
        values[(f"{PREFIX}effort-{stream.name}", args)] = price
    task = build_task(context, facts, values, "optimistic")
    domain = _priced_domain(task.domain, table.charged, tuple(streams.values()), unit_costs)
    return Task(domain, task.problem)


def _priced_domain(
    domain: Domain, charged: frozenset[str], streams: tuple[StreamDeclaration, ...], unit: bool
) -> Domain:
    return replace(
        domain,
        predicates=domain.predicates
        + tuple(Predicate(PREFIX + s.name, (*s.inputs, *s.outputs)) for s in streams),
        functions=domain.functions
        + tuple(Function(f"{PREFIX}effort-{s.name}", (*s.inputs, *s.outputs)) for s in streams)
        + tuple(
            Function(f"{PREFIX}effort-{p.name}", p.parameters)
            for p in domain.predicates
            if p.name in charged
        ),
        actions=tuple(_priced_action(a, charged, unit) for a in domain.actions)
        + tuple(_stream_action(s) for s in streams),
    )


def _priced_action(action: Action, charged: frozenset[str], unit: bool) -> Action:
    conjuncts = (
        action.precondition.operands
        if isinstance(action.precondition, And)
        else (action.precondition,)
    )
    terms: list[NumericExpression] = [
        FunctionTerm(f"{PREFIX}effort-{c.predicate}", c.args)
        for c in conjuncts
        if isinstance(c, Atom) and c.predicate in charged
    ]
    effects = (
        action.effect.effects if isinstance(action.effect, ConjunctiveEffect) else (action.effect,)
    )
    costs = [e.amount for e in effects if isinstance(e, CostEffect)]
    base: list[NumericExpression] = [NumericConstant(1.0)] if unit else costs
    if not terms and not unit:
        return action
    kept = tuple(e for e in effects if not isinstance(e, CostEffect))
    total = base + terms
    amount = total[0] if len(total) == 1 else Arithmetic("+", tuple(total))
    return replace(action, effect=ConjunctiveEffect((*kept, CostEffect(amount))))


def _stream_action(stream: StreamDeclaration) -> Action:
    name = PREFIX + stream.name
    parameters = (*stream.inputs, *stream.outputs)
    args = tuple(p.name for p in parameters)
    effects: list[Effect] = [AddEffect(a) for a in stream.certified]
    effects.append(CostEffect(FunctionTerm(f"{PREFIX}effort-{stream.name}", args)))
    precondition = And((Atom(name, args), *stream.domain))
    return Action(name, parameters, precondition, ConjunctiveEffect(tuple(effects)))
