"""Aligning torque of MF-MCTyre 1.1: pure slip (142)–(157), combined slip (178)–(184).

The pneumatic trail multiplies the side force from slip only: (143) and (180) use F_y at
γ = 0, as printed (note); the camber moment is in the residual torque M_zr, whose peak D_r
has the extra camber terms q_Dz10, q_Dz11 (155). The trail has no horizontal shift (153);
the shift moved to the residual torque (156).

The trail (144)/(179), the residual torque (146)/(181), the equivalent slip angles
(183)–(184) and the moment arm s (182) have exactly the MF-Tyre 5.2 form; the evaluation
uses the 5.2 functions (models.mf52.aligning, models.mf52.combined_moment) with these
coefficients, and its own F'_y (180).
"""

from __future__ import annotations

import numpy as np


def coefficients(p, Fz, dfz, alpha, gamma):
    """(145)–(156): trail and residual-torque coefficients."""
    R0 = p["UNLOADED_RADIUS"]
    Fz0 = p["FNOMIN"]  # R0/F_z0 in (151) is the file's FNOMIN (note: (80), (83), (84) alike)
    gamma_z = gamma * p["LGAZ"]  # (148)
    abs_gamma_z = np.abs(gamma_z)
    SHt = 0.0  # (153)
    alpha_t = alpha + SHt  # (145)
    Bt = (
        (p["QBZ1"] + p["QBZ2"] * dfz + p["QBZ3"] * dfz**2)
        * (1.0 + p["QBZ4"] * gamma_z + p["QBZ5"] * abs_gamma_z) * p.Ky_over_muy
    )  # (149)  # fmt: skip
    Ct = p["QCZ1"]  # (150)
    Dt = (
        Fz * (p["QDZ1"] + p["QDZ2"] * dfz)
        * (1.0 + p["QDZ3"] * abs_gamma_z + p["QDZ4"] * gamma_z**2) * (R0 / Fz0) * p["LTR"]
    )  # (151): |γ_z| with q_Dz3 in MF-MCTyre  # fmt: skip
    Et = (p["QEZ1"] + p["QEZ2"] * dfz + p["QEZ3"] * dfz**2) * (
        1.0 + (p["QEZ4"] + p["QEZ5"] * gamma_z) * (2.0 / np.pi) * np.arctan(Bt * Ct * alpha_t)
    )
    Et = np.minimum(Et, 1.0)  # (152), E ≤ 1 by clipping (note)
    Br = p["QBZ9"] * p.Ky_over_muy  # (154): no q_Bz10 term in MF-MCTyre
    Dr = (
        Fz * (
            (p["QDZ6"] + p["QDZ7"] * dfz) * p["LRES"]
            + (p["QDZ8"] + p["QDZ9"] * dfz) * gamma_z
            + (p["QDZ10"] + p["QDZ11"] * dfz) * gamma_z * abs_gamma_z
        ) * R0 * p["LMUY"]
    )  # (155)  # fmt: skip
    SHr = p["QHZ1"] + p["QHZ2"] * dfz + (p["QHZ3"] + p["QHZ4"] * dfz) * gamma_z  # (156)
    alpha_r = alpha + SHr  # (147), reading: the printed S_Hf is S_Hr of (156)
    return {
        "gamma_z": gamma_z, "SHt": SHt, "alpha_t": alpha_t, "Bt": Bt, "Ct": Ct, "Dt": Dt,
        "Et": Et, "Br": Br, "Dr": Dr, "SHr": SHr, "alpha_r": alpha_r,
    }  # fmt: skip
