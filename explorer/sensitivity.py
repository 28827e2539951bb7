"""Sensitivity: a fan of curves for one parameter, and the table "what moves".

The fan redraws one plot of the Forces / Moments views for the chosen parameter at a
few values around its present one: ×(1 ± 10 %) and ×(1 ± 25 %), or, where the value
is 0 (a ratio means nothing there), absolute steps of ±ABS_STEP and ±2.5·ABS_STEP.

"What moves" ranks parameters by how much a +10 % step (or +ABS_STEP from 0) changes,
at the operating point's Fz and γ (pure slip, κ = 0 and α = 0): the peak D, the slope
at the shifted origin and the asymptote of F_x0 and F_y0 (explorer.construction, from
the model's own B, C, D, E, S_H, S_V), and the peak |M_z0| over the α sweep and the
slope ∂M_z0/∂α at α = 0. Changes in % of the present value, signed so that + is larger
in magnitude (a steeper negative slope is +). No GUI here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from explorer.compute import (
    OperatingPoint,
    Plot,
    Series,
    Settings,
    compute_curves,
    fy_construction,
    point_inputs,
)
from explorer.construction import Construction

FAN_FACTORS = (0.75, 0.9, 1.1, 1.25)
ABS_STEP = 0.1  # a step for a parameter whose value is 0
FAN_PLOTS = ("Fy_alpha", "Fx_kappa", "Mz_alpha")
RANK_STEP = 0.1  # +10 % for the table
METRICS = ("Fx0 peak", "Fx0 slope", "Fx0 asymptote", "Fy0 peak", "Fy0 slope",
           "Fy0 asymptote", "Mz0 peak", "Mz0 slope")
N_MZ = 121
H = 1e-5  # rad, for ∂Mz0/∂α at α = 0


def fan_values(value: float) -> tuple[tuple[float, str], ...]:
    """(value, label suffix) of the fan around ``value``."""
    if value == 0.0:
        return tuple((s * ABS_STEP, f"{s * ABS_STEP:+g}") for s in (-2.5, -1.0, 1.0, 2.5))
    return tuple((value * f, f"{(f - 1.0) * 100:+.0f} %") for f in FAN_FACTORS)


def fan_plot(tyre, baseline, point: OperatingPoint, settings: Settings, key: str,
             plot_key: str, comparison=None, comparison_label: str = "B") -> Plot:
    """``plot_key`` for the tyre, its baseline, the comparison tyre (``comparison``, drawn
    as ``comparison_label``, over the fan) if given, and the fan of ``key`` (as
    "family")."""
    if plot_key not in FAN_PLOTS:
        raise ValueError(f"no fan of {plot_key!r}: one of {', '.join(FAN_PLOTS)}")
    plain = replace(settings, load_family=False, camber_family=False)
    base = compute_curves(tyre, baseline, point, plain, plots=(plot_key,),
                          comparison=comparison, comparison_label=comparison_label
                          ).plots[plot_key]
    value = float(tyre.params.get(key, 0.0))
    fan: list[Series] = []
    for v, suffix in fan_values(value):
        try:
            edited = tyre.with_params(**{key: v})
            y = compute_curves(edited, edited, point, plain, plots=(plot_key,)
                               ).plots[plot_key].current.y
        except (ValueError, ArithmeticError) as err:  # e.g. LFZO ≤ 0 refused by the model
            y = np.full(len(base.x), np.nan)
            suffix += f" (refused: {err})"
        fan.append(Series(f"{key} = {v:.4g} ({suffix})", "family", y))
    series = [base.series[0], *fan, *base.series[1:]]  # under the current curve
    title = f"Sensitivity to {key} = {value:.6g}: {base.title}"
    return Plot("sens", title, base.x_label, base.y_label, base.x, tuple(series))


@dataclass(frozen=True)
class Row:
    key: str
    step: str
    changes: dict[str, float]  # metric -> % change (NaN where the value is 0)

    @property
    def largest(self) -> float:
        finite = [abs(v) for v in self.changes.values() if math.isfinite(v)]
        return max(finite, default=0.0)


def _metrics(tyre, point: OperatingPoint, settings: Settings) -> dict[str, float]:
    alpha = np.concatenate([[0.0, -H, H], np.linspace(-0.35, 0.35, N_MZ)])
    with np.errstate(all="ignore"):
        r = tyre.evaluate(point.Fz, 0.0, alpha, point.gamma, point.Vx,
                          use_mode=settings.use_mode, limits=settings.limits,
                          **point_inputs(tyre, point, settings))  # p, turn slip (MF 6.x)
    at = r.values_at(0, ("Bx", "Cx", "Dx", "Ex", "SHx", "SVx", "By", "Cy", "Dy", "Ey",
                         "SHy", "SVy", "Bgam", "Cgam", "Egam", "gamma_y"))
    fx = Construction(at["Bx"], at["Cx"], at["Dx"], at["Ex"], at["SHx"], at.get("SVx", 0.0))
    fy = fy_construction(at)
    mz = np.asarray(r["Mz"], dtype=float)
    return {
        "Fx0 peak": abs(fx.D), "Fx0 slope": fx.slope, "Fx0 asymptote": fx.side(1).asymptote,
        "Fy0 peak": abs(fy.D), "Fy0 slope": fy.slope, "Fy0 asymptote": fy.side(1).asymptote,
        "Mz0 peak": float(np.nanmax(np.abs(mz[3:]))), "Mz0 slope": (mz[2] - mz[1]) / (2 * H),
    }


def what_moves(tyre, point: OperatingPoint, settings: Settings, keys) -> list[Row]:
    """One row per parameter of ``keys`` (a +10 % or +ABS_STEP step), largest first."""
    now = _metrics(tyre, point, settings)
    rows = []
    for key in keys:
        value = float(tyre.params.get(key, 0.0))
        step = value * RANK_STEP if value != 0.0 else ABS_STEP
        try:
            # A +10 % probe, never a tyre the user gets: unchecked (a non-finite metric
            # shows as nan in its row).
            moved = _metrics(tyre.with_params(check=False, **{key: value + step}), point,
                             settings)
        except (ValueError, ArithmeticError):
            continue
        # Relative to the present value with its sign: + is larger in magnitude.
        changes = {m: ((moved[m] - now[m]) / now[m] * 100.0 if now[m] else math.nan)
                   for m in METRICS}
        rows.append(Row(key, "+10 %" if value != 0.0 else f"+{ABS_STEP:g}", changes))
    rows.sort(key=lambda row: row.largest, reverse=True)
    return rows


def what_moves_markdown(rows: list[Row], point_text: str, top: int = 14) -> str:
    if not rows:
        return "No parameter to rank."
    head = "| parameter | step | " + " | ".join(METRICS) + " |"
    lines = [f"**What moves** at {point_text} (pure slip at this Fz and γ; % change of "
             "each measure for the step; ranked by the largest):", "", head,
             "|" + "---|" * (len(METRICS) + 2)]
    for row in rows[:top]:
        cells = " | ".join("–" if not math.isfinite(v) else
                           ("0" if abs(v) < 0.005 else f"{v:+.2f}") for v in
                           (row.changes[m] for m in METRICS))
        lines.append(f"| `{row.key}` | {row.step} | {cells} |")
    still = sum(1 for r in rows if r.largest < 0.005)
    lines.append("")
    lines.append(f"{len(rows)} parameters ranked; {still} move none of these measures here.")
    return "\n".join(lines)
