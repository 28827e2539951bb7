"""The teaching view's text: the Magic Formula and its coefficients at the operating point.

Pure string building (markdown with HTML subscripts, which viser's markdown renders);
the numbers come from ``CurveSet.point`` (the model's own intermediates, not recomputed).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from explorer.compute import camber_phase


def fmt(value: float, digits: int = 4) -> str:
    """A number with ``digits`` significant digits, no exponent for everyday sizes."""
    if value is None or not math.isfinite(value):
        return "–"
    if value == 0.0:
        return "0"
    magnitude = math.floor(math.log10(abs(value)))
    if magnitude >= 6 or magnitude <= -5:
        return f"{value:.{digits - 1}e}"
    decimals = max(digits - 1 - magnitude, 0)
    text = f"{value:,.{decimals}f}"
    return text.replace(",", "\u202f")  # narrow no-break space groups thousands


def _row(name: str, eqs: str, x: str, p: Mapping[str, float], s: str, units: dict) -> str:
    def v(key: str) -> str:
        if key not in p:
            return "–"
        unit = units.get(key, "")
        return f"{fmt(p[key])}{' ' + unit if unit else ''}"

    K = v(f"K{s}") if f"K{s}" in p else "–"
    SV = v(f"SV{s}") if f"SV{s}" in p else "–"
    return (f"| **{name}** {eqs} | x = {x} | {v('B' + s)} | {v('C' + s)} | {v('D' + s)} | "
            f"{v('E' + s)} | {v('SH' + s)} | {SV} | {K} |")


def teaching_markdown(p: Mapping[str, float], point_text: str, after_table: str = "") -> str:
    """The formula, the coefficient table and what each coefficient does;
    ``after_table`` (markdown) follows the table (the pressure factors of MF 6.x)."""
    rows = [
        _row("F<sub>x0</sub>", "(17)–(27)", "κ + S<sub>Hx</sub>", p, "x",
             {"Dx": "N", "SVx": "N", "Kx": "N"}),
        _row("F<sub>y0</sub>", "(29)–(39)", "α + S<sub>Hy</sub>", p, "y",
             {"By": "/rad", "Dy": "N", "SHy": "rad", "SVy": "N", "Ky": "N/rad"}),
        _row("trail t", "(42)–(52)", "α + S<sub>Ht</sub>", p, "t",
             {"Bt": "/rad", "Dt": "m", "SHt": "rad"}),
    ]
    if "Cgam" in p:  # MF-MCTyre 1.1: the camber force inside the sine of (128)
        rows.append(
            f"| **camber part** (128), (138)–(141) | x = γ<sub>y</sub> | {fmt(p['Bgam'])} | "
            f"{fmt(p['Cgam'])} | (D<sub>y</sub>) | {fmt(p['Egam'])} | – | – | "
            f"K<sub>γ</sub> = {fmt(p['Kgam'])} N/rad |")
    peak = p.get("Dy", math.nan)
    phase = camber_phase(p)
    asym = peak * math.sin(p.get("Cy", math.nan) * math.pi / 2.0 + phase)
    lines = [
        f"#### Magic Formula at {point_text}",
        "**Sine version (12)** for F<sub>x0</sub> (17) and F<sub>y0</sub> (29): "
        "Y = D·sin[C·arctan{B·x − E·(B·x − arctan(B·x))}] + S<sub>V</sub>  ",
        "**Cosine version (13)** for the pneumatic trail (42): "
        "t = D<sub>t</sub>·cos[C<sub>t</sub>·arctan{B<sub>t</sub>·x − E<sub>t</sub>·"
        "(B<sub>t</sub>·x − arctan(B<sub>t</sub>·x))}]·cos α",
        "",
        "| | input | B | C | D | E | S<sub>H</sub> | S<sub>V</sub> | K = B·C·D |",
        "|---|---|---|---|---|---|---|---|---|",
        *rows,
        "",
        *([after_table, ""] if after_table else []),
        "**Drawn on the F<sub>y0</sub>–α plot below** (κ = 0, so F<sub>y</sub> = "
        "F<sub>y0</sub>):",
        f"- peak **D<sub>y</sub> = {fmt(peak)} N** = μ<sub>y</sub>·F<sub>z</sub> "
        f"(33), μ<sub>y</sub> = {fmt(p.get('muy', math.nan))}",
        f"- asymptote **D<sub>y</sub>·sin(C<sub>y</sub>π/2"
        f"{' + φγ' if 'Cgam' in p else ''}) = {fmt(asym)} N**: where the curve goes "
        "far beyond the peak",
        f"- slope at the shifted origin **K<sub>y</sub> = B·C·D = "
        f"{fmt(p.get('Ky', math.nan))} N/rad** = "
        f"{fmt(p.get('Ky', math.nan) * math.pi / 180.0)} N/deg (36)",
        f"- shifted origin α = −S<sub>Hy</sub> = {fmt(-math.degrees(p.get('SHy', 0.0)))}°, "
        f"F<sub>y</sub> = S<sub>Vy</sub> = {fmt(p.get('SVy', 0.0))} N"
        + (" (MF-MCTyre (128) has no S<sub>Vy</sub>; the camber phase φγ = "
           f"{fmt(phase)} rad lifts the origin to D<sub>y</sub>·sin φγ)" if "Cgam" in p
           else " (30), (38), (39)"),
        "",
        "D sets the peak; C how far the force falls after it (C > 1: a peak, then the "
        "asymptote D·sin(Cπ/2)); B = K/(C·D) stretches the slip axis, so that K = B·C·D is "
        "the slope at the origin; E ≤ 1 ((23), (35)) shapes the curve around the peak; "
        "S<sub>H</sub> and S<sub>V</sub> move the origin (ply-steer, conicity, camber).",
        "",
        f"**Outputs at the point:** F<sub>x</sub> = {fmt(p.get('Fx', math.nan))} N, "
        f"F<sub>y</sub> = {fmt(p.get('Fy', math.nan))} N, "
        f"M<sub>z</sub> = {fmt(p.get('Mz', math.nan))} N·m, "
        f"M<sub>x</sub> = {fmt(p.get('Mx', math.nan))} N·m, "
        f"M<sub>y</sub> = {fmt(p.get('My', math.nan))} N·m; "
        f"t = {fmt(p.get('t', math.nan))} m, M<sub>zr</sub> = {fmt(p.get('Mzr', math.nan))} N·m, "
        f"G<sub>xα</sub> = {fmt(p.get('Gxa', math.nan))}, "
        f"G<sub>yκ</sub> = {fmt(p.get('Gyk', math.nan))}, "
        f"R<sub>e</sub> = {fmt(p.get('Re', math.nan) * 1000.0)} mm.",
    ]
    return "\n".join(lines)
