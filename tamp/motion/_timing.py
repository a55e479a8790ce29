"""Time parameterisation of a piecewise-linear joint path under velocity and acceleration
limits: each segment gets a trapezoidal (or triangular) speed profile, rest to rest.

Stopping at the waypoints keeps the executed path exactly the verified one (a blended or
spline-fitted path would cut corners the collision checks never saw); shortcutting leaves few
waypoints, so the stops cost little.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tamp.motion._space import Array, Conf, Point

PANDA_VELOCITY_LIMITS: Conf = (2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61)
"""rad/s, from the Panda's URDF."""
PANDA_ACCELERATION_LIMITS: Conf = (15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0)
"""rad/s^2, Franka's datasheet."""


@dataclass(frozen=True)
class JointLimits:
    velocity: Conf = PANDA_VELOCITY_LIMITS
    acceleration: Conf = PANDA_ACCELERATION_LIMITS
    scale: float = 0.4
    """The fraction of both limits to use (a simulated position controller tracks a gentle
    profile far better than one at the robot's limits)."""


@dataclass(frozen=True)
class TimedTrajectory:
    """A joint path with times: segment k goes from `waypoints[k]` at `times[k]` to
    `waypoints[k + 1]` at `times[k + 1]`, its speed along the segment rising at a constant
    rate for `ramps[k]` seconds, cruising, and falling for as long."""

    waypoints: tuple[Conf, ...]
    times: tuple[float, ...]
    ramps: tuple[float, ...]

    @property
    def duration(self) -> float:
        return self.times[-1]

    def sample(self, t: float) -> tuple[Array, Array]:
        """Positions and velocities at time `t` (clamped to the trajectory)."""
        points = np.asarray(self.waypoints)
        if len(points) == 1 or t <= 0:
            return points[0].copy(), np.zeros(points.shape[1])
        if t >= self.duration:
            return points[-1].copy(), np.zeros(points.shape[1])
        k = min(int(np.searchsorted(self.times, t, side="right")) - 1, len(self.ramps) - 1)
        s, ds = _profile(t - self.times[k], self.times[k + 1] - self.times[k], self.ramps[k])
        delta = points[k + 1] - points[k]
        return points[k] + s * delta, ds * delta

    def at_rate(self, hz: float) -> tuple[Array, Array]:
        """Positions and velocities every 1/`hz` seconds, the last sample at the end."""
        count = max(1, math.ceil(self.duration * hz))
        stamps = [min(i / hz, self.duration) for i in range(count + 1)]
        samples = [self.sample(t) for t in stamps]
        return np.array([q for q, _ in samples]), np.array([v for _, v in samples])


def _profile(t: float, duration: float, ramp: float) -> tuple[float, float]:
    """The fraction of the segment done at `t`, and its rate, for a symmetric trapezoid."""
    if duration <= 0:
        return 1.0, 0.0
    peak = 1.0 / (duration - ramp)  # the area under the speed profile is 1
    rate = peak / ramp if ramp > 0 else math.inf
    if t < ramp:
        return 0.5 * rate * t * t, rate * t
    if t <= duration - ramp:
        return 0.5 * peak * ramp + peak * (t - ramp), peak
    left = duration - t
    return 1.0 - 0.5 * rate * left * left, rate * left


def retime(path: Sequence[Point], limits: JointLimits | None = None) -> TimedTrajectory:
    """The fastest rest-to-rest trapezoidal timing of each segment within `limits`."""
    limits = limits or JointLimits()
    velocity = np.array(limits.velocity) * limits.scale
    acceleration = np.array(limits.acceleration) * limits.scale
    points = [tuple(float(v) for v in q) for q in path]
    times, ramps = [0.0], []
    for a, b in itertools.pairwise(points):
        delta = np.abs(np.subtract(b, a))
        moving = delta > 1e-12
        if not moving.any():
            times.append(times[-1])
            ramps.append(0.0)
            continue
        # The segment's fraction s(t) may change at most this fast, and accelerate this hard.
        peak = float(np.min(velocity[moving] / delta[moving]))
        rate = float(np.min(acceleration[moving] / delta[moving]))
        if peak * peak / rate >= 1.0:  # never reaches the peak: triangular
            ramp = math.sqrt(1.0 / rate)
            duration = 2 * ramp
        else:
            ramp = peak / rate
            duration = 1.0 / peak + ramp
        times.append(times[-1] + duration)
        ramps.append(ramp)
    return TimedTrajectory(tuple(points), tuple(times), tuple(ramps))
