"""Which actions apply in a state, without testing every action.

Each action is filed under one of its positive precondition facts, the one that fewest other
actions need (a fact like ``(ontable a)`` rather than ``(handempty)``), so a state only tests the
actions filed under its true facts.
"""

from __future__ import annotations

from collections import Counter

from tamp.grounding import GroundTask, bits


class SuccessorGenerator:
    def __init__(self, task: GroundTask) -> None:
        uses = Counter(fact for action in task.actions for fact in bits(action.pre_pos))
        self._always: list[tuple[int, int, int]] = []
        by_fact: dict[int, list[tuple[int, int, int]]] = {}
        for index, action in enumerate(task.actions):
            entry = (index, action.pre_pos, action.pre_neg)
            facts = list(bits(action.pre_pos))
            if not facts:
                self._always.append(entry)
                continue
            key = min(facts, key=lambda fact: (uses[fact], fact))
            by_fact.setdefault(key, []).append(entry)
        self._keys = 0
        for fact in by_fact:
            self._keys |= 1 << fact
        self._by_fact = by_fact

    def __call__(self, extended_state: int) -> list[int]:
        """The indices of the actions applicable in `extended_state` (derived facts set)."""
        result = [
            index
            for index, pos, neg in self._always
            if extended_state & pos == pos and not extended_state & neg
        ]
        by_fact = self._by_fact
        for fact in bits(extended_state & self._keys):
            for index, pos, neg in by_fact[fact]:
                if extended_state & pos == pos and not extended_state & neg:
                    result.append(index)
        return result
