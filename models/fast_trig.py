"""Sine and cosine from the half-angle tangent, and the Magic Formula (12)/(13) with them.

Why: numpy's float64 ``sin``/``cos`` run the scalar C library here (≈ 13 ns a point),
while ``tan`` and ``arctan`` are vectorised (≈ 1.5 ns). With h = tan(x/2),

    sin x = 2h/(1 + h²),   cos x = (1 − h²)/(1 + h²),

exact identities whose float64 error is at most a few 1e-16 absolute, for every finite x
(h stays finite: tan of a float never reaches its pole). The Magic Formula evaluates
sin/cos of C·arctan(·) a dozen times per point, so this is most of the speed of a
combined-slip evaluation. Shared by MF-Tyre 5.2 and MF-MCTyre 1.1.
"""

from __future__ import annotations

import numpy as np

from models.magic import magic_argument


def sin_half_tan(x) -> np.ndarray:
    """sin x as 2h/(1 + h²), h = tan(x/2)."""
    h = np.tan(0.5 * x)
    return 2.0 * h / (1.0 + h * h)


def cos_half_tan(x) -> np.ndarray:
    """cos x as (1 − h²)/(1 + h²), h = tan(x/2)."""
    h = np.tan(0.5 * x)
    h2 = h * h
    return (1.0 - h2) / (1.0 + h2)


def sin_c_arctan(C, y) -> np.ndarray:
    """sin(C·arctan y), the outer part of (12), with the half angle folded into C."""
    h = np.tan((0.5 * C) * np.arctan(y))
    return 2.0 * h / (1.0 + h * h)


def cos_c_arctan(C, y) -> np.ndarray:
    """cos(C·arctan y), the outer part of (13), with the half angle folded into C."""
    h = np.tan((0.5 * C) * np.arctan(y))
    h2 = h * h
    return (1.0 - h2) / (1.0 + h2)


def magic_sine(B, C, D, E, x) -> np.ndarray:
    """(12) Y(x) = D·sin[C·arctan{B·x − E·(B·x − arctan(B·x))}], sine from tan(·/2)."""
    return D * sin_c_arctan(C, magic_argument(B, E, x))


def magic_cosine(B, C, D, E, x) -> np.ndarray:
    """(13) Y(x) = D·cos[C·arctan{B·x − E·(B·x − arctan(B·x))}], cosine from tan(·/2)."""
    return D * cos_c_arctan(C, magic_argument(B, E, x))
