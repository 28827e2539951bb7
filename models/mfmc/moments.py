"""Overturning couple (185) and rolling resistance torque (186) of MF-MCTyre 1.1.

(185) is MF-Tyre 5.2's (83) verbatim, so the 5.2 function is used. (186) is (84) without
the MF-Tyre 5.0 fallback (85), which the MF-MCTyre chapter does not have: here S_Hx (125)
already puts the rolling resistance force into F_x, and M_y must stay (186) even when
q_sy1 = q_sy2 = 0.
"""

from __future__ import annotations

import numpy as np

from models.mf52.moments import overturning  # (185) ≡ (83)

__all__ = ["overturning", "rolling_resistance"]


def rolling_resistance(p, Fz, Fx, Vx):
    """(186), as the note reads (84): negative for forward rolling with q_sy1 > 0 (ISO),

    M_y = −R0·F_z·(q_sy1 + q_sy2·F_x/F_z0 + q_sy3·|V_x/V_ref| + q_sy4·(V_x/V_ref)⁴)·λ_My.
    """
    v = Vx * p.inv_Vref
    v2 = v * v
    return -p.R0 * Fz * (
        p.QSY1 + p.QSY2 * (Fx / p.Fz0) + p.QSY3 * np.abs(v) + p.QSY4 * (v2 * v2)
    ) * p.LMY  # fmt: skip
