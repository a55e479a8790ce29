"""The actor-critic of RL finetuning, in the DrQ-v2 style: a deterministic actor explored with a
scheduled Gaussian standard deviation (or the BC policy's own, `AgentConfig.noise`), twin critics with a slowly tracking target, n-step
returns; anchored to a BC policy (SPIRE) by warm starting and a KL penalty.

The actor acts in the BC policy's space: it reads the BC policy's input features (normalised
observation and its last changes) and its mean is a normalised action, mapped to the 7-D action
by the BC normalisation. Three ways to start:

- ``init``: the actor is a copy of the BC network, finetuned (the paper's initialisation);
- ``residual``: the BC network stays fixed and a residual network, whose mean starts at exactly
  zero, is added to its mean (the paper's residual policy);
- ``scratch``: a fresh network, no BC (the Plan-Seq-Learn-style baseline), on unnormalised
  observations.

The actor loss is DrQ-v2's, -min(Q1, Q2)(s, a) with a = clip(mu + clip(sigma eps)), plus
a penalty on a mean outside the action box (the actor is not tanh-squashed, to start exactly at
the BC policy), plus alpha * KL(pi_theta || pi_BC), pi_theta = N(mu, sigma^2) with the scheduled sigma and pi_BC the BC
policy's Gaussian (both in action units); with a fixed sigma its gradient pulls mu towards the
BC mean, each dimension weighted by the inverse of the BC variance.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from numpy.typing import NDArray
from torch import nn

from learning.features import Normalizer
from learning.network import GaussianPolicyNet, NetworkConfig
from learning.policy import TrainedPolicy
from learning.rl.replay import Batch
from skills.control import ACTION_DIM
from skills.observation import ObservationSpec
from tamp.errors import require

MODES = ("init", "residual", "scratch")
NOISES = ("schedule", "bc")


@dataclass(frozen=True)
class AgentConfig:
    mode: str = "residual"
    """``init`` (the actor starts as the BC network), ``residual`` (a residual on the fixed
    BC mean) or ``scratch`` (no BC)."""
    kl_alpha: float = 0.05
    """Weight of KL(pi_theta || pi_BC) in the actor loss (0: no anchor)."""
    lr: float = 1e-4
    """Adam's learning rate, of the actor and of the critics."""
    discount: float = 0.95
    """The paper's is 0.99. Under the sparse reward a step saved is worth 1 - discount of the
    return: at 0.99 the finetuned Square policy stayed at BC's 18 steps in 20,000 frames, at
    0.95 it fell to 14.5 (docs/experiments.md, rl-square-discount)."""
    nstep: int = 3
    """Steps of the returns the critics learn from."""
    batch_size: int = 256
    """Transitions per update."""
    critic_hidden: int = 256
    """Units of the critics' two hidden layers (the paper's 1024 is for image features on a
    GPU; 256 serves low-dimensional observations on a CPU)."""
    actor_hidden: int = 256
    """Hidden units of a ``scratch`` actor (a warm-started one has the BC network's shape)."""
    critic_warmup: int = 0
    """Updates that train the critics only, before the actor starts moving: a warm-started
    actor would otherwise follow the gradient of a critic that has not yet seen a return."""
    bounded_values: bool = True
    """Clip the bootstrapped values of the critics' targets to [0, 1], the range of every
    return under the sparse reward (1 once, when the effects hold, and the section ends).
    Unclipped (DrQ-v2), the twin minimum's underestimate compounds where rewards are rare:
    on Three Piece place-on the mean Q fell to -0.2 within 8000 frames."""
    tau: float = 0.01
    """Rate at which the target critics track the critics."""
    std_start: float = 0.05
    std_end: float = 0.02
    std_frames: int = 50_000
    """The exploration standard deviation (action units) falls linearly from `std_start` to
    `std_end` over these frames (DrQ-v2's 1.0 to 0.1 from scratch; around a BC policy 0.2
    already halved Square's success before any update)."""
    noise: str = "schedule"
    """How the actor explores and how the finetuned policy then acts. ``schedule``: around the
    actor's mean with the scheduled deviation below, deployed as its mean (DrQ-v2's). ``bc``:
    with the BC policy's own deviation in each state, in training and deployed, as BC acts.
    Coffee's BC close acting with its mean closed 35 of 49 lids, drawing as BC does 46: a
    finetuned mean starts from the weaker policy."""
    std_clip: float = 0.3
    """Exploration noise is clipped to this in the losses (DrQ-v2's stddev_clip)."""
    kl_std_floor: float = 0.3
    """The BC policy's standard deviation is taken as at least this in the KL. BC fitted on
    scripted experts is nearly deterministic (0.002 on Square), and the KL's 1 / sigma_BC^2
    would pin the actor to it whatever alpha. At 0.05, alpha = 0.05 priced moving Square's
    descent from BC's -0.5 to -1 (half the steps) at 2.5, against a return of at most 1."""

    def __post_init__(self) -> None:
        require(self.mode in MODES, self, "mode", f"one of {', '.join(MODES)}")
        require(self.noise in NOISES, self, "noise", f"one of {', '.join(NOISES)}")
        scratch = self.mode == "scratch"
        require(
            not (scratch and self.noise == "bc"),
            self,
            "noise",
            "not 'bc' for RL from scratch, which has no BC deviation to explore with",
        )
        require(
            not (scratch and self.kl_alpha > 0),
            self,
            "kl_alpha",
            "0 for RL from scratch, which has no BC policy to stay near",
        )
        for option in ("kl_alpha", "critic_warmup", "std_start", "std_end", "std_clip"):
            require(getattr(self, option) >= 0, self, option, "not negative")
        for option in ("lr", "kl_std_floor"):
            require(getattr(self, option) > 0, self, option, "positive")
        require(0 < self.tau <= 1, self, "tau", "in (0, 1]")
        require(0 < self.discount <= 1, self, "discount", "in (0, 1]")
        for option in ("nstep", "batch_size", "critic_hidden", "actor_hidden", "std_frames"):
            require(getattr(self, option) >= 1, self, option, "at least 1")

    def std(self, frame: int) -> float:
        fraction = min(1.0, frame / self.std_frames)
        return self.std_start + fraction * (self.std_end - self.std_start)


