"""Reading a task folder: ``world.yaml``, ``domain.pddl``, ``stream.pddl`` and ``task.yaml`` (and,
when it names hooks, ``hooks.py``), every name checked against the others where it is written.

``task.yaml``::

    name: square                                # what policies and demonstrations record
    description: insert the nut onto the peg
    goal: (Inserted nut peg insert-policy)      # PDDL, over the world's bodies
    facts: [(Peg peg)]                          # initial facts beyond the world's
    steps: {default: 100, broad: 200}           # a learned action's step limit, per variant
    classical: {move: move, pick: pick}         # role -> action (default: the role's name)
    predicates: {at_pose: AtPose}               # tamp.execution.Vocabulary (defaults shown)
    objects:
      nut: {grasp_part: handle, grasp_lever: 0.03, picked: true, pick_ignores: [cabinet]}
    fluents:                                    # a fact of this predicate about a fixture
      Closed: {joint: lid_joint, position: 0.0} # puts its joint there, for the planner
    streams: {my-ik: pick}                      # stream -> sampler (tamp.tasks.SAMPLERS)
    conditions:                                 # named conditions (tamp.tasks._conditions)
      on_peg: {position: {of: nut, relative_to: peg, axes: world, x: [-0.03, 0.03]}}
    success: on_peg                             # the task's test, a condition
    learned:                                    # in the order a plan meets them
      insert:
        start:                                  # where the section starts, in the holder's frame
          at: {xyz: [0, 0, 0.1]}                # the held object's frame (hand: carry) or the
          link: base                            # grasp frame (push, pinch); on this link
          height: [0.02, 0.04]                  # sampled this far above it,
          radius: 0.005                         # this far off it,
          yaws: [3.1416]                        # turned by one of these (or symmetry: 4)
          yaw_noise: 0.05                       # and up to this much more
          hand: carry                           # carry (the held object), push or pinch
          standoff: 0.0                         # push/pinch: backed off along the fingers
          fixed_orientation: {rpy: [3.14, 0, 0]}# push: the hand's orientation in the holder's
        outcome: {xyz: [0, 0, -0.09]}           # base frame, kept while the link moves
        streams: {start: sample-pre-insert, outcome: predict-insertion}
        achieves: {(Inserted nut peg insert-policy): on_peg}
        keeps: {}                               # looser tests of achieved facts, for replans

Every error is a `SpecError` (or the PDDL reader's `ParseError`) naming the file, line and
column.
"""

from __future__ import annotations

import importlib.util
import math
import re
import sys
import traceback
from collections.abc import Mapping
from dataclasses import fields
from pathlib import Path
from types import ModuleType
from typing import Any

from tamp.errors import PddlError, SourceLocation, SpecError
from tamp.execution import ROLE_ARITY, ROLES, Vocabulary
from tamp.kinematics import PreActionSpec, yaw_symmetries
from tamp.language import Domain, load_domain, load_streams, parse_problem
from tamp.tasks._conditions import Conditions
from tamp.tasks._definition import DEFAULT_STREAMS, SAMPLERS, Binding, TaskDefinition
from worlds.pose import IDENTITY
from worlds.reader import Node, Reader, read_text
from worlds.spec import WorldSpec, load_world

FILES = ("world.yaml", "domain.pddl", "stream.pddl", "task.yaml")
"""What a task folder holds (and, when its task file names hooks, ``hooks.py``)."""

HANDS = ("carry", "push", "pinch")
VOCABULARY_ARITY = {
    "at_conf": 1,
    "conf": 1,
    "can_move": 0,
    "pose": 2,
    "at_pose": 2,
    "hand_empty": 0,
    "grasp": 2,
    "at_grasp": 2,
    "movable": 1,
    "placement": 2,
}


def read_task(folder: Path) -> TaskDefinition:
    """The task in `folder`."""
    folder = Path(folder)
    if not folder.is_dir():
        raise SpecError(f"{folder}: no such task folder")
    missing = [name for name in FILES if not (folder / name).is_file()]
    if missing:
        raise SpecError(
            f"{folder}: a task folder holds {', '.join(FILES)}; this one lacks {', '.join(missing)}"
        )
    world = load_world(folder / "world.yaml")
    domain = load_domain(folder / "domain.pddl")
    streams = load_streams(str(folder / "stream.pddl"), domain)
    domain = streams.extend(domain)
    file = folder / "task.yaml"
    return _TaskFile(str(file), folder, world, domain, streams).read(read_text(file))


