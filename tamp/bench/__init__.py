"""Benchmarks that ship with the package, so `tamp bench NAME` can run them anywhere; the
scripts under ``benchmarks/`` call them and write their JSON results."""

from tamp.bench.execution import ExecutionBenchConfig, execution_benchmark
from tamp.bench.motion import MotionBenchConfig, motion_benchmark

__all__ = ["ExecutionBenchConfig", "MotionBenchConfig", "execution_benchmark", "motion_benchmark"]
