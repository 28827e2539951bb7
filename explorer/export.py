"""A plot as a file: CSV of every series (units in the header) and PNG for slides.

PNG is drawn on the server with matplotlib (Agg, no display): viser offers no public
way to read a chart back from the page, and a page-side capture would need a hook into
viser's uPlot component; the server has the same arrays the page draws, and renders
them in the chart's own styles (explorer.plots.series_style) and y range.
No viser here (tested without a browser).
"""

from __future__ import annotations

import csv
import io
import math
import re

import numpy as np

from explorer.compute import Plot, nice_range
from explorer.plots import series_config


def _unit(label: str) -> str:
    """'Fy (N)' -> 'N'; '' when the label names no unit."""
    m = re.search(r"\(([^()]*)\)\s*$", label)
    return m.group(1) if m else ""


def filename(plot: Plot, ext: str) -> str:
    stem = re.sub(r"[^A-Za-z0-9_]+", "_", plot.key).strip("_")
    return f"{stem}.{ext}"


def plot_csv(plot: Plot) -> bytes:
    """One row per x; a column per series, headed 'label [unit]' (the x column by the
    x quantity, e.g. 'α [deg]'); NaN (no point there) as an empty cell."""
    x_unit, y_unit = _unit(plot.x_label), _unit(plot.y_label)
    x_name = plot.x_label.split(" (")[0]
    header = [f"{x_name} [{x_unit}]" if x_unit else x_name]
    header += [f"{s.label} [{y_unit}]" if y_unit else s.label for s in plot.series]
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(header)
    columns = [plot.x, *(s.y for s in plot.series)]
    for row in zip(*columns, strict=True):
        writer.writerow(["" if not math.isfinite(v) else repr(float(v)) for v in row])
    return out.getvalue().encode("utf-8")


def plot_png(plot: Plot, y_range: tuple[float, float] | None = None, *,
             width_in: float = 10.0, height_in: float = 5.6, dpi: int = 150) -> bytes:
    """The chart as a PNG: the page's styles, legend, title, axes and y range."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure  # no pyplot: no global state between tabs

    fig = Figure(figsize=(width_in, height_in), dpi=dpi)
    ax = fig.add_subplot()
    styles = series_config(plot)[1:]
    x = plot.x
    for s, style in zip(plot.series, styles, strict=True):
        colour = style.get("stroke", "#000000")
        points = style.get("points", {})
        if points.get("show"):
            ok = np.isfinite(s.y)
            ax.plot(x[ok], s.y[ok], linestyle="none", marker="o",
                    markersize=points.get("size", 8) / 1.6,
                    markerfacecolor=points.get("fill", colour), markeredgecolor="#ffffff",
                    label=s.label, zorder=5)
            continue
        dash = style.get("dash")
        line = ax.plot(x, s.y, color=colour, linewidth=style.get("width", 1.5) * 0.8,
                       label=s.label)[0]
        if dash:
            line.set_dashes([d * 0.6 for d in dash])
    ax.set_title(plot.title)
    ax.set_xlabel(plot.x_label)
    ax.set_ylabel(plot.y_label)
    ax.set_ylim(*(y_range or nice_range(*plot.y_extent())))
    finite = x[np.isfinite(x)]
    if finite.size:
        ax.set_xlim(float(finite.min()), float(finite.max()))
    ax.grid(True, color="#e0e0e0", linewidth=0.6)
    ax.legend(fontsize=7, loc="best", framealpha=0.85)
    fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    return buffer.getvalue()
