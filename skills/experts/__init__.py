"""Scripted experts: closed-loop controllers over the object state that solve a learned action's
section most of the time, standing in for a human demonstrator."""

from skills.experts.servo import ExpertConfig, ServoExpert

__all__ = ["ExpertConfig", "ServoExpert"]
