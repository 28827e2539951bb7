"""Relaxation lengths of MF-MCTyre 1.1: σ_κ (189) and σ_α (190) with p_Ty3.

They depend on load and camber only, never on the slip, so the steady-state evaluation
reports them and the transient layer (models.transient) integrates with them.
"""

from __future__ import annotations

from models.fast_trig import sin_c_arctan
from models.magic import nonzero
from models.mf52.relaxation import longitudinal_relaxation_length  # (189) ≡ (88)

__all__ = ["lateral_relaxation_length", "longitudinal_relaxation_length"]


def lateral_relaxation_length(p, Fz, gamma):
    """(190): σ_α = p_Ty1·sin[p_Ty2·arctan{F_z/((p_Ty3 + p_Ky4·γ²)·F_z0·λ_Fz0)}]
    ·(1 − p_Ky5·γ²)·R0·λ_Fz0·λ_σα, with γ unscaled as printed."""
    gamma2 = gamma * gamma
    load = nonzero((p.PTY3 + p.PKY4 * gamma2) * p.Fz0 * p.LFZO)
    return (
        p.PTY1 * sin_c_arctan(p.PTY2, Fz / load)
        * (1.0 - p.PKY5 * gamma2) * p.R0 * p.LFZO * p.LSGAL
    )  # fmt: skip
