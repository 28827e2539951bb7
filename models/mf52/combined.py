"""MF-Tyre 5.2 combined slip forces: F_x (56)–(64) and F_y (65)–(75).

MF-MCTyre 1.1 has the same combined slip (158)–(177) with three additions, switched on by
its :class:`CombinedTerms` (models.mfmc.evaluate) and each marked at its term below:
r_Bx3·γ² in B_xα (161) and r_By4·γ² in B_yκ (170), with γ unscaled as printed; E_xα ≤ 1
(164); and the κ-induced side force scaled by LKYKA (175) where 5.2 has LVYKA (73).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from models.fast_trig import sin_c_arctan
from models.mf52.parameters import MF52Parameters
from models.weighting import cos_arctan, weighting

if TYPE_CHECKING:
    from models.mfmc._fields import MC11Fields

Array = np.ndarray


@dataclass(frozen=True, slots=True)
class CombinedTerms:
    """Which model's combined-slip terms to use; the defaults are MF-Tyre 5.2's."""

    camber_in_B: bool = False  # + r_Bx3·γ² (161), + r_By4·γ² (170) (MF-MCTyre)
    limit_Exa: bool = False  # E_xα ≤ 1 (164) (MF-MCTyre); (62) has no limit (note)
    kappa_induced_scale: str = "LVYKA"  # λ of S_Vyκ: LVYKA (73); LKYKA in (175)


MF52_TERMS = CombinedTerms()


def longitudinal(
    p: MF52Parameters | MC11Fields,  # MF-MCTyre 1.1 (models.mfmc) reads r_Bx3, r_By4
    dfz: Array,
    kappa: Array,
    alpha: Array,
    Fx0: Array,
    gamma: Array | float = 0.0,
    terms: CombinedTerms = MF52_TERMS,
) -> dict[str, Array]:
    """(56) F_x = F_x0·G_xα with G_xα (64)."""
    Bxa: Any = p.RBX1  # a float, an array once γ or κ enter
    rBx3 = getattr(p, "RBX3", 0.0) if terms.camber_in_B else 0.0  # MF-MCTyre only
    if rBx3 != 0.0:
        Bxa = Bxa + rBx3 * gamma**2                                    # (161) MC: + r_Bx3·γ²
    Bxa = Bxa * cos_arctan(p.RBX2 * kappa) * p.LXAL                    # (59)
    Cxa = p.RCX1                                                       # (60)
    Exa = p.REX1 + p.REX2 * dfz                                        # (62), no limit (note)
    if terms.limit_Exa:
        Exa = np.minimum(Exa, 1.0)                                     # (164) MC: (≤ 1)
    SHxa = p.RHX1                                                      # (63)
    alpha_s = alpha + SHxa                                             # (58)
    Gxa = weighting(Bxa, Cxa, Exa, alpha_s, SHxa)                      # (64)
    return {
        "Bxa": Bxa, "Cxa": np.asarray(Cxa), "Exa": np.asarray(Exa), "SHxa": np.asarray(SHxa),
        "alpha_s": alpha_s, "Gxa": Gxa, "Fx_combined": Fx0 * Gxa,      # (56)
    }  # fmt: skip


def lateral_weighting(
    p: MF52Parameters | MC11Fields,  # MF-MCTyre 1.1 (models.mfmc) reads r_Bx3, r_By4
    dfz: Array,
    kappa: Array,
    alpha: Array,
    gamma: Array | float = 0.0,
    terms: CombinedTerms = MF52_TERMS,
) -> dict[str, Array]:
    """G_yκ (75) with its coefficients (67)–(72)."""
    Byk: Any = p.RBY1  # a float, an array once γ or α enter
    rBy4 = getattr(p, "RBY4", 0.0) if terms.camber_in_B else 0.0  # MF-MCTyre only
    if rBy4 != 0.0:
        Byk = Byk + rBy4 * gamma * gamma                               # (170) MC: + r_By4·γ²
    Byk = Byk * cos_arctan(p.RBY2 * (alpha - p.RBY3)) * p.LYKA         # (68)
    Cyk = p.RCY1                                                       # (69)
    Eyk = p.REY1 + p.REY2 * dfz                                        # (71), no limit (note)
    SHyk = p.RHY1 + p.RHY2 * dfz                                       # (72)
    kappa_s = kappa + SHyk                                             # (67)
    Gyk = weighting(Byk, Cyk, Eyk, kappa_s, SHyk)                      # (75)
    return {
        "Byk": Byk, "Cyk": np.asarray(Cyk), "Eyk": np.asarray(Eyk), "SHyk": np.asarray(SHyk),
        "kappa_s": kappa_s, "Gyk": Gyk,
    }  # fmt: skip


def lateral(
    p: MF52Parameters | MC11Fields,  # MF-MCTyre 1.1 (models.mfmc) reads r_Bx3, r_By4
    Fz: Array,
    dfz: Array,
    kappa: Array,
    alpha: Array,
    gamma: Array,
    muy: Array,
    Fy0: Array,
    terms: CombinedTerms = MF52_TERMS,
) -> dict[str, Array]:
    """(65) F_y = F_y0·G_yκ + S_Vyκ with G_yκ (75) and the κ-induced side force (73)."""
    out = lateral_weighting(p, dfz, kappa, alpha, gamma, terms)        # (67)–(72), (75)
    DVyk = (muy * Fz * (p.RVY1 + p.RVY2 * dfz + p.RVY3 * gamma)        # (74)
            * cos_arctan(p.RVY4 * alpha))
    scale = getattr(p, terms.kappa_induced_scale)                      # λVyκ (73); MC: (175)
    SVyk = DVyk * sin_c_arctan(p.RVY5, p.RVY6 * kappa) * scale         # (73)
    out.update(DVyk=DVyk, SVyk=SVyk, Fy_combined=Fy0 * out["Gyk"] + SVyk)  # (65)
    return out
