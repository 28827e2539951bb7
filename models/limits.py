"""Validity ranges of an MF data set: the manual's "tire model output at extreme input values".

The reading (docs/readings.md, "Validity ranges") lives here, once:
- with limits on, κ, α, γ are clipped to [KPUMIN, KPUMAX], [ALPMIN, ALPMAX],
  [CAMMIN, CAMMAX] before any formula is evaluated;
- Fz above FZMAX is evaluated at FZMAX;
- for 0 ≤ Fz < FZMIN the forces and moments are those at FZMIN scaled by Fz/FZMIN;
- Fz ≤ 0 gives zero force.
With limits off only the last rule stays: a lifted-off tyre carries no force in any
model, whereas the others are properties of the fitted data, not of the physics.
A missing bound is no bound. Shared by MF-Tyre 5.2 and MF-MCTyre 1.1.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from models.result import Clipped


def _bound(params: Mapping[str, float], key: str, default: float) -> float:
    value = params.get(key)
    if value is None or isinstance(value, str) or not math.isfinite(float(value)):
        return default
    return float(value)


@dataclass(frozen=True, slots=True)
class ValidityRange:
    """The [*MIN, *MAX] bounds of a data set, SI (radians, newton)."""

    kappa: tuple[float, float] = (-math.inf, math.inf)
    alpha: tuple[float, float] = (-math.inf, math.inf)
    gamma: tuple[float, float] = (-math.inf, math.inf)
    Fz: tuple[float, float] = (0.0, math.inf)

    @classmethod
    def from_params(cls, params: Mapping[str, float]) -> ValidityRange:
        def pair(lo: str, hi: str, lo_default: float) -> tuple[float, float]:
            return (_bound(params, lo, lo_default), _bound(params, hi, math.inf))

        return cls(
            kappa=pair("KPUMIN", "KPUMAX", -math.inf),
            alpha=pair("ALPMIN", "ALPMAX", -math.inf),
            gamma=pair("CAMMIN", "CAMMAX", -math.inf),
            Fz=(max(_bound(params, "FZMIN", 0.0), 0.0), _bound(params, "FZMAX", math.inf)),
        )


@dataclass(frozen=True, slots=True)
class LimitedInputs:
    """Inputs as the formulas see them, the output scale per point and the flags."""

    Fz: np.ndarray      # load the formulas are evaluated at
    kappa: np.ndarray
    alpha: np.ndarray
    gamma: np.ndarray
    scale: np.ndarray | float   # factor on Fx, Fy, Mx, My, Mz (low load, lift-off)
    clipped: Clipped


def _clip(x: np.ndarray, bounds: tuple[float, float], enabled: bool):
    """x clipped to its bounds and the per-point flag (np.clip is slow on small inputs)."""
    lo, hi = bounds
    if not enabled or (lo == -math.inf and hi == math.inf):
        return x, np.zeros(np.shape(x), dtype=bool)
    clipped = np.minimum(np.maximum(x, lo), hi)
    return clipped, clipped != x


def apply_limits(
    valid: ValidityRange,
    Fz: np.ndarray,
    kappa: np.ndarray,
    alpha: np.ndarray,
    gamma: np.ndarray,
    *,
    enabled: bool = True,
) -> LimitedInputs:
    """Clip the inputs to the validity range (or not) and say per point what was clipped.

    Arrays keep their own shapes (no broadcasting here), so a curve at one load keeps its
    load-only work scalar; the flags have the shapes of their inputs.
    """
    kappa_c, k_flag = _clip(kappa, valid.kappa, enabled)
    alpha_c, a_flag = _clip(alpha, valid.alpha, enabled)
    gamma_c, g_flag = _clip(gamma, valid.gamma, enabled)

    lift_off = Fz <= 0.0
    fz_min, fz_max = valid.Fz
    if enabled:
        high = Fz > fz_max
        low = (Fz < fz_min) & ~lift_off
        Fz_eval = np.minimum(np.maximum(Fz, fz_min), fz_max)
    else:
        high = np.zeros(np.shape(Fz), dtype=bool)
        low = high
        Fz_eval = np.maximum(Fz, 0.0)

    # Output scale: 1 in range, Fz/FZMIN below FZMIN, 0 when lifted off.
    scale: np.ndarray | float
    if low.any():
        scale = np.where(lift_off, 0.0, np.where(low, Fz / fz_min, 1.0))
    elif lift_off.any():
        scale = np.where(lift_off, 0.0, 1.0)
    else:
        scale = 1.0
    clipped = Clipped(  # no pressure input: its flag is all False
        kappa=k_flag, alpha=a_flag, gamma=g_flag, p=np.zeros(np.shape(Fz), dtype=bool),
        Fz_high=high, Fz_low=low, lift_off=lift_off,
    )
    return LimitedInputs(Fz_eval, kappa_c, alpha_c, gamma_c, scale, clipped)


def broadcast_clipped(clipped: Clipped, shape: tuple[int, ...]) -> Clipped:
    """The flags broadcast to the full evaluation shape (read-only views where needed)."""
    flags = clipped.as_dict()
    if all(np.shape(v) == shape for v in flags.values()):
        return clipped
    return clipped.with_flags({k: v if np.shape(v) == shape else np.broadcast_to(v, shape)
                               for k, v in flags.items()})
