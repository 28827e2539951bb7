"""Transient (relaxation) behaviour of MF-Tyre 5.2 and MF-MCTyre 1.1: USE_MODE 11–14.

``simulate(tyre, t, Vx=…, kappa=… | Vsx=…, alpha=… | Vsy=…, gamma=…, Fz=…)`` integrates
the tyre deformations u, v of (86)–(87) / (187)–(188) and returns a :class:`TransientRun`
with the forces and moments over time; the manoeuvres ``step_alpha``, ``step_kappa``,
``sine_alpha`` and ``frequency_sweep`` build the standard inputs. Inputs are numbers,
arrays on the grid, or functions of time such as :class:`Step` and :class:`Sine`.
"""

from __future__ import annotations

from models.transient.manoeuvres import (
    FrequencyResponse,
    first_order_lag,
    frequency_sweep,
    sine_alpha,
    step_alpha,
    step_kappa,
)
from models.transient.relaxation import SIGMA_MIN, gyroscopic_couple, relaxation_lengths
from models.transient.signals import Ramp, Sampled, Sine, Step
from models.transient.simulate import (
    CSV_COLUMNS,
    TransientRun,
    simulate,
    time_grid,
    transient_use_mode,
)

__all__ = [
    "CSV_COLUMNS",
    "SIGMA_MIN",
    "FrequencyResponse",
    "Ramp",
    "Sampled",
    "Sine",
    "Step",
    "TransientRun",
    "first_order_lag",
    "frequency_sweep",
    "gyroscopic_couple",
    "relaxation_lengths",
    "simulate",
    "sine_alpha",
    "step_alpha",
    "step_kappa",
    "time_grid",
    "transient_use_mode",
]
