"""Evaluating skills on whole tasks: success rate and mean steps, per task and per section."""

from learning.eval.evaluate import EvalConfig, EvalResult, SectionStats, evaluate, markdown_table

__all__ = ["EvalConfig", "EvalResult", "SectionStats", "evaluate", "markdown_table"]
