"""Longitudinal force of MF-MCTyre 1.1: pure slip (115)–(126).

(115)–(126) are MF-Tyre 5.2's (16)–(27) (models.mf52.pure_slip.longitudinal) except the
horizontal shift (125): there is no p_Hx; S_Hx is chosen so that at κ = 0 the free-rolling
tyre carries exactly the rolling resistance force −q_sy1·F_z·λ_My that balances M_y (186).
Combined slip (158)–(166) is (56)–(64) with r_Bx3 (161) and E_xα ≤ 1 (164):
models.mf52.combined with the MC terms (models.mfmc.evaluate.COMBINED).
"""

from __future__ import annotations

from models.magic import nonzero
from models.mf52 import pure_slip


def rolling_resistance_shift(p, Fz, dfz, SVx, Kx):
    """(125) S_Hx = −(q_sy1·F_z·λ_My + S_Vx)/K_x: F_x0(κ = 0) = −q_sy1·F_z·λ_My."""
    return -(p.QSY1 * Fz * p.LMY + SVx) / nonzero(Kx)


def pure(p, Fz, dfz, kappa, gamma):
    """(115)–(126): F_x0(κ, γ, F_z) and its coefficients, with S_Hx from (125)."""
    return pure_slip.longitudinal(p, Fz, dfz, kappa, gamma, shift=rolling_resistance_shift)
