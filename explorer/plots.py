"""uPlot charts of one browser tab: styles per series role, creation and fast updates.

A :class:`Chart` owns one ``add_uplot`` handle. Updating sends only the data (binary
float64, the chart is not rebuilt); the series configuration and the y range are sent
again only when they change (a family switched on, the data outgrowing the range), since
those rebuild the chart in the browser.

Readings of viser 1.1.1 / uPlot 1.6 that the charts rely on (one place):
- NaN in a series draws nothing there, but uPlot's automatic y range turns NaN when a
  series holds any, so every chart gets an explicit y range (``compute.nice_range``);
- an x scale with a fixed range keeps the user's drag-zoom across data updates (viser
  rewrites it), and double-click resets it;
- the y axis needs ``size`` ≥ 60 px, or "-5,000" loses its minus sign;
- ``handle.data = ...`` casts each array through typing-generic comparisons (~0.1 ms an
  array, 3 ms a redraw here); the arrays are fresh float64 already, so
  :func:`send_data` stores and queues them as that setter does for a tuple, minus the
  cast (viser is pinned to 1.1.1; it falls back to the setter if the internals differ);
- the friction-circle chart has an unsorted x (constant-α blocks, see compute): its
  x range must be explicit and contain every point;
- the legend shows no live values and the cursor no hover points: every chart has
  series that are NaN almost everywhere (the operating-point marker, the one-sided
  construction lines), and uPlot would list them as "NaN" at the cursor and draw their
  hover points outside the plot area (the readout gives the point's values, the CSV
  export every value).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from explorer.compute import Plot, nice_range

CURRENT = "#1565c0"
BASELINE = "#6b6b6b"
MARKER = "#d32f2f"
MEASURED = "#75757599"  # measured dots: grey, translucent, behind the curves
COMPARISON = "#212121"  # B: black dash-dot, unlike any family colour or the baseline
FAMILY = ("#ef6c00", "#2e7d32", "#6a1b9a", "#00838f", "#ad1457", "#827717", "#4e342e",
          "#f9a825")  # none close to the current curve's blue
# A family member keeps its colour whichever other family is on: loads take the first
# three colours, cambers the next five (friction-circle α curves count from the first).
FAMILY_OFFSET = {"Fz": 0, "γ": 3}
GUIDES = (  # teaching construction, by label prefix: (colour, dash, width)
    ("peak", ("#2e7d32", [3, 3], 1.5)),
    ("asymptote", ("#8e24aa", [10, 4, 2, 4], 1.5)),
    ("slope", ("#ef6c00", None, 1.75)),
    ("top curvature", ("#ef6c00", None, 1.75)),  # explorer.weighting_view
    ("SV level", ("#9e9e9e", [2, 4], 1.0)),
    ("D·sin φγ level", ("#9e9e9e", [2, 4], 1.0)),
)
Y_AXIS_SIZE = 68  # px: room for "-10,000"


def series_style(label: str, role: str, index: int) -> dict:
    """The uPlot series options for one series of a plot."""
    no_points = {"show": False}
    if role == "current":
        return {"label": label, "stroke": CURRENT, "width": 2.25, "points": no_points}
    if role == "baseline":
        return {"label": label, "stroke": BASELINE, "width": 1.5, "dash": [7, 5],
                "points": no_points}
    if role == "part":  # a term of the current curve's sum (the Mz parts)
        colour = {"−": FAMILY[0], "M": FAMILY[1], "s": FAMILY[2]}.get(label[:1], FAMILY[3])
        return {"label": label, "stroke": colour, "width": 1.5, "dash": [6, 3],
                "points": no_points}
    if role == "comparison":
        return {"label": label, "stroke": COMPARISON, "width": 1.75, "dash": [12, 4, 3, 4],
                "points": no_points}
    if role == "family":
        return {"label": label, "stroke": FAMILY[index % len(FAMILY)], "width": 1.25,
                "points": no_points}
    if role == "marker":
        return {"label": label, "stroke": MARKER, "width": 0,
                "points": {"show": True, "size": 11, "fill": MARKER, "stroke": "#ffffff",
                           "width": 1.5}}
    if role == "measured":  # points only (width 0 and no fill: no path drawn); the
        # points' outline gives the legend its swatch (uPlot takes it when width is 0)
        return {"label": label, "stroke": MEASURED, "width": 0,
                "points": {"show": True, "size": 4, "fill": MEASURED, "stroke": MEASURED,
                           "width": 1}}
    if role == "origin":
        return {"label": label, "stroke": "#212121", "width": 0,
                "points": {"show": True, "size": 9, "fill": "#212121", "stroke": "#ffffff",
                           "width": 1}}
    colour, dash, width = next((style for prefix, style in GUIDES if label.startswith(prefix)),
                               ("#9e9e9e", [4, 4], 1.0))
    style = {"label": label, "stroke": colour, "width": width, "points": no_points}
    if dash:
        style["dash"] = dash
    return style


def series_config(plot: Plot) -> tuple[dict, ...]:
    x_series = {"label": plot.x_label}
    styles = []
    counts: dict[str, int] = {}
    for s in plot.series:
        family = s.label.split(" ", 1)[0]  # "Fz = 2000 N", "γ = +3°", "α = -8°"
        index = FAMILY_OFFSET.get(family, 0) + counts.get(family, 0)
        styles.append(series_style(s.label, s.role, index))
        if s.role == "family":
            counts[family] = counts.get(family, 0) + 1
    return (x_series, *styles)


def _axes(plot: Plot) -> tuple[dict, dict]:
    return (
        {"label": plot.x_label, "labelSize": 22},
        {"label": plot.y_label, "size": Y_AXIS_SIZE, "labelSize": 22},
    )


def _scales(y_range: tuple[float, float], x_range: tuple[float, float] | None) -> dict:
    scales: dict = {"x": {"time": False}, "y": {"range": y_range}}
    if x_range is not None:
        scales["x"] = {"time": False, "range": x_range}
    return scales


class Chart:
    """One uPlot chart in the current GUI container, fed with :class:`Plot` objects."""

    def __init__(self, gui, plot: Plot, *, aspect: float = 2.2, height: int | None = None,
                 visible: bool = True):
        self.key = plot.key
        self._layout = plot.layout
        self._title = plot.title
        self._y_range: tuple[float, float] | None = None
        self._y_range, self._x_range = self._ranges(plot)
        self._sent = (plot.x, *(s.y for s in plot.series))
        self.handle = gui.add_uplot(
            data=(plot.x, *(s.y for s in plot.series)),
            series=series_config(plot),
            scales=_scales(self._y_range, self._x_range),
            axes=_axes(plot),
            title=plot.title,
            aspect=aspect,
            height=height,
            legend={"live": False},  # see the module docstring: no "operating point: NaN"
            padding=(14, 24, 0, 4),
            cursor={"drag": {"x": True, "y": False}, "points": {"show": False}},
            visible=visible,
        )

    def _ranges(self, plot: Plot):
        """(y range, x range or None), kept while the data still fits them."""
        if not plot.parametric:
            return nice_range(*plot.y_extent(), current=self._y_range), None
        # Friction circle: one symmetric range on both axes, so the circle looks round;
        # it must contain every x, the unplotted end points included.
        lo, hi = plot.y_extent()
        m = max(abs(lo), abs(hi), float(np.nanmax(np.abs(plot.x))), 1.0)
        rng = nice_range(-m, m, current=self._y_range)
        if not _inside(plot.x, rng):
            rng = nice_range(-1.05 * m, 1.05 * m)
        return rng, rng

    def update(self, plot: Plot) -> None:
        """Send new data; series config and ranges only when they changed."""
        rebuild = plot.layout != self._layout
        y_range, x_range = self._ranges(plot)
        scales_changed = y_range != self._y_range or x_range != self._x_range
        self._y_range, self._x_range = y_range, x_range
        if rebuild:
            self._layout = plot.layout
            self.handle.series = series_config(plot)
        if plot.title != self._title:  # e.g. the teaching plot of another model
            self._title = plot.title
            self.handle.title = plot.title
        if scales_changed or rebuild:
            self.handle.scales = _scales(y_range, x_range)
        data = (plot.x, *(s.y for s in plot.series))
        if rebuild or scales_changed or not _same(data, self._sent):
            send_data(self.handle, data)  # unchanged curves are not sent again
            self._sent = data

    @property
    def y_range(self) -> tuple[float, float]:
        if self._y_range is None:  # (set in __init__: not reached)
            raise RuntimeError("the chart has no y range yet")
        return self._y_range

    @property
    def uuid(self) -> str:
        """The chart's id in the page (``window.__viserTestpoints.uplots[uuid]``)."""
        return self.handle._impl.uuid


