"""MF-Tyre 5.2 pure slip: load increment (14)–(15), Fx0 (16)–(27) and Fy0 (28)–(39).

Each function returns its quantities by their manual names, so the evaluation can hand
them to the result container unchanged. Quantities that depend on the load only keep the
shape of the load input (a curve at one load does the load work once).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from models.fast_trig import magic_sine
from models.magic import nonzero, sgn
from models.mf52.parameters import MF52Parameters

Array = np.ndarray


def sin_2_arctan(x: Array) -> Array:
    """sin(2·arctan x) = 2x/(1 + x²), exactly: (36) and (89) without trigonometry."""
    return 2.0 * x / (1.0 + x * x)


def load_increment(p: MF52Parameters, Fz: Array) -> Array:
    """(14) df_z = (F_z − F'_z0)/F'_z0 with (15) F'_z0 = F_z0·λFz0."""
    return (Fz - p.Fz0s) / p.Fz0s


def horizontal_shift_x(p: MF52Parameters, Fz: Array, dfz: Array, SVx: Array, Kx: Array) -> Array:
    """(26) S_Hx = (p_Hx1 + p_Hx2·df_z)·λHx."""
    return (p.PHX1 + p.PHX2 * dfz) * p.LHX


ShiftX = Callable[[Any, Array, Array, Array, Array], Array]


def longitudinal(
    p: MF52Parameters,
    Fz: Array,
    dfz: Array,
    kappa: Array,
    gamma: Array,
    *,
    shift: ShiftX = horizontal_shift_x,
) -> dict[str, Array]:
    """Pure longitudinal force F_x0(κ, F_z) (16)–(27) and its coefficients.

    ``shift(p, F_z, df_z, S_Vx, K_x)`` gives S_Hx: (26) here; MF-MCTyre 1.1 supplies its
    (125), which is built from S_Vx and K_x.
    """
    gamma_x = gamma * p.LGAX                                          # (19)
    Cx = p.PCX1 * p.LCX                                               # (20)
    mux = (p.PDX1 + p.PDX2 * dfz) * (1.0 - p.PDX3 * gamma_x**2) * p.LMUX  # (22)
    Dx = mux * Fz                                                     # (21)
    Kx = Fz * (p.PKX1 + p.PKX2 * dfz) * np.exp(p.PKX3 * dfz) * p.LKX  # (24)
    Bx = Kx / nonzero(Cx * Dx)                                        # (25)
    SVx = Fz * (p.PVX1 + p.PVX2 * dfz) * p.LVX * p.LMUX               # (27)
    SHx = shift(p, Fz, dfz, SVx, Kx)                                  # (26)
    kappa_x = kappa + SHx                                             # (18)
    Ex = (p.PEX1 + p.PEX2 * dfz + p.PEX3 * dfz**2) * p.LEX            # (23) ...
    if p.PEX4 != 0.0:
        Ex = Ex * (1.0 - p.PEX4 * sgn(kappa_x))                       # ... {1 − p_Ex4·sgn(κx)}
    Ex = np.minimum(Ex, 1.0)                                          # ... (≤ 1), note
    Fx0 = magic_sine(Bx, Cx, Dx, Ex, kappa_x) + SVx                   # (17)
    return {
        "kappa_x": kappa_x, "gamma_x": gamma_x, "mux": mux,
        "Bx": Bx, "Cx": np.asarray(Cx), "Dx": Dx, "Ex": Ex, "Kx": Kx,
        "SHx": SHx, "SVx": SVx, "Fx0": Fx0,
    }  # fmt: skip


def cornering_stiffness(p: MF52Parameters, Fz: Array, gamma_y: Array) -> Array:
    """(36) K_y = p_Ky1·F_z0·sin[2·arctan{F_z/(p_Ky2·F_z0·λFz0)}]·(1 − p_Ky3·|γy|)·λFz0·λKy."""
    Ky = p.PKY1 * p.Fz0 * sin_2_arctan(Fz / p.Ky_load) * p.LFZO * p.LKY
    if p.PKY3 != 0.0:
        Ky = Ky * (1.0 - p.PKY3 * np.abs(gamma_y))
    return Ky


def lateral(
    p: MF52Parameters, Fz: Array, dfz: Array, alpha: Array, gamma: Array
) -> dict[str, Array]:
    """Pure lateral force F_y0(α, γ, F_z) (28)–(39) and its coefficients."""
    gamma_y = gamma * p.LGAY                                          # (31)
    Cy = p.PCY1 * p.LCY                                               # (32)
    muy = (p.PDY1 + p.PDY2 * dfz) * (1.0 - p.PDY3 * gamma_y**2) * p.LMUY  # (34)
    Dy = muy * Fz                                                     # (33)
    Ky = cornering_stiffness(p, Fz, gamma_y)                          # (36)
    By = Ky / nonzero(Cy * Dy)                                        # (37)
    SHy = (p.PHY1 + p.PHY2 * dfz) * p.LHY + p.PHY3 * gamma_y          # (38)
    SVy = Fz * ((p.PVY1 + p.PVY2 * dfz) * p.LVY                       # (39)
                + (p.PVY3 + p.PVY4 * dfz) * gamma_y) * p.LMUY
    alpha_y = alpha + SHy                                             # (30)
    Ey = ((p.PEY1 + p.PEY2 * dfz)                                     # (35) ...
          * (1.0 - (p.PEY3 + p.PEY4 * gamma_y) * sgn(alpha_y)) * p.LEY)
    Ey = np.minimum(Ey, 1.0)                                          # ... (≤ 1), note
    Fy0 = magic_sine(By, Cy, Dy, Ey, alpha_y) + SVy                   # (29)
    return {
        "alpha_y": alpha_y, "gamma_y": gamma_y, "muy": muy,
        "By": By, "Cy": np.asarray(Cy), "Dy": Dy, "Ey": Ey, "Ky": Ky,
        "SHy": SHy, "SVy": SVy, "Fy0": Fy0,
    }  # fmt: skip
