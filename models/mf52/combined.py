"""MF-Tyre 5.2 combined slip forces: F_x (56)–(64) and F_y (65)–(75)."""

from __future__ import annotations

import numpy as np

from models.fast_trig import sin_c_arctan
from models.mf52.parameters import MF52Parameters
from models.weighting import cos_arctan, weighting

Array = np.ndarray


def longitudinal(
    p: MF52Parameters, dfz: Array, kappa: Array, alpha: Array, Fx0: Array
) -> dict[str, Array]:
    """(56) F_x = F_x0·G_xα with G_xα (64)."""
    Bxa = p.RBX1 * cos_arctan(p.RBX2 * kappa) * p.LXAL                 # (59)
    Cxa = p.RCX1                                                       # (60)
    Exa = p.REX1 + p.REX2 * dfz                                        # (62), no limit (note)
    SHxa = p.RHX1                                                      # (63)
    alpha_s = alpha + SHxa                                             # (58)
    Gxa = weighting(Bxa, Cxa, Exa, alpha_s, SHxa)                      # (64)
    return {
        "Bxa": Bxa, "Cxa": np.asarray(Cxa), "Exa": np.asarray(Exa), "SHxa": np.asarray(SHxa),
        "Gxa": Gxa, "Fx_combined": Fx0 * Gxa,                          # (56)
    }  # fmt: skip


def lateral(
    p: MF52Parameters,
    Fz: Array,
    dfz: Array,
    kappa: Array,
    alpha: Array,
    gamma: Array,
    muy: Array,
    Fy0: Array,
) -> dict[str, Array]:
    """(65) F_y = F_y0·G_yκ + S_Vyκ with G_yκ (75) and the κ-induced side force (73)."""
    Byk = p.RBY1 * cos_arctan(p.RBY2 * (alpha - p.RBY3)) * p.LYKA      # (68)
    Cyk = p.RCY1                                                       # (69)
    Eyk = p.REY1 + p.REY2 * dfz                                        # (71), no limit (note)
    SHyk = p.RHY1 + p.RHY2 * dfz                                       # (72)
    kappa_s = kappa + SHyk                                             # (67)
    Gyk = weighting(Byk, Cyk, Eyk, kappa_s, SHyk)                      # (75)
    DVyk = (muy * Fz * (p.RVY1 + p.RVY2 * dfz + p.RVY3 * gamma)        # (74)
            * cos_arctan(p.RVY4 * alpha))
    SVyk = DVyk * sin_c_arctan(p.RVY5, p.RVY6 * kappa) * p.LVYKA      # (73)
    return {
        "Byk": Byk, "Cyk": np.asarray(Cyk), "Eyk": np.asarray(Eyk), "SHyk": np.asarray(SHyk),
        "Gyk": Gyk, "DVyk": DVyk, "SVyk": SVyk, "Fy_combined": Fy0 * Gyk + SVyk,  # (65)
    }  # fmt: skip
