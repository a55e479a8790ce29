"""Where a fluent stream is known to fail: the optimistic problem stops using it there.

A fluent stream's optimistic instance stands for all states, but its real instances are per
state, and one may fail in a state where another succeeds (PDDLStream's advanced/fluent: b1 can
be picked only once b2 is off the table). A real instance that has given nothing is recorded with
its state's fluent facts (`SolveContext.blocked`); the optimistic domain then derives
``(#blocked-STREAM inputs...)`` wherever all of one such state's facts hold, and every action
whose precondition uses a fact the stream certifies requires it not to. The next optimistic plan
takes the action in another state, or not at all. Without this the same plan came back after
every failure, and the instance's rising complexity carried it off to the complexity limit: a
solvable problem was reported infeasible. (PDDLStream blocks failed fluent instances the same way,
with its ``~stream-negative`` facts.)
"""

from __future__ import annotations

from dataclasses import replace

from tamp.language import (
    EQUALITY,
    Action,
    And,
    Atom,
    Axiom,
    Formula,
    Not,
    Predicate,
    StreamDeclaration,
    Task,
)

PREFIX = "#blocked-"


def blocked_task(
    task: Task,
    streams: tuple[StreamDeclaration, ...],
    blocked: dict[tuple[str, tuple[str, ...]], set[frozenset[tuple[str, ...]]]],
) -> Task:
    """`task` with the recorded failures of fluent streams forbidden (see the module docstring)."""
    if not blocked:
        return task
    by_name = {s.name: s for s in streams}
    failing = {name for name, _ in blocked}
    axioms = []
    for (name, inputs), states in sorted(blocked.items()):
        stream = by_name[name]
        head = Predicate(PREFIX + name, stream.inputs)
        for facts in sorted(states, key=sorted):
            equalities = [
                Atom(EQUALITY, (p.name, value))
                for p, value in zip(stream.inputs, inputs, strict=True)
            ]
            body = And((*equalities, *(Atom(f[0], tuple(f[1:])) for f in sorted(facts))))
            axioms.append(Axiom(head, body))
    certifiers = {
        atom.predicate: (stream, atom)
        for stream in streams
        if stream.name in failing
        for atom in stream.certified
    }
    domain = task.domain
    heads = tuple(Predicate(PREFIX + n, by_name[n].inputs) for n in sorted(failing))
    return Task(
        replace(
            domain,
            predicates=domain.predicates + heads,
            actions=tuple(_forbid(a, certifiers) for a in domain.actions),
            axioms=domain.axioms + tuple(axioms),
        ),
        task.problem,
    )


def _forbid(action: Action, certifiers: dict[str, tuple[StreamDeclaration, Atom]]) -> Action:
    """`action` requiring, for each fact of its precondition that a failing fluent stream
    certifies, that the stream is not blocked for the fact's inputs."""
    conjuncts = (
        action.precondition.operands
        if isinstance(action.precondition, And)
        else (action.precondition,)
    )
    extra: list[Formula] = []
    for conjunct in conjuncts:
        if not isinstance(conjunct, Atom) or conjunct.predicate not in certifiers:
            continue
        stream, template = certifiers[conjunct.predicate]
        position = {term: i for i, term in enumerate(template.args)}
        if not all(p.name in position for p in stream.inputs):
            continue  # the fact does not say the stream's inputs: nothing to match
        inputs = tuple(conjunct.args[position[p.name]] for p in stream.inputs)
        extra.append(Not(Atom(PREFIX + stream.name, inputs)))
    if not extra:
        return action
    return replace(action, precondition=And((*conjuncts, *extra)))
