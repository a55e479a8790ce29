"""A trained policy for one learned action, as deployed: the network with its normalisation and
observation spec, saved to and loaded from one file (``<action>.pt``), and registered as the
skill of its action.

    policy = TrainedPolicy.load("runs/square/insert.pt", action="insert")
    policy.register(registry)             # tamp run square --skills runs/square does this
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
from numpy.typing import NDArray

from learning.features import Normalizer, stack_history
from learning.network import GaussianPolicyNet, NetworkConfig
from learning.seeds import SeedRanges
from skills.control import ACTION_DIM
from skills.observation import Observation, ObservationSpec
from skills.registry import SkillRegistry
from skills.section import Section
from skills.skill import Policy
from tamp.errors import SkillError
from tamp.execution import RobotTask
from worlds.pybullet_world import PyBulletWorld

INPUT_CLIP = 10.0
"""Normalised inputs are clipped to +-this (standard deviations of the demos)."""

FORMAT = "spire-tamp policy 1"
"""Written into every policy file; a file without it is not one of ours."""


@dataclass
class TrainedPolicy:
    task: str
    action: str
    spec: ObservationSpec
    observations: Normalizer
    actions: Normalizer
    network: GaussianPolicyNet
    history: int = 0
    """Past observation changes the network sees after the observation (`stack_history`)."""
    sample: bool = True
    """As a skill, draw each action from the Gaussian (seeded by the episode) rather than take
    its mean."""
    residual: GaussianPolicyNet | None = None
    """An RL residual (`tamp train rl --residual`): its mean is added to the network's."""
    action_std: float | None = None
    """The standard deviation (in action units) the actions are drawn with; None: the
    network's own (BC). An RL actor has no trained deviation: it acts with its mean (0)."""
    seeds: SeedRanges = field(default_factory=SeedRanges)
    """The episode seeds this policy, and those it was finetuned from, were trained and
    selected on (`learning.seeds`): an evaluation on any of them is refused."""

    @classmethod
    def create(
        cls,
        task: str,
        action: str,
        spec: ObservationSpec,
        observations: Normalizer,
        actions: Normalizer,
        config: NetworkConfig,
        history: int = 0,
    ) -> TrainedPolicy:
        image = spec.image_size if spec.camera is not None else None
        network = GaussianPolicyNet(len(observations.mean), ACTION_DIM, config, image)
        return cls(task, action, spec, observations, actions, network, history)

    def inputs(self, recent: Sequence[Observation]) -> tuple[torch.Tensor, torch.Tensor | None]:
        """The network's inputs (a batch of one) for the section's observations so far (the
        last `history` + 1 are used; the newest last)."""
        frames = np.stack([self.spec.flatten(o) for o in recent[-(self.history + 1) :]])
        features = stack_history(frames, self.history)[-1]
        # Beyond 10 standard deviations is off the demos: a feature the demos barely varied
        # (the gripper holding a nut) would otherwise enter at thousands.
        normalised = np.clip(self.observations.apply(features), -INPUT_CLIP, INPUT_CLIP)
        low_dim = torch.from_numpy(normalised)[None]
        images = None
        if self.spec.camera is not None:
            image = np.asarray(recent[-1][f"{self.spec.camera}_image"])
            images = torch.from_numpy(image)[None]
        return low_dim, images

    def act(
        self, recent: Sequence[Observation], rng: np.random.Generator | None = None
    ) -> NDArray[np.float64]:
        """The action after the section's observations `recent` (the newest last), clipped to
        the action box: drawn from the policy's Gaussian with `rng`, else its mean."""
        inputs = self.inputs(recent)
        with torch.no_grad():
            mean, log_std = self.network(*inputs)
            if self.residual is not None:
                mean = mean + self.residual(*inputs)[0]
        z = mean[0].numpy()
        if rng is not None and self.action_std is None:
            z = z + np.exp(log_std[0].numpy()) * rng.standard_normal(z.shape)
        action = self.actions.invert(z).astype(np.float64)
        if rng is not None and self.action_std is not None:
            action = action + self.action_std * rng.standard_normal(action.shape)
        return np.clip(action, -1.0, 1.0)

    def skill_policy(self, section: Section) -> Policy:
        return _Deployed(self)

    def register(self, registry: SkillRegistry) -> None:
        """Make this policy the skill of its learned action in `registry`."""
        registry.register(self.action, self.skill_policy, self.spec)

    def state(self) -> dict[str, Any]:
        """Everything `load` needs, as plain types and tensors (loadable with weights_only)."""
        return {
            "format": FORMAT,
            "task": self.task,
            "action": self.action,
            "spec": {
                "objects": list(self.spec.objects),
                "camera": self.spec.camera,
                "image_size": self.spec.image_size,
                "relative": self.spec.relative,
            },
            "observations": self.observations.to_dict(),
            "actions": self.actions.to_dict(),
            "network": self.network.config.to_dict(),
            "history": self.history,
            "weights": self.network.state_dict(),
            "residual": None if self.residual is None else self.residual.state_dict(),
            "action_std": self.action_std,
            "seeds": self.seeds.to_json(),
        }

    @classmethod
    def from_state(cls, state: dict[str, Any]) -> TrainedPolicy:
        spec = ObservationSpec(
            tuple(state["spec"]["objects"]),
            state["spec"]["camera"],
            state["spec"]["image_size"],
            bool(state["spec"].get("relative", False)),  # absent from policies before 2026-12-18
        )
        policy = cls.create(
            state["task"],
            state["action"],
            spec,
            Normalizer.from_dict(state["observations"]),
            Normalizer.from_dict(state["actions"]),
            NetworkConfig(**state["network"]),
            int(state["history"]),
        )
        policy.network.load_state_dict(state["weights"])
        policy.network.eval()
        if state.get("residual") is not None:
            policy.residual = policy.make_residual()
            policy.residual.load_state_dict(state["residual"])
            policy.residual.eval()
        policy.action_std = state.get("action_std")
        policy.seeds = SeedRanges.from_json(state.get("seeds"))
        return policy

    def make_residual(self) -> GaussianPolicyNet:
        """A network shaped like this one whose mean starts at exactly zero."""
        image = self.spec.image_size if self.spec.camera is not None else None
        residual = GaussianPolicyNet(
            len(self.observations.mean), ACTION_DIM, self.network.config, image
        )
        torch.nn.init.zeros_(residual.mean.weight)
        torch.nn.init.zeros_(residual.mean.bias)
        return residual

    def nonfinite(self) -> str:
        """What of the policy is not finite ("" if all is): the weights of a run whose loss
        diverged, say, which must never be saved or deployed."""
        for name, normalizer in (("observations", self.observations), ("actions", self.actions)):
            if not (np.isfinite(normalizer.mean).all() and np.isfinite(normalizer.std).all()):
                return f"its {name} normalisation"
        networks = [("network", self.network)]
        if self.residual is not None:
            networks.append(("residual", self.residual))
        for label, network in networks:
            for key, tensor in network.state_dict().items():
                if tensor.is_floating_point() and not torch.isfinite(tensor).all():
                    return f"its {label}'s {key}"
        return ""

    def save(self, path: Path | str) -> None:
        """Write the policy to `path` atomically (a reader never sees half a file); a policy
        with anything not finite is refused, and nothing is written."""
        bad = self.nonfinite()
        if bad:
            raise SkillError(f"{path}: not saved: {bad} is not finite")
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        partial = path.with_name(path.name + ".partial")
        torch.save(self.state(), partial)
        os.replace(partial, path)

    @classmethod
    def load(
        cls, path: Path | str, *, action: str | None = None, task: str | None = None
    ) -> TrainedPolicy:
        """The policy in `path`; with `action` (and `task`) given, it must have been trained for
        that action (of that task)."""
        path = Path(path)
        if not path.is_file():
            raise SkillError(f"{path}: no such policy file")
        try:
            state = torch.load(path, weights_only=True)
        except Exception as error:  # torch's own words, less its advice on weights_only
            first = str(error).strip().splitlines()[0] if str(error).strip() else ""
            if first.startswith("Weights only load failed"):
                first = "it holds objects other than tensors and plain values"
            raise SkillError(
                f"{path}: not a policy file (torch cannot read it: {first[:200]})"
            ) from None
        if not isinstance(state, dict) or state.get("format") != FORMAT:
            raise SkillError(f"{path}: not a policy file of this stack (no '{FORMAT}' marker)")
        if action is not None and state.get("action") != action:
            raise SkillError(
                f"{path}: this policy was trained for learned action '{state['action']}' "
                f"of task {state['task']!r}, not for '{action}'"
            )
        if task is not None and state.get("task") != task:
            raise SkillError(
                f"{path}: this policy was trained on task {state['task']!r}, not {task!r} "
                "(its observations have that task's layout)"
            )
        try:
            policy = cls.from_state(state)
        except Exception as error:  # whatever a damaged state makes the decoding raise
            text = str(error).strip().splitlines()[0] if str(error).strip() else ""
            raise SkillError(
                f"{path}: a damaged policy file ({type(error).__name__}: {text[:200]})"
            ) from None
        bad = policy.nonfinite()
        if bad:
            raise SkillError(f"{path}: a damaged policy file: {bad} is not finite")
        return policy


