"""The Magic Formula playground: y = D·sin[C·arctan{B·x − E·(B·x − arctan(B·x))}] + S_V
with x = X + S_H (the sine version (12)), from six numbers and no tyre file.

Drawn with its construction (explorer.construction: peaks where the sine passes ±π/2,
asymptotes D·sin(±Cπ/2), the slope B·C·D at the shifted origin, the S_V level) and the
curve of the previous setting, faint, so each factor's effect is seen. No GUI here.
"""

from __future__ import annotations

import math

import numpy as np

from explorer.compute import Plot, Series, level_series
from explorer.construction import Construction

NAMES = ("B", "C", "D", "E", "SH", "SV")
DEFAULT = (10.0, 1.9, 1.0, 0.97, 0.0, 0.0)  # a typical lateral force, normalised D = 1
RANGES = {  # slider (lo, hi, step)
    "B": (0.0, 30.0, 0.1), "C": (0.0, 2.5, 0.01), "D": (-2.0, 2.0, 0.01),
    "E": (-3.0, 1.0, 0.01), "SH": (-0.2, 0.2, 0.005), "SV": (-0.5, 0.5, 0.01),
}
X_HALF = 0.6  # the x range ±X_HALF (rad of slip angle, or κ)
N = 401
_X = np.linspace(-X_HALF, X_HALF, N)
_X.flags.writeable = False


def check(values) -> tuple[float, ...]:
    """The six numbers as floats; ValueError naming the first that is not finite or E > 1."""
    out = tuple(float(v) for v in values)
    if len(out) != len(NAMES):
        raise ValueError(f"the playground takes {len(NAMES)} numbers: {', '.join(NAMES)}")
    for name, v in zip(NAMES, out, strict=True):
        if not math.isfinite(v):
            raise ValueError(f"{name} = {v} is not a finite number")
    if out[3] > 1.0:
        raise ValueError(f"E = {out[3]:g}: the Magic Formula needs E ≤ 1 ((23), (35))")
    return out


def curve(values, x: np.ndarray = _X) -> np.ndarray:
    B, C, D, E, SH, SV = values
    bx = B * (x + SH)
    return D * np.sin(C * np.arctan(bx - E * (bx - np.arctan(bx)))) + SV  # (12)


def playground_plot(values, previous=None) -> Plot:
    values = check(values)
    c = Construction(*values)
    x = _X
    y = curve(values)
    right = x >= c.origin
    series = [Series("previous", "baseline",
                     curve(previous) if previous is not None else np.full(N, np.nan)),
              Series("y", "current", y)]
    series += level_series(c, right)
    line = c.origin_value + c.slope * (x - c.origin)
    bound = 1.15 * max(abs(c.D), 1e-9)
    series.append(Series("slope B·C·D at the shifted origin", "guide",
                         np.where(np.abs(line - c.origin_value) <= bound, line, np.nan)))
    series.append(Series("SV level", "guide", np.full(N, c.SV)))
    origin = np.full(N, np.nan)
    origin[int(np.argmin(np.abs(x - c.origin)))] = c.origin_value
    series.append(Series("shifted origin (x = −SH)", "origin", origin))
    title = ("y = D·sin[C·arctan{B·x − E·(B·x − arctan B·x)}] + SV, x = X + SH: "
             + ", ".join(f"{n} = {v:g}" for n, v in zip(NAMES, values, strict=True)))
    return Plot("play", title, "X (slip: rad or –)", "y (force, in units of D)", x,
                tuple(series))


def playground_markdown(values) -> str:
    """What the playground's construction shows, with its numbers."""
    c = Construction(*check(values))
    pos, neg = c.side(1), c.side(-1)

    def side(s, name):
        peak = f"peak {s.peak:.4g}" if s.peak is not None else "no peak"
        return f"{name}: {peak}, asymptote {s.asymptote:.4g}"

    return (
        "**Playground** — the sine version (12) from six numbers, no tyre file. "
        f"K = B·C·D = **{c.BCD:.4g}** is the slope at the shifted origin "
        f"X = −S<sub>H</sub> = {c.origin + 0.0:.4g}, y = S<sub>V</sub> = {c.SV:.4g}; "
        f"{side(pos, 'X > −S<sub>H</sub>')}; {side(neg, 'X < −S<sub>H</sub>')}. "
        "D: the peak; C: how far the curve falls after it (a peak only for C > 1); "
        "B: stretches X (the slope is B·C·D); E: the curvature near the peak and where "
        "the peak lies; S<sub>H</sub>, S<sub>V</sub>: move the origin. "
        "The dashed curve is the previous setting."
    )
