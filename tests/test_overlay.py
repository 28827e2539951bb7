"""The measured dots on the main charts (explorer.overlay): the dots at the measured x with
the measured y, the curves unchanged at their own x, the friction circle's combined dots,
and the dots taken again only when the nearest group changes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from explorer.compute import OperatingPoint, Plot, Series, Settings, compute_curves
from explorer.overlay import (
    MAX_DOTS,
    MEASURED_PLOTS,
    Dots,
    MeasuredOverlay,
    group_label,
    measured_dots,
    with_dots,
)
from explorer.plot_specs import PLOT_SPECS
from explorer.plots import series_config
from models import load_tyre
from models.measured import split_sweeps
from models.measured.sweeps import combined, pure_lateral, pure_longitudinal
from models.measured.synthetic import synthetic_measurement
from tests.conftest import PRESETS

CAR = PRESETS / "tyres" / "mf52_205_60R15_car.tir"


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(CAR)


@pytest.fixture(scope="module")
def measured(tyre):
    data = synthetic_measurement(tyre, seed=1)
    return data, split_sweeps(data)


def _curve_part(plot: Plot) -> np.ndarray:
    """Where the merged plot holds the grid's x (its dots series is NaN there)."""
    return ~np.isfinite(plot.series[0].y)


def test_dots_merge_into_a_plain_plots_x_and_the_curves_keep_their_values():
    x = np.linspace(-10.0, 10.0, 21)
    x = np.insert(x, 13, 3.0)  # the operating point's x, as compute inserts it (here on
    # a grid x: two equal x)
    current = 3.0 * x + 1.0
    marker = np.full(len(x), np.nan)
    marker[13] = current[13]
    plot = Plot("Fy_alpha", "t", "α (deg)", "Fy (N)", x,
                (Series("as loaded", "baseline", x ** 2), Series("Fy", "current", current),
                 Series("operating point", "marker", marker)))
    dots = Dots("measured (group 1: …)", np.array([-12.0, -3.3, 0.0, 2.5, 3.0, 7.25, 10.0]),
                np.array([5.0, -9.0, 1.5, 8.0, 9.5, 22.0, 31.0]))
    out = with_dots(plot, dots)
    assert np.all(np.diff(out.x) >= 0.0)  # one sorted x for uPlot
    assert out.series[0].role == "measured" and out.series[0].label == dots.label
    assert [s.label for s in out.series[1:]] == [s.label for s in plot.series]
    grid = _curve_part(out)
    # The curves at the grid's x: the same values, bit for bit.
    assert np.array_equal(out.x[grid], x)
    for new, old in zip(out.series[1:], plot.series, strict=True):
        assert np.array_equal(new.y[grid], old.y, equal_nan=True)
    # The dots at the measured x with the measured y (−12 lies beyond the grid: left out).
    assert np.array_equal(out.x[~grid], dots.x[1:])
    assert np.array_equal(out.series[0].y[~grid], dots.y[1:])
    # Between grid points a curve takes the value on its drawn segment; a marker none.
    assert np.allclose(out.series[2].y[~grid], 3.0 * dots.x[1:] + 1.0, rtol=1e-15)
    assert np.allclose(out.series[1].y[~grid], np.interp(dots.x[1:], x, x ** 2))
    assert np.all(np.isnan(out.series[3].y[~grid]))
    assert np.nansum(np.isfinite(out.series[3].y)) == 1  # the marker is still one point
    # A merge kept from an earlier redraw (same grid, same dots) gives the same plot.
    overlay = MeasuredOverlay()
    first = overlay.apply({"Fy_alpha": plot}, {"Fy_alpha": dots})["Fy_alpha"]
    kept = overlay._merges["Fy_alpha"]
    again = overlay.apply({"Fy_alpha": plot}, {"Fy_alpha": dots})["Fy_alpha"]
    assert overlay._merges["Fy_alpha"] is kept
    for a, b, c in zip(out.series, first.series, again.series, strict=True):
        assert np.array_equal(a.y, b.y, equal_nan=True) and np.array_equal(b.y, c.y,
                                                                           equal_nan=True)


