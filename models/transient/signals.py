"""Input time histories for the transient simulation: constants, steps, sines, ramps,
sampled data, or any callable of time.

The integrator treats each input as linear between two grid points (models.transient.
integrate), so it needs, per grid point, the value just *after* it (right limit, used for
the interval that starts there) and just *before* it (left limit, for the interval that
ends there). For continuous inputs both are the value; a :class:`Step` exactly on a grid
point then changes its interval's input at once, with no half-step smear.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

Array = np.ndarray


@dataclass(frozen=True)
class Step:
    """``before`` until ``at``, ``value`` from ``at`` on (the value at ``at`` is ``value``)."""

    value: float
    at: float = 0.0
    before: float = 0.0

    def __call__(self, t) -> Array:
        return np.where(np.asarray(t) < self.at, self.before, self.value)

    def left(self, t) -> Array:
        """The left limit: ``before`` at ``t = at`` itself."""
        return np.where(np.asarray(t) <= self.at, self.before, self.value)


@dataclass(frozen=True)
class Sine:
    """``offset + amplitude·sin(2π·frequency·t + phase)``; arrays broadcast (a sweep)."""

    amplitude: float | Array
    frequency: float | Array
    offset: float = 0.0
    phase: float = 0.0

    def __call__(self, t) -> Array:
        omega = 2.0 * math.pi * np.asarray(self.frequency)
        return self.offset + np.asarray(self.amplitude) * np.sin(omega * t + self.phase)


@dataclass(frozen=True)
class Ramp:
    """``initial`` until ``start``, then rising at ``rate`` per second until ``stop``."""

    rate: float
    start: float = 0.0
    initial: float = 0.0
    stop: float = math.inf

    def __call__(self, t) -> Array:
        elapsed = np.clip(np.asarray(t, dtype=float), self.start, self.stop) - self.start
        return self.initial + self.rate * elapsed


@dataclass(frozen=True)
class Sampled:
    """Measured or designed data, linear between samples, held beyond the ends."""

    times: Array
    values: Array

    def __post_init__(self) -> None:
        times = np.asarray(self.times, dtype=float)
        if times.ndim != 1 or times.size < 2 or not np.all(np.diff(times) > 0):
            raise ValueError("Sampled: times must be a strictly increasing 1-D array")
        if np.shape(self.values) != times.shape:
            raise ValueError("Sampled: values must have the shape of times")

    def __call__(self, t) -> Array:
        return np.interp(t, self.times, self.values)


Signal = float | Array | Callable[[Array], Array]


def sample(signal: Signal, t: Array, name: str) -> tuple[Array, Array]:
    """(right limits, left limits) of ``signal`` at the grid ``t``.

    A scalar stays a 0-d array (the work that depends on it stays scalar); an array must
    have the grid's shape (time along axis 0) and is taken as continuous.
    """
    if callable(signal):
        right = np.broadcast_to(np.asarray(signal(t), dtype=float), t.shape)
        left_of = getattr(signal, "left", None)
        left = right
        if left_of is not None:
            left = np.broadcast_to(np.asarray(left_of(t), dtype=float), t.shape)
    else:
        right = np.asarray(signal, dtype=float)
        if right.ndim and right.shape != t.shape:
            raise ValueError(f"{name}: {right.shape} samples for a time grid of {t.shape}")
        left = right
    if not (np.isfinite(right).all() and np.isfinite(left).all()):
        raise ValueError(f"{name}: the input is not finite everywhere")
    return right, left
