"""Normal load of MF-MCTyre 1.1 from the compression of a round cross-section (99)–(100).

A motorcycle tyre rolls on its shoulder when cambered: the compression is measured from the
centre of a cross-section of radius r_t = WIDTH/2 (Table 26, Table 42), so at constant axle
height h_a the deflection changes with camber as r_t + (R0 − r_t)·cos γ − h_a.

The effective rolling radius (101)–(105) is MF-Tyre 5.2's (2)–(6) verbatim, from ρ = F_z/C_z
(102): models.mf52.radius.effective_rolling_radius, re-exported here.
"""

from __future__ import annotations

import numpy as np

from models.mf52.radius import effective_rolling_radius  # (103)–(105) ≡ (4)–(6)
from models.mfmc.params import prepare

__all__ = ["compression", "cross_section_radius", "effective_rolling_radius", "normal_load"]


def cross_section_radius(params) -> float:
    """r_t = 0.5·W (99), W = WIDTH, the nominal section width."""
    return 0.5 * prepare(params)["WIDTH"]


def compression(params, h_a, gamma, h_a_dot=0.0, gamma_dot=0.0):
    """(99): ρ = max(0, ρ'), ρ' = r_t + (R0 − r_t)·cos γ − h_a; returns (ρ, dρ/dt).

    ``h_a`` is the axle height above the road tangent plane; dρ/dt follows from
    differentiating ρ' (zero where the tyre is off the ground, ρ' ≤ 0).
    """
    p = prepare(params)
    R0 = p["UNLOADED_RADIUS"]
    r_t = 0.5 * p["WIDTH"]
    gamma = np.asarray(gamma, dtype=float)
    rho_prime = r_t + (R0 - r_t) * np.cos(gamma) - np.asarray(h_a, dtype=float)
    rho_prime_dot = -(R0 - r_t) * np.sin(gamma) * gamma_dot - np.asarray(h_a_dot, dtype=float)
    in_contact = rho_prime > 0.0
    return np.where(in_contact, rho_prime, 0.0), np.where(in_contact, rho_prime_dot, 0.0)


def normal_load(params, h_a, gamma=0.0, h_a_dot=0.0, gamma_dot=0.0):
    """(100): F_z = C_z·ρ + K_z·dρ/dt, with ρ from (99).

    The damper cannot pull the tyre onto the road, so F_z is not allowed below zero.
    """
    p = prepare(params)
    rho, rho_dot = compression(p, h_a, gamma, h_a_dot, gamma_dot)
    Fz = p["VERTICAL_STIFFNESS"] * rho + p["VERTICAL_DAMPING"] * rho_dot
    return np.maximum(Fz, 0.0)
