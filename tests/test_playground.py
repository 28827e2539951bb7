"""The Magic Formula playground: the formula (12) itself and its construction."""

from __future__ import annotations

import math

import numpy as np
import pytest

from explorer.playground import check, curve, playground_plot


def test_the_curve_is_the_sine_version_by_hand():
    B, C, D, E, SH, SV = 8.0, 1.5, 1.2, 0.5, 0.02, 0.1
    X = 0.13
    bx = B * (X + SH)
    by_hand = D * math.sin(C * math.atan(bx - E * (bx - math.atan(bx)))) + SV
    assert float(curve((B, C, D, E, SH, SV), np.array([X]))[0]) == pytest.approx(by_hand,
                                                                                 rel=1e-14)


def test_the_construction_is_drawn_where_the_curve_is():
    values = (10.0, 1.6, 1.0, 0.6, 0.03, -0.05)
    plot = playground_plot(values, previous=(10.0, 1.9, 1.0, 0.97, 0.0, 0.0))
    x, y = plot.x, plot.current.y
    line = next(s for s in plot.series if s.label.startswith("slope"))
    ok = np.flatnonzero(np.isfinite(line.y))
    slope = (line.y[ok[-1]] - line.y[ok[0]]) / (x[ok[-1]] - x[ok[0]])
    h = 1e-7
    x0 = -0.03
    ends = curve(values, np.array([x0 - h, x0 + h]))
    tangent = (ends[1] - ends[0]) / (2 * h)
    assert slope == pytest.approx(tangent, rel=1e-6)
    assert slope == pytest.approx(10 * 1.6 * 1.0, rel=1e-12)  # B·C·D
    # C > 1: a peak on each side at SV ± D, reached inside ±0.6.
    peak = plot.series_named("peak D").y
    assert np.nanmax(peak) == pytest.approx(values[5] + values[2])
    assert y.max() == pytest.approx(values[5] + values[2], abs=1e-4)
    assert plot.series_named("previous").y == pytest.approx(curve((10.0, 1.9, 1.0, 0.97, 0, 0)))


def test_a_curve_with_c_below_one_has_no_peak_lines():
    plot = playground_plot((10.0, 0.8, 1.0, 0.0, 0.0, 0.0))
    assert not [s for s in plot.series if s.label.startswith("peak")]
    assert [s.label for s in plot.series if s.label.startswith("asymptote")] == [
        "asymptote D·sin(Cπ/2)", "asymptote D·sin(−Cπ/2)"]


def test_values_the_formula_cannot_take_are_refused():
    with pytest.raises(ValueError, match="E ≤ 1"):
        check((10.0, 1.9, 1.0, 1.2, 0.0, 0.0))
    with pytest.raises(ValueError, match="not a finite"):
        check((math.nan, 1.9, 1.0, 0.5, 0.0, 0.0))
