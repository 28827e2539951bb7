"""The standard transient manoeuvres: steps in slip angle and in κ, a sinusoidal slip angle,
and a frequency sweep giving gain and phase of F_y against frequency (up to 8 Hz, the
model's range, manual "Introduction").

For a small slip angle the lateral deformation is a first-order lag in travelled distance,
α'(s) = α/(1 + σ_α·s/V): after a step F_y reaches 1 − e⁻¹ of its change after σ_α of
travel, and the sine response has gain 1/√(1 + (ωσ_α/V)²) and phase −arctan(ωσ_α/V)
(:func:`first_order_lag`). Larger amplitudes show the Magic Formula's saturation.
"""

from __future__ import annotations

import csv
import io
import math
import os
from dataclasses import dataclass

import numpy as np

from models.files import atomic_open
from models.transient.relaxation import relaxation_lengths
from models.transient.signals import Sine, Step
from models.transient.simulate import (
    TransientRun,
    pressure_input,
    run_use_mode,
    simulate,
    time_grid,
    transient_use_mode,
)
from models.use_mode import parse_use_mode

Array = np.ndarray

DEFAULT_DT = 1e-3  # [s]: 20 samples per relaxation time of a car tyre at 100 km/h
DEFAULT_AT = 0.1  # [s] of straight running before a step, so plots show the step
SWEEP_FREQUENCIES = np.geomspace(0.1, 8.0, 41)  # [Hz], log spaced like a Bode plot


def _on_grid(t: Array, at: float) -> float:
    """The grid time nearest to ``at``: a step exactly on a node has no smear."""
    return float(t[int(np.argmin(np.abs(t - at)))])


def step_alpha(
    tyre, alpha: float, *, speed: float, duration: float = 2.0, dt: float = DEFAULT_DT,
    at: float = DEFAULT_AT, Fz=None, gamma: float = 0.0, kappa: float = 0.0,
    use_mode: int | None = None, limits: bool = True, p: float | None = None,
) -> TransientRun:  # fmt: skip
    """A step in slip angle from 0 to ``alpha`` [rad] at ``at`` s, at constant ``speed``."""
    t = time_grid(duration, dt)
    return simulate(
        tyre, t, Vx=speed, kappa=kappa, alpha=Step(alpha, _on_grid(t, at)), gamma=gamma,
        Fz=Fz, use_mode=use_mode, limits=limits, p=p,
    )  # fmt: skip


def step_kappa(
    tyre, kappa: float, *, speed: float, duration: float = 2.0, dt: float = DEFAULT_DT,
    at: float = DEFAULT_AT, Fz=None, gamma: float = 0.0, alpha: float = 0.0,
    use_mode: int | None = None, limits: bool = True, p: float | None = None,
) -> TransientRun:  # fmt: skip
    """A step in longitudinal slip from 0 to ``kappa`` at ``at`` s, at constant ``speed``."""
    t = time_grid(duration, dt)
    return simulate(
        tyre, t, Vx=speed, kappa=Step(kappa, _on_grid(t, at)), alpha=alpha, gamma=gamma,
        Fz=Fz, use_mode=use_mode, limits=limits, p=p,
    )  # fmt: skip


def sine_alpha(
    tyre, amplitude: float, frequency: float, *, speed: float, duration: float | None = None,
    samples_per_period: int = 200, offset: float = 0.0, Fz=None, gamma: float = 0.0,
    kappa: float = 0.0, use_mode: int | None = None, limits: bool = True,
    p: float | None = None,
) -> TransientRun:  # fmt: skip
    """α(t) = offset + amplitude·sin(2π·frequency·t) from rest; 5 periods (≥ 2 s) unless
    ``duration`` is given."""
    if not frequency > 0.0:
        raise ValueError("frequency must be positive")
    if duration is None:
        duration = max(2.0, 5.0 / frequency)
    dt = min(DEFAULT_DT, 1.0 / (frequency * samples_per_period))
    return simulate(
        tyre, time_grid(duration, dt), Vx=speed, kappa=kappa,
        alpha=Sine(amplitude, frequency, offset), gamma=gamma, Fz=Fz,
        use_mode=use_mode, limits=limits, p=p,
    )  # fmt: skip


def first_order_lag(frequency, sigma: float, speed: float) -> Array:
    """α'/α = 1/(1 + i·ω·σ/V): the linear relaxation response at ``frequency`` [Hz]."""
    omega = 2.0 * math.pi * np.asarray(frequency, dtype=float)
    return 1.0 / (1.0 + 1j * omega * sigma / abs(speed))