def test_measured_style_is_points_only_and_first():
    x = np.array([0.0, 1.0])
    plot = Plot("k", "t", "x", "y (N)", x, (Series("Fy", "current", x),))
    out = with_dots(plot, Dots("measured (group 2: Fz 4000 N, γ +0.0°)",
                               np.array([0.5]), np.array([3.0])))
    style = series_config(out)[1]
    assert style["label"].startswith("measured (group 2")
    assert style["width"] == 0 and style["points"]["show"] is True


def test_the_specs_name_the_dots_of_the_main_plots():
    assert set(MEASURED_PLOTS) == {"Fy_alpha", "Fx_kappa", "Mz_alpha", "Mx_alpha", "Fy_Fx",
                                   "Fy_Fx_alpha"}
    assert MEASURED_PLOTS["Fy_alpha"].y == "Fy" and MEASURED_PLOTS["Fx_kappa"].x == "kappa"
    assert {m.rows for k, m in MEASURED_PLOTS.items() if PLOT_SPECS[k].block == "alpha"} == {
        "lateral"}


def test_fy_alpha_gets_the_nearest_groups_pure_lateral_points(tyre, measured):
    data, sweeps = measured
    point = OperatingPoint(Fz=4100.0, gamma=math.radians(0.1))
    plots = compute_curves(tyre, tyre, point, Settings(), plots=("Fy_alpha", "Fx_kappa")).plots
    dots = MeasuredOverlay().dots(data, sweeps, Fz=point.Fz, gamma=point.gamma,
                                  pressure=None, Vx=point.Vx)
    group = sweeps.nearest(point.Fz, point.gamma, None, point.Vx if "Vx" in data else None)
    assert round(group.Fz, -2) == 4000 and dots["Fy_alpha"].label == group_label(group)
    out = MeasuredOverlay().apply(plots, dots)
    fy = out["Fy_alpha"]
    grid = _curve_part(fy)
    assert np.array_equal(fy.x[grid], plots["Fy_alpha"].x)
    assert np.array_equal(fy.current.y[grid], plots["Fy_alpha"].current.y)
    # Every dot is a measured (α in deg, Fy) pair of the group's κ ≈ 0 rows.
    rows = group.rows[pure_lateral(data.subset(group.rows), sweeps.tolerances)]
    pairs = set(zip(data["alpha"][rows] * (180.0 / math.pi), data["Fy"][rows], strict=True))
    dx, dy = fy.x[~grid], fy.series[0].y[~grid]
    assert dx.size == min(rows.size, MAX_DOTS) and dx.size > 100
    assert set(zip(dx, dy, strict=True)) <= pairs
    assert np.ptp(dx) > 20.0  # the ±12° sweep
    # Fx–κ: the same group's α ≈ 0 rows, κ as it is.
    fx = out["Fx_kappa"]
    rows = group.rows[pure_longitudinal(data.subset(group.rows), sweeps.tolerances)]
    g = _curve_part(fx)
    assert set(fx.x[~g]) <= set(data["kappa"][rows])
    assert set(fx.series[0].y[~g]) <= set(data["Fx"][rows])


