"""MF-Tyre 5.2 vertical load from deflection (1), (3) and effective rolling radius (4)–(6)."""

from __future__ import annotations

import numpy as np

from models.mf52.parameters import MF52Parameters

Array = np.ndarray


def normal_load(p: MF52Parameters, rho: Array, rho_dot: Array | float = 0.0) -> Array:
    """(1) F_z = C_z·ρ + K_z·ρ̇ (C_z = VERTICAL_STIFFNESS, K_z = VERTICAL_DAMPING)."""
    return p.VERTICAL_STIFFNESS * np.asarray(rho, float) + p.VERTICAL_DAMPING * np.asarray(
        rho_dot, float
    )


def deflection(p: MF52Parameters, Fz: Array) -> Array:
    """(3) ρ = F_z/C_z (0 when the file gives no vertical stiffness)."""
    if p.VERTICAL_STIFFNESS <= 0.0:
        return np.zeros_like(np.asarray(Fz, float))
    return np.asarray(Fz, float) / p.VERTICAL_STIFFNESS


def effective_rolling_radius(p: MF52Parameters, Fz: Array) -> Array:
    """(4) R_e = R_0 − ρ_Fz0·(D·arctan(B·ρ_d) + F·ρ_d), ρ_Fz0 = F_z0/C_z (5), ρ_d = ρ/ρ_Fz0 (6).

    Uses ρ = F_z/C_z (3) and the unloaded radius R_0 (note). Without a vertical stiffness
    the deflection is unknown and R_e = R_0.
    """
    if p.VERTICAL_STIFFNESS <= 0.0:
        return np.full(np.shape(Fz), p.R0)
    rho_Fz0 = p.Fz0 / p.VERTICAL_STIFFNESS                               # (5)
    rho_d = deflection(p, Fz) / rho_Fz0                                  # (3), (6)
    return p.R0 - rho_Fz0 * (p.DREFF * np.arctan(p.BREFF * rho_d) + p.FREFF * rho_d)  # (4)
