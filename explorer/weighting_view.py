"""The combined-slip weighting functions taught: G_xα–α and G_yκ–κ with their construction.

Both weighting functions are the cosine version of the Magic Formula, normalised:

    G(X) = cos[C·arctan{B·x − E·(B·x − arctan(B·x))}] / G0,   x = X + S_H,
    G0 = cos[C·arctan{B·S_H − E·(B·S_H − arctan(B·S_H))}]

(MF-Tyre 5.2 (56)–(64) for G_xα with X = α, (65)–(75) for G_yκ with X = κ; MF-MCTyre 1.1
(158)–(177); MF-Tyre 6.x (4.E50)–(4.E67); models.weighting evaluates it). What each
coefficient does, as drawn on the Combined view's two plots:

- S_H shifts the bell: its top is at x = 0, i.e. X = −S_H, where G = 1/G0; dividing by
  G0 makes G = 1 at X = 0 (no slip of the other kind: pure slip again);
- B·C narrows it: near the top G ≈ (1 − (B·C·x)²/2)/G0 (E enters only at fourth order,
  as in the sine version the slope B·C·D does not see E), so its curvature there is
  −(B·C)²/G0; B is the one the load and the other slip change ((59): B_xα falls with κ);
- C sets how far it falls: far out arctan{…} → ±π/2 (E ≠ 1), so G → cos(C·π/2)/G0 —
  C = 1 falls to zero, C < 1 stays above it;
- E shapes the flanks between the top and the floor: the curve with E = 0 is drawn
  beside it.

Pure arithmetic on the point's coefficients (no GUI): the plots and the text read the
same :class:`Weighting`, so the numbers the text states are the lines drawn. The curve
itself is the model's own G along the sweep, and the construction is laid along the
model's own x = α_S (κ_S) of that sweep, so clipped inputs stay consistent.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace

import numpy as np

from explorer.compute import DEG, WEIGHTING_PLOTS, Plot, Series
from explorer.teaching import fmt

__all__ = ["WEIGHTING_PLOTS", "Weighting", "weighting_markdown", "weighting_of",
           "weighting_parts", "with_construction"]

# Each plot: (the point's coefficient suffix, the x quantity along the sweep, x scale to
# the plot's unit (α in degrees, κ as it is))
_OF = {"Gxa_alpha": ("xa", "alpha_s", 1.0 / DEG), "Gyk_kappa": ("yk", "kappa_s", 1.0)}
CURVATURE_SPAN = 1.0  # the top's parabola is drawn where |B·C·x| ≤ this

# Series labels (fixed: a label that changed would rebuild the chart on every redraw)
TOP = "top of the bell 1/G0 (x = 0: X = −SH)"
FLOOR = "asymptote cos(C·π/2)/G0 (C)"
CURVATURE = "top curvature (1 − (B·C·x)²/2)/G0 (B·C)"
NO_E = "E = 0 (what E does)"


def _magic_argument(B: float, E: float, x):
    bx = B * x
    return bx - E * (bx - np.arctan(bx))


@dataclass(frozen=True, slots=True)
class Weighting:
    """One weighting function's B, C, E, S_H and what follows from them."""

    B: float
    C: float
    E: float
    SH: float

    @property
    def G0(self) -> float:
        """The normaliser: the cosine at x = S_H (X = 0)."""
        return math.cos(self.C * math.atan(_magic_argument(self.B, self.E, self.SH)))

    @property
    def top_x(self) -> float:
        """X of the top (x = 0), in the input's unit (rad for α)."""
        return -self.SH

    @property
    def top(self) -> float:
        """G at the top: 1/G0."""
        return 1.0 / self.G0

    @property
    def floor(self) -> float:
        """The limit of G far out on either side: cos(C·π/2)/G0 (E ≠ 1; for E = 1 the
        argument tends to arctan(π/2), as the E term then cancels B·x)."""
        far = math.pi / 2.0 if self.E != 1.0 else math.atan(math.pi / 2.0)
        return math.cos(self.C * far) / self.G0

    @property
    def curvature(self) -> float:
        """d²G/dx² at the top: −(B·C)²/G0."""
        return -((self.B * self.C) ** 2) / self.G0

    def value(self, x: np.ndarray) -> np.ndarray:
        """G at x = X + S_H (the model's own formula, for the guides)."""
        return np.cos(self.C * np.arctan(_magic_argument(self.B, self.E, x))) / self.G0

    def parabola(self, x: np.ndarray) -> np.ndarray:
        """The top's osculating parabola, NaN beyond |B·C·x| > CURVATURE_SPAN."""
        bcx = self.B * self.C * x
        return np.where(np.abs(bcx) <= CURVATURE_SPAN, (1.0 - 0.5 * bcx * bcx) / self.G0,
                        np.nan)


def weighting_of(pt: Mapping[str, float], key: str) -> Weighting | None:
    """The weighting function of plot ``key`` from the point's coefficients (None if the
    model gave none)."""
    s = _OF[key][0]
    names = (f"B{s}", f"C{s}", f"E{s}", f"SH{s}")
    if not all(n in pt and math.isfinite(pt[n]) for n in names):
        return None
    return Weighting(*(float(pt[n]) for n in names))


