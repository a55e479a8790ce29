"""Behaviour cloning per learned action: the dataset of its sections, a Gaussian policy fitted by
negative log-likelihood, and the deployable policy that registers as the action's skill."""

from learning.bc.data import Normalizer, SectionData, load_sections
from learning.bc.network import GaussianPolicyNet, NetworkConfig
from learning.bc.policy import TrainedPolicy, load_skills
from learning.bc.train import BCConfig, BCResult, train_bc

__all__ = [
    "BCConfig",
    "BCResult",
    "GaussianPolicyNet",
    "NetworkConfig",
    "Normalizer",
    "SectionData",
    "TrainedPolicy",
    "load_sections",
    "load_skills",
    "train_bc",
]
