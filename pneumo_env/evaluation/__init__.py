"""Evaluation of policies on the pneumatic actuator: metrics, runner, scenarios, tables, plots.

Anything with SB3's ``predict`` is a policy; see :mod:`pneumo_env.evaluation.cli`.
"""

from pneumo_env.evaluation.metrics import (
    max_relative_error,
    mean_relative_error,
    metrics_of,
    rms_error,
    step_response,
    trajectory_metrics,
)
from pneumo_env.evaluation.runner import Trajectory, run_episode, run_step_test

__all__ = [
    "Trajectory",
    "max_relative_error",
    "mean_relative_error",
    "metrics_of",
    "rms_error",
    "run_episode",
    "run_step_test",
    "step_response",
    "trajectory_metrics",
]