def with_construction(plot: Plot, pt: Mapping[str, float], x_model: np.ndarray) -> Plot:
    """The plain G curve ``plot`` (Gxa_alpha or Gyk_kappa) with its construction drawn:
    the top, the floor, the top's curvature and the curve with E = 0, laid along the
    model's own x = slip + S_H of the sweep (``x_model``)."""
    w = weighting_of(pt, plot.key)
    if w is None:
        return plot
    n = len(plot.x)
    scale = _OF[plot.key][2]
    top = np.full(n, np.nan)
    top[int(np.argmin(np.abs(plot.x - w.top_x * scale)))] = w.top
    guides = (
        Series(FLOOR, "level", np.full(n, w.floor)),
        Series(CURVATURE, "guide", w.parabola(x_model)),
        Series(NO_E, "guide", replace(w, E=0.0).value(x_model)),
        Series(TOP, "origin", top),
    )
    series = list(plot.series)
    at = next(i + 1 for i, s in enumerate(series) if s.role == "current")
    series[at:at] = guides
    return replace(plot, series=tuple(series))


# Equation numbers per model family: (G_xα, G_yκ)
_EQ = {
    "mf52": ("(56)–(64)", "(65)–(75)", "(59)", "(68)"),
    "mc": ("(158)–(166)", "(167)–(177)", "(161)", "(170)"),
    "mf6x": ("(4.E50)–(4.E57)", "(4.E58)–(4.E67)", "(4.E54)", "(4.E62)"),
}


def family_of(pt: Mapping[str, float]) -> str:
    """Which model's equation numbers the point's intermediates belong to."""
    if "Cgam" in pt:
        return "mc"
    if "dpi" in pt:  # inflation pressure: MF-Tyre 6.x
        return "mf6x"
    return "mf52"


def weighting_markdown(pt: Mapping[str, float], point_text: str, combined: bool) -> str:
    """The Combined view's text: the formula, and each coefficient with what it does and
    the number drawn for it (the same :class:`Weighting` as the plots)."""
    return "\n\n".join(weighting_parts(pt, point_text, combined))


def weighting_parts(pt: Mapping[str, float], point_text: str, combined: bool
                    ) -> tuple[str, str]:
    """(formula and table, what each coefficient does): shown above and below the two
    plots, so that the table and the plots are seen together at 1400×900."""
    eq = _EQ[family_of(pt)]
    gx, gy = weighting_of(pt, "Gxa_alpha"), weighting_of(pt, "Gyk_kappa")
    lines = [f"#### The weighting functions G<sub>xα</sub>, G<sub>yκ</sub> at {point_text}",
             "G = cos[C·arctan{B·x − E·(B·x − arctan B·x)}] / G<sub>0</sub>, x = X + "
             "S<sub>H</sub>, G<sub>0</sub> = the same at x = S<sub>H</sub>, so G = 1 at X = 0 "
             f"(pure slip). F<sub>x</sub> = F<sub>x0</sub>·G<sub>xα</sub> {eq[0]}, X = α; "
             f"F<sub>y</sub> = F<sub>y0</sub>·G<sub>yκ</sub> + S<sub>Vyκ</sub> {eq[1]}, X = κ."]
    if not combined:
        lines.append("**This USE_MODE has no combined slip**: the curves of the other views "
                     "are F<sub>x0</sub> and F<sub>y0</sub>; G is drawn as combined slip "
                     "(USE_MODE 4) would apply it.")
    lines += ["", "| | B | C | E | S<sub>H</sub> | top 1/G<sub>0</sub> at X | curvature "
              "−(BC)²/G<sub>0</sub> | floor cos(Cπ/2)/G<sub>0</sub> | G here |",
              "|---|---|---|---|---|---|---|---|---|"]
    for name, w, x_name, unit, to_unit, g in (
            ("G<sub>xα</sub>", gx, "α", "°", 1.0 / DEG, "Gxa"),
            ("G<sub>yκ</sub>", gy, "κ", "", 1.0, "Gyk")):
        if w is None:
            lines.append(f"| {name} | – | – | – | – | – | – | – | – |")
            continue
        per = "/rad²" if x_name == "α" else ""
        lines.append(
            f"| **{name}** | {fmt(w.B)} | {fmt(w.C)} | {fmt(w.E)} | {fmt(w.SH)} | "
            f"{fmt(w.top)} at {x_name} = {fmt(w.top_x * to_unit)}{unit} | "
            f"{fmt(w.curvature)}{per} | {fmt(w.floor)} | {fmt(pt.get(g, math.nan))} |")
    head = "\n".join(lines)
    lines = [
        "**What each does, as drawn:** S<sub>H</sub> shifts the bell (its top at X = "
        "−S<sub>H</sub>, black dot); B narrows it — near the top G ≈ (1 − (B·C·x)²/2)/"
        "G<sub>0</sub> (orange), E does not enter there — and is what the other slip "
        f"changes (B<sub>xα</sub> falls as κ grows {eq[2]}, B<sub>yκ</sub> as α grows "
        f"{eq[3]}); C sets the floor the bell falls to far out, cos(C·π/2)/G<sub>0</sub> "
        "(purple: C = 1 falls to zero); E shapes the flanks between them (grey: the same "
        "function with E = 0).",
    ]
    return head, "\n".join(lines)
