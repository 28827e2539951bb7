"""Sensitivity: the fan is the edited tyre's curves; "what moves" measures the model."""

from __future__ import annotations

import math

import numpy as np
import pytest

from explorer.compute import compute_curves
from explorer.sensitivity import METRICS, fan_values, what_moves
from explorer.session import Session
from models.schema import scaling_factors
from tests.conftest import MANUAL_TYRE, PRESETS


def test_the_fan_draws_the_tyre_at_each_value():
    session = Session.from_file(MANUAL_TYRE)
    session.set_settings(sensitivity_key="PKY1", sensitivity_plot="Fy_alpha")
    session.set_point(alpha=math.radians(2.0))
    plot = session.curves(plots=("sens",)).plots["sens"]
    fan = [s for s in plot.series if s.role == "family"]
    value = session.tyre.params["PKY1"]
    assert [s.label for s in fan] == [f"PKY1 = {v:.4g} ({t})" for v, t in fan_values(value)]
    for (v, _), s in zip(fan_values(value), fan, strict=True):
        edited = session.tyre.with_params(PKY1=v)
        expected = compute_curves(edited, edited, session.point, session.settings,
                                  plots=("Fy_alpha",)).plots["Fy_alpha"].current.y
        np.testing.assert_array_equal(s.y, expected)
    assert plot.current.y == pytest.approx(
        session.curves(plots=("Fy_alpha",)).plots["Fy_alpha"].current.y)
    # A value of 0 gets absolute steps (a ratio of 0 is 0).
    assert [v for v, _ in fan_values(0.0)] == [-0.25, -0.1, 0.1, 0.25]


def test_what_moves_measures_what_each_lambda_is_defined_to_scale():
    session = Session.from_file(MANUAL_TYRE)
    keys = [s.key for s in scaling_factors(session.model)]
    rows = {r.key: r.changes for r in what_moves(session.tyre, session.point,
                                                   session.settings, keys)}
    # λμx scales D_x (20) and so the peak and the asymptote D·sin(Cπ/2), not K_x (21).
    assert rows["LMUX"]["Fx0 peak"] == pytest.approx(10.0, abs=1e-6)
    assert rows["LMUX"]["Fx0 asymptote"] == pytest.approx(10.0, abs=1e-6)
    assert rows["LMUX"]["Fx0 slope"] == pytest.approx(0.0, abs=1e-7)
    # λKy scales K_y (36): the slope, not the peak (33).
    assert rows["LKY"]["Fy0 slope"] == pytest.approx(10.0, abs=1e-6)
    assert rows["LKY"]["Fy0 peak"] == pytest.approx(0.0, abs=1e-7)
    # λCx changes only the shape: the asymptote D·sin(Cπ/2) with C = p_Cx1·λCx (18).
    c = session.tyre.params["PCX1"]
    expected = (math.sin(1.1 * c * math.pi / 2) / math.sin(c * math.pi / 2) - 1) * 100
    assert rows["LCX"]["Fx0 asymptote"] == pytest.approx(expected, rel=1e-6)
    assert rows["LCX"]["Fx0 peak"] == pytest.approx(0.0, abs=1e-7)
    # Ranked by the largest change.
    ranked = what_moves(session.tyre, session.point, session.settings, keys)
    largest = [r.largest for r in ranked]
    assert largest == sorted(largest, reverse=True)
    assert set(ranked[0].changes) == set(METRICS)


def test_what_moves_runs_for_a_motorcycle_tyre_and_any_coefficient():
    session = Session.from_file(PRESETS / "tyres" / "mfmc_120_70R17_front.tir")
    session.set_point(gamma=math.radians(30.0))
    rows = what_moves(session.tyre, session.point, session.settings, ["PKY1", "PDY1", "PCY2"])
    by_key = {r.key: r.changes for r in rows}
    assert by_key["PDY1"]["Fy0 peak"] == pytest.approx(10.0, abs=1e-6)
    assert all(math.isfinite(v) for r in rows for v in r.changes.values())
