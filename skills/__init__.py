"""Skills: the registry binding PDDL actions to skills, the 20 Hz end-effector control learned
skills act through, their observations, handoff sections and scripted experts."""

from skills.control import ACTION_DIM, ControlConfig, apply_action
from skills.observation import Observation, ObservationSpec, observe
from skills.registry import SkillRegistry
from skills.section import Section
from skills.skill import (
    LearnedSkill,
    Policy,
    Recorder,
    SectionResult,
    SectionStatus,
    Step,
)

__all__ = [
    "ACTION_DIM",
    "ControlConfig",
    "LearnedSkill",
    "Observation",
    "ObservationSpec",
    "Policy",
    "Recorder",
    "Section",
    "SectionResult",
    "SectionStatus",
    "SkillRegistry",
    "Step",
    "apply_action",
    "observe",
]
