"""Measured points on the main charts: the dots of the group nearest the operating point.

Which channel each plot shows, and from which rows, is its spec's ``measured``
(explorer.plot_specs): the α plots the group's κ ≈ 0 rows, Fx–κ its α ≈ 0 rows, the
friction circles the combined rows of the nearest group that has any. The dots are taken
once per group change (:class:`MeasuredOverlay` keeps them), at most :data:`MAX_DOTS` a
chart, evenly spread over the rows sorted along x, and merged into each redraw's plots by
:func:`with_dots`:

- uPlot draws every series of a chart against one x array, so a plain plot gets the sorted
  union of its grid and the dots' x. At the dots' x each curve gets the points on its own
  straight segments, so the polyline the page draws is the one it drew before (no
  reliance on how uPlot bridges NaN, which is not its null gap) and the values at the
  grid's x are unchanged; point-like series (the operating-point marker, the shifted
  origin) are NaN there. The dots' series is NaN at the grid's x and drawn as points only.
  The merge depends on the grid and the dots only (:class:`Merge`, kept while both stay).
  Dots beyond the grid's x range are left out: the axes keep following the file's
  validity ranges, and the Data tab shows the whole group.
- the friction circle is parametric (NaN-separated blocks, explorer.compute): the dots are
  one more block.
The dots' series comes first, so the page draws it behind the curves. No viser here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace

import numpy as np

from explorer.compute import Plot, Series
from explorer.plot_specs import PLOT_SPECS, Measured
from models.measured.sweeps import Sweeps, combined, pure_lateral, pure_longitudinal

MAX_DOTS = 400  # measured points drawn per chart
ROLE = "measured"
POINT_ROLES = frozenset({"marker", "origin"})  # single points: no value between grid x
PLOT_UNITS = {"alpha": 180.0 / math.pi, "gamma": 180.0 / math.pi}  # plot unit per SI unit
MEASURED_PLOTS: Mapping[str, Measured] = {
    key: spec.measured for key, spec in PLOT_SPECS.items() if spec.measured is not None}


@dataclass(frozen=True, slots=True)
class Dots:
    """Measured points of one plot, in its units (sorted along x for a plain plot)."""

    label: str
    x: np.ndarray
    y: np.ndarray


def group_label(group) -> str:
    """The dots' legend entry: 'measured (group 3: Fz 4000 N, γ +0.0°)'."""
    parts = [f"Fz {group.Fz:.0f} N", f"γ {math.degrees(group.gamma):+.1f}°"]
    if group.pressure is not None:
        parts.append(f"p {group.pressure / 1e3:.0f} kPa")
    return f"measured (group {group.index + 1}: {', '.join(parts)})"


def _thinned(n: int, limit: int) -> np.ndarray:
    """At most ``limit`` indices of 0 … n−1, evenly spread, first and last kept."""
    if n <= limit:
        return np.arange(n)
    return np.unique(np.linspace(0, n - 1, limit).round().astype(np.int64))


def measured_dots(data, sweeps, group, measured: Measured, *, scale: float = 1.0,
                  limit: int = MAX_DOTS) -> Dots | None:
    """The dots of ``measured`` from ``group``'s rows of its kind of slip; None if the data
    has not the channels or the group not those rows."""
    if group is None or measured.x not in data or measured.y not in data:
        return None
    kind = {"lateral": pure_lateral, "longitudinal": pure_longitudinal,
            "combined": combined}[measured.rows]
    rows = group.rows[kind(data.subset(group.rows), sweeps.tolerances)]
    if rows.size == 0:
        return None
    x = data[measured.x][rows] * PLOT_UNITS.get(measured.x, 1.0)
    y = data[measured.y][rows] * PLOT_UNITS.get(measured.y, 1.0) * scale
    order = np.argsort(x, kind="stable")  # as a plain plot's x (a parametric one: no matter)
    x, y = x[order], y[order]
    keep = _thinned(rows.size, limit)
    return Dots(group_label(group), np.array(x[keep], dtype=float),
                np.array(y[keep], dtype=float))


@dataclass(frozen=True, slots=True)
class Merge:
    """Where a plain plot's grid and its dots go in the merged x, and each dot's place on
    the grid's segments (a curve there: y[lo] + w·(y[lo + 1] − y[lo]), the point on the
    drawn straight segment). Depends on the grid and the dots only: kept across redraws
    that leave both (a slider other than the plot's own x)."""

    grid: np.ndarray  # the grid it was made for (compared by identity)
    dots: Dots
    x: np.ndarray  # the merged x, sorted
    grid_at: np.ndarray  # index in x of each grid point
    dots_at: np.ndarray  # index in x of each dot inside the grid's range
    dy: np.ndarray  # those dots' y
    lo: np.ndarray  # the grid segment [lo, hi = lo + 1] each of them lies on
    hi: np.ndarray
    w: np.ndarray  # and where on it (0 … 1)


def fits(merge: Merge | None, x: np.ndarray, dots: Dots) -> bool:
    """Whether ``merge`` was made for this very grid and these dots."""
    return merge is not None and merge.grid is x and merge.dots is dots


