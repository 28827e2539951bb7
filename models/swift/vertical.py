"""Vertical force of SWIFT-Tyre: free radius (217)–(219), overall characteristic (220)–(221),
the residual vertical spring in series with the belt, and bottoming.

Readings (docs/readings.md, "Vertical force"):
- (220) with its missing bracket: Fz = s·(q_Fz2·ρ̄z² + q_Fz1·ρ̄z)·Fz0 with the factor
  s = 1 + q_V2·|Ω̄| − (q_Fcx·F̄x)² − (q_Fcy·F̄y)² (:func:`load_factor`), Ω̄ = Ω/Ω0, where
  q_V2 is ``SwiftParameters.q_v2``: Q_V2/Ω0 for a SWIFT-Tyre 1.0 file (the ruling,
  :data:`models.swift.parameters.SPEED_TERM_READING`);
- q_Fz1 from (221) (``SwiftParameters.q_fz1``);
- the residual spring sits in series with the belt's vertical spring c_bz (= c_bx, (212))
  and is chosen so that the pair reproduces (220) statically: for a residual deflection
  ρr the force u·Fz0 solves u = s·P(ρ̄r + ε·u), P(ρ̄) = q_Fz2·ρ̄² + q_Fz1·ρ̄,
  ε = Fz0/(c_bz·R0) — a quadratic in u, solved in closed form
  (:func:`residual_vertical_force`), with the belt stiffness of the moment. A series
  pair is softer than either spring, so this works only while the stiffness of (220)
  stays below c_bz. Where it would not (with Q_V2 as printed, ≈ 2.5, above ≈ 18 m/s;
  with the ruling only at extreme speed and load, e.g. 6 kN over the 20 mm cleat at
  60 m/s), the factor s is capped so that the stiffness of (220) at the residual
  deflection stays at most :data:`MAX_SERIES_STIFFNESS_RATIO`·c_bz (ours) — a guard the
  run reports with its time spans (:mod:`models.swift.guards`), never silently; it does
  not act on the example tyre over the preset roads at 1–40 m/s;
- bottoming: the linear BOTTOM_STIFF spring acts once the loaded radius falls below
  RIM_RADIUS + BOTTOM_OFFST, and the larger of the two curves is taken, blended over a
  band BOTTOM_TRNSF wide in force (Fig. 42) (:func:`with_bottoming`).
"""

from __future__ import annotations

import math

from models.swift.parameters import SwiftParameters

# Largest stiffness of the overall characteristic (220) the series pair is asked to give,
# as a fraction of the belt's vertical stiffness (module docstring; the residual spring is
# then at most 1/(1/0.8 − 1) = 4 times stiffer than the belt). A reported guard.
MAX_SERIES_STIFFNESS_RATIO = 0.8


def normalised_spin(Omega, p: SwiftParameters):
    """Ω̄ = Ω/Ω0 with Ω0 = V0/R0 (200): the normalisation of (208), (217), (220)."""
    return Omega / p.Omega0


def free_radius_of_spin(om, q_re0: float, q_v1: float, R0: float):
    """(217)–(218): R_Ω = (q_re0 + q_V1·Ω̄²)·R0 at the normalised spin Ω̄ — the one place of
    the formula; plain floats (the right-hand side calls it) or numpy arrays."""
    return (q_re0 + q_v1 * om * om) * R0


def free_radius(Omega, p: SwiftParameters):
    """(217)–(218) at the spin Ω [rad/s]: floats or numpy arrays."""
    return free_radius_of_spin(normalised_spin(Omega, p), p.q_re0, p.q_v1, p.R0)


def load_factor(Omega: float, Fx: float, Fy: float, p: SwiftParameters) -> float:
    """The bracket of (220): 1 + q_V2·|Ω̄| − (q_Fcx·Fx/Fz0)² − (q_Fcy·Fy/Fz0)²."""
    fx, fy = p.q_fcx * Fx / p.Fz0, p.q_fcy * Fy / p.Fz0
    return 1.0 + p.q_v2 * abs(normalised_spin(Omega, p)) - fx * fx - fy * fy