@dataclass(frozen=True, eq=False)
class FrequencyResponse:
    """Gain and phase of F_y against a sinusoidal slip angle, per frequency.

    ``gain`` [N/rad] is |F̂_y/α̂| of the first harmonics; ``static_gain`` [N/rad] the
    same for the steady-state model (the quasi-static limit, signed: negative in ISO
    axes); ``normalised_gain = gain/|static_gain|`` → 1 and ``phase`` [deg] → 0 at low
    frequency, with a lag negative. ``theory_gain``/``theory_phase``: the first-order lag
    with σ_α at the operating point, for comparison.
    """

    frequency: Array
    gain: Array
    phase: Array
    normalised_gain: Array
    static_gain: float
    theory_gain: Array
    theory_phase: Array
    speed: float
    amplitude: float
    sigma_alpha: float

    COLUMNS = ("frequency", "gain", "phase", "normalised_gain", "theory_gain", "theory_phase")

    def to_csv(self, target: str | os.PathLike[str] | io.TextIOBase) -> None:
        """Write :attr:`COLUMNS` (Hz, N/rad, deg, -, -, deg) as CSV with a header row."""
        if isinstance(target, io.TextIOBase):
            self._write(target)
        else:
            with atomic_open(target) as handle:  # never a half-written file
                self._write(handle)

    def _write(self, handle) -> None:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(self.COLUMNS)
        for row in zip(*(getattr(self, name) for name in self.COLUMNS), strict=True):
            writer.writerow(f"{x + 0.0:.10g}" for x in row)


def _first_harmonic(y: Array, phase: Array) -> Array:
    """2·mean(y·e^(−iθ)) over whole periods along axis 0 (the complex amplitude)."""
    return 2.0 * np.mean(y * np.exp(-1j * phase), axis=0)


def frequency_sweep(
    tyre, *, speed: float, amplitude: float = math.radians(0.5), frequencies=None,
    offset: float = 0.0, Fz=None, gamma: float = 0.0, kappa: float = 0.0,
    samples_per_period: int = 256, measured_periods: int = 2,
    use_mode: int | None = None, limits: bool = True, p: float | None = None,
) -> FrequencyResponse:  # fmt: skip
    """Gain and phase of F_y for α = offset + amplitude·sin(2πft), one run per frequency.

    All frequencies are simulated together (one column each, every column with its own
    time step), first for enough periods that the start has died out (10 relaxation
    times), then ``measured_periods`` whose first harmonics give the response.
    """
    f = np.asarray(SWEEP_FREQUENCIES if frequencies is None else frequencies, dtype=float)
    if f.ndim != 1 or f.size == 0 or not (f > 0.0).all():
        raise ValueError("frequencies must be a non-empty list of positive values")
    if not speed or not math.isfinite(speed):
        raise ValueError("a frequency sweep needs a rolling speed")
    Fz_value = tyre.params["FNOMIN"] if Fz is None else float(Fz)
    mode = transient_use_mode(run_use_mode(tyre, use_mode))
    _, sigma_alpha, _ = relaxation_lengths(
        tyre, Fz_value, gamma, speed, use_mode=parse_use_mode(mode).value, limits=limits,
        **pressure_input(p),
    )
    sigma = float(sigma_alpha)
    settle = max(1, math.ceil(10.0 * sigma / abs(speed) * f.max()))
    periods = settle + measured_periods
    n = periods * samples_per_period
    cycles = np.linspace(0.0, periods, n + 1)[:, None]  # time in periods, per column
    t = cycles / f[None, :]
    run = simulate(
        tyre, t, Vx=speed, kappa=kappa, alpha=Sine(amplitude, f, offset), gamma=gamma,
        Fz=Fz_value, use_mode=mode, limits=limits, initial="steady", p=p,
    )  # fmt: skip
    window = slice(settle * samples_per_period, n)  # whole measured periods, no end node
    theta = 2.0 * math.pi * cycles[window]
    H = _first_harmonic(run.Fy[window], theta) / _first_harmonic(run.alpha[window], theta)
    # the quasi-static gain: the same harmonic of the steady-state curve
    theta_s = np.linspace(0.0, 2.0 * math.pi, samples_per_period, endpoint=False)[:, None]
    alpha_s = offset + amplitude * np.sin(theta_s)
    steady = tyre.evaluate(Fz_value, kappa, alpha_s, gamma, speed, use_mode=run.use_mode,
                           limits=limits, **pressure_input(p))  # fmt: skip
    static = float(
        (_first_harmonic(steady.Fy, theta_s) / _first_harmonic(alpha_s, theta_s)).real[0]
    )
    relative = H / static
    lag = first_order_lag(f, sigma, speed)
    return FrequencyResponse(
        frequency=f,
        gain=np.abs(H),
        phase=np.degrees(np.angle(relative)),
        normalised_gain=np.abs(relative),
        static_gain=static,
        theory_gain=np.abs(lag),
        theory_phase=np.degrees(np.angle(lag)),
        speed=float(speed),
        amplitude=float(amplitude),
        sigma_alpha=sigma,
    )
