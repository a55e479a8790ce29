"""The policy network: a Gaussian over the 7-D action, given the low-dimensional observation and,
when the skill observes a camera, an 84 x 84 image through DrQ-v2's convolutional encoder.

Inputs and outputs are normalised (`learning.bc.data.Normalizer`): the network sees standardised
observations and predicts standardised actions.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import torch
from torch import nn

from tamp.errors import require


@dataclass(frozen=True)
class NetworkConfig:
    hidden: int = 256
    """Units of each hidden layer of the MLP head."""
    layers: int = 2
    """Hidden layers of the MLP head."""
    feature_dim: int = 50
    """Size the image features are projected to (DrQ-v2's trunk) before joining the
    low-dimensional observation; unused without a camera."""
    min_log_std: float = -5.0
    max_log_std: float = 1.0
    """Bounds of the predicted log standard deviation (of standardised actions)."""

    def __post_init__(self) -> None:
        for option in ("hidden", "feature_dim"):
            require(getattr(self, option) >= 1, self, option, "at least 1")
        require(self.layers >= 0, self, "layers", "not negative")
        require(
            self.min_log_std < self.max_log_std,
            self,
            "min_log_std",
            f"below max_log_std ({self.max_log_std})",
        )

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


class DrQEncoder(nn.Module):
    """DrQ-v2's image encoder: four 3x3 convolutions of 32 channels (the first with stride 2),
    ReLU, on pixels scaled to [-0.5, 0.5]."""

    def __init__(self, image_size: int) -> None:
        super().__init__()
        self.convs = nn.Sequential(
            nn.Conv2d(3, 32, 3, stride=2),
            nn.ReLU(),
            nn.Conv2d(32, 32, 3, stride=1),
            nn.ReLU(),
            nn.Conv2d(32, 32, 3, stride=1),
            nn.ReLU(),
            nn.Conv2d(32, 32, 3, stride=1),
            nn.ReLU(),
            nn.Flatten(),
        )
        with torch.no_grad():
            self.output_dim = int(self.convs(torch.zeros(1, 3, image_size, image_size)).shape[1])

    def forward(self, images: torch.Tensor) -> torch.Tensor:
        """`images`: (B, H, W, 3) uint8."""
        x = images.permute(0, 3, 1, 2).float() / 255.0 - 0.5
        features: torch.Tensor = self.convs(x)
        return features


class GaussianPolicyNet(nn.Module):
    def __init__(
        self,
        low_dim: int,
        action_dim: int,
        config: NetworkConfig,
        image_size: int | None = None,
    ) -> None:
        super().__init__()
        self.config = config
        self.encoder: DrQEncoder | None = None
        self.trunk: nn.Module | None = None
        width = low_dim
        if image_size is not None:
            self.encoder = DrQEncoder(image_size)
            self.trunk = nn.Sequential(
                nn.Linear(self.encoder.output_dim, config.feature_dim),
                nn.LayerNorm(config.feature_dim),
                nn.Tanh(),
            )
            width += config.feature_dim
        body: list[nn.Module] = []
        for _ in range(config.layers):
            body += [nn.Linear(width, config.hidden), nn.ReLU()]
            width = config.hidden
        self.body = nn.Sequential(*body)
        self.mean = nn.Linear(width, action_dim)
        self.log_std = nn.Linear(width, action_dim)

    def forward(
        self, low_dim: torch.Tensor, images: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Mean and log standard deviation of the (standardised) action."""
        x = low_dim
        if self.encoder is not None and self.trunk is not None:
            if images is None:
                raise ValueError("this policy observes a camera: pass the images")
            x = torch.cat([x, self.trunk(self.encoder(images))], dim=-1)
        h = self.body(x)
        log_std = self.log_std(h).clamp(self.config.min_log_std, self.config.max_log_std)
        return self.mean(h), log_std

    def log_prob(
        self, low_dim: torch.Tensor, actions: torch.Tensor, images: torch.Tensor | None = None
    ) -> torch.Tensor:
        """Log-density of each of `actions` (a diagonal Gaussian: the components summed)."""
        mean, log_std = self.forward(low_dim, images)
        z = (actions - mean) / log_std.exp()
        return (-0.5 * z.pow(2) - log_std - 0.5 * math.log(2 * math.pi)).sum(-1)

    def nll(
        self, low_dim: torch.Tensor, actions: torch.Tensor, images: torch.Tensor | None = None
    ) -> torch.Tensor:
        """Mean negative log-likelihood of `actions` (the behaviour-cloning loss)."""
        return -self.log_prob(low_dim, actions, images).mean()
