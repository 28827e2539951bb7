"""Relaxation lengths σ_κ, σ_α for a tyre, and the gyroscopic couple (95)–(98), (196)–(198).

σ depends on load and camber only (not on the slip), so it is read from one steady-state
evaluation at the inputs' F_z and γ, by the model's ``relaxation_lengths`` (its registry
spec):
- MF-Tyre 5.2: (88)–(89); MF-MCTyre 1.1: (189)–(190) — both reported by the model's
  steady-state evaluation as ``sigma_kappa``, ``sigma_alpha``;
- SWIFT-Tyre 1.0 in USE_MODE 1x (no rigid ring): (236)–(237) from the SWIFT stiffnesses
  (models.swift.contact.relaxation_lengths), with K_x, K_y and R_e of the same evaluation.
"""

from __future__ import annotations

import numpy as np

Array = np.ndarray

# A relaxation length cannot vanish in (86)–(87) (it divides the state in (90)–(91)); at
# lift-off or for a degenerate data set it is held at 1 mm, far below any contact length.
SIGMA_MIN = 1e-3


def relaxation_lengths(tyre, Fz, gamma, Vx, *, use_mode: int, limits: bool = True,
                       **inputs):
    """(σ_κ, σ_α, notes) at loads ``Fz`` and cambers ``gamma`` (arrays broadcast);
    ``inputs`` are the model's extra inputs (p=, phit=, turn_slip=)."""
    r = tyre.evaluate(Fz, 0.0, 0.0, gamma, Vx, use_mode=use_mode, limits=limits, **inputs)
    sigma_kappa, sigma_alpha, notes = tyre.spec.relaxation_lengths(tyre, r)
    notes = list(notes)
    sigma_kappa = np.asarray(sigma_kappa, dtype=float)
    sigma_alpha = np.asarray(sigma_alpha, dtype=float)
    if (sigma_kappa < SIGMA_MIN).any() or (sigma_alpha < SIGMA_MIN).any():
        notes.append(f"relaxation length below {SIGMA_MIN * 1e3:g} mm held at that value")
    return np.maximum(sigma_kappa, SIGMA_MIN), np.maximum(sigma_alpha, SIGMA_MIN), notes


# (97) holds "for pure cornering conditions": MF-Tyre 5.2 takes the factor as 1 where
# there is no combined slip (see gyroscopic_couple).
GYROSCOPIC_FACTOR_IS_ONE_WITHOUT_COMBINED_SLIP = True


def gyroscopic_couple(tyre, result, Vr, dv_dt):
    """(95)–(96) / (196)–(197): M_z,gyr = c_gyr·m_belt·V_r·dv/dt·cos[arctan(B_r·α_r,eq)].

    c_gyr = q_Tz1·λ_gyr, m_belt = MBELT, V_r = R_e·Ω = V_x − V_sx (106), (110).
    Reading (GYROSCOPIC_FACTOR_IS_ONE_WITHOUT_COMBINED_SLIP): MF-Tyre 5.2 sets the cosine
    factor to 1 "for pure cornering conditions" (97), so it is 1 in the modes without
    combined slip (USE_MODE 11–13) and (95) as printed, with α_r,eq (81), in USE_MODE 14;
    MF-MCTyre 1.1 (196) has no (97) and keeps the factor in every mode (α_r itself where
    κ plays no part). In steady state dv/dt = 0 and the couple vanishes.
    """
    p = tyre.params
    c_gyr = p.get("QTZ1", 0.0) * p.get("LGYR", 1.0)  # (96)/(197)
    couple = c_gyr * p.get("MBELT", 0.0) * Vr * dv_dt
    combined = abs(result.use_mode) % 10 == 4  # the steady part of USE_MODE 14 (Table 18)
    factor_is_one = (not tyre.spec.gyroscopic_cosine_always and not combined
                     and GYROSCOPIC_FACTOR_IS_ONE_WITHOUT_COMBINED_SLIP)
    if not factor_is_one:
        alpha_r = result["alpha_r_eq"] if "alpha_r_eq" in result else result["alpha_r"]
        Br_alpha = result["Br"] * alpha_r
        couple = couple / np.sqrt(1.0 + Br_alpha * Br_alpha)  # cos(arctan x) = 1/√(1 + x²)
    return couple