def merge_of(x: np.ndarray, dots: Dots) -> Merge:
    """The :class:`Merge` of the sorted grid ``x`` (two points or more) and ``dots``."""
    inside = (dots.x >= x[0]) & (dots.x <= x[-1])
    dx = dots.x[inside]
    n, m = len(x), len(dx)
    # A dot goes after every grid x at or below it: grid points first among equals.
    after = np.searchsorted(x, dx, side="right")
    dots_at = after + np.arange(m)
    is_dot = np.zeros(n + m, dtype=bool)
    is_dot[dots_at] = True
    grid_at = np.flatnonzero(~is_dot)
    merged = np.empty(n + m)
    merged[grid_at] = x
    merged[dots_at] = dx
    # x[after − 1] ≤ dot < x[after]; a dot at the last x lies on the last segment (w = 1).
    lo = np.minimum(after - 1, n - 2)
    hi = lo + 1
    width = x[hi] - x[lo]  # 0 only between equal grid x, where the dot is that x: w = 0
    w = (dx - x[lo]) / np.where(width > 0.0, width, 1.0)
    return Merge(x, dots, merged, grid_at, dots_at, dots.y[inside], lo, hi, w)


def with_dots(plot: Plot, dots: Dots, merge: Merge | None = None) -> Plot:
    """``plot`` with the measured dots as its first series (see the module docstring);
    ``merge``: :func:`merge_of` its x and ``dots``, if known."""
    if plot.parametric:
        return _parametric_with_dots(plot, dots)
    if len(plot.x) < 2:  # no segment to lay the dots along
        return plot
    if merge is None or not fits(merge, plot.x, dots):
        merge = merge_of(plot.x, dots)
    total, lo, hi, w = len(merge.x), merge.lo, merge.hi, merge.w
    first = np.full(total, np.nan)
    first[merge.dots_at] = merge.dy
    series = [Series(dots.label, ROLE, first)]
    for s in plot.series:
        y = np.empty(total)
        y[merge.grid_at] = s.y
        if s.role in POINT_ROLES:
            y[merge.dots_at] = np.nan
        else:
            y0 = s.y[lo]
            y[merge.dots_at] = y0 + w * (s.y[hi] - y0)
        series.append(Series(s.label, s.role, y))
    return Plot(plot.key, plot.title, plot.x_label, plot.y_label, merge.x, tuple(series),
                plot.parametric)


def _parametric_with_dots(plot: Plot, dots: Dots) -> Plot:
    """The dots as one more NaN-separated block before the closing unplotted x."""
    n0, n = len(plot.x), len(dots.x)
    x = np.concatenate([plot.x[:-1], dots.x, plot.x[-1:]])
    finite = x[1:-1][np.isfinite(x[1:-1])]
    lo, hi = float(finite.min()), float(finite.max())
    pad = 0.005 * max(hi - lo, 1.0)  # the unplotted ends just beyond the data, as compute's
    x[0], x[-1] = min(x[0], lo - pad), max(x[-1], hi + pad)
    first = np.full(n0 + n, np.nan)
    first[n0 - 1:-1] = dots.y
    series = [Series(dots.label, ROLE, first)]
    for s in plot.series:
        y = np.full(n0 + n, np.nan)
        y[:n0 - 1] = s.y[:-1]
        y[-1] = s.y[-1]
        series.append(Series(s.label, s.role, y))
    return Plot(plot.key, plot.title, plot.x_label, plot.y_label, x, tuple(series), True)


class MeasuredOverlay:
    """The dots of one tab's data set: taken again only when the nearest group changes."""

    def __init__(self) -> None:
        self._key: tuple | None = None
        self._data: object | None = None
        self._dots: dict[str, Dots] = {}
        self._merges: dict[str, Merge] = {}  # per plain plot: its grid's last merge
        self._combined_of: object | None = None
        self._combined: Sweeps | None = None  # the sweeps' groups with combined rows

    def dots(self, data, sweeps, *, Fz: float, gamma: float, pressure: float | None,
             Vx: float | None) -> dict[str, Dots]:
        """Plot key -> its dots, for the group nearest (Fz, γ, pressure, Vx); {} without
        data. Vx counts if the data has a speed channel, pressure if given."""
        if data is None or sweeps is None or not sweeps.groups:
            self._key, self._data, self._dots = None, None, {}
            return {}
        vx = Vx if "Vx" in data else None
        group = sweeps.nearest(Fz, gamma, pressure, vx)
        reduced = self._combined
        if reduced is None or self._combined_of is not sweeps:
            reduced = replace(sweeps, groups=[g for g in sweeps.groups if g.combined])
            self._combined_of, self._combined = sweeps, reduced
        mixed = reduced.nearest(Fz, gamma, pressure, vx)
        key = (group.index, None if mixed is None else mixed.index)
        if self._data is data and key == self._key:
            return self._dots
        out: dict[str, Dots] = {}
        for plot_key, measured in MEASURED_PLOTS.items():
            chosen = mixed if measured.rows == "combined" else group
            dots = measured_dots(data, sweeps, chosen, measured,
                                 scale=PLOT_SPECS[plot_key].scale)
            if dots is not None:
                out[plot_key] = dots
        self._key, self._data, self._dots = key, data, out
        return out

    def apply(self, plots: Mapping[str, Plot], dots: Mapping[str, Dots]) -> dict[str, Plot]:
        """The plots with their dots (plots without dots: the same objects)."""
        out: dict[str, Plot] = {}
        for key, plot in plots.items():
            if key not in dots:
                out[key] = plot
                continue
            merge = self._merges.get(key)
            if not plot.parametric and len(plot.x) >= 2 and not fits(merge, plot.x, dots[key]):
                merge = self._merges[key] = merge_of(plot.x, dots[key])
            out[key] = with_dots(plot, dots[key], merge)
        return out


