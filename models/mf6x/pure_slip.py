"""MF-Tyre 6.x basic quantities (4.E1)–(4.E8), F_x0 (4.E9)–(4.E18), F_y0 (4.E19)–(4.E30).

Equation ids are those of Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. (2012), §4.3.2,
and of the paper (Besselink, Schmeitz & Pacejka 2010, "(A..)") where the readings of
models.mf6x.readings say so. Turn slip enters through the ζ factors of a
:class:`models.mf6x.turn_slip.Spin` (None: every ζ = 1, reading 5).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.fast_trig import cos_half_tan, magic_sine, sin_c_arctan
from models.mf6x import turn_slip
from models.mf6x.parameters import MF6Parameters
from models.mf6x.readings import A_MU, EPS, any_true, is_number, sign1, signed_eps, times

Array = np.ndarray


@dataclass(frozen=True, slots=True)
class Basic:
    """The operating point and (4.E1)–(4.E8) shared by every formula of one pass."""

    Fz: Array
    dfz: Array
    dpi: Array
    kappa: Array
    alpha: Array
    gamma: Array
    Vx: Array
    cos_alpha_p: Array   # cos α' = V_cx/V'_c (4.E6), reading 4
    cos_alpha: Array     # cos α (of D_r (4.E47) and V_c)
    LMUX_s: Array | float  # λ*_μx (4.E7)
    LMUY_s: Array | float  # λ*_μy (4.E7)
    LMUX_p: Array | float  # λ'_μx (4.E8)
    LMUY_p: Array | float  # λ'_μy (4.E8)
    limits: bool
    smooth: Array | float  # low-speed factor of the shifts (reading 6)


def basic(p: MF6Parameters, Fz, kappa, alpha, gamma, Vx, pres, limits: bool,
          smooth) -> Basic:
    """(4.E1)–(4.E8) at the evaluation point."""
    dfz = (Fz - p.Fz0s) / p.Fz0s                                     # (4.E2a)
    dpi = (pres - p.p0) / p.p0                                       # (4.E2b)
    speed = np.abs(Vx)
    cos_alpha = cos_half_tan(alpha)
    Vc = speed / np.abs(cos_alpha)          # (3.39) √(V_cx² + V_sy²), V_sy = tan α·|V_cx| (4.E3)
    cos_alpha_p = Vx / (Vc + EPS)                                    # (4.E6), (4.E6a)
    if p.LMUV != 0.0:
        Vsy = np.tan(alpha) * speed                                  # (4.E3), (2.12)
        Vsx = -kappa * speed                                         # (4.E5)
        Vs = np.sqrt(Vsx * Vsx + Vsy * Vsy)
        decay = 1.0 + p.LMUV * Vs / p.LONGVL
        LMUX_s, LMUY_s = p.LMUX / decay, p.LMUY / decay              # (4.E7)
    else:
        LMUX_s, LMUY_s = p.LMUX, p.LMUY                              # (4.E7), λμV = 0
    LMUX_p = A_MU * LMUX_s / (1.0 + (A_MU - 1.0) * LMUX_s)           # (4.E8)
    LMUY_p = A_MU * LMUY_s / (1.0 + (A_MU - 1.0) * LMUY_s)           # (4.E8)
    return Basic(Fz, dfz, dpi, kappa, alpha, gamma, Vx, cos_alpha_p, cos_alpha,
                 LMUX_s, LMUY_s, LMUX_p, LMUY_p, limits, smooth)


def _zero_at_no_load(mu, Fz):
    """μ = 0 where F_z = 0 (MFeval's zero-load correction of the reported μ)."""
    return np.where(Fz == 0.0, 0.0, mu) if any_true(Fz == 0.0) else mu


def _scaled_by_speed(x, smooth):
    return x if (is_number(smooth) and smooth == 1.0) else x * smooth


def longitudinal(p: MF6Parameters, b: Basic, spin: turn_slip.Spin | None) -> dict[str, Array]:
    """Pure longitudinal force F_x0 (4.E9)–(4.E18)."""
    dfz, dpi, Fz = b.dfz, b.dpi, b.Fz
    zeta1 = 1.0 if spin is None else turn_slip.zeta1(p, dfz, b.kappa, spin)  # (4.105)
    Cx = p.PCX1 * p.LCX                                               # (4.E11)
    mux = times((p.PDX1 + p.PDX2 * dfz) * (1.0 + p.PPX3 * dpi + p.PPX4 * dpi * dpi)  # (4.E13)
                * (1.0 - p.PDX3 * b.gamma * b.gamma), b.LMUX_s)
    mux = _zero_at_no_load(mux, Fz)
    Dx = times(mux * Fz, zeta1)                                       # (4.E12)
    Kx = times(Fz * (p.PKX1 + p.PKX2 * dfz) * np.exp(p.PKX3 * dfz)    # (4.E15)
               * (1.0 + p.PPX1 * dpi + p.PPX2 * dpi * dpi), p.LKX)
    CD = Cx * Dx
    Bx = Kx / (CD + signed_eps(Dx))                                   # (4.E16)
    SHx = _scaled_by_speed(times(p.PHX1 + p.PHX2 * dfz, p.LHX), b.smooth)  # (4.E17)
    SVx = _scaled_by_speed(times(Fz * (p.PVX1 + p.PVX2 * dfz), p.LVX, b.LMUX_p, zeta1),
                           b.smooth)                                  # (4.E18)
    kappa_x = b.kappa + SHx                                           # (4.E10)
    Ex = times((p.PEX1 + p.PEX2 * dfz + p.PEX3 * dfz * dfz)           # (4.E14)
               * (1.0 - p.PEX4 * np.sign(kappa_x)), p.LEX)
    if b.limits:
        Ex = np.minimum(Ex, 1.0)                                      # (4.E14) ≤ 1, reading 8
    Fx0 = magic_sine(Bx, Cx, Dx, Ex, kappa_x) + SVx                   # (4.E9)
    if any_true(b.Vx < 0.0):
        Fx0 = np.where(b.Vx < 0.0, -Fx0, Fx0)                         # reading 7
    return {
        "kappa_x": kappa_x, "mux": mux, "Bx": Bx, "Cx": np.asarray(Cx), "Dx": Dx,
        "Ex": Ex, "Kx": Kx, "SHx": SHx, "SVx": SVx, "Fx0": Fx0,
    }  # fmt: skip


def cornering_stiffness(p: MF6Parameters, Fz, dpi, gamma, zeta3=1.0) -> Array:
    """(4.E25) K_yα = p_Ky1·F'_z0·(1 + p_py1·dp_i)·(1 − p_Ky3·|γ|)
    ·sin[p_Ky4·arctan{(F_z/F'_z0)/((p_Ky2 + p_Ky5·γ²)·(1 + p_py2·dp_i))}]·ζ3·λKyα."""
    load = (p.PKY2 + p.PKY5 * gamma * gamma) * (1.0 + p.PPY2 * dpi)
    if any_true(load == 0.0):
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = (Fz / p.Fz0s) / load
        ratio = np.where(np.isnan(ratio), 0.0, ratio)                 # 0/0 at F_z = 0
    else:
        ratio = (Fz / p.Fz0s) / load
    Ky = times((1.0 + p.PPY1 * dpi) * sin_c_arctan(p.PKY4, ratio), p.PKY1 * p.Fz0s, zeta3,
               p.LKY)
    if is_number(gamma) and gamma == 0.0:
        return Ky
    return Ky * (1.0 - p.PKY3 * np.abs(gamma))


def lateral_base(p: MF6Parameters, b: Basic) -> dict[str, Array]:
    """The camber-free factors of (4.E23), (4.E24), (4.E27), (4.E29), shared by F_y0 at γ
    and at γ = 0 (M_z needs both)."""
    dfz, dpi = b.dfz, b.dpi
    return {
        "mu": times((p.PDY1 + p.PDY2 * dfz) * (1.0 + p.PPY3 * dpi + p.PPY4 * dpi * dpi),
                    b.LMUY_s),
        "SVy": times(b.Fz * (p.PVY1 + p.PVY2 * dfz), p.LVY, b.LMUY_p),
        "SHy": times(p.PHY1 + p.PHY2 * dfz, p.LHY),
        "Ey": times(p.PEY1 + p.PEY2 * dfz, p.LEY),
    }


def lateral(p: MF6Parameters, b: Basic, gamma, spin: turn_slip.Spin | None,
            base: dict[str, Array] | None = None, *, force_only: bool = False
            ) -> dict[str, Array]:
    """Pure lateral force F_y0 (4.E19)–(4.E30) at camber ``gamma`` (γ* = γ, reading 4);
    ``base`` is :func:`lateral_base` when already computed. ``force_only``: F_y0 is all
    the caller reads (F_y0(γ = 0) of M_z), so K_yγ0 and K'_yα are left out where F_y0
    does not need them (no camber, no turn slip)."""
    dfz, dpi, Fz = b.dfz, b.dpi, b.Fz
    base = lateral_base(p, b) if base is None else base
    no_camber = is_number(gamma) and gamma == 0.0
    if spin is None:
        zeta2 = zeta3 = 1.0                                           # reading 5
    else:
        zeta2 = turn_slip.zeta2(p, dfz, b.alpha, spin)                # (4.77)
        zeta3 = turn_slip.zeta3(p, spin)                              # (4.79)
    Ky = cornering_stiffness(p, Fz, dpi, gamma, zeta3)                # (4.E25)
    if force_only and no_camber and spin is None:
        Kyg0 = Ky_p = None                                            # not needed by F_y0
    else:
        Kyg0 = times(Fz * (p.PKY6 + p.PKY7 * dfz) * (1.0 + p.PPY5 * dpi), p.LKYC)  # (4.E30)
        Ky_p = Ky + signed_eps(Ky)                                    # (4.E39)
    SVyg = (0.0 if no_camber                                          # (4.E28)
            else times(Fz * (p.PVY3 + p.PVY4 * dfz) * gamma, p.LKYC, b.LMUY_p, zeta2))
    if spin is None:
        SHy = base["SHy"] if no_camber else base["SHy"] + (Kyg0 * gamma - SVyg) / Ky_p  # (4.E27)
    else:
        zeta4 = turn_slip.zeta4(p, b, Kyg0, SVyg, Ky_p, spin)         # (4.84), ζ0 = 0 (4.83)
        SHy = base["SHy"] + zeta4 - 1.0                               # (4.E27)
    SVy = times(base["SVy"], zeta2)                                   # (4.E29) ...
    if not no_camber:
        SVy = SVy + SVyg                                              # ... + S_Vyγ
    SHy = _scaled_by_speed(SHy, b.smooth)                             # reading 6
    SVy = _scaled_by_speed(SVy, b.smooth)
    alpha_y = b.alpha + SHy                                           # (4.E20)
    Cy = p.PCY1 * p.LCY                                               # (4.E21)
    muy = base["mu"] if no_camber else base["mu"] * (1.0 - p.PDY3 * gamma * gamma)  # (4.E23)
    Dy = times(muy * Fz, zeta2)                                       # (4.E22)
    sign_ay = sign1(alpha_y)
    if no_camber:                                                     # (4.E24)
        Ey = base["Ey"] * (1.0 - p.PEY3 * sign_ay)
    else:
        Ey = base["Ey"] * (1.0 + p.PEY5 * gamma * gamma - (p.PEY3 + p.PEY4 * gamma) * sign_ay)
    if b.limits:
        Ey = np.minimum(Ey, 1.0)                                      # (4.E24) ≤ 1, reading 8
    By = Ky / (Cy * Dy + signed_eps(Dy))                              # (4.E26)
    Fy0 = magic_sine(By, Cy, Dy, Ey, alpha_y) + SVy                   # (4.E19)
    muy = _zero_at_no_load(muy, Fz)
    out = {
        "alpha_y": alpha_y, "muy": muy, "By": By, "Cy": np.asarray(Cy), "Dy": Dy,
        "Ey": Ey, "Ky": Ky, "Ky_prime": Ky_p, "Kyg0": Kyg0, "SVyg": np.asarray(SVyg),
        "SHy": SHy, "SVy": SVy, "Fy0": Fy0, "zeta2": np.asarray(zeta2),
    }  # fmt: skip
    if Kyg0 is None:  # force_only
        del out["Ky_prime"], out["Kyg0"]
    return out
