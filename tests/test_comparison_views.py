"""The comparison B on the Transient and Sensitivity views, and the Playground saying why it
has none."""

from __future__ import annotations

import math

import numpy as np
import pytest

import explorer.transient_view as transient_view
from explorer.compute import PLAYGROUND_NO_B, compute_curves
from explorer.session import Session
from explorer.transient_view import TRANSIENT_PLOTS, transient_plots
from models.transient import relaxation_lengths
from tests.conftest import MANUAL_TYRE


@pytest.fixture
def session() -> Session:
    """A: LSGAL 0.8; B: a snapshot with LSGAL 1.5 (the longest lag of A, baseline, B)."""
    s = Session.from_file(MANUAL_TYRE)
    s.set_point(alpha=math.radians(0.5), kappa=0.005)
    s.edit("LSGAL", 1.5)
    s.freeze_comparison()
    s.edit("LSGAL", 0.8)
    return s


def _b(plot, label):
    return next(s for s in plot.series if s.role == "comparison" and s.label == label)


def test_the_transient_view_draws_b_on_the_same_distance_grid(session):
    plots = session.curves(plots=TRANSIENT_PLOTS).plots
    label = session.comparison_label
    b_tyre = session.comparison
    p = session.point
    # B's lateral lag is its own: 63.2 % of its step at its σα (first order, (87)).
    _, sa, _ = relaxation_lengths(b_tyre, p.Fz, p.gamma, p.Vx, use_mode=14)
    fy = plots["tr_Fy"]
    y = _b(fy, label).y
    reached = (np.interp(float(sa), fy.x, y) - y[0]) / (y[-1] - y[0])
    assert reached == pytest.approx(1.0 - math.exp(-1.0), abs=0.03)
    # B is run on the grid of the plot (the longest lag of A, baseline, B sets the run):
    # the same as drawing B as the tyre itself (its run is the longest here).
    alone = transient_plots(b_tyre, session.baseline, p, session.settings, TRANSIENT_PLOTS)
    for key in TRANSIENT_PLOTS:
        plot = plots[key]
        np.testing.assert_array_equal(plot.x, alone[key].x)
        np.testing.assert_array_equal(_b(plot, label).y, alone[key].current.y)
        labels = [s.label for s in plot.series]
        assert labels.index(label) == labels.index("as loaded") + 1  # under the curve
    # A's lag is shorter than B's: at B's σα, A is further along.
    a = fy.current.y
    assert (np.interp(float(sa), fy.x, a) - a[0]) / (a[-1] - a[0]) > reached + 0.05
    # Without B: no comparison series.
    session.clear_comparison()
    plain = session.curves(plots=TRANSIENT_PLOTS).plots
    assert not any(s.role == "comparison" for pl in plain.values() for s in pl.series)


def test_a_b_that_cannot_be_run_says_why(session, monkeypatch):
    b_tyre = session.comparison
    sigmas = transient_view._sigmas

    def refusing(tyre, *args):
        if tyre is b_tyre:
            raise ValueError("USE_MODE 14: no relaxation here")
        return sigmas(tyre, *args)

    monkeypatch.setattr(transient_view, "_sigmas", refusing)
    plot = session.curves(plots=("tr_Fy",)).plots["tr_Fy"]
    b = next(s for s in plot.series if s.role == "comparison")
    assert b.label == (f"{session.comparison_label} (no step response: "
                       "USE_MODE 14: no relaxation here)")
    assert np.all(np.isnan(b.y))
    assert np.all(np.isfinite(plot.current.y))  # A is drawn as ever


def test_the_sensitivity_fan_draws_b_over_the_fan():
    session = Session.from_file(MANUAL_TYRE)
    session.set_point(alpha=math.radians(2.0))
    session.edit("LMUY", 0.8)
    session.freeze_comparison()
    session.edit("LMUY", 1.1)
    session.set_settings(sensitivity_key="LKY", sensitivity_plot="Fy_alpha")
    plot = session.curves(plots=("sens",)).plots["sens"]
    b = _b(plot, session.comparison_label)
    b_tyre = session.comparison
    expected = compute_curves(b_tyre, b_tyre, session.point, session.settings,
                              plots=("Fy_alpha",)).plots["Fy_alpha"].current.y
    np.testing.assert_array_equal(b.y, expected)
    # B's peak is its own μy: 0.8 / 1.1 of A's (LMUY scales Dy, (32))
    assert np.max(np.abs(b.y)) / np.max(np.abs(plot.current.y)) == pytest.approx(
        0.8 / 1.1, rel=0.01)
    roles = [s.role for s in plot.series]
    assert roles == ["baseline", *["family"] * 4, "comparison", "current", "marker"]


def test_the_playground_says_b_is_not_drawn(session):
    plot = session.curves(plots=("play",)).plots["play"]
    assert plot.title.endswith(PLAYGROUND_NO_B)
    assert not any(s.role == "comparison" for s in plot.series)
    session.clear_comparison()
    assert PLAYGROUND_NO_B not in session.curves(plots=("play",)).plots["play"].title


@pytest.mark.parametrize("alpha, kappa", [(0.0, 0.0), (math.radians(3.0), 0.04)])
def test_b_on_the_teaching_plots_is_bs_own_curve_of_each_plot(alpha, kappa):
    """B on Fy0, t, Fx0 and Mz's parts is B's own pure-slip curve of that quantity (it was
    once its trail t on every teaching plot), with or without the point's other slip."""
    session = Session.from_file(MANUAL_TYRE)
    session.set_point(alpha=alpha, kappa=kappa)
    session.edit("LMUX", 0.8)
    session.edit("LMUY", 0.85)
    session.freeze_comparison()
    session.edit("LMUX", 1.0)
    session.edit("LMUY", 1.0)
    keys = ("teach_Fy", "teach_t", "teach_Fx", "teach_Mz")
    plots = session.curves(plots=keys).plots
    b_tyre = session.comparison
    alone = compute_curves(b_tyre, b_tyre, session.point, session.settings, plots=keys).plots
    for key in keys:
        b = _b(plots[key], session.comparison_label)
        np.testing.assert_array_equal(b.y, alone[key].current.y, err_msg=key)
    # B's Fx0 peak is its own μx: 0.8 of A's (LMUX scales Dx, (19))
    ratio = np.max(np.abs(_b(plots["teach_Fx"], session.comparison_label).y)) / np.max(
        np.abs(plots["teach_Fx"].current.y))
    assert ratio == pytest.approx(0.8, rel=0.01)
