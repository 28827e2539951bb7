"""MF-Tyre 5.2 overturning couple (83) and rolling resistance torque (84)–(85)."""

from __future__ import annotations

import numpy as np

from models.mf52.parameters import MF52Parameters

Array = np.ndarray


def overturning(p: MF52Parameters, Fz: Array, gamma: Array, Fy: Array) -> Array:
    """(83) M_x = R_0·F_z·{q_sx1·λVMx + (−q_sx2·γ + q_sx3·F_y/F_z0)·λMx}, F_z0 = FNOMIN."""
    return p.R0 * Fz * (p.QSX1 * p.LVMX + (-p.QSX2 * gamma + p.QSX3 * (Fy / p.Fz0)) * p.LMX)


def rolling_resistance(
    p: MF52Parameters,
    Fz: Array,
    Fx: Array,
    Vx: Array,
    SVx: Array,
    Kx: Array,
    SHx: Array,
    *,
    fallback_85: bool = True,
) -> Array:
    """Rolling resistance torque M_y, (84) or, when q_sy1 = q_sy2 = 0, (85).

    (84) as the note reads it: negative for forward rolling with q_sy1 > 0 (ISO),
        M_y = −R_0·F_z·(q_sy1 + q_sy2·F_x/F_z0 + q_sy3·|V_x/V_ref| + q_sy4·(V_x/V_ref)⁴)·λMy.
    (85) as printed, M_y = R_0·(S_Vx + K_x·S_Hx): R_0 times the force at zero slip, which
        is already negative for a tyre with rolling resistance; λMy scales it too, being
        the scale factor of the rolling resistance torque (Table 6).
    ``fallback_85=False``: (84) always. MF-MCTyre's (186) is (84) without (85): its S_Hx
    (125) already puts the rolling resistance force into F_x.
    """
    if fallback_85 and p.QSY1 == 0.0 and p.QSY2 == 0.0:
        return p.R0 * (SVx + Kx * SHx) * p.LMY                          # (85)
    v = Vx * p.inv_Vref
    v2 = v * v
    return -p.R0 * Fz * (p.QSY1 + p.QSY2 * (Fx / p.Fz0)                 # (84)
                         + p.QSY3 * np.abs(v) + p.QSY4 * (v2 * v2)) * p.LMY
