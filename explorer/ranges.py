"""Slider and sweep ranges of the operating point, from the file's validity ranges.

The one place where the explorer decides how far each input goes:
- a slider spans the file's validity range ([ALPMIN, ALPMAX], [KPUMIN, KPUMAX],
  [CAMMIN, CAMMAX], [FZMIN, FZMAX]) intersected with the span a tyre report plots
  (``PLOT_SPAN``), because a fitted range may be ±90° of slip angle while everything of
  interest happens within ±20°;
- "beyond" widens every slider by ``BEYOND`` (the inputs the model then clips or, with
  the limits off, extrapolates);
- a curve sweeps its input over the slider's range, so the operating point is always on
  its plot; loads and speeds sweep from zero.
Angles are in degrees here (the GUI's unit); everything else is SI.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

# Widest span a slider gets from the validity range (degrees for angles).
PLOT_SPAN = {"alpha": 20.0, "kappa": 1.0, "gamma": 60.0}  # γ: motorcycle tyres reach 60°
BEYOND = 1.5  # factor on every slider range when the user goes beyond the validity range
SPEED_SPAN = 3.0  # Vx slider up to SPEED_SPAN × LONGVL (the measurement speed)
FALLBACK_FNOMIN = 4000.0  # N, only when a file has no FNOMIN at all


@dataclass(frozen=True, slots=True)
class InputRange:
    lo: float
    hi: float
    step: float

    def clamp(self, value: float) -> float:
        return min(max(value, self.lo), self.hi)


def _finite(params: Mapping[str, float], key: str) -> float | None:
    value = params.get(key)
    if value is None or isinstance(value, str):
        return None
    value = float(value)
    return value if math.isfinite(value) else None


def nominal_load(params: Mapping[str, float]) -> float:
    fz0 = _finite(params, "FNOMIN")
    return fz0 if fz0 and fz0 > 0 else FALLBACK_FNOMIN


def _angle(params, lo_key, hi_key, span):
    lo = _finite(params, lo_key)
    hi = _finite(params, hi_key)
    lo_deg = -span if lo is None else max(math.degrees(lo), -span)
    hi_deg = span if hi is None else min(math.degrees(hi), span)
    if not lo_deg < hi_deg:
        lo_deg, hi_deg = -span, span
    return lo_deg, hi_deg


def _inward(span: tuple[float, float], step: float) -> tuple[float, float]:
    """An angle range in round numbers of ``step`` (deg), rounded inward so the slider
    stays inside the file's validity range (CAMMIN = −0.26191 rad: ±15.0°, not ±15.006°)."""
    lo = math.ceil(span[0] / step - 1e-6) * step
    hi = math.floor(span[1] / step + 1e-6) * step
    if not lo < hi:  # a range narrower than one step stays as it is
        return round(span[0], 3), round(span[1], 3)
    return round(lo, 6), round(hi, 6)


def slider_ranges(params: Mapping[str, float], *, beyond: bool = False) -> dict[str, InputRange]:
    """Ranges of the five operating-point sliders: alpha, kappa, gamma (deg), Fz (N), Vx."""
    fz0 = nominal_load(params)
    alpha = _angle(params, "ALPMIN", "ALPMAX", PLOT_SPAN["alpha"])
    gamma = _angle(params, "CAMMIN", "CAMMAX", PLOT_SPAN["gamma"])
    k_lo, k_hi = _finite(params, "KPUMIN"), _finite(params, "KPUMAX")
    span = PLOT_SPAN["kappa"]
    kappa = (-span if k_lo is None else max(k_lo, -span), span if k_hi is None else min(k_hi, span))
    if not kappa[0] < kappa[1]:
        kappa = (-span, span)
    fz_lo = max(_finite(params, "FZMIN") or 0.0, 0.0)
    fz_hi = _finite(params, "FZMAX") or 3.0 * fz0
    if not fz_lo < fz_hi:
        fz_lo, fz_hi = 0.0, 3.0 * fz0
    vref = _finite(params, "LONGVL") or 16.7
    vx = (0.0, SPEED_SPAN * max(vref, 1.0))
    if beyond:
        alpha = (alpha[0] * BEYOND, alpha[1] * BEYOND)
        gamma = (gamma[0] * BEYOND, gamma[1] * BEYOND)
        kappa = (max(kappa[0] * BEYOND, -1.0 * BEYOND), kappa[1] * BEYOND)
        fz_lo, fz_hi = 0.0, fz_hi * BEYOND
        vx = (0.0, vx[1] * BEYOND)
    fz_step = 10.0 ** math.floor(math.log10(max(fz_hi, 100.0) / 500.0))
    return {
        "alpha": InputRange(*_inward(alpha, 0.1), 0.1),
        "kappa": InputRange(round(kappa[0], 4), round(kappa[1], 4), 0.005),
        "gamma": InputRange(*_inward(gamma, 0.1), 0.1),
        "Fz": InputRange(math.floor(fz_lo), math.ceil(fz_hi), fz_step),
        "Vx": InputRange(0.0, round(vx[1], 1), 0.1),
    }
