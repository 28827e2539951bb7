"""The rigid ring: belt stiffness corrections (208)–(210) and gravity (207). The belt
forces and torques on the rim (211)–(216) are written once, inline in the right-hand side
of :mod:`models.swift.model`.

Plain-float functions: they run inside the time integration. Stiffnesses and dampings are
the physical ones of :class:`~models.swift.parameters.SwiftParameters` (c̄·ρ̄·Fz0 = c·ρ;
the damping terms use k = 2κ√(m·c) as docs/readings.md, "Damping", reads them).
"""

from __future__ import annotations

import math

from models.swift.parameters import SwiftParameters

# (209)–(210) can drive the stiffness to zero or below at high speed and load (Q_BVX ≈ 4 in
# the example file). The factor 1 − q·√Qv is held at least at this fraction of the nominal
# stiffness so the ring never loses its spring (our safeguard; a guard the run reports,
# models.swift.guards).
BELT_STIFFNESS_FLOOR = 0.1


def speed_deflection_measure(Omega: float, rho_q: float, p: SwiftParameters) -> float:
    """(208): Qv = |Ω̄|·ρ̄, Ω̄ = Ω/Ω0, ρ̄ = ρq/R0.

    ``rho_q`` stands for √(ρbx² + ρbz²) of (208), read as the deflection the belt's load
    would give at the nominal stiffness, |F_b|/c_bx0, at the operating point
    (:data:`models.swift.model.BELT_STIFFNESS_LAG` explains why).
    """
    return abs(Omega / p.Omega0) * max(rho_q, 0.0) / p.R0


def belt_stiffness(Omega: float, rho_q: float, p: SwiftParameters) -> tuple[float, float]:
    """(209)–(210): the in-plane translation and wind-up stiffnesses (c_bx, c_bθ) now."""
    root = math.sqrt(speed_deflection_measure(Omega, rho_q, p))
    fx = max(1.0 - p.q_bvx * root, BELT_STIFFNESS_FLOOR)  # (209)
    ft = max(1.0 - p.q_bvt * root, BELT_STIFFNESS_FLOOR)  # (210)
    return p.c_bx0 * fx, p.c_bt0 * ft


def gravity_force(p: SwiftParameters) -> float:
    """(207): F_grv = c_grv·m̄_b·m0 along global Z (C_GRV = −9.81: downward)."""
    return p.c_grv * p.m_b
