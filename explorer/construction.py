"""The geometry of one Magic Formula curve, as the teaching views draw and state it.

For y = D·sin[C·arctan{B·x − E·(B·x − arctan(B·x))} + φ] + S_V with x = X + S_H (the
sine version (12); MF-MCTyre's lateral force (128) adds the camber phase
φ = C_γ·arctan{B_γ·γ_y − E_γ·(B_γ·γ_y − arctan(B_γ·γ_y))}, MF-Tyre 5.2 has φ = 0):

- shifted origin: X = −S_H (x = 0), where y = S_V + D·sin φ;
- slope there: dy/dX = D·cos φ·C·B = K·cos φ with K = B·C·D (the E term has zero slope
  at x = 0, so E does not enter);
- far out, arctan(…) → ±sgn(B)·π/2 (for E < 1), so the asymptotes are
  S_V + D·sin(±sgn(B)·C·π/2 + φ) on the side x > 0 (+) and x < 0 (−);
- the peak |y − S_V| = |D| is reached on a side only if the sine's argument passes ±π/2
  on its way from φ to that side's asymptote angle; else that side rises monotonically
  to its asymptote and has no peak.
Pure arithmetic (no GUI, no model): the plots and the text both read it, so the numbers
the text states are the lines drawn.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class Side:
    """One side of the shifted origin: its asymptote and its peak (None: no peak)."""

    asymptote: float
    peak: float | None
    angle: float  # the sine's argument far out on this side (rad)
    peak_sign: int = 0  # the peak is S_V + peak_sign·D (0: no peak)


@dataclass(frozen=True, slots=True)
class Construction:
    B: float
    C: float
    D: float
    E: float
    SH: float  # x = X + SH (in the input's unit, e.g. rad)
    SV: float
    phi: float = 0.0  # MF-MCTyre's camber phase inside the sine of (128)

    @property
    def BCD(self) -> float:
        """K = B·C·D: the slope at the shifted origin without the camber phase."""
        return self.B * self.C * self.D

    @property
    def origin(self) -> float:
        """X of the shifted origin (x = 0)."""
        return -self.SH

    @property
    def origin_value(self) -> float:
        """y at the shifted origin: S_V + D·sin φ."""
        return self.SV + self.D * math.sin(self.phi)

    @property
    def slope(self) -> float:
        """dy/dX at the shifted origin: B·C·D·cos φ."""
        return self.BCD * math.cos(self.phi)

    def side(self, sign: int) -> Side:
        """The side x > 0 (sign = +1) or x < 0 (sign = −1)."""
        direction = sign * (1.0 if self.B >= 0.0 else -1.0)
        end = direction * self.C * math.pi / 2.0 + self.phi
        lo, hi = sorted((self.phi, end))
        peak_sign = 1 if lo <= math.pi / 2.0 <= hi else -1 if lo <= -math.pi / 2.0 <= hi else 0
        peak = self.SV + peak_sign * self.D if peak_sign else None
        return Side(self.SV + self.D * math.sin(end), peak, end, peak_sign)

    def value(self, X: float) -> float:
        """y at X (the formula itself, for checks)."""
        bx = self.B * (X + self.SH)
        inner = bx - self.E * (bx - math.atan(bx))
        return self.D * math.sin(self.C * math.atan(inner) + self.phi) + self.SV
