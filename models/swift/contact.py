"""The contact patch of SWIFT-Tyre: contact length (231), contact relaxation (232)–(235),
effective rolling radius (222)–(224) and the relaxation lengths of USE_MODE 1x
(236)–(237). The residual springs (228)–(230) are written once, inline in the right-hand
side of :mod:`models.swift.model`.

Functions with a ``_scalar`` suffix take and return plain floats (they run inside the
time integration, where numpy's per-call overhead would dominate); the others broadcast
numpy arrays.
"""

from __future__ import annotations

import math

import numpy as np

from models.swift.parameters import SwiftParameters

# --- contact length (231) -------------------------------------------------------------
# √(Fz/Fz0) in (231) has an infinite slope at zero load. Through the two-point follower
# (longer contact → other effective height → other load) that makes the enveloping loop
# statically unstable near lift-off on a sloping basic curve: its gain da/dFz·dFz/dw·dw/da
# exceeds 1 below ≈ 500 N for a 20 mm step. Below x_r = CONTACT_ROOT_BLEND·Fz0 the root is
# replaced by the parabola √x_r·u·(1.5 − 0.5·u), u = (Fz/Fz0)/x_r, which meets it with
# equal value and slope at x_r and keeps the slope finite (1.5/√x_r) at zero load (ours;
# a guard the run reports where it acts, models.swift.guards).
CONTACT_ROOT_BLEND = 0.25


_SQRT_BLEND = math.sqrt(CONTACT_ROOT_BLEND)


def _blended_root(fz):
    """The C¹ parabola that stands in for √fz below CONTACT_ROOT_BLEND (floats or arrays)."""
    u = fz / CONTACT_ROOT_BLEND
    return _SQRT_BLEND * u * (1.5 - 0.5 * u)


def _half_length(fz, root, R0: float, q_a1: float, q_a2: float):
    """(231) from the normalised load fz = Fz/Fz0 and its (blended) root: the one place
    of the formula, for floats and arrays alike."""
    return R0 * (q_a2 * fz + q_a1 * root)


def half_contact_length(Fz, R0: float, Fz0: float, q_a1: float, q_a2: float):
    """(231) with Fz normalised by Fz0 (note, step 7): a = R0·(q_a2·Fz/Fz0 + q_a1·√(Fz/Fz0)).

    The manual prints √(Fz²) and √Fz, which only has the dimension of a length when Fz is
    normalised; ``a`` is the *half* contact length (≈ 54 mm at 4 kN for the example tyre).
    Below CONTACT_ROOT_BLEND·Fz0 the root is blended (see above). Vectorised; a load ≤ 0
    gives a = 0.
    """
    fz = np.maximum(np.asarray(Fz, dtype=float), 0.0) / Fz0
    root = np.where(fz >= CONTACT_ROOT_BLEND, np.sqrt(fz), _blended_root(fz))
    return _half_length(fz, root, R0, q_a1, q_a2)


def half_contact_length_scalar(Fz: float, R0: float, Fz0: float, q_a1: float,
                               q_a2: float) -> float:
    """:func:`half_contact_length` for one float (no numpy: it runs inside the integration)."""
    fz = Fz / Fz0 if Fz > 0.0 else 0.0
    root = math.sqrt(fz) if fz >= CONTACT_ROOT_BLEND else _blended_root(fz)
    return _half_length(fz, root, R0, q_a1, q_a2)


# FLT_A filters the contact length against load changes. The manual only calls it a
# "contact length filter"; we read it as the bandwidth [rad/s] of a first-order lag
# da/dt = FLT_A·(a(Fz) − a) (note, step 7: "first-order, inference"). FLT_A ≤ 0: no filter.
def contact_length_rate(a_filtered: float, a_target: float, flt_a: float) -> float:
    """Right-hand side of the FLT_A contact-length filter (inference, see comment above)."""
    return flt_a * (a_target - a_filtered)