class _Deployed:
    """A trained policy as a skill's `Policy`: it reads the observation only."""

    def __init__(self, policy: TrainedPolicy) -> None:
        self.policy = policy
        self.recent: list[Observation] = []
        self.rng = np.random.default_rng(0)

    def reset(self, section: Section, rng: np.random.Generator) -> None:
        self.recent = []
        self.rng = rng

    def act(self, observation: Observation, world: PyBulletWorld) -> NDArray[np.float64]:
        kept = self.recent[-self.policy.history :] if self.policy.history else []
        self.recent = [*kept, observation]
        return self.policy.act(self.recent, self.rng if self.policy.sample else None)


def load_skills(
    folder: Path | str, definition: RobotTask, fill: SkillRegistry | None = None
) -> SkillRegistry:
    """A registry with the policies in `folder` (``<action>.pt``, one per learned action of
    the task). A learned action without one takes its skill from `fill` if given; else it is an
    error that names the missing actions."""
    folder = Path(folder)
    if not folder.is_dir():
        raise SkillError(f"{folder}: no such folder of trained policies")
    task, learned = definition.name, definition.learned
    registry = SkillRegistry()
    missing: list[str] = []
    for action in learned:
        path = folder / f"{action}.pt"
        if path.is_file():
            TrainedPolicy.load(path, action=action, task=task).register(registry)
        elif fill is not None:
            skill = fill.learned(action)
            registry.register(action, skill.policy, skill.observation, skill.control)
        else:
            missing.append(action)
    if missing:
        raise SkillError(
            f"{folder}: no trained policy for learned action(s) {', '.join(missing)} of task "
            f"{task!r} (expected {', '.join(f'{a}.pt' for a in missing)}; train with "
            f"`tamp train bc {task} --action NAME --out {folder}`)"
        )
    return registry
