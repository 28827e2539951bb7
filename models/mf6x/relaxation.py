"""MF-Tyre 6.x relaxation lengths from the structural stiffnesses (paper (17)–(19)).

σ_κ = |K_xκ/C_x|, σ_α = |K_yα/C_y| with the overall tyre stiffnesses
C_x = c_x0·(1 + p_cfx1·df_z + p_cfx2·df_z²)·(1 + p_cfx3·dp_i)   (17)
C_y = c_y0·(1 + p_cfy1·df_z + p_cfy2·df_z²)·(1 + p_cfy3·dp_i)   (18)
(c_x0 = LONGITUDINAL_STIFFNESS, c_y0 = LATERAL_STIFFNESS). A file without a structural
stiffness has no relaxation length: it is reported as 0 (no lag), never as a division by 0.
"""

from __future__ import annotations

import numpy as np

from models.mf6x.parameters import MF6Parameters

Array = np.ndarray


def longitudinal_stiffness(p: MF6Parameters, dfz, dpi) -> Array:
    """(17) C_x."""
    return (p.LONGITUDINAL_STIFFNESS * (1.0 + p.PCFX1 * dfz + p.PCFX2 * dfz * dfz)
            * (1.0 + p.PCFX3 * dpi))


def lateral_stiffness(p: MF6Parameters, dfz, dpi) -> Array:
    """(18) C_y."""
    return (p.LATERAL_STIFFNESS * (1.0 + p.PCFY1 * dfz + p.PCFY2 * dfz * dfz)
            * (1.0 + p.PCFY3 * dpi))


def _ratio(K, C) -> Array:
    with np.errstate(divide="ignore", invalid="ignore"):
        sigma = np.abs(K / C)
    return np.where(np.isfinite(sigma), sigma, 0.0)


def longitudinal_relaxation_length(p: MF6Parameters, Kx, dfz, dpi) -> Array:
    """(19) σ_κ = |K_xκ/C_x|."""
    return _ratio(Kx, longitudinal_stiffness(p, dfz, dpi))


def lateral_relaxation_length(p: MF6Parameters, Ky, dfz, dpi) -> Array:
    """(19) σ_α = |K_yα/C_y|."""
    return _ratio(Ky, lateral_stiffness(p, dfz, dpi))


def relaxation_lengths(p: MF6Parameters, Fz, gamma=0.0, pressure=None, Vx=None, *,
                       limits: bool = True) -> tuple[Array, Array]:
    """(σ_κ, σ_α) at load F_z, camber γ and pressure p (None: INFLPRES) at zero slip, from
    the K_xκ, K_yα of a steady-state evaluation there (what a transient run needs)."""
    from models.mf6x.evaluate import evaluate

    result = evaluate(p, Fz, 0.0, 0.0, gamma, Vx, p=pressure, limits=limits)
    return result["sigma_kappa"], result["sigma_alpha"]
