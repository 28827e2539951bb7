"""The Transient view: step responses at the operating point with σκ, σα marked."""

from __future__ import annotations

import math

import numpy as np
import pytest

from explorer.session import Session
from models.transient import relaxation_lengths
from tests.conftest import MANUAL_TYRE, PRESETS

KEYS = ("tr_Fy", "tr_Mz", "tr_Fx")


@pytest.mark.parametrize("path", [MANUAL_TYRE, PRESETS / "tyres" / "mfmc_120_70R17_front.tir"])
def test_the_step_responses_reach_63_percent_near_sigma(path):
    """In the linear range (a small step) the force lag is first order in the distance
    rolled, (86)–(87): 63.2 % of the step at s = σ, to the grid and the slow growth
    of σ with the deformation."""
    session = Session.from_file(path)
    session.set_point(alpha=math.radians(0.5), kappa=0.005)
    plots = session.curves(plots=KEYS).plots
    p = session.point
    sk, sa, _ = relaxation_lengths(session.tyre, p.Fz, p.gamma, p.Vx, use_mode=14)
    for key, sigma in (("tr_Fy", float(sa)), ("tr_Fx", float(sk))):
        plot = plots[key]
        y = plot.current.y
        step = y[-1] - y[0]
        assert abs(step) > 10.0, key
        reached = (np.interp(sigma, plot.x, y) - y[0]) / step
        assert reached == pytest.approx(1.0 - math.exp(-1.0), abs=0.03), key
        mark = next(s for s in plot.series if s.role == "origin")
        assert mark.label.endswith(f"= {sigma * 1000:.0f} mm")
        assert plot.x[np.isfinite(mark.y)][0] == pytest.approx(sigma, abs=plot.x[1] - plot.x[0])
        assert y[-1] == pytest.approx(y[-1 - 5], rel=2e-3)  # settled by the run's end


def test_lsgal_stretches_the_lateral_lag_and_the_baseline_stays(tmp_path):
    session = Session.from_file(MANUAL_TYRE)
    before = session.curves(plots=("tr_Fy",)).plots["tr_Fy"]
    session.edit("LSGAL", 2.0)
    after = session.curves(plots=("tr_Fy",)).plots["tr_Fy"]

    def sigma(plot):
        mark = next(s for s in plot.series if s.role == "origin")
        return float(plot.x[np.isfinite(mark.y)][0])

    assert sigma(after) == pytest.approx(2.0 * sigma(before), rel=0.02)
    # The dashed baseline is the unedited response (integrated on the longer run's grid,
    # so equal to the discretisation: 1 % of the step).
    step = abs(before.current.y[-1] - before.current.y[0])
    np.testing.assert_allclose(np.interp(before.x, after.x, after.series_named("as loaded").y),
                               before.current.y, atol=0.01 * step)


def test_transient_plots_are_computed_only_when_asked_for():
    session = Session.from_file(MANUAL_TYRE)
    assert not set(KEYS) & set(session.curves().plots)