def overall_vertical_force(rho_z: float, factor: float, p: SwiftParameters) -> float:
    """(220): the overall static Fz at total deflection ρz = R_Ω − R_l (0 without contact)."""
    if rho_z <= 0.0:
        return 0.0
    r = rho_z / p.R0  # (219)
    return factor * (p.q_fz2 * r * r + p.q_fz1 * r) * p.Fz0


def overall_deflection(Fz: float, factor: float, p: SwiftParameters) -> float:
    """The inverse of (220): total deflection ρz at load Fz."""
    if Fz <= 0.0:
        return 0.0
    u = Fz / (factor * p.Fz0)
    if p.q_fz2 == 0.0:
        return u / p.q_fz1 * p.R0
    return 2.0 * u / (p.q_fz1 + math.sqrt(p.q_fz1 * p.q_fz1 + 4.0 * p.q_fz2 * u)) * p.R0


def residual_vertical_force(rho_r: float, factor: float, c_bz: float,
                            p: SwiftParameters) -> float:
    """Force of the residual vertical spring at deflection ρr (series pair reproduces (220)).

    Solves A·u² + B·u + C = 0 for u = Fz/Fz0 with A = s·q2·ε², B = s·ε·(2·q2·ρ̄r + q1) − 1,
    C = s·P(ρ̄r) (module docstring); the root that vanishes with ρr, in the form that stays
    accurate for small C. B + 1 is the stiffness of (220) at ρr over c_bz: s is capped so
    that B + 1 ≤ MAX_SERIES_STIFFNESS_RATIO.
    """
    if rho_r <= 0.0 or factor <= 0.0:
        return 0.0
    r = rho_r / p.R0
    eps = p.Fz0 / (c_bz * p.R0)
    factor = min(factor, MAX_SERIES_STIFFNESS_RATIO / (eps * (2.0 * p.q_fz2 * r + p.q_fz1)))
    a = factor * p.q_fz2 * eps * eps
    b = factor * eps * (2.0 * p.q_fz2 * r + p.q_fz1) - 1.0
    c = factor * (p.q_fz2 * r * r + p.q_fz1 * r)
    disc = b * b - 4.0 * a * c
    # beyond the fold of the series characteristic (a belt softer than the tyre, far outside
    # any real deflection) keep the force growing linearly instead of failing
    root = math.sqrt(disc) if disc > 0.0 else 0.0
    denom = -b + root
    if denom <= 1e-12:
        return factor * (p.q_fz2 * r * r + p.q_fz1 * r) * p.Fz0
    return 2.0 * c / denom * p.Fz0


def bottoming_force(R_l: float, p: SwiftParameters) -> float:
    """The linear bottoming spring (Fig. 42): BOTTOM_STIFF·(RIM_RADIUS + BOTTOM_OFFST − R_l)."""
    return p.bottom_stiff * (p.rim_radius + p.bottom_offst - R_l)


def with_bottoming(Fz: float, R_l: float, p: SwiftParameters) -> float:
    """max(normal curve, bottoming curve), C¹-blended over BOTTOM_TRNSF (a force, Fig. 42).

    The bottoming curve is independent of the normal spring; "the actual point where the
    vertical force starts to increase is the point of intersection" of the two, and within
    a band of width T = BOTTOM_TRNSF around it the quadratic (a+b)/2 + (d² + h²)/(4h),
    d = a − b, h = T/2, joins them with matching slopes.
    """
    if p.bottom_stiff <= 0.0:
        return Fz
    fb = bottoming_force(R_l, p)
    d = Fz - fb
    h = 0.5 * p.bottom_trnsf
    if h <= 0.0:
        return max(Fz, fb)
    if d >= h:
        return Fz
    if d <= -h:
        return fb
    return 0.5 * (Fz + fb) + (d * d + h * h) / (4.0 * h)