class TwinCritic(nn.Module):
    def __init__(self, features: int, hidden: int) -> None:
        super().__init__()

        def head() -> nn.Sequential:
            return nn.Sequential(
                nn.Linear(features + ACTION_DIM, hidden),
                nn.LayerNorm(hidden),
                nn.Tanh(),
                nn.Linear(hidden, hidden),
                nn.ReLU(),
                nn.Linear(hidden, 1),
            )

        self.q1, self.q2 = head(), head()

    def forward(self, x: torch.Tensor, a: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        xa = torch.cat([x, a], dim=-1)
        return self.q1(xa).squeeze(-1), self.q2(xa).squeeze(-1)


class Agent:
    def __init__(
        self,
        config: AgentConfig,
        reference: TrainedPolicy | None,
        spec: ObservationSpec,
        features: int,
        task: str,
        action: str,
        history: int,
        seed: int = 0,
    ) -> None:
        """`reference`: the BC policy (None for ``scratch``); `features`: the input size."""
        if config.mode != "scratch" and reference is None:
            raise ValueError(f"mode {config.mode!r} needs a BC policy to start from")
        if spec.camera is not None:
            raise ValueError(
                "RL finetuning reads low-dimensional observations only; this policy observes "
                f"the {spec.camera} camera"
            )
        self.config, self.reference = config, reference
        with torch.random.fork_rng():  # initialisation seeded without touching the caller's RNG
            torch.manual_seed(seed)
            if reference is not None:
                observations, actions = reference.observations, reference.actions
                self.base: GaussianPolicyNet | None = reference.network
                self.base.requires_grad_(False)
                if config.mode == "init":
                    self.actor = copy.deepcopy(reference.network).requires_grad_(True)
                else:
                    self.actor = reference.make_residual()
            else:
                observations = Normalizer(
                    np.zeros(features, np.float32), np.ones(features, np.float32)
                )
                actions = Normalizer(
                    np.zeros(ACTION_DIM, np.float32), np.ones(ACTION_DIM, np.float32)
                )
                self.base = None
                self.actor = GaussianPolicyNet(
                    features, ACTION_DIM, NetworkConfig(hidden=config.actor_hidden)
                )
            self.critic = TwinCritic(features, config.critic_hidden)
        self.critic_target = copy.deepcopy(self.critic).requires_grad_(False)
        self.policy = TrainedPolicy(
            task, action, spec, observations, actions, self._deployed_network(), history
        )
        if reference is not None:  # what it was trained and selected on stays on record
            self.policy.seeds = reference.seeds
        self.action_mean = torch.from_numpy(actions.mean)
        self.action_scale = torch.from_numpy(actions.std)
        self.actor_optimiser = torch.optim.Adam(self.actor.parameters(), config.lr)
        self.critic_optimiser = torch.optim.Adam(self.critic.parameters(), config.lr)
        self.updates = 0

    def _deployed_network(self) -> GaussianPolicyNet:
        return self.base if self.config.mode == "residual" and self.base is not None else self.actor

    # --- acting ---------------------------------------------------------------------------

    def mean(self, x: torch.Tensor) -> torch.Tensor:
        """The actor's mean action (action units, unclipped) for normalised features `x`."""
        z: torch.Tensor = self.actor(x)[0]
        if self.config.mode == "residual" and self.base is not None:
            z = z + self.base(x)[0]
        return z * self.action_scale + self.action_mean

    def reference_gaussian(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """The BC policy's mean, clipped to the action box as its actions are when it acts,
        and its standard deviation, in action units. Unclipped, the mean of a BC network on
        states its demos never saw reached tens of units and the KL millions."""
        assert self.base is not None
        with torch.no_grad():
            z, log_std = self.base(x)
        mean = (z * self.action_scale + self.action_mean).clamp(-1.0, 1.0)
        return mean, log_std.exp() * self.action_scale

    def act(
        self, x: NDArray[np.float32], frame: int, rng: np.random.Generator | None
    ) -> NDArray[np.float32]:
        """The action for features `x`: the mean plus exploration noise drawn with `rng` (the
        mean alone without it), clipped to the action box."""
        features = torch.from_numpy(x)[None]
        with torch.no_grad():
            mean = self.mean(features)[0].numpy().astype(np.float64)
            if rng is not None:
                std = self.exploration_std(features, frame)
                scale = std[0].numpy() if isinstance(std, torch.Tensor) else std
                mean = mean + scale * rng.standard_normal(ACTION_DIM)
        return np.clip(mean, -1.0, 1.0).astype(np.float32)

    def exploration_std(self, x: torch.Tensor, frame: int) -> torch.Tensor | float:
        """The exploration deviation (action units) at features `x` (`AgentConfig.noise`)."""
        if self.config.noise == "bc":
            return self.reference_gaussian(x)[1]
        return self.config.std(frame)

    def deployable(self) -> TrainedPolicy:
        """The policy as a skill: the actor's mean, without exploration noise (DrQ-v2's
        evaluation mode), or with ``noise = "bc"`` drawing with BC's deviation as BC does.
        Drawn with the exploration deviation, the finetuned Square policy
        took 20.7 steps; its mean, 18.7."""
        policy = copy.copy(self.policy)
        policy.network = copy.deepcopy(self._deployed_network())
        policy.residual = copy.deepcopy(self.actor) if self.config.mode == "residual" else None
        policy.action_std = None if self.config.noise == "bc" else 0.0
        return policy

    # --- learning -------------------------------------------------------------------------

    def _noisy(
        self, mean: torch.Tensor, std: torch.Tensor | float, generator: torch.Generator
    ) -> torch.Tensor:
        noise = torch.randn(mean.shape, generator=generator) * std
        # A plain clamp, not DrQ-v2's straight-through one: that let the critic push an
        # unsquashed mean on beyond the box (to |mu| ~ 13 in 150 updates without the KL).
        return (mean + noise.clamp(-self.config.std_clip, self.config.std_clip)).clamp(-1.0, 1.0)

    def kl(self, x: torch.Tensor, mean: torch.Tensor, std: torch.Tensor | float) -> torch.Tensor:
        """KL(N(mean, std^2) || pi_BC(. | x)) per state (zero without a BC policy)."""
        if self.base is None:
            return torch.zeros(len(x))
        reference, scale = self.reference_gaussian(x)
        scale = scale.clamp(min=self.config.kl_std_floor)
        terms = torch.log(scale / std) + (std**2 + (mean - reference) ** 2) / (2 * scale**2) - 0.5
        return terms.sum(-1)

    def target(
        self, batch: Batch, std: torch.Tensor | float, generator: torch.Generator
    ) -> torch.Tensor:
        """The critics' n-step target: the batch's returns plus the discounted target value of
        the actor's noisy action where the n steps end."""
        x_next = torch.from_numpy(batch.next_features)
        with torch.no_grad():
            a_next = self._noisy(self.mean(x_next), std, generator)
            following: torch.Tensor = torch.min(*self.critic_target(x_next, a_next))
            if self.config.bounded_values:
                following = following.clamp(0.0, 1.0)
        return torch.from_numpy(batch.returns) + torch.from_numpy(batch.discounts) * following

    def update(self, batch: Batch, frame: int, generator: torch.Generator) -> dict[str, float]:
        """One critic and (after `critic_warmup` updates) one actor step on `batch`; the losses
        and the deviation from BC."""
        config = self.config
        x = torch.from_numpy(batch.features)
        a = torch.from_numpy(batch.actions)
        std = self.exploration_std(x, frame)
        following = self.exploration_std(torch.from_numpy(batch.next_features), frame)
        target = self.target(batch, following, generator)
        q1, q2 = self.critic(x, a)
        critic_loss = (q1 - target).pow(2).mean() + (q2 - target).pow(2).mean()
        self.critic_optimiser.zero_grad()
        critic_loss.backward()
        self.critic_optimiser.step()

        mean = self.mean(x)
        q = torch.min(*self.critic(x, self._noisy(mean, std, generator)))
        kl = self.kl(x, mean, std)
        outside = (mean.abs() - 1.0).clamp(min=0.0).pow(2).sum(-1)  # keeps the mean in the box
        actor_loss = -q.mean() + config.kl_alpha * kl.mean() + outside.mean()
        self.actor_optimiser.zero_grad()
        if self.updates >= config.critic_warmup:
            actor_loss.backward()
            self.actor_optimiser.step()

        with torch.no_grad():
            for target_p, p in zip(
                self.critic_target.parameters(), self.critic.parameters(), strict=True
            ):
                target_p.lerp_(p, config.tau)
            deviation = (
                (mean - self.reference_gaussian(x)[0]).norm(dim=-1).mean().item()
                if self.base is not None
                else math.nan
            )
        self.updates += 1
        return {
            "critic_loss": critic_loss.item(),
            "actor_loss": actor_loss.item(),
            "q": q.mean().item(),
            "kl": kl.mean().item(),
            "deviation": deviation,
            "std": std.mean().item() if isinstance(std, torch.Tensor) else std,
        }

    # --- checkpoints ----------------------------------------------------------------------

    def state_dict(self) -> dict[str, Any]:
        return {
            "actor": self.actor.state_dict(),
            "critic": self.critic.state_dict(),
            "critic_target": self.critic_target.state_dict(),
            "actor_optimiser": self.actor_optimiser.state_dict(),
            "critic_optimiser": self.critic_optimiser.state_dict(),
            "updates": self.updates,
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        self.actor.load_state_dict(state["actor"])
        self.critic.load_state_dict(state["critic"])
        self.critic_target.load_state_dict(state["critic_target"])
        self.actor_optimiser.load_state_dict(state["actor_optimiser"])
        self.critic_optimiser.load_state_dict(state["critic_optimiser"])
        self.updates = int(state["updates"])
