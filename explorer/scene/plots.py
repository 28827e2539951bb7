"""Data of the SWIFT panel's uPlot charts (no viser here).

The time series are plotted against travelled distance. uPlot's own cursor follows the
mouse, so the animation's position is drawn as a *vertical line series*: two extra x
values at the cursor, NaN in that series everywhere else; the other series get their
interpolated value there, so their lines are unbroken.
"""

from __future__ import annotations

from collections.abc import Collection

import numpy as np

from explorer.scene.overlays import level_mask
from explorer.scene.poses import Animation, ConstructionView

MAX_POINTS = 600  # per series: plenty for a 400 px wide chart

# The side view's series after x (:func:`side_view`), each with the construction layer
# (explorer.scene.layers) whose switch shows or hides it there as in 3-D; None: always.
SIDE_VIEW_LAYERS: tuple[str | None, ...] = (
    "road", "sampled", "basic_curve", "plane", "followers", None,  # None: the tyre
    "basic_functions", "basic_functions")


def _thin(n: int, max_points: int = MAX_POINTS) -> np.ndarray:
    return np.unique(np.linspace(0, n - 1, min(n, max_points)).round().astype(int))


def history(anim: Animation) -> dict[str, np.ndarray]:
    """Distance-based series of a run in display units (mm, degrees, kN, rad/s)."""
    d = anim.data
    i = _thin(len(d))
    omega = np.asarray(d["omega"], dtype=float)
    return {
        "x": np.asarray(d["x"], dtype=float)[i],
        "road_mm": 1000.0 * np.asarray(d["road_z"], dtype=float)[i],
        "w_mm": 1000.0 * np.asarray(d["w"], dtype=float)[i],
        "beta_deg": np.degrees(np.asarray(d["beta"], dtype=float))[i],
        "Fz_kN": np.asarray(d["Fz"], dtype=float)[i] / 1000.0,
        "Fx_kN": np.asarray(d["Fx"], dtype=float)[i] / 1000.0,
        "Fy_kN": np.asarray(d["Fy"], dtype=float)[i] / 1000.0,
        # Fluctuation about the steady spin at the start of the run (before the obstacle).
        "domega": (omega - omega[0])[i],
        # level stretches (w, β and road as at the steady start): where the MF's steady
        # state is drawn beside the run
        "level": level_mask(d)[i],
    }


def with_cursor(x: np.ndarray, series: list[np.ndarray], x_cursor: float,
                low: float, high: float) -> tuple[np.ndarray, ...]:
    """(x, *series, cursor) with a vertical line from ``low`` to ``high`` at ``x_cursor``."""
    x = np.asarray(x, dtype=float)
    xc = float(np.clip(x_cursor, x[0], x[-1]))
    k = int(np.searchsorted(x, xc))
    xs = np.insert(x, k, [xc, xc])
    out = [xs]
    for s in series:
        v = float(np.interp(xc, x, s))
        out.append(np.insert(np.asarray(s, dtype=float), k, [v, v]))
    cursor = np.full(xs.shape, np.nan)
    cursor[k], cursor[k + 1] = low, high
    out.append(cursor)
    return tuple(out)


def padded_range(*arrays: np.ndarray, pad: float = 0.08,
                 min_span: float = 1e-3) -> tuple[float, float]:
    """min/max over the finite values, widened by ``pad`` of the span."""
    finite = np.concatenate([np.asarray(a, float)[np.isfinite(a)] for a in arrays])
    if finite.size == 0:
        return -1.0, 1.0
    lo, hi = float(finite.min()), float(finite.max())
    span = max(hi - lo, min_span)
    return lo - pad * span, hi + pad * span


def side_view(c: ConstructionView, belt_centre: tuple[float, float],
              outer_radius: float, *, top: float | None = None,
              origin: float = 0.0, hidden: Collection[str] = ()) -> tuple[np.ndarray, ...]:
    """The construction as aligned series over one x grid, heights in mm.

    x is in metres from ``origin`` (the wheel centre, so the chart's x range is fixed
    while the wheel rolls); ``belt_centre`` is (x, z) in road axes, true to scale.

    Returns (x, road, sampled road, basic curve, effective plane, followers, tyre,
    basic functions of even steps, of odd steps); each series is NaN where it has no
    point (lines span the gaps), except the two basic-function series: each function is
    filled in over the whole grid within its own range and NaN outside, so that drawn
    without spanning gaps (:data:`BASIC_FUNCTION_SERIES`) each step's function is its own
    curve. The tyre's outline is kept below ``top`` [m] (default: a little above the
    construction). The series of a layer in ``hidden`` (keys of explorer.scene.layers,
    switched off) are all NaN: not drawn, on the same grid, so nothing else moves.
    """
    curves: list[np.ndarray] = []
    road = c.road if c.road is not None else c.basic_curve[:0]
    sampled = c.sampled if c.sampled is not None else c.basic_curve[:0]
    curves.append(road)
    curves.append(sampled)
    curves.append(c.basic_curve)
    # The effective plane: a line through (x, w) at angle β, 1.5 contact lengths long.
    xm = float(c.centre[0])
    half = max(1.5 * c.a, float(np.ptp(c.followers[:, 0])))
    px = np.array([xm - half, xm + half])
    curves.append(np.stack([px, c.w + (px - xm) * np.tan(c.beta)], -1))
    curves.append(c.followers)
    # The lower half of the tyre's outer circle, about the belt centre.
    # Only its part near the road, so that the chart's height stays on the construction.
    xb, zb = belt_centre
    phi = np.linspace(-np.pi, 0.0, 181)
    arc = np.stack([xb + outer_radius * np.cos(phi), zb + outer_radius * np.sin(phi)], -1)
    if top is None:
        heights = np.concatenate([cv[:, 1] for cv in curves])
        top = float(heights.max()) + max(0.01, 0.6 * float(np.ptp(heights)))
    arc = arc[arc[:, 1] <= top]
    curves.append(arc if len(arc) else arc.reshape(0, 2))
    functions = [f for f in c.basic_functions if len(f) >= 2]
    xs = np.concatenate([cv[:, 0] for cv in curves] + [f[:, 0] for f in functions])
    order = np.argsort(xs, kind="stable")
    grid = xs[order]
    out = [grid - origin]
    offset = 0
    for cv in curves:
        column = np.full(xs.shape, np.nan)
        column[offset:offset + len(cv)] = 1000.0 * cv[:, 1]
        out.append(column[order])
        offset += len(cv)
    parity = [np.full(grid.shape, np.nan), np.full(grid.shape, np.nan)]
    for f, step in zip(c.basic_functions, c.step_numbers(), strict=True):
        if len(f) < 2:
            continue
        inside = (grid >= f[0, 0]) & (grid <= f[-1, 0])
        parity[step % 2][inside] = 1000.0 * np.interp(grid[inside], f[:, 0], f[:, 1])
    out.extend(parity)
    for column, layer in enumerate(SIDE_VIEW_LAYERS, start=1):
        if layer is not None and layer in hidden:
            out[column] = np.full(grid.shape, np.nan)
    return tuple(out)
