"""The teaching view's pressure part (models that take inflation pressure, MF-Tyre 6.x).

Each factor the pressure puts into a formula of the table above it, written out with the
file's coefficients and the model's own dp_i = (p − p_i0)/p_i0 at the operating point
(Pacejka 2012 §4.3.2, Besselink et al. 2010), equation numbers as in models/mf6x:

- μ_x (4.E13): (1 + p_px3·dp_i + p_px4·dp_i²); K_xκ (4.E15): (1 + p_px1·dp_i + p_px2·dp_i²);
- μ_y (4.E23): (1 + p_py3·dp_i + p_py4·dp_i²); K_yα (4.E25): (1 + p_py1·dp_i) in front,
  (1 + p_py2·dp_i) on the load of its peak; K_yγ0 (4.E30): (1 + p_py5·dp_i);
- D_t (A60): (1 − p_pz1·dp_i).

Pure string building; the point's values come from the model (``dpi``, ``p_eval``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from explorer.teaching import fmt

# (what it scales, equation, [(coefficient key, its symbol, power of dp_i)], sign)
FACTORS: tuple[tuple[str, str, tuple[tuple[str, str, int], ...], float], ...] = (
    ("μ<sub>x</sub>, so D<sub>x</sub>", "(4.E13)",
     (("PPX3", "p<sub>px3</sub>", 1), ("PPX4", "p<sub>px4</sub>", 2)), 1.0),
    ("K<sub>xκ</sub>", "(4.E15)",
     (("PPX1", "p<sub>px1</sub>", 1), ("PPX2", "p<sub>px2</sub>", 2)), 1.0),
    ("μ<sub>y</sub>, so D<sub>y</sub>", "(4.E23)",
     (("PPY3", "p<sub>py3</sub>", 1), ("PPY4", "p<sub>py4</sub>", 2)), 1.0),
    ("K<sub>yα</sub> (in front)", "(4.E25)", (("PPY1", "p<sub>py1</sub>", 1),), 1.0),
    ("the load of the K<sub>yα</sub> peak", "(4.E25)",
     (("PPY2", "p<sub>py2</sub>", 1),), 1.0),
    ("K<sub>yγ0</sub> (camber stiffness)", "(4.E30)",
     (("PPY5", "p<sub>py5</sub>", 1),), 1.0),
    ("D<sub>t</sub> (trail peak)", "(A60)", (("PPZ1", "p<sub>pz1</sub>", 1),), -1.0),
)


def pressure_factor(params: Mapping[str, float], terms, sign: float, dpi: float) -> float:
    """1 + sign·Σ coefficient·dp_i^power: the factor of one row of FACTORS."""
    return 1.0 + sign * sum(float(params.get(key, 0.0)) * dpi ** power
                            for key, _, power in terms)


def pressure_markdown(p: Mapping[str, float], params: Mapping[str, float]) -> str:
    """The pressure factors at the point; "" when the model has no pressure (no dp_i)."""
    if "dpi" not in p:
        return ""
    dpi = p["dpi"]
    pressure = p.get("p_eval", math.nan)
    nominal = float(params.get("NOMPRES", math.nan))
    lines = [
        f"**Inflation pressure** p = {fmt(pressure / 1e3)} kPa: dp<sub>i</sub> = "
        f"(p − p<sub>i0</sub>)/p<sub>i0</sub> = {fmt(dpi)} (p<sub>i0</sub> = NOMPRES = "
        f"{fmt(nominal / 1e3)} kPa). The factors it puts into the formulas above:",
        "",
        "| scales | factor | with the file's values | = |",
        "|---|---|---|---|",
    ]
    for what, eq, terms, sign in FACTORS:
        op = "+" if sign > 0 else "−"
        symbolic = "1 " + " ".join(
            f"{op} {sym}·dp<sub>i</sub>{'²' if power == 2 else ''}"
            for _, sym, power in terms)
        numeric = "1 " + " ".join(
            f"{op} ({fmt(float(params.get(key, 0.0)))})·({fmt(dpi)})"
            f"{'²' if power == 2 else ''}" for key, _, power in terms)
        value = pressure_factor(params, terms, sign, dpi)
        lines.append(f"| {what} {eq} | ({symbolic}) | ({numeric}) | **{fmt(value)}** |")
    return "\n".join(lines)