def test_the_friction_circle_gets_combined_points_as_one_more_block(tyre, measured):
    data, sweeps = measured
    point = OperatingPoint(Fz=4000.0)
    plot = compute_curves(tyre, tyre, point, Settings(), plots=("Fy_Fx",)).plots["Fy_Fx"]
    dots = MeasuredOverlay().dots(data, sweeps, Fz=point.Fz, gamma=0.0, pressure=None,
                                  Vx=point.Vx)
    out = with_dots(plot, dots["Fy_Fx"])
    n = len(dots["Fy_Fx"].x)
    block = slice(len(plot.x) - 1, len(plot.x) - 1 + n)
    assert np.array_equal(out.x[block], dots["Fy_Fx"].x)
    assert np.array_equal(out.series[0].y[block], dots["Fy_Fx"].y)
    assert np.all(np.isnan(np.delete(out.series[0].y, np.r_[block])))
    for new, old in zip(out.series[1:], plot.series, strict=True):  # untouched elsewhere
        assert np.array_equal(np.delete(new.y, np.r_[block]), old.y, equal_nan=True)
        assert np.all(np.isnan(new.y[block]))
    assert np.array_equal(np.delete(out.x, np.r_[block])[1:-1], plot.x[1:-1])
    assert out.x[0] < np.nanmin(out.x[1:-1]) and out.x[-1] > np.nanmax(out.x[1:-1])
    group = next(g for g in sweeps.groups if dots["Fy_Fx"].label == group_label(g))
    rows = group.rows[combined(data.subset(group.rows), sweeps.tolerances)]
    assert group.combined > 0 and set(dots["Fy_Fx"].x) <= set(data["Fx"][rows])


def test_dots_are_taken_again_only_when_the_group_changes(measured):
    data, sweeps = measured
    overlay = MeasuredOverlay()
    first = overlay.dots(data, sweeps, Fz=4000.0, gamma=0.0, pressure=None, Vx=16.7)
    same = overlay.dots(data, sweeps, Fz=4050.0, gamma=0.0, pressure=None, Vx=16.7)
    assert same is first  # a slider move within the group: nothing recomputed
    other = overlay.dots(data, sweeps, Fz=8000.0, gamma=0.0, pressure=None, Vx=16.7)
    far = sweeps.nearest(8000.0, 0.0, None, 16.7)
    assert other is not first and other["Fy_alpha"].label == group_label(far)
    assert round(far.Fz, -2) == 8000
    assert overlay.dots(None, None, Fz=4000.0, gamma=0.0, pressure=None, Vx=16.7) == {}


def test_dots_are_thinned_evenly_along_x(measured):
    data, sweeps = measured
    group = sweeps.nearest(4000.0, 0.0)
    full = measured_dots(data, sweeps, group, MEASURED_PLOTS["Fy_alpha"])
    thin = measured_dots(data, sweeps, group, MEASURED_PLOTS["Fy_alpha"], limit=40)
    assert len(full.x) > 200 and len(thin.x) == 40
    assert thin.x[0] == full.x[0] and thin.x[-1] == full.x[-1]  # the sweep's ends kept
    assert set(zip(thin.x, thin.y, strict=True)) <= set(zip(full.x, full.y, strict=True))
    where = {pair: i for i, pair in enumerate(zip(full.x, full.y, strict=True))}
    ranks = np.array([where[pair] for pair in zip(thin.x, thin.y, strict=True)])
    assert np.ptp(np.diff(ranks)) <= 1  # evenly spread over the rows sorted along x


def test_a_channel_the_data_lacks_draws_no_dots(measured):
    data, sweeps = measured
    group = sweeps.nearest(4000.0, 0.0)
    assert measured_dots(data, sweeps, group, MEASURED_PLOTS["Fy_alpha"]) is not None
    lacking = data.subset(np.arange(len(data)))
    del lacking.channels["Mx"]
    assert measured_dots(lacking, sweeps, group, MEASURED_PLOTS["Mx_alpha"]) is None


def test_a_chart_with_dots_exports_them(tyre, measured):
    from explorer.export import plot_csv, plot_png

    data, sweeps = measured
    point = OperatingPoint(Fz=4000.0)
    plots = compute_curves(tyre, tyre, point, Settings(), plots=("Fy_alpha",)).plots
    dots = MeasuredOverlay().dots(data, sweeps, Fz=4000.0, gamma=0.0, pressure=None,
                                  Vx=point.Vx)
    plot = MeasuredOverlay().apply(plots, dots)["Fy_alpha"]
    rows = plot_csv(plot).decode("utf-8").splitlines()
    assert rows[0].startswith('α [deg],"measured (group ')
    assert len(rows) == 1 + len(plot.x)
    assert plot_png(plot, (-6000.0, 6000.0)).startswith(b"\x89PNG")
