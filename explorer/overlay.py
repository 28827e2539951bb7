"""Measured points on the main charts: the dots of the group nearest the operating point.

Which channel each plot shows, and from which rows, is its spec's ``measured``
(explorer.plot_specs). The dots are taken once per group change (:class:`MeasuredOverlay`
keeps them), at most :data:`MAX_DOTS` a chart, evenly spread over the rows sorted along x,
and merged into each redraw's plots by :func:`with_dots`:

- uPlot draws every series of a chart against one x array, so a plain plot gets the sorted
  union of its grid and the dots' x. Each curve is given its own straight-line
  interpolation at the dots' x: the polyline the page draws is the same as before (the
  added points lie on its segments; no reliance on how uPlot bridges NaN), and its values
  at the grid's x are unchanged. Point-like series (the operating-point marker, the shifted
  origin) are NaN there. The dots' series is NaN at the grid's x and drawn as points only.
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


def with_dots(plot: Plot, dots: Dots) -> Plot:
    """``plot`` with the measured dots as its first series (see the module docstring)."""
    if plot.parametric:
        return _parametric_with_dots(plot, dots)
    x = plot.x
    inside = (dots.x >= x[0]) & (dots.x <= x[-1])
    dx, dy = dots.x[inside], dots.y[inside]
    merged = np.concatenate([x, dx])
    order = np.argsort(merged, kind="stable")  # a grid x before an equal dot x
    gap = np.full(len(dx), np.nan)
    series = [Series(dots.label, ROLE, np.concatenate([np.full(len(x), np.nan), dy])[order])]
    for s in plot.series:
        between = gap if s.role in POINT_ROLES else np.interp(dx, x, s.y)
        series.append(replace(s, y=np.concatenate([s.y, between])[order]))
    return replace(plot, x=merged[order], series=tuple(series))


def _parametric_with_dots(plot: Plot, dots: Dots) -> Plot:
    """The dots as one more NaN-separated block before the closing unplotted x."""
    n = len(dots.x)
    x = np.concatenate([plot.x[:-1], dots.x, plot.x[-1:]])
    finite = x[1:-1][np.isfinite(x[1:-1])]
    lo, hi = float(finite.min()), float(finite.max())
    pad = 0.005 * max(hi - lo, 1.0)  # the unplotted ends just beyond the data, as compute's
    x[0], x[-1] = min(x[0], lo - pad), max(x[-1], hi + pad)
    gap = np.full(n, np.nan)
    series = [replace(s, y=np.concatenate([s.y[:-1], gap, s.y[-1:]])) for s in plot.series]
    y = np.full(len(x), np.nan)
    y[len(plot.x) - 1:-1] = dots.y
    return replace(plot, x=x, series=(Series(dots.label, ROLE, y), *series))


class MeasuredOverlay:
    """The dots of one tab's data set: taken again only when the nearest group changes."""

    def __init__(self) -> None:
        self._key: tuple | None = None
        self._data: object | None = None
        self._dots: dict[str, Dots] = {}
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


def apply_dots(plots: Mapping[str, Plot], dots: Mapping[str, Dots]) -> dict[str, Plot]:
    """The plots with their dots (the plots without any unchanged, the same objects)."""
    return {key: with_dots(plot, dots[key]) if key in dots else plot
            for key, plot in plots.items()}
