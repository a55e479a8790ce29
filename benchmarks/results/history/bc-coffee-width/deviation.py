"""How widely a BC close policy draws its actions, over the states of its own demos.

    python deviation.py POLICY.pt DEMO.hdf5 ...

Prints, per action component, the median and 90th percentile of the policy's standard
deviation in action units, the spread of the demos' actions, and the median error of the
policy's mean against the demos' actions.
"""

import sys

import numpy as np
import torch

from learning.bc.data import load_sections
from learning.bc.policy import INPUT_CLIP, TrainedPolicy

policy = TrainedPolicy.load(sys.argv[1])
data = load_sections(sys.argv[2:], "close", history=policy.history, relative=policy.spec.relative)
x = np.clip(policy.observations.apply(data.low_dim), -INPUT_CLIP, INPUT_CLIP)
with torch.no_grad():
    mean, log_std = policy.network(torch.from_numpy(x.astype(np.float32)), None)
std = np.exp(log_std.numpy()) * policy.actions.std
error = np.abs(policy.actions.invert(mean.numpy()) - data.actions)
print("policy deviation, median    ", np.median(std, 0).round(3))
print("policy deviation, 90th pct  ", np.percentile(std, 90, 0).round(3))
print("demo actions' spread        ", data.actions.std(0).round(3))
print("mean's error on demos, median", np.median(error, 0).round(3))