class _TaskFile(Reader):
    def __init__(
        self, file: str, folder: Path, world: WorldSpec, domain: Domain, streams: Any
    ) -> None:
        super().__init__(file)
        self.folder, self.world, self.domain, self.streams = folder, world, domain, streams
        self.predicates = {p.name.lower(): p for p in domain.predicates}
        self.actions = {a.name: a for a in domain.actions}
        self._hooks: ModuleType | None = None

    def read(self, text: str) -> TaskDefinition:
        root = self.parse(text)
        optional = ("description", "facts", "steps", "classical", "predicates", "objects")
        keys = self.mapping(
            root,
            ("name", "goal", "success"),
            (*optional, "fluents", "streams", "conditions", "learned"),
        )
        named = dict(keys["conditions"].value) if "conditions" in keys else {}
        if "conditions" in keys and not isinstance(keys["conditions"].value, dict):
            raise self.fail(keys["conditions"], "expected a mapping from names to conditions")
        conditions = Conditions(self, self.world, named, self.hooks)
        learned = self._learned(keys["learned"], conditions) if "learned" in keys else {}
        vocabulary = self._vocabulary(keys.get("predicates"))
        classical = self._classical(keys.get("classical"), learned)
        objects = self._objects(keys["objects"]) if "objects" in keys else {}
        pre_actions = {name: spec for name, (spec, _, _, _) in learned.items()}
        achievements = {f: t for _, a, _, _ in learned.values() for f, t in a.items()}
        kept = {f: t for _, _, k, _ in learned.values() for f, t in k.items()}
        bindings = self._bindings(keys.get("streams"), learned)
        goal_node = keys["goal"]
        goal = self.text(goal_node)
        facts = tuple(self._fact(n) for n in self._list(keys["facts"])) if "facts" in keys else ()
        self._check_goal(goal_node, goal, facts)
        return TaskDefinition(
            name=self.text(keys["name"]),
            folder=self.folder,
            description=self.text(keys["description"]) if "description" in keys else "",
            world=self.world,
            domain=self.domain,
            streams=self.streams,
            goal=goal,
            facts=facts,
            learned=tuple(learned),
            classical=classical,
            vocabulary=vocabulary,
            pre_actions=pre_actions,
            achievements=achievements,
            kept=kept,
            success_test=conditions.read(keys["success"]),
            fluent_joints=self._fluents(keys["fluents"]) if "fluents" in keys else {},
            bindings=bindings,
            section_steps=self._steps(keys["steps"]) if "steps" in keys else {"default": 100},
            grasp_parts={k: v[0] for k, v in objects.items() if v[0]},
            grasp_levers={k: v[1] for k, v in objects.items() if math.isfinite(v[1])},
            pick_ignores={k: v[2] for k, v in objects.items() if v[2]},
            picked=tuple(k for k, v in objects.items() if v[3]),
        )

    # -- the parts --

    def hooks(self) -> ModuleType | None:
        """The folder's hooks.py, imported once (None without one)."""
        path = self.folder / "hooks.py"
        if self._hooks is None and path.is_file():
            name = f"tamp_task_hooks_{abs(hash(str(path.resolve())))}"
            spec = importlib.util.spec_from_file_location(name, path)
            assert spec is not None and spec.loader is not None
            module = importlib.util.module_from_spec(spec)
            try:
                spec.loader.exec_module(module)
            except Exception as error:
                frames = [
                    f for f in traceback.extract_tb(error.__traceback__) if f.filename == str(path)
                ]
                line = frames[-1].lineno if frames and frames[-1].lineno else 1
                message = f"hooks.py cannot be imported: {type(error).__name__}: {error}"
                raise SpecError(message, SourceLocation(str(path), line, 1)) from None
            sys.modules.setdefault(name, module)
            self._hooks = module
        return self._hooks

    def _list(self, node: Node) -> list[Node]:
        if not isinstance(node.value, list):
            raise self.fail(node, "expected a list")
        return list(node.value)

    def _fact(self, node: Node) -> str:
        """A ground fact ``(Predicate arg ...)`` over the world's bodies and the domain's
        constants, as written."""
        text = self.text(node)
        match = re.fullmatch(r"\(\s*([^\s()]+)((?:\s+[^\s()]+)*)\s*\)", text)
        if match is None:
            raise self.fail(node, f"expected a fact '(Predicate arg ...)', found {text!r}")
        predicate, args = match.group(1), match.group(2).split()
        declared = self.predicates.get(predicate.lower())
        if declared is None:
            raise self.fail(node, f"predicate '{predicate}' is not declared in domain.pddl")
        if len(args) != declared.arity:
            raise self.fail(
                node, f"'{predicate}' takes {declared.arity} argument(s), {len(args)} given"
            )
        known = {b.name for b in self.world.bodies} | {c.name for c in self.domain.constants}
        for arg in args:
            if arg not in known:
                raise self.fail(node, f"'{arg}' is neither a body of world.yaml nor a constant")
        return text

    def _check_goal(self, node: Node, goal: str, facts: tuple[str, ...]) -> None:
        """The goal must parse as a formula over the world's bodies (the problem's objects)."""
        objects = " ".join(b.name for b in self.world.bodies)
        text = f"(define (problem check) (:domain {self.domain.name}) (:objects {objects}) (:init {' '.join(facts)}) (:goal {goal}))"
        try:
            parse_problem(text, self.domain, "<goal>")
        except PddlError as error:
            raise self.fail(node, f"the goal does not read: {error.message}") from None

    def _vocabulary(self, node: Node | None) -> Vocabulary:
        names = [f.name for f in fields(Vocabulary)]
        keys = self.mapping(node, (), names) if node is not None else {}
        vocabulary = Vocabulary(**{k: self.text(v) for k, v in keys.items()})
        if vocabulary.unknown_conf not in {c.name for c in self.domain.constants}:
            message = (
                f"domain.pddl declares no constant '{vocabulary.unknown_conf}', the configuration a"
                " learned action ends in (predicates: unknown_conf)"
            )
            where = keys.get("unknown_conf")
            raise self.fail(where, message) if where else SpecError(message, None)
        for role, arity in VOCABULARY_ARITY.items():
            name = getattr(vocabulary, role)
            declared = self.predicates.get(name.lower())
            if declared is not None and declared.arity != arity:
                where = keys.get(role)
                message = f"predicate '{name}' ({role}) takes {arity} argument(s) here, {declared.arity} in domain.pddl"
                raise self.fail(where, message) if where else SpecError(message, declared.location)
        return vocabulary

    def _classical(self, node: Node | None, learned: Mapping[str, Any]) -> dict[str, str]:
        keys = self.mapping(node, (), ROLES) if node is not None else {}
        roles: dict[str, str] = {}
        for role in ROLES:
            name = self.text(keys[role]) if role in keys else role
            action = self.actions.get(name)
            if action is None:
                if role in keys:
                    raise self.fail(keys[role], f"domain.pddl has no action '{name}'")
                continue
            if len(action.parameters) != ROLE_ARITY[role]:
                message = (
                    f"action '{name}' ({role}) takes {len(action.parameters)} parameter(s); the"
                    f" {role} role reads {ROLE_ARITY[role]} (tamp.execution.ROLES)"
                )
                raise SpecError(message, action.location)
            roles[name] = role
        for action in self.domain.actions:
            if action.name not in roles and action.name not in learned:
                raise SpecError(
                    f"action '{action.name}' is neither classical ({', '.join(ROLES)}, or"
                    " 'classical' in task.yaml) nor a learned action of task.yaml",
                    action.location,
                )
        return roles

    def _learned(
        self, node: Node, conditions: Conditions
    ) -> dict[str, tuple[PreActionSpec, dict[str, Any], dict[str, Any], dict[str, str]]]:
        result = {}
        for name, child in self.named(node, lambda n, c: (n, c)):
            if name not in self.actions:
                raise SpecError(
                    f"learned action '{name}' is not an action of domain.pddl",
                    child.location,
                    child.path,
                )
            keys = self.mapping(child, ("start",), ("outcome", "streams", "achieves", "keeps"))
            spec = self._start(keys["start"], keys.get("outcome"))
            streams = (
                self.mapping(keys["streams"], (), ("start", "outcome")) if "streams" in keys else {}
            )
            adds = self._adds(name)
            achieves = self._achieved(keys.get("achieves"), conditions, name, adds)
            keeps = self._achieved(keys.get("keeps"), conditions, name, adds)
            for fact in keeps:
                if fact not in achieves:
                    raise self.fail(
                        keys["keeps"], f"{fact} is kept but not among the facts achieved"
                    )
            result[name] = (spec, achieves, keeps, {k: self.text(v) for k, v in streams.items()})
        return result

    def _adds(self, action: str) -> set[str]:
        """The predicates (lower case) `action` adds."""
        from tamp.language import AddEffect, ConjunctiveEffect

        found: set[str] = set()

        def walk(effect: Any) -> None:
            if isinstance(effect, AddEffect):
                found.add(effect.atom.predicate.lower())
            elif isinstance(effect, ConjunctiveEffect):
                for part in effect.effects:
                    walk(part)

        walk(self.actions[action].effect)
        return found

    def _achieved(
        self, node: Node | None, conditions: Conditions, action: str, adds: set[str]
    ) -> dict[str, Any]:
        if node is None:
            return {}
        if not isinstance(node.value, dict):
            raise self.fail(node, "expected a mapping from facts to conditions")
        result = {}
        for fact_text, condition in node.value.items():
            fact_node = Node(fact_text, condition.location, condition.path)
            fact = self._fact(fact_node)
            predicate = fact.strip("() ").split()[0]
            if predicate.lower() not in adds:
                raise self.fail(fact_node, f"action '{action}' does not add '{predicate}' facts")
            result[fact] = conditions.read(condition)
        return result

    def _start(self, node: Node, outcome: Node | None) -> PreActionSpec:
        optional = ("at", "link", "height", "radius", "yaws", "symmetry", "yaw_noise", "hand")
        keys = self.mapping(node, (), (*optional, "standoff", "fixed_orientation"))
        hand = self.text(keys["hand"]) if "hand" in keys else "carry"
        if hand not in HANDS:
            raise self.fail(keys["hand"], f"hand: one of {', '.join(HANDS)}")
        if "yaws" in keys and "symmetry" in keys:
            raise self.fail(node, "give yaws or symmetry, not both")
        yaws: tuple[float, ...] = (0.0,)
        if "yaws" in keys:
            yaws = tuple(self.number(n) for n in self._list(keys["yaws"])) or (0.0,)
        elif "symmetry" in keys:
            order = self.number(keys["symmetry"])
            if order < 1 or order != int(order):
                raise self.fail(keys["symmetry"], "symmetry: a whole number of turns, at least 1")
            yaws = yaw_symmetries(int(order))
        standoff = self.number(keys["standoff"]) if "standoff" in keys else 0.0
        if standoff < 0 or (standoff and hand == "carry"):
            raise self.fail(keys["standoff"], "standoff: at least 0, and 0 for hand: carry")
        defaults = PreActionSpec()
        return PreActionSpec(
            X_HT=self.pose(keys["at"]) if "at" in keys else IDENTITY,
            height=self.interval(keys["height"]) if "height" in keys else defaults.height,
            radius=self.number(keys["radius"]) if "radius" in keys else defaults.radius,
            yaws=yaws,
            yaw_noise=self.number(keys["yaw_noise"]) if "yaw_noise" in keys else defaults.yaw_noise,
            link=self.text(keys["link"]) if "link" in keys else "base",
            outcome=self.pose(outcome) if outcome is not None else None,
            holding=hand == "carry",
            pinch=hand == "pinch",
            standoff=standoff,
            base_rotation=self.pose(keys["fixed_orientation"])
            if "fixed_orientation" in keys
            else None,
        )

    def _bindings(
        self, node: Node | None, learned: Mapping[str, tuple[Any, Any, Any, dict[str, str]]]
    ) -> dict[str, Binding]:
        declared = {s.name: s for s in self.streams.streams}
        bindings: dict[str, Binding] = {
            name: Binding(kind) for name, kind in DEFAULT_STREAMS.items() if name in declared
        }
        where: dict[str, Node] = {}
        keys = dict(node.value) if node is not None and isinstance(node.value, dict) else {}
        if node is not None and not isinstance(node.value, dict):
            raise self.fail(node, "expected a mapping from streams to samplers")
        for stream, child in keys.items():
            kind = self.text(child)
            if kind not in SAMPLERS:
                raise self.fail(
                    child, f"unknown sampler '{kind}'; the samplers: {', '.join(SAMPLERS)}"
                )
            bindings[stream], where[stream] = Binding(kind), child
        for action, (_, _, _, streams) in learned.items():
            for kind, stream in streams.items():
                bindings[stream] = Binding(kind, action)
        for stream, binding in bindings.items():
            if stream not in declared:
                location = where[stream].location if stream in where else None
                raise SpecError(
                    f"stream '{stream}' is bound but stream.pddl declares no such stream", location
                )
            inputs = len(declared[stream].inputs)
            wanted = self._inputs(binding, learned)
            if inputs != wanted:
                raise SpecError(
                    f"stream '{stream}' has {inputs} input(s); its binding ({binding.kind}"
                    f"{' of ' + binding.action if binding.action else ''}) takes {wanted}",
                    declared[stream].location,
                )
        for name, stream in declared.items():
            if name not in bindings and not stream.rule:  # the planner binds rules
                raise SpecError(
                    f"stream '{name}' has no binding: name its sampler under 'streams' in"
                    f" task.yaml ({', '.join(SAMPLERS)}), or a learned action's start or outcome",
                    stream.location,
                )
        if self.streams.functions or self.streams.predicates:
            other = (*self.streams.functions, *self.streams.predicates)[0]
            raise SpecError(
                f"'{other.name}': a robot task's streams bind to samplers; cost functions and"
                " external predicates are for task folders with a streams.py",
                other.location,
            )
        return bindings

    def _inputs(self, binding: Binding, learned: Mapping[str, tuple[Any, ...]]) -> int:
        if binding.kind == "start":
            return 4 if learned[binding.action][0].holding else 2
        if binding.kind == "outcome":
            if learned[binding.action][0].outcome is None:
                return -1  # refused below: the action moves no object
            return 3
        return SAMPLERS[binding.kind]

    def _objects(self, node: Node) -> dict[str, tuple[str, float, tuple[str, ...], bool]]:
        result = {}
        movable = {b.name: b for b in self.world.objects}
        fixtures = {b.name for b in self.world.fixtures}
        for name, child in self.named(node, lambda n, c: (n, c)):
            if name not in movable:
                raise SpecError(
                    f"'{name}' is not a movable object of world.yaml ({', '.join(movable)})",
                    child.location,
                    child.path,
                )
            keys = self.mapping(child, (), ("grasp_part", "grasp_lever", "picked", "pick_ignores"))
            part = self.text(keys["grasp_part"]) if "grasp_part" in keys else ""
            parts = {p.name for link in movable[name].links for p in link.parts if p.name}
            if part and part not in parts:
                raise self.fail(
                    keys["grasp_part"],
                    f"'{name}' has no part '{part}' ({', '.join(sorted(parts)) or 'no named parts'})",
                )
            lever = self.positive(keys["grasp_lever"]) if "grasp_lever" in keys else math.inf
            picked = keys["picked"].value if "picked" in keys else False
            if not isinstance(picked, bool):
                raise self.fail(keys["picked"], "expected true or false")
            ignores = (
                tuple(self.text(n) for n in self._list(keys["pick_ignores"]))
                if "pick_ignores" in keys
                else ()
            )
            for ignored in ignores:
                if ignored not in fixtures:
                    raise self.fail(
                        keys["pick_ignores"], f"'{ignored}' is not a fixture of world.yaml"
                    )
            result[name] = (part, lever, ignores, picked)
        return result

    def _fluents(self, node: Node) -> dict[str, tuple[str, float]]:
        joints = {f"{link.name}_joint" for body in self.world.fixtures for link in body.links[1:]}
        result = {}
        for predicate, child in self.named(node, lambda n, c: (n, c)):
            if predicate.lower() not in self.predicates:
                raise SpecError(
                    f"predicate '{predicate}' is not declared in domain.pddl",
                    child.location,
                    child.path,
                )
            keys = self.mapping(child, ("joint", "position"))
            joint = self.text(keys["joint"])
            if joint not in joints:
                raise self.fail(
                    keys["joint"],
                    f"no fixture of world.yaml has a joint '{joint}' ({', '.join(sorted(joints)) or 'none'})",
                )
            result[predicate.lower()] = (joint, self.number(keys["position"]))
        return result

    def _steps(self, node: Node) -> dict[str, int]:
        if isinstance(node.value, int | float) and not isinstance(node.value, bool):
            return {"default": self._count(node)}
        keys = self.mapping(node, (), ("default", *self.world.variants))
        return {variant: self._count(child) for variant, child in keys.items()}

    def _count(self, node: Node) -> int:
        value = self.number(node)
        if value < 1 or value != int(value):
            raise self.fail(node, "expected a whole number of steps, at least 1")
        return int(value)
