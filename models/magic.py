"""The Magic Formula itself and the numerical guards every model shares.

Readings fixed in docs/readings.md ("Conventions") live here, once:
- sgn(0) = +1 inside E (23), (35) and the equivalent slip angles (81)–(82);
- divisions that can reach zero are guarded with a small epsilon of the right sign,
  never by branching the formula.
"""

from __future__ import annotations

import numpy as np

EPS = 1e-6  # size of the signed guard on denominators (note: "1e-6 of the right sign")


def sgn(x: np.ndarray | float) -> np.ndarray:
    """Sign with sgn(0) = +1 (note, Conventions)."""
    return np.where(np.asarray(x) >= 0.0, 1.0, -1.0)


def nonzero(d: np.ndarray | float) -> np.ndarray:
    """``d`` pushed away from zero by EPS in its own direction (sgn(0) = +1)."""
    d = np.asarray(d, dtype=float)
    return d + EPS * sgn(d)


def magic_argument(B, E, x):
    """The inner argument B·x − E·(B·x − arctan(B·x)) of (12)/(13)."""
    Bx = B * x
    return Bx - E * (Bx - np.arctan(Bx))


def magic_sine(B, C, D, E, x):
    """(12): Y(x) = D·sin[C·arctan{B·x − E·(B·x − arctan(B·x))}]."""
    return D * np.sin(C * np.arctan(magic_argument(B, E, x)))


def magic_cosine(B, C, D, E, x):
    """(13): Y(x) = D·cos[C·arctan{B·x − E·(B·x − arctan(B·x))}]."""
    return D * np.cos(C * np.arctan(magic_argument(B, E, x)))
