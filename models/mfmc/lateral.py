"""Lateral force of MF-MCTyre 1.1: pure slip with the camber force inside the sine
(127)–(141). Combined slip (167)–(177) is MF-Tyre 5.2's (65)–(75) with r_By4 (170) and
LKYKA (175): models.mf52.combined with the MC terms (models.mfmc.evaluate.COMBINED).

Unlike MF-Tyre 5.2, camber does not shift the curve (no S_Vy, no p_Hy3): the camber force
has its own Magic Formula, B_γ, C_γ, E_γ, K_γ, added to the slip term *inside* the sine
(128), so that side force from slip and from camber saturate together at D_y. With
C_y + C_γ < 2 the sine argument stays within ±π and the force never turns back.
"""

from __future__ import annotations

import numpy as np

from models.fast_trig import sin_c_arctan, sin_half_tan
from models.magic import magic_argument, nonzero, sgn


def pure(p, Fz, dfz, alpha, gamma):
    """(127)–(141): F_y0(α, γ, F_z) and its coefficients, as a dict of arrays."""
    return _pure(p, Fz, dfz, alpha, gamma, camber=True)


def pure_at_zero_camber(p, Fz, dfz, alpha):
    """F_y0(α, γ = 0, F_z): the side force the trail acts on in (143) and (180).

    Every camber dependence goes: μ_y, E_y, K_y at γ = 0 and no camber term in (128).
    """
    return _pure(p, Fz, dfz, alpha, 0.0, camber=False)


def _pure(p, Fz, dfz, alpha, gamma, *, camber: bool):
    Fz0 = p["FNOMIN"]
    gamma_y = gamma * p["LGAY"]  # (130)
    gamma_y2 = gamma_y * gamma_y
    SHy = p["PHY1"] * p["LHY"]  # (137)
    alpha_y = alpha + SHy  # (129)
    Cy = p["PCY1"] * p["LCY"]  # (131)
    mu_y = p["PDY1"] * np.exp(p["PDY2"] * dfz) * (1.0 - p["PDY3"] * gamma_y2) * p["LMUY"]  # (133)
    Dy = mu_y * Fz  # (132)
    Ey = p["PEY1"] + p["PEY2"] * gamma_y2  # (134) ...
    if p["PEY3"] != 0.0 or p["PEY4"] != 0.0:  # ... + (p_Ey3 + p_Ey4·γ_y)·sgn(α_y) ...
        Ey = Ey + (p["PEY3"] + p["PEY4"] * gamma_y) * sgn(alpha_y)
    Ey = np.minimum(Ey * p["LEY"], 1.0)  # ... (≤ 1), by clipping (note)
    Ky_load = nonzero((p["PKY3"] + p["PKY4"] * gamma_y2) * Fz0 * p["LFZO"])
    Ky = (
        p["PKY1"] * Fz0 * sin_c_arctan(p["PKY2"], Fz / Ky_load)
        * (1.0 - p["PKY5"] * gamma_y2) * p["LFZO"] * p["LKY"]
    )  # (135)  # fmt: skip
    By = Ky / nonzero(Cy * Dy)  # (136)
    out = {
        "gamma_y": gamma_y, "SHy": SHy, "alpha_y": alpha_y, "Cy": Cy, "muy": mu_y, "Dy": Dy,
        "Ey": Ey, "Ky": Ky, "By": By,
    }  # fmt: skip
    argument = Cy * np.arctan(magic_argument(By, Ey, alpha_y))
    if camber:
        Cgam = p["PCY2"] * p["LCC"]  # (138)
        Kgam = (p["PKY6"] + p["PKY7"] * dfz) * Fz * p["LKC"]  # (139)
        Egam = np.minimum(p["PEY5"] * p["LEC"], 1.0)  # (140)
        Bgam = Kgam / nonzero(Cgam * Dy)  # (141), D_γ = D_y (see camber_argument)
        argument = argument + Cgam * np.arctan(camber_argument(Bgam, Egam, gamma_y))
        out.update(Cgam=Cgam, Kgam=Kgam, Egam=Egam, Bgam=Bgam)
    out["Fy0"] = Dy * sin_half_tan(argument)  # (128)
    return out


def camber_argument(Bgam, Egam, gamma_y):
    """The camber part of (128): B_γ·γ_y − E_γ·(B_γ·γ_y − arctan(B_γ·γ_y)).

    Reading of (128): the manual prints the innermost arctan as arctan(B_γ·α_γ); there is no
    α_γ anywhere in the model, and with γ_y the camber term is a Magic Formula in γ_y like
    the slip term is in α_y. (141) divides K_γ by C_γ·D_γ; the camber term shares D_y, so
    D_γ = D_y and K_γ = ∂F_y0/∂γ_y at α_y = 0, γ = 0 as (139) states.
    """
    return magic_argument(Bgam, Egam, gamma_y)
