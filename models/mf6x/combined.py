"""MF-Tyre 6.x combined slip: F_x (4.E50)–(4.E57) and F_y (4.E58)–(4.E67)."""

from __future__ import annotations

import numpy as np

from models.fast_trig import sin_c_arctan
from models.mf6x.parameters import MF6Parameters
from models.mf6x.pure_slip import Basic
from models.mf6x.readings import is_number, times
from models.weighting import cos_arctan, weighting

Array = np.ndarray


def longitudinal(p: MF6Parameters, b: Basic, Fx0: Array) -> dict[str, Array]:
    """(4.E50) F_x = G_xα·F_x0."""
    Cxa = p.RCX1                                                       # (4.E55)
    Exa = p.REX1 + p.REX2 * b.dfz                                      # (4.E56)
    if b.limits:
        Exa = np.minimum(Exa, 1.0)                                     # ≤ 1, reading 8
    SHxa = p.RHX1                                                      # (4.E57)
    Bxa = times((p.RBX1 + p.RBX3 * b.gamma * b.gamma)                  # (4.E54)
                * cos_arctan(p.RBX2 * b.kappa), p.LXAL)
    alpha_s = b.alpha + SHxa                                           # (4.E53)
    Gxa = weighting(Bxa, Cxa, Exa, alpha_s, SHxa)                      # (4.E51)/(4.E52)
    return {
        "Bxa": Bxa, "Cxa": np.asarray(Cxa), "Exa": np.asarray(Exa), "SHxa": np.asarray(SHxa),
        "alpha_s": alpha_s, "Gxa": Gxa, "Fx_combined": Gxa * Fx0,     # (4.E50)
    }  # fmt: skip


def lateral_weighting(p: MF6Parameters, b: Basic) -> dict[str, Array]:
    """G_yκ (4.E59)/(4.E60) with (4.E61)–(4.E65)."""
    Byk = times((p.RBY1 + p.RBY4 * b.gamma * b.gamma)                  # (4.E62)
                * cos_arctan(p.RBY2 * (b.alpha - p.RBY3)), p.LYKA)
    Cyk = p.RCY1                                                       # (4.E63)
    Eyk = p.REY1 + p.REY2 * b.dfz                                      # (4.E64)
    if b.limits:
        Eyk = np.minimum(Eyk, 1.0)                                     # ≤ 1, reading 8
    SHyk = p.RHY1 + p.RHY2 * b.dfz                                     # (4.E65)
    kappa_s = b.kappa + SHyk                                           # (4.E61)
    Gyk = weighting(Byk, Cyk, Eyk, kappa_s, SHyk)                      # (4.E59)/(4.E60)
    return {
        "Byk": Byk, "Cyk": np.asarray(Cyk), "Eyk": np.asarray(Eyk), "SHyk": np.asarray(SHyk),
        "kappa_s": kappa_s, "Gyk": Gyk,
    }  # fmt: skip


def lateral(p: MF6Parameters, b: Basic, muy: Array, Fy0: Array, zeta2) -> dict[str, Array]:
    """(4.E58) F_y = G_yκ·F_y0 + S_Vyκ."""
    out = lateral_weighting(p, b)
    DVyk = times(muy * b.Fz * (p.RVY1 + p.RVY2 * b.dfz + p.RVY3 * b.gamma)  # (4.E67)
                 * cos_arctan(p.RVY4 * b.alpha), zeta2)
    SVyk = times(DVyk * sin_c_arctan(p.RVY5, p.RVY6 * b.kappa), p.LVYKA)  # (4.E66)
    if not (is_number(b.smooth) and b.smooth == 1.0):
        SVyk = SVyk * b.smooth                                         # reading 6
    out.update(DVyk=DVyk, SVyk=SVyk, Fy_combined=out["Gyk"] * Fy0 + SVyk)  # (4.E58)
    return out
