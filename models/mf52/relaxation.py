"""MF-Tyre 5.2 relaxation lengths σ_κ (88) and σ_α (89), reported as steady-state outputs."""

from __future__ import annotations

import numpy as np

from models.mf52.parameters import MF52Parameters

Array = np.ndarray


def longitudinal_relaxation_length(p: MF52Parameters, Fz: Array, dfz: Array) -> Array:
    """(88) σ_κ = F_z·(p_Tx1 + p_Tx2·df_z)·exp(−p_Tx3·df_z)·(R_0/F_z0)·λσκ."""
    return Fz * (p.PTX1 + p.PTX2 * dfz) * np.exp(-p.PTX3 * dfz) * (p.R0 / p.Fz0) * p.LSGKP


def lateral_relaxation_length(p: MF52Parameters, Fz: Array, gamma: Array) -> Array:
    """(89) σ_α = p_Ty1·sin[2·arctan{F_z/(p_Ty2·F_z0·λFz0)}]·(1 − p_Ky3·|γ|)·R_0·λFz0·λσα."""
    return (p.PTY1 * np.sin(2.0 * np.arctan(Fz / p.Ty_load)) * (1.0 - p.PKY3 * np.abs(gamma))
            * p.R0 * p.LFZO * p.LSGAL)
