"""MF-Tyre 5.2 combined-slip aligning torque (76)–(82)."""

from __future__ import annotations

import numpy as np

from models.magic import nonzero, sgn
from models.mf52 import aligning
from models.mf52.parameters import MF52Parameters

Array = np.ndarray


def equivalent_slip_angle(alpha_x: Array, ratio_kappa_sq: Array) -> Array:
    """(81)/(82) α_eq = arctan√(tan²α + (K_x/K_y)²κ²)·sgn(α), sgn(0) = +1 (note)."""
    tan_a = np.tan(alpha_x)
    return np.arctan(np.sqrt(tan_a * tan_a + ratio_kappa_sq)) * sgn(alpha_x)


def aligning_torque(
    p: MF52Parameters,
    dfz: Array,
    kappa: Array,
    gamma: Array,
    cos_alpha: Array,
    c: dict[str, Array],
    Kx: Array,
    Ky: Array,
    Fx: Array,
    Fy: Array,
    SVyk: Array,
    *,
    Fy_prime: Array | None = None,
) -> dict[str, Array]:
    """(76) M'_z = −t·F'_y + M_zr + s·F_x at the equivalent slip angles (81)–(82).

    ``Fy_prime`` replaces (78) where a model defines F'_y otherwise (MF-MCTyre (180)).
    """
    ratio_kappa = Kx / nonzero(Ky) * kappa
    ratio_kappa_sq = ratio_kappa * ratio_kappa
    alpha_t_eq = equivalent_slip_angle(c["alpha_t"], ratio_kappa_sq)           # (81)
    alpha_r_eq = equivalent_slip_angle(c["alpha_r"], ratio_kappa_sq)           # (82)
    t = aligning.trail(c, alpha_t_eq, cos_alpha)                               # (77)
    Mzr = aligning.residual_torque(c, alpha_r_eq, cos_alpha)                   # (79)
    if Fy_prime is None:
        # (78): in 5.2 F'_y = F_y − S_Vyκ with F_y as computed, camber included (note).
        Fy_prime = Fy - SVyk
    s = ((p.SSZ1 + p.SSZ2 * (Fy / p.Fz0) + (p.SSZ3 + p.SSZ4 * dfz) * gamma)    # (80)
         * p.R0 * p.LS)
    Mz = -t * Fy_prime + Mzr + s * Fx                                          # (76)
    return {
        "alpha_t_eq": alpha_t_eq, "alpha_r_eq": alpha_r_eq,
        "t": t, "Mzr": Mzr, "Fy_prime": Fy_prime, "s": s, "Mz_combined": Mz,
    }  # fmt: skip
