"""MF-Tyre 5.2 relaxation lengths σ_κ (88) and σ_α (89), reported as steady-state outputs."""

from __future__ import annotations

import numpy as np

from models.mf52.parameters import MF52Parameters
from models.mf52.pure_slip import sin_2_arctan

Array = np.ndarray


def longitudinal_relaxation_length(p: MF52Parameters, Fz: Array, dfz: Array) -> Array:
    """(88) σ_κ = F_z·(p_Tx1 + p_Tx2·df_z)·exp(−p_Tx3·df_z)·(R_0/F_z0)·λσκ."""
    sigma = Fz * (p.PTX1 + p.PTX2 * dfz) * (p.R0 / p.Fz0 * p.LSGKP)
    return sigma * np.exp(-p.PTX3 * dfz) if p.PTX3 != 0.0 else sigma


def lateral_relaxation_length(p: MF52Parameters, Fz: Array, gamma: Array) -> Array:
    """(89) σ_α = p_Ty1·sin[2·arctan{F_z/(p_Ty2·F_z0·λFz0)}]·(1 − p_Ky3·|γ|)·R_0·λFz0·λσα."""
    sigma = p.PTY1 * p.R0 * p.LFZO * p.LSGAL * sin_2_arctan(Fz / p.Ty_load)
    return sigma * (1.0 - p.PKY3 * np.abs(gamma)) if p.PKY3 != 0.0 else sigma
