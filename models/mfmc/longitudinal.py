"""Longitudinal force of MF-MCTyre 1.1: pure slip (115)–(126), combined slip (158)–(166).

The one structural difference from MF-Tyre 5.2 is the horizontal shift (125): there is no
p_Hx; S_Hx is chosen so that at κ = 0 the free-rolling tyre carries exactly the rolling
resistance force −q_sy1·F_z·λ_My that balances M_y (186).
"""

from __future__ import annotations

import numpy as np

from models.fast_trig import magic_sine
from models.magic import nonzero, sgn
from models.weighting import cos_arctan
from models.weighting import weighting as weighting_function


def pure(p, Fz, dfz, kappa, gamma):
    """(115)–(126): F_x0(κ, γ, F_z) and its coefficients, as a dict of arrays."""
    gamma_x = gamma * p["LGAX"]  # (118)
    Cx = p["PCX1"] * p["LCX"]  # (119)
    mu_x = (p["PDX1"] + p["PDX2"] * dfz) * (1.0 - p["PDX3"] * gamma_x**2) * p["LMUX"]  # (121)
    Dx = mu_x * Fz  # (120)
    Kx = Fz * (p["PKX1"] + p["PKX2"] * dfz) * np.exp(p["PKX3"] * dfz) * p["LKX"]  # (123)
    Bx = Kx / nonzero(Cx * Dx)  # (124)
    SVx = Fz * (p["PVX1"] + p["PVX2"] * dfz) * p["LVX"] * p["LMUX"]  # (126)
    SHx = -(p["QSY1"] * Fz * p["LMY"] + SVx) / nonzero(Kx)  # (125)
    kappa_x = kappa + SHx  # (117)
    Ex = (p["PEX1"] + p["PEX2"] * dfz + p["PEX3"] * dfz**2) * p["LEX"]  # (122) ...
    if p["PEX4"] != 0.0:
        Ex = Ex * (1.0 - p["PEX4"] * sgn(kappa_x))  # ... {1 − p_Ex4·sgn(κ_x)} ...
    Ex = np.minimum(Ex, 1.0)  # ... (≤ 1), by clipping (note)
    Fx0 = magic_sine(Bx, Cx, Dx, Ex, kappa_x) + SVx  # (116)
    return {
        "gamma_x": gamma_x, "Cx": Cx, "mux": mu_x, "Dx": Dx, "Kx": Kx, "Bx": Bx,
        "Ex": Ex, "SHx": SHx, "SVx": SVx, "kappa_x": kappa_x, "Fx0": Fx0,
    }  # fmt: skip


def weighting(p, dfz, kappa, alpha, gamma):
    """(159)–(166): G_xα with r_Bx3 (161); ``gamma`` unscaled, as printed in (161)."""
    Bxa = (p["RBX1"] + p["RBX3"] * gamma**2) * cos_arctan(p["RBX2"] * kappa) * p["LXAL"]  # (161)
    Cxa = p["RCX1"]  # (162)
    Exa = np.minimum(p["REX1"] + p["REX2"] * dfz, 1.0)  # (164), printed with (≤ 1)
    SHxa = p["RHX1"]  # (165)
    alpha_s = alpha + SHxa  # (160)
    Gxa = weighting_function(Bxa, Cxa, Exa, alpha_s, SHxa)  # (166)
    return {"Bxa": Bxa, "Cxa": Cxa, "Exa": Exa, "SHxa": SHxa, "alpha_s": alpha_s, "Gxa": Gxa}
