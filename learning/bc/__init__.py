"""Behaviour cloning per learned action: the dataset of its sections and a Gaussian policy fitted
by negative log-likelihood (deployed as a `learning.policy.TrainedPolicy`)."""

from learning.bc.data import SectionData, load_sections
from learning.bc.train import BCConfig, BCResult, train_bc
from learning.network import NetworkConfig

__all__ = [
    "BCConfig",
    "BCResult",
    "NetworkConfig",
    "SectionData",
    "load_sections",
    "train_bc",
]
