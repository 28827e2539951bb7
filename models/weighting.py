"""The combined-slip weighting function of the Magic Formula, shared by all models.

MF-Tyre 5.2 (64), (75) and MF-MCTyre 1.1 reduce a pure-slip force by

    G = cos[C·arctan{B·x − E·(B·x − arctan(B·x))}]
        / cos[C·arctan{B·S_H − E·(B·S_H − arctan(B·S_H))}],   x = slip + S_H,

which is 1 at zero slip of the other direction. The denominator stays near 1 for every
sensible data set; it is kept at least EPS away from zero (sign kept) but not shifted
otherwise, so that G = 1 holds exactly where the manual says it does.
"""

from __future__ import annotations

import numpy as np

from models.fast_trig import cos_c_arctan, magic_argument
from models.magic import EPS


def weighting(B, C, E, x, SH) -> np.ndarray:
    """G(x) of (64)/(75): the cosine Magic Formula at x normalised by its value at S_H."""
    numerator = cos_c_arctan(C, magic_argument(B, E, x))
    denominator = cos_c_arctan(C, magic_argument(B, E, SH))
    small = np.abs(denominator) < EPS
    if np.any(small):
        denominator = np.where(small, np.where(denominator < 0.0, -EPS, EPS), denominator)
    return numerator / denominator


def cos_arctan(x) -> np.ndarray:
    """cos(arctan x) = 1/√(1 + x²): the reduction slopes (59), (68), (74) without trig."""
    return 1.0 / np.sqrt(1.0 + x * x)