def _same(a: tuple[np.ndarray, ...], b: tuple[np.ndarray, ...]) -> bool:
    """Bit-identical data (NaN included): a plain byte comparison, cheaper than ==."""
    return len(a) == len(b) and all(
        x is y or (x.shape == y.shape and x.tobytes() == y.tobytes())  # grids are shared
        for x, y in zip(a, b, strict=True))


def send_data(handle, data: tuple[np.ndarray, ...]) -> None:
    """``handle.data = data`` without viser's per-array cast (see module docstring)."""
    data = tuple(np.ascontiguousarray(a, dtype=np.float64) for a in data)  # no copy if so
    impl = getattr(handle, "_impl", None)
    if impl is None or not hasattr(handle, "_queue_update") or impl.removed:
        handle.data = data
        return
    impl.props.data = data  # what `handle.data = ...` stores for a tuple of arrays
    handle._queue_update("data", data)


def _inside(x: np.ndarray, rng: tuple[float, float]) -> bool:
    finite = x[np.isfinite(x)]
    return bool(finite.size == 0 or (finite.min() > rng[0] and finite.max() < rng[1]))


class Charts:
    """The charts of one tab by plot key."""

    def __init__(self) -> None:
        self.charts: dict[str, Chart] = {}

    def add(self, gui, plot: Plot, **kwargs) -> Chart:
        chart = Chart(gui, plot, **kwargs)
        self.charts[plot.key] = chart
        return chart

    def update(self, plots: Mapping[str, Plot]) -> None:
        for key, chart in self.charts.items():
            if key in plots:
                chart.update(plots[key])