# --- contact relaxation (232)–(235) ----------------------------------------------------
# (232) σc = m·a with the adhesion level m. The manual (after Maurice's eq. 3.28) does not
# print m itself. We use the brush-model reading: m is the adhesion fraction of the contact,
# falling linearly with the normalised composite slip s = √((κ/κ_sl)² + (tanα/α_sl)²) to
# full sliding at s = 1, where κ_sl = 3·Dx/Kx and α_sl = 3·|Dy/Ky| are the brush model's
# full-sliding slips for the MF peak and slip stiffness. Near zero slip (233) modifies m
# within the band s < q_amin (α_min = q_amin·α_sl): there |s| is replaced by the C¹
# parabola (s² + q_amin²)/(2·q_amin), so m never reaches 1 and stays smooth.
# At full sliding m is held at ADHESION_MIN so that σc > 0 (a numerical floor, ours; the
# run reports where it acts, models.swift.guards).
ADHESION_MIN = 0.05
FULL_SLIDING_FACTOR = 3.0  # brush model: full sliding at slip = 3·μFz/(slip stiffness)


def full_sliding_slips(Dx: float, Kx: float, Dy: float, Ky: float) -> tuple[float, float]:
    """(κ_sl, α_sl) of the brush model for the MF peak D and slip stiffness K (inference)."""
    tiny = 1e-9
    k_sl = FULL_SLIDING_FACTOR * abs(Dx) / max(abs(Kx), tiny)
    a_sl = FULL_SLIDING_FACTOR * abs(Dy) / max(abs(Ky), tiny)
    return max(k_sl, tiny), max(a_sl, tiny)


def adhesion_level(kappa: float, tan_alpha: float, kappa_sl: float, alpha_sl: float,
                   q_amin: float) -> float:
    """Adhesion level m of (232) with the zero-slip band of (233) (inference, see above)."""
    s = math.hypot(kappa / kappa_sl, tan_alpha / alpha_sl)
    if q_amin > 0.0 and s < q_amin:  # (233): α_min = q_amin·α_sl
        s = (s * s + q_amin * q_amin) / (2.0 * q_amin)
    return max(1.0 - s, ADHESION_MIN)


def contact_damping_time(Vx: float, q_kc1: float, q_kc2: float) -> float:
    """(235): k_cx/c_cx = q_kc1/(1 + q_kc2·|Vx|) [s] (with the forward speed Vx)."""
    return q_kc1 / (1.0 + q_kc2 * abs(Vx))


# --- effective rolling radius (222)–(224) ---------------------------------------------
def effective_rolling_radius(R_omega, rho_z, p: SwiftParameters):
    """(222)–(224): Re = R_Ω − ρFz0·(D·arctan(B·ρd) + F·ρd), ρFz0 = Fz0/Cz, ρd = ρz/ρFz0.

    ``R_omega`` is the free radius (217)–(218), :func:`models.swift.vertical.free_radius`.

    ``rho_z`` is the total radial deflection R_Ω − R_l to the effective plane (note,
    step 8); a negative deflection (no contact) counts as zero. Broadcasts.
    """
    rho_fz0 = p.Fz0 / p.Cz  # (223)
    rho_d = np.maximum(np.asarray(rho_z, dtype=float), 0.0) / rho_fz0  # (224)
    return R_omega - rho_fz0 * (p.dreff * np.arctan(p.breff * rho_d) + p.freff * rho_d)


# --- relaxation lengths without the rigid ring: USE_MODE 1x (236)–(237) ----------------
def relaxation_lengths(p: SwiftParameters, Fz, Kx, Ky, Re):
    """(236)–(237): σκ and σα from the SWIFT stiffnesses, for the transient (1x) model.

    σκ = (a + Kx·(1/c_bx + 1/c_rx + Re²/c_bθ))·λσκ,
    σα = (a − Ky·(1/c_by + 1/c_ry + Re²/c_bγ))·λσα   (Ky < 0 in ISO axes),
    with a the half contact length (231) at Fz (the manual's "α" in (236)–(237) is this a)
    and the nominal belt stiffnesses. Broadcasts over Fz, Kx, Ky, Re.
    """
    a = half_contact_length(Fz, p.R0, p.Fz0, p.q_a1, p.q_a2)
    Re = np.asarray(Re, dtype=float)
    sigma_kappa = (a + np.asarray(Kx) * (1.0 / p.c_bx0 + 1.0 / p.c_rx + Re**2 / p.c_bt0))
    sigma_alpha = (a - np.asarray(Ky) * (1.0 / p.c_by + 1.0 / p.c_ry + Re**2 / p.c_bg))
    return sigma_kappa * p.lsgkp, sigma_alpha * p.lsgal
