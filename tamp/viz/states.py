"""The symbolic state along a plan: which fluent facts hold before and after each action."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from tamp.execution import ground_effects
from tamp.streams import SolveResult, StreamProblem
from tamp.viz._figures import axes_on


@dataclass(frozen=True)
class PlanStates:
    """`states[k]` holds before `actions[k]`; the last state is the plan's end."""

    actions: tuple[str, ...]
    """Each action as PDDL text."""
    states: tuple[frozenset[str], ...]
    """Fluent facts as lower-case PDDL text, ``(atpose nut p0-nut)``."""

    def changes(self, step: int) -> tuple[frozenset[str], frozenset[str]]:
        """The facts action `step` added and those it deleted."""
        before, after = self.states[step], self.states[step + 1]
        return after - before, before - after


def plan_states(problem: StreamProblem, result: SolveResult) -> PlanStates:
    """Progress `problem`'s initial fluent facts through `result`'s plan by the actions' effects
    (plain add and delete effects; a domain with conditional effects is refused)."""
    domain = problem.task.domain
    fluent = {name.lower() for name in domain.fluent_predicates}
    state = frozenset(
        f"({' '.join((atom.predicate, *atom.args))})".lower()
        for atom in problem.task.problem.init
        if atom.predicate.lower() in fluent
    )
    states = [state]
    for action in result.plan:
        effects = ground_effects(domain, action)
        deleted = {e.fact for e in effects if not e.added}
        added = {e.fact for e in effects if e.added}
        state = (state - deleted) | added
        states.append(state)
    return PlanStates(tuple(str(a) for a in result.plan), tuple(states))


def draw_states(
    states: PlanStates, ax: Axes | None = None, *, predicates: Iterable[str] | None = None
) -> Figure:
    """A grid of facts (rows) by plan step (columns): filled where the fact holds, green in the
    column where an action added it, red where the next action deleted it."""
    wanted = None if predicates is None else {p.lower() for p in predicates}
    facts = sorted(
        {f for s in states.states for f in s if wanted is None or f[1:].split()[0] in wanted}
    )
    figure, ax = axes_on(ax, (2 + 0.9 * len(states.states), 1 + 0.28 * len(facts)))
    for column, state in enumerate(states.states):
        added = states.changes(column - 1)[0] if column else frozenset()
        nxt = states.changes(column)[1] if column < len(states.actions) else frozenset()
        for row, fact in enumerate(facts):
            if fact in state:
                colour = "#4c9a5b" if fact in added else "#c0392b" if fact in nxt else "#8a8f98"
                ax.add_patch(_cell(column, row, colour))
    ax.set_xlim(-0.5, len(states.states) - 0.5)
    ax.set_ylim(len(facts) - 0.5, -0.5)
    ax.set_yticks(range(len(facts)), facts, fontsize=7)
    labels = ["initial", *(a if len(a) < 28 else a[:27] + "…" for a in states.actions)]
    ax.set_xticks(range(len(states.states)), labels, rotation=35, ha="right", fontsize=7)
    ax.set_title("fluent facts along the plan (green: just added; red: deleted next)", fontsize=9)
    return figure


def _cell(column: int, row: int, colour: str) -> Rectangle:
    return Rectangle((column - 0.42, row - 0.4), 0.84, 0.8, color=colour)
