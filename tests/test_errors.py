"""A refused option names its config, the option and the value, and is caught as either a
`TampError` or a `ValueError`."""

from __future__ import annotations

import pickle

import pytest

from learning.rl import AgentConfig
from learning.scheduler import SchedulerConfig
from tamp.errors import ConfigError, TampError
from tamp.motion import MotionConfig


def test_a_refused_option_names_its_config_option_and_value() -> None:
    with pytest.raises(ConfigError) as caught:
        MotionConfig(timeout=-2.0)
    error = caught.value
    assert (error.config, error.option, error.value) == ("MotionConfig", "timeout", -2.0)
    assert str(error) == "MotionConfig.timeout = -2.0: positive"
    assert isinstance(error, TampError) and isinstance(error, ValueError)
    copy = pickle.loads(pickle.dumps(error))  # as from an evaluation's worker process
    assert (type(copy), vars(copy), str(copy)) == (ConfigError, vars(error), str(error))


def test_options_checked_together_before_are_each_named_on_their_own() -> None:
    with pytest.raises(ConfigError, match=r"^SchedulerConfig\.repeats = 0: at least 1$"):
        SchedulerConfig(workers=2, repeats=0)
    with pytest.raises(ConfigError, match=r"^AgentConfig\.discount = 1\.5: in \(0, 1\]$"):
        AgentConfig(discount=1.5)
