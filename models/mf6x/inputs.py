"""The inputs as the MF-Tyre 6.x formulas see them: validity ranges and low speed.

Readings 6, 8 and 13 of models.mf6x.readings (MFeval's parseInputs): with limits on, κ
and α are reduced at low speed, then α, γ, κ, p are clipped to their ranges and F_z to
FZMAX; F_z below FZMIN is *not* raised for the forces (only D_t, D_r of M_z see FZMIN,
and M_x, M_y their own low-load factors, models.mf6x.moments). A negative F_z is 0.
With limits off nothing is clipped or reduced. The flags say per point what was changed;
``Fz_low`` (0 < F_z < FZMIN) is flagged with limits on or off, since the M_x and M_y
low-load factors apply either way, and its wording (:data:`LOW_LOAD_LIMITS`,
:data:`LOW_LOAD_NO_LIMITS`) says what the model did there.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.mf6x.parameters import MF6Parameters
from models.mf6x.readings import any_true, is_number, low_speed_factors
from models.result import Clipped

Array = np.ndarray

# Clipped.low_load for 6.x: below FZMIN the forces are *not* evaluated at FZMIN (reading 8).
LOW_LOAD_LIMITS = ("forces at Fz itself; Mz's trail and residual torque (Dt, Dr) at FZMIN; "
                   "Mx times (Fz/FZMIN)^2, My times Fz/FZMIN")
LOW_LOAD_NO_LIMITS = "Mx times (Fz/FZMIN)^2, My times Fz/FZMIN (also with limits off)"


@dataclass(frozen=True, slots=True)
class Inputs6:
    Fz: Array        # load of the force formulas (≥ 0, ≤ FZMAX with limits)
    Fz_raw: Array    # max(F_z, 0): M_y, R_e, the 6.2 radius target
    Fz_trail: Array  # F_z of D_t and D_r: max(F_z, FZMIN) with limits, 0 when lifted off
    kappa: Array
    kappa_raw: Array  # κ as given (M_y, ω)
    alpha: Array
    gamma: Array
    p: Array
    phit: Array
    Vx: Array
    linear: Array | float   # low-speed linear factor (1 above VXLOW)
    smooth: Array | float   # low-speed smooth factor (1 above VXLOW)
    clipped: Clipped
    p_clipped: Array


def _clip(x: Array, lo: float, hi: float, enabled: bool) -> tuple[Array, Array]:
    if not enabled or (lo == -np.inf and hi == np.inf):
        return x, np.zeros(np.shape(x), dtype=bool)
    out = np.minimum(np.maximum(x, lo), hi)
    return out, out != x


def prepare_inputs(p: MF6Parameters, Fz, kappa, alpha, gamma, Vx, pres, phit,
                   limits: bool) -> Inputs6:
    """Readings 6, 8, 13: what each formula sees."""
    lift_off = Fz <= 0.0
    Fz_raw = np.maximum(Fz, 0.0)
    low = (Fz_raw < p.FZMIN) & ~lift_off  # M_x, M_y low-load factors (reading 8)
    if not limits:
        p_flag = np.zeros(np.shape(pres), dtype=bool)
        flags = Clipped(kappa=np.zeros(np.shape(kappa), dtype=bool),
                        alpha=np.zeros(np.shape(alpha), dtype=bool),
                        gamma=np.zeros(np.shape(gamma), dtype=bool), p=p_flag,
                        Fz_high=np.zeros(np.shape(Fz), dtype=bool), Fz_low=low,
                        lift_off=lift_off, low_load=LOW_LOAD_NO_LIMITS)
        return Inputs6(Fz_raw, Fz_raw, Fz_raw, kappa, kappa, alpha, gamma, pres, phit, Vx,
                       1.0, 1.0, flags, p_flag)
    linear, smooth = low_speed_factors(Vx, p.VXLOW)                     # reading 6
    phit_e = phit * np.cos(alpha) if any_true(phit != 0.0) else phit     # reading 13
    if not is_number(linear) or linear != 1.0:
        kappa_e = kappa * linear
        phit_e = phit_e * linear
    else:
        kappa_e = kappa
    phit_e = np.where(Vx < 0.0, -phit_e, phit_e) if any_true(phit_e != 0.0) else phit_e
    if np.min(np.abs(Vx)) >= p.VXLOW:  # |V_cx| + |V_sy| ≥ |V_cx| ≥ VXLOW: no reduction
        alpha_e = alpha
    else:
        speed_sum = np.abs(Vx) + np.abs(np.tan(alpha) * Vx)             # |V_cx| + |V_sy|
        slow = speed_sum < p.VXLOW
        alpha_e = np.where(slow, alpha * (speed_sum / p.VXLOW), alpha) if any_true(slow) \
            else alpha
    alpha_c, a_flag = _clip(alpha_e, p.ALPMIN, p.ALPMAX, True)
    gamma_c, g_flag = _clip(gamma, p.CAMMIN, p.CAMMAX, True)
    kappa_c, k_flag = _clip(kappa_e, p.KPUMIN, p.KPUMAX, True)
    p_c, p_flag = _clip(pres, p.PRESMIN, p.PRESMAX, True)
    Fz_c = np.minimum(Fz_raw, p.FZMAX)
    high = Fz_raw > p.FZMAX
    Fz_trail = np.maximum(Fz_c, p.FZMIN) * ~lift_off if p.FZMIN > 0.0 else Fz_c  # reading 8
    flags = Clipped(kappa=k_flag, alpha=a_flag, gamma=g_flag, p=p_flag, Fz_high=high,
                    Fz_low=low, lift_off=lift_off, low_load=LOW_LOAD_LIMITS)
    return Inputs6(Fz_c, Fz_raw, Fz_trail, kappa_c, kappa, alpha_c, gamma_c, p_c, phit_e,
                   Vx, linear, smooth, flags, p_flag)
