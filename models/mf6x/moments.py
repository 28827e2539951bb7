"""MF-Tyre 6.x overturning couple M_x (4.E69) and rolling resistance torque M_y (A48)."""

from __future__ import annotations

import numpy as np

from models.fast_trig import cos_c_arctan, sin_half_tan
from models.mf6x.parameters import MF6Parameters
from models.mf6x.readings import any_true, rolling_low_speed, times

Array = np.ndarray


def low_load(Fz: Array, fz_min: float, power: int) -> Array:
    """Reading 8: F_z·(F_z/FZMIN)^power below FZMIN (M_x: power 2, M_y: power 1)."""
    if fz_min <= 0.0 or not any_true(Fz < fz_min):
        return Fz
    return np.where(Fz < fz_min, Fz * (Fz / fz_min) ** power, Fz)


def _power(x, exponent: float):
    """x**exponent for x ≥ 0 (exp·log is faster than numpy's pow; 0 stays 0 for exponent > 0)."""
    if exponent == 0.0:
        return 1.0
    if exponent == 1.0:
        return x
    if np.ndim(x) == 0:
        return float(x) ** exponent
    with np.errstate(divide="ignore"):
        out = np.log(x)
    out *= exponent
    return np.exp(out, out=out)


def overturning(p: MF6Parameters, Fz: Array, gamma: Array, Fy: Array, dpi: Array) -> Array:
    """(4.E69) with q_sx12–14 (TNO equation manual; reading 12), F_z0 = FNOMIN:
    M_x = R0·F_z·λMx·{q_sx1·λVMx − q_sx2·γ·(1 + p_pMx1·dp_i) + q_sx3·F_y/F_z0
          + q_sx4·cos[q_sx5·arctan{(q_sx6·F_z/F_z0)²}]·sin[q_sx7·γ + q_sx8·arctan(q_sx9·F_y/F_z0)]
          + q_sx10·arctan(q_sx11·F_z/F_z0)·γ}
          + R0·λMx·{F_y·(q_sx13 + q_sx14·|γ|) − F_z·q_sx12·γ·|γ|}."""
    Fz = low_load(Fz, p.FZMIN, 2)
    fz, fy = Fz / p.Fz0, Fy / p.Fz0
    inner = p.QSX1 * p.LVMX - p.QSX2 * gamma * (1.0 + p.PPMX1 * dpi) + p.QSX3 * fy
    if p.QSX4 != 0.0:
        load = p.QSX6 * fz
        inner = inner + p.QSX4 * cos_c_arctan(p.QSX5, load * load) * sin_half_tan(
            p.QSX7 * gamma + p.QSX8 * np.arctan(p.QSX9 * fy))
    if p.QSX10 != 0.0:
        inner = inner + p.QSX10 * np.arctan(p.QSX11 * fz) * gamma
    Mx = times(Fz * inner, p.R0, p.LMX)
    if p.QSX12 != 0.0 or p.QSX13 != 0.0 or p.QSX14 != 0.0:
        abs_g = np.abs(gamma)
        Mx = Mx + p.R0 * p.LMX * (Fy * (p.QSX13 + p.QSX14 * abs_g) - Fz * p.QSX12 * gamma * abs_g)
    return Mx


def rolling_resistance(p: MF6Parameters, Fz_raw: Array, Fx: Array, Vx: Array, kappa_raw: Array,
                       gamma: Array, pres: Array) -> Array:
    """(A48) M_y = −R0·F_z0·λMy·{q_sy1 + q_sy2·F_x/F_z0 + q_sy3·|V_x/V0| + q_sy4·(V_x/V0)⁴
    + (q_sy5 + q_sy6·F_z/F_z0)·γ²}·(F_z/F_z0)^q_sy7·(p/p_i0)^q_sy8 (reading 11), with the
    backward-speed sign (reading 7) and the low-speed fade (reading 11)."""
    Fz = low_load(Fz_raw, p.FZMIN, 1)
    fz = Fz / p.Fz0
    v = Vx / p.LONGVL
    v2 = v * v
    bracket = p.QSY1 + p.QSY2 * (Fx / p.Fz0) + p.QSY3 * np.abs(v) + p.QSY4 * (v2 * v2)
    if p.QSY5 != 0.0 or p.QSY6 != 0.0:
        bracket = bracket + (p.QSY5 + p.QSY6 * fz) * gamma * gamma
    if p.QSY7 != 0.0 and p.QSY8 != 0.0 and np.ndim(fz) and np.shape(pres) == np.shape(fz):
        with np.errstate(divide="ignore"):  # (F_z/F_z0)^q_sy7·(p/p_i0)^q_sy8 as one exp
            log = p.QSY7 * np.log(fz)
            log += p.QSY8 * np.log(pres / p.p0)
        factor = np.exp(log, out=log)
    else:
        factor = _power(fz, p.QSY7)
        if p.QSY8 != 0.0:
            factor = factor * _power(pres / p.p0, p.QSY8)
    My = -p.R0 * p.Fz0 * p.LMY * bracket * factor
    if any_true(Vx < 0.0):
        My = np.where(Vx < 0.0, -My, My)                             # reading 7
    return rolling_low_speed(My, kappa_raw, Vx, p.VXLOW)             # reading 11
