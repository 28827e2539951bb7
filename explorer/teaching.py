"""The teaching view's text: the Magic Formula and its coefficients at the operating point.

Pure string building (markdown with HTML subscripts, which viser's markdown renders);
the numbers come from ``CurveSet.point`` (the model's own intermediates, not recomputed).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from explorer.compute import camber_phase, fx_construction, fy_construction
from explorer.construction import Construction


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


def point_text(state) -> str:
    """The operating point of a session state, as headings name it."""
    p = state.point
    return (f"α = {math.degrees(p.alpha):.2f}°, κ = {p.kappa:.3f}, "
            f"γ = {math.degrees(p.gamma):.2f}°, Fz = {p.Fz:.0f} N, Vx = {p.Vx:.1f} m/s")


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


# Equation numbers per model (MF-Tyre 5.2: (12)–(52); MF-MCTyre 1.1: (115)–(153)).
_EQ = {
    False: {"Fx0": "(17)–(27)", "Fy0": "(29)–(39)", "trail": "(42)–(52)", "formula": "(12)",
            "alpha_y": "(30)", "D": "(33)", "mu": "(34)", "K": "(36)", "B": "(37)",
            "SH": "(38)", "SV": "(39)", "t": "(42)"},
    True: {"Fx0": "(115)–(126)", "Fy0": "(127)–(141)", "trail": "(144)–(153)",
           "formula": "(128)", "alpha_y": "(129)", "D": "(132)", "mu": "(133)", "K": "(135)",
           "B": "(136)", "SH": "(137)", "SV": "", "t": "(144)"},
}


def _side_text(c: Construction, sign: int, x0_deg: float, phase: str) -> str:
    s = c.side(sign)
    where = f"α {'>' if sign > 0 else '<'} {fmt(x0_deg)}°"
    angle = ("" if s.angle - c.phi >= 0.0 else "−") + "Cπ/2"
    if s.peak is not None:
        peak = (f"peak **S<sub>V</sub> {'+' if s.peak_sign > 0 else '−'} D = "
                f"{fmt(s.peak)} N**")
    else:
        peak = (f"no peak (the sine's argument goes from φγ to {angle}{phase} without "
                "passing ±π/2)")
    return (f"- {where}: {peak}; asymptote **S<sub>V</sub> + D·sin({angle}{phase}) = "
            f"{fmt(s.asymptote)} N**")


def teaching_markdown(p: Mapping[str, float], point_text: str) -> str:
    """The formula, the coefficient table and what each coefficient does; the numbers
    of the construction are those drawn (explorer.construction)."""
    return "\n\n".join(teaching_parts(p, point_text))


def teaching_parts(p: Mapping[str, float], point_text: str) -> tuple[str, str]:
    """(formula and table, what is drawn and what each coefficient does): the view
    shows the first above the F_y0 plot and the second below it, so the table and the
    plot are seen together at 1400×900."""
    mc = "Cgam" in p
    eq = _EQ[mc]
    rows = [
        _row("F<sub>x0</sub>", eq["Fx0"], "κ + S<sub>Hx</sub>", p, "x",
             {"Dx": "N", "SVx": "N", "Kx": "N"}),
        _row("F<sub>y0</sub>", eq["Fy0"], "α + S<sub>Hy</sub>", p, "y",
             {"By": "/rad", "Dy": "N", "SHy": "rad", "SVy": "N", "Ky": "N/rad"}),
        _row("trail t", eq["trail"], "α + S<sub>Ht</sub>", p, "t",
             {"Bt": "/rad", "Dt": "m", "SHt": "rad"}),
    ]
    if mc:  # MF-MCTyre 1.1: the camber force inside the sine of (128)
        rows.append(
            f"| **camber part** (128), (138)–(141) | x = γ<sub>y</sub> | {fmt(p['Bgam'])} | "
            f"{fmt(p['Cgam'])} | (D<sub>y</sub>) | {fmt(p['Egam'])} | – | – | "
            f"K<sub>γ</sub> = {fmt(p['Kgam'])} N/rad |")
    c = fy_construction(p) if all(k in p for k in ("By", "Cy", "Dy", "Ey", "SHy")) else None
    if mc:
        formula = [
            "**MF-MCTyre 1.1 lateral force (128):** F<sub>y0</sub> = D<sub>y</sub>·sin["
            "C<sub>y</sub>·arctan{B<sub>y</sub>α<sub>y</sub> − E<sub>y</sub>(B<sub>y</sub>"
            "α<sub>y</sub> − arctan B<sub>y</sub>α<sub>y</sub>)} + φγ], with the camber phase "
            "φγ = C<sub>γ</sub>·arctan{B<sub>γ</sub>γ<sub>y</sub> − E<sub>γ</sub>(B<sub>γ</sub>"
            "γ<sub>y</sub> − arctan B<sub>γ</sub>γ<sub>y</sub>)} "
            f"= {fmt(camber_phase(p))} rad; α<sub>y</sub> = α + S<sub>Hy</sub> (129), "
            "γ<sub>y</sub> = γ·λ<sub>γy</sub> (130), D<sub>y</sub> = μ<sub>y</sub>F<sub>z</sub> "
            "(132), B<sub>y</sub> = K<sub>y</sub>/(C<sub>y</sub>D<sub>y</sub>) (136), "
            "B<sub>γ</sub> = K<sub>γ</sub>/(C<sub>γ</sub>D<sub>y</sub>) (141). No S<sub>Vy</sub>: "
            "camber acts inside the sine, so slip and camber force saturate together.  ",
            "**Cosine version (13)** for the pneumatic trail (144): "
            "t = D<sub>t</sub>·cos[C<sub>t</sub>·arctan{B<sub>t</sub>·α<sub>t</sub> − "
            "E<sub>t</sub>·(B<sub>t</sub>·α<sub>t</sub> − arctan(B<sub>t</sub>·α<sub>t</sub>))}]"
            "·cos α",
        ]
    else:
        formula = [
            "**Sine version (12)** for F<sub>x0</sub> (17) and F<sub>y0</sub> (29): "
            "Y = D·sin[C·arctan{B·x − E·(B·x − arctan(B·x))}] + S<sub>V</sub>  ",
            "**Cosine version (13)** for the pneumatic trail (42): "
            "t = D<sub>t</sub>·cos[C<sub>t</sub>·arctan{B<sub>t</sub>·x − E<sub>t</sub>·"
            "(B<sub>t</sub>·x − arctan(B<sub>t</sub>·x))}]·cos α",
        ]
    lines = [
        f"#### Magic Formula at {point_text}",
        *formula,
        "",
        "| | input | B | C | D | E | S<sub>H</sub> | S<sub>V</sub> | K = B·C·D |",
        "|---|---|---|---|---|---|---|---|---|",
        *rows,
    ]
    head = "\n".join(lines)
    lines = []
    if c is not None:
        lines += _drawn(p, c, mc, eq)
    lines += [
        "",
        "D sets the peak; C how far the force falls after it (C > 1: a peak, then the "
        "asymptote D·sin(Cπ/2)); B = K/(C·D) stretches the slip axis, so that K = B·C·D is "
        "the slope at the origin; E ≤ 1 shapes the curve around the peak; "
        "S<sub>H</sub> and S<sub>V</sub> move the origin (ply-steer, conicity, camber)"
        + ("; in MF-MCTyre the camber phase φγ moves the origin up the sine instead, so "
           "the slope there is K·cos φγ." if mc else "."),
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
    return head, "\n".join(lines)


def _drawn(p: Mapping[str, float], c: Construction, mc: bool, eq: dict) -> list[str]:
    """What the F_y0–α plot draws, with the numbers it is drawn from."""
    x0 = math.degrees(c.origin)
    phase = " + φγ" if mc else ""
    deg = math.pi / 180.0
    out = [
        "**Drawn on the F<sub>y0</sub>–α plot** (κ = 0, so F<sub>y</sub> = "
        "F<sub>y0</sub>):",
        f"- shifted origin (α<sub>y</sub> = 0 {eq['alpha_y']}) at **α = −S<sub>Hy</sub> = "
        f"{fmt(x0)}°, F<sub>y</sub> = {fmt(c.origin_value)} N**"
        + (" = D<sub>y</sub>·sin φγ" if mc else f" = S<sub>Vy</sub> {eq['SV']}"),
        f"- slope at the shifted origin **∂F<sub>y0</sub>/∂α = {fmt(c.slope)} N/rad = "
        f"{fmt(c.slope * deg)} N/deg**"
        + (f" = B·C·D·cos φγ; B·C·D = K<sub>y</sub> {eq['K']} = {fmt(c.BCD)} N/rad = "
           f"{fmt(c.BCD * deg)} N/deg is the slip term's stiffness, the slope only where "
           "φγ = 0 (γ = 0)" if mc else f" = K<sub>y</sub> = B·C·D {eq['K']}"),
        f"- D<sub>y</sub> = μ<sub>y</sub>·F<sub>z</sub> {eq['D']} = {fmt(c.D)} N, "
        f"μ<sub>y</sub> = {fmt(p.get('muy', math.nan))} {eq['mu']}",
        _side_text(c, 1, x0, phase),
        _side_text(c, -1, x0, phase),
    ]
    return out


def fx_mz_markdown(p: Mapping[str, float], point_text: str, combined: bool) -> str:
    """The "Fx0 & Mz" view's text: F_x0's construction and M_z's parts at the point (the
    weighting functions are taught in the Combined view: explorer.weighting_view)."""
    mc = "Cgam" in p
    eq = _EQ[mc]
    v = lambda key: fmt(p.get(key, math.nan))  # noqa: E731
    lines = [f"#### F<sub>x0</sub>, M<sub>z</sub> and the weighting functions at {point_text}"]
    if all(k in p for k in ("Bx", "Cx", "Dx", "Ex", "SHx")):
        c = fx_construction(p)
        pos, neg = c.side(1), c.side(-1)
        lines += [
            f"**F<sub>x0</sub> {eq['Fx0']}**, sine version (12) with x = κ + S<sub>Hx</sub>: "
            f"B<sub>x</sub> = {v('Bx')}, C<sub>x</sub> = {v('Cx')}, D<sub>x</sub> = {v('Dx')} N, "
            f"E<sub>x</sub> = {v('Ex')}, S<sub>Hx</sub> = {v('SHx')}, S<sub>Vx</sub> = "
            f"{v('SVx')} N. Drawn on the F<sub>x0</sub>–κ plot (α = 0):",
            f"- slope at the shifted origin κ = {fmt(c.origin)}: **K<sub>x</sub> = B·C·D = "
            f"{fmt(c.slope)} N** per unit κ ({fmt(c.slope / 100.0)} N per % slip)",
            f"- κ > {fmt(c.origin)}: " + (f"peak **{fmt(pos.peak)} N**; " if pos.peak is not None
                                         else "no peak; ")
            + f"asymptote **{fmt(pos.asymptote)} N**",
            f"- κ < {fmt(c.origin)}: " + (f"peak **{fmt(neg.peak)} N**; " if neg.peak is not None
                                         else "no peak; ")
            + f"asymptote **{fmt(neg.asymptote)} N**",
            "",
        ]
    force = "F′<sub>y</sub>" if combined else ("F<sub>y0,γ=0</sub>" if mc else "F<sub>y0</sub>")
    f_value = p.get("Fy_prime" if combined else ("Fy0_gamma0" if mc else "Fy0"), math.nan)
    t, mzr = p.get("t", math.nan), p.get("Mzr", math.nan)
    if combined:
        s_fx = p.get("s", math.nan) * p.get("Fx", math.nan)
        lines.append(
            f"**M<sub>z</sub> = −t·F′<sub>y</sub> + M<sub>zr</sub> + s·F<sub>x</sub> (76)** at "
            f"the point: −({fmt(t)} m)·({fmt(f_value)} N) + {fmt(mzr)} N·m + "
            f"({v('s')} m)·({v('Fx')} N) = {fmt(-t * f_value)} + {fmt(mzr)} + {fmt(s_fx)} = "
            f"**{fmt(-t * f_value + mzr + s_fx)} N·m** (M<sub>z</sub> = {v('Mz')} N·m). The "
            "plot draws the parts at κ = 0: the trail's moment −t·F′<sub>y</sub> is most of "
            "M<sub>z</sub> at small α and falls as the trail t (cosine version (13)) shrinks; "
            "M<sub>zr</sub> (residual torque) stays.")
    else:
        eqn = "(143)" if mc else "(41)"
        lines.append(
            f"**M<sub>z0</sub> = −t·{force} + M<sub>zr</sub> {eqn}** at the point: "
            f"−({fmt(t)} m)·({fmt(f_value)} N) + {fmt(mzr)} N·m = "
            f"**{fmt(-t * f_value + mzr)} N·m** (M<sub>z</sub> = {v('Mz')} N·m).")
    if "Bxa" in p:
        lines += ["", f"**Weighting functions**: F<sub>x</sub> = F<sub>x0</sub>·G<sub>xα</sub> "
                  f"(G<sub>xα</sub> = {v('Gxa')} here), F<sub>y</sub> = F<sub>y0</sub>·"
                  f"G<sub>yκ</sub> + S<sub>Vyκ</sub> (G<sub>yκ</sub> = {v('Gyk')}): the "
                  "Combined view draws both with what their B, C, E and S<sub>H</sub> do."]
    return "\n".join(lines)
