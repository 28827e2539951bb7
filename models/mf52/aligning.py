"""MF-Tyre 5.2 pure-slip aligning torque (40)–(55): pneumatic trail and residual torque.

The trail and residual-torque coefficients are shared with combined slip (76)–(82),
which evaluates the same trail (42) and residual torque (44) at equivalent slip angles.
"""

from __future__ import annotations

import numpy as np

from models.fast_trig import magic_cosine
from models.magic import nonzero
from models.mf52.parameters import MF52Parameters

Array = np.ndarray

TWO_OVER_PI = 2.0 / np.pi


def coefficients(
    p: MF52Parameters,
    Fz: Array,
    dfz: Array,
    alpha: Array,
    gamma: Array,
    lateral: dict[str, Array],
) -> dict[str, Array]:
    """B_t … S_Hr of (43)–(54), given the pure lateral force quantities of (29)–(39)."""
    gamma_z = gamma * p.LGAZ                                                  # (47)
    SHt = p.QHZ1 + p.QHZ2 * dfz + (p.QHZ3 + p.QHZ4 * dfz) * gamma_z           # (52)
    alpha_t = alpha + SHt                                                     # (43)
    SHr = lateral["SHy"] + lateral["SVy"] / nonzero(lateral["Ky"])            # (46)
    alpha_r = alpha + SHr                                                     # (45)
    Bt = ((p.QBZ1 + p.QBZ2 * dfz + p.QBZ3 * dfz**2)                           # (48)
          * (1.0 + p.QBZ4 * gamma_z + p.QBZ5 * np.abs(gamma_z)) * p.Ky_over_muy)
    Ct = p.QCZ1                                                               # (49)
    Dt = (Fz * (p.QDZ1 + p.QDZ2 * dfz)                                        # (50)
          * (1.0 + p.QDZ3 * gamma_z + p.QDZ4 * gamma_z**2) * (p.R0 / p.Fz0) * p.LTR)
    # (51) with α_t of (43): the combined trail (77) uses this same E_t.
    Et = (p.QEZ1 + p.QEZ2 * dfz + p.QEZ3 * dfz**2) * (
        1.0 + (p.QEZ4 + p.QEZ5 * gamma_z) * TWO_OVER_PI * np.arctan(Bt * Ct * alpha_t)
    )
    Et = np.minimum(Et, 1.0)                                                  # (51) ≤ 1, note
    Br = p.QBZ9 * p.Ky_over_muy + p.QBZ10 * lateral["By"] * lateral["Cy"]     # (53)
    # (54): λ_r is LRES (λMr); λμγ read as λμy (note, "Scaling factors").
    Dr = Fz * ((p.QDZ6 + p.QDZ7 * dfz) * p.LRES
               + (p.QDZ8 + p.QDZ9 * dfz) * gamma_z) * p.R0 * p.LMUY
    return {
        "gamma_z": gamma_z, "alpha_t": alpha_t, "alpha_r": alpha_r,
        "Bt": Bt, "Ct": np.asarray(Ct), "Dt": Dt, "Et": Et, "SHt": SHt,
        "Br": Br, "Dr": Dr, "SHr": SHr,
    }  # fmt: skip


def trail(c: dict[str, Array], alpha_t: Array, cos_alpha: Array) -> Array:
    """(42)/(77) t = D_t·cos[C_t·arctan{B_t·α_t − E_t·(B_t·α_t − arctan(B_t·α_t))}]·cos(α)."""
    return magic_cosine(c["Bt"], c["Ct"], c["Dt"], c["Et"], alpha_t) * cos_alpha


def residual_torque(c: dict[str, Array], alpha_r: Array, cos_alpha: Array) -> Array:
    """(44)/(79) M_zr = D_r·cos[arctan(B_r·α_r)]·cos(α), with cos(arctan x) = 1/√(1 + x²)."""
    Br_alpha = c["Br"] * alpha_r
    return c["Dr"] * cos_alpha / np.sqrt(1.0 + Br_alpha * Br_alpha)


def pure_aligning(
    c: dict[str, Array], Fy0: Array, cos_alpha: Array
) -> dict[str, Array]:
    """(41) M_z0 = −t·F_y0 + M_zr with t (42) at α_t and M_zr (44) at α_r."""
    t0 = trail(c, c["alpha_t"], cos_alpha)
    Mzr0 = residual_torque(c, c["alpha_r"], cos_alpha)
    return {"t0": t0, "Mzr0": Mzr0, "Mz0": -t0 * Fy0 + Mzr0}


def aligning_stiffness(p: MF52Parameters, dfz: Array, c: dict[str, Array], Ky: Array) -> Array:
    """(55) K_z = −t·K_y with the trail t (42) at α = 0 (α_t = S_Ht, cos α = 1).

    K_z ≈ ∂M_z/∂α at α = 0 in ISO axes (K_y < 0, t > 0); the printed "≈ −∂M_z/∂α"
    belongs to the other sign convention. E_t (51) is taken at α_t = S_Ht too.
    """
    Bt, Ct, SHt = c["Bt"], c["Ct"], c["SHt"]
    Et0 = (p.QEZ1 + p.QEZ2 * dfz + p.QEZ3 * dfz**2) * (
        1.0 + (p.QEZ4 + p.QEZ5 * c["gamma_z"]) * TWO_OVER_PI * np.arctan(Bt * Ct * SHt)
    )
    t_at_zero = magic_cosine(Bt, Ct, c["Dt"], np.minimum(Et0, 1.0), SHt)
    return -t_at_zero * Ky
