"""The teaching view: the construction drawn on Fy0–α is the curve's own, for every model.

The slope line must be tangent to the model's curve at the shifted origin (checked
against a central difference of ``Tyre.evaluate``, not against the construction's
formula), the peak and asymptote lines must lie inside the axes, and every number the
text states must be the one drawn.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from explorer.compute import nice_range
from explorer.session import Session
from explorer.teaching import fmt, teaching_markdown
from tests.conftest import PRESETS

TYRES = ("mf52_205_60R15_car.tir", "swift_205_60R15_manual.tir", "mfmc_120_70R17_front.tir")
DEG = math.pi / 180.0
NUM = r"(-?[\d\u202f.]+(?:e[-+]?\d+)?)"  # as fmt writes it (narrow spaces group thousands)


def _number(text: str) -> float:
    return float(text.replace("\u202f", "").replace("−", "-"))


def _grid(session: Session):
    g = session.ranges()["gamma"]
    fz0 = session.point.Fz
    for gamma in (g.lo * 0.8, g.lo * 0.3, 0.0, g.hi * 0.4, g.hi * 0.75):
        for load in (0.6, 1.0, 1.4):
            for alpha in (0.0, 4.0):
                yield gamma, load * fz0, alpha


@pytest.mark.parametrize("name", TYRES)
def test_the_drawn_construction_is_the_curves_own_and_the_text_says_it(name):
    session = Session.from_file(PRESETS / "tyres" / name)
    tyre = session.tyre
    checked = 0
    for gamma, fz, alpha in _grid(session):
        session.set_point(gamma=gamma * DEG, Fz=fz, alpha=alpha * DEG, kappa=0.0)
        curves = session.curves(plots=("teach_Fy", "teach_t"))
        p, plot = curves.point, curves.plots["teach_Fy"]
        x = plot.x
        line = next(s for s in plot.series if s.label.startswith("slope at the shifted"))
        ok = np.isfinite(line.y)
        i, j = np.flatnonzero(ok)[[0, -1]]
        drawn_slope = (line.y[j] - line.y[i]) / (x[j] - x[i])  # N/deg
        # The model's own curve at its shifted origin α = −S_Hy (30) / (129).
        a0 = -p["SHy"]
        h = 1e-6
        fy = np.asarray(tyre.evaluate(Fz=fz, kappa=0.0, alpha=np.array([a0 - h, a0, a0 + h]),
                                      gamma=gamma * DEG, Vx=session.point.Vx)["Fy"])
        true_slope = (fy[2] - fy[0]) / (2 * h) * DEG
        assert drawn_slope == pytest.approx(true_slope, rel=5e-3), (gamma, fz)
        at_origin = line.y[i] + drawn_slope * (math.degrees(a0) - x[i])
        assert at_origin == pytest.approx(fy[1], abs=1e-6 * abs(p["Dy"])), (gamma, fz)
        # Peak and asymptote lines inside the axes the chart gets.
        lo, hi = nice_range(*plot.y_extent())
        for s in plot.series:
            if s.role == "level":
                level = s.y[np.isfinite(s.y)]
                assert level.size and lo <= level.min() and level.max() <= hi, s.label
        # The text's numbers are the drawn ones (to the 4 digits it shows).
        text = teaching_markdown(p, "here")
        m = re.search(rf"∂F<sub>y0</sub>/∂α = {NUM} N/rad = {NUM} N/deg", text)
        assert m and _number(m.group(2)) == _number(fmt(drawn_slope)), text
        m = re.search(rf"α = −S<sub>Hy</sub> = {NUM}°, F<sub>y</sub> = {NUM} N", text)
        assert _number(m.group(1)) == _number(fmt(math.degrees(a0)))
        assert _number(m.group(2)) == _number(fmt(fy[1]))
        levels = {s.label: float(s.y[np.isfinite(s.y)][0]) for s in plot.series
                  if s.role == "level"}
        peaks = [_number(v) for v in re.findall(rf"peak \*\*S<sub>V</sub> [+−] D = {NUM} N", text)]
        asymptotes = [_number(v) for v in re.findall(rf"\) = {NUM} N\*\*$", text, re.M)]
        assert sorted(peaks) == sorted(_number(fmt(v)) for k, v in levels.items()
                                       if k.startswith("peak"))
        assert sorted(asymptotes) == sorted(_number(fmt(v)) for k, v in levels.items()
                                            if k.startswith("asymptote"))
        checked += 1
    assert checked == 30


def test_the_motorcycle_text_is_its_own_formula_and_names_bcd_apart():
    """The issue's case: γ = 45°, α = 0 with the motorcycle preset."""
    session = Session.from_file(PRESETS / "tyres" / "mfmc_120_70R17_front.tir")
    session.set_point(gamma=45 * DEG, alpha=0.0)
    curves = session.curves(plots=("teach_Fy",))
    p = curves.point
    text = teaching_markdown(p, "here")
    assert "(128)" in text and "(141)" in text and "(36)" not in text and "(29)" not in text
    bcd = p["By"] * p["Cy"] * p["Dy"] * DEG
    assert f"B·C·D = K<sub>y</sub> (135) = {fmt(p['Ky'])} N/rad = {fmt(bcd)} N/deg" in text
    # The slope at the shifted origin is reduced by the camber phase: |K·cos φγ| < |BCD|.
    slope = _number(re.search(rf"= {NUM} N/deg\*\*", text).group(1))
    assert abs(slope) < 0.85 * abs(bcd)
    labels = [s.label for s in curves.plots["teach_Fy"].series]
    assert "slope at the shifted origin K·cos φγ" in labels
    assert not any(label == "slope K = BCD" for label in labels)
    # This side's sine argument never reaches −π/2: no peak line is drawn there.
    assert [label for label in labels if label.startswith("peak")] == ["peak D"]


@pytest.mark.parametrize("name", TYRES)
@pytest.mark.parametrize("use_mode", [None, 3])
def test_the_mz_parts_sum_to_the_plotted_mz(name, use_mode):
    """(76) M_z = −t·F'_y + M_zr + s·F_x in combined slip; (41) / (143) without it."""
    session = Session.from_file(PRESETS / "tyres" / name)
    session.set_settings(use_mode=use_mode)
    for gamma in (0.0, 0.5 * session.ranges()["gamma"].hi):
        session.set_point(gamma=gamma * DEG, alpha=2 * DEG, kappa=0.03)
        plot = session.curves(plots=("teach_Mz",)).plots["teach_Mz"]
        parts = [s.y for s in plot.series if s.role == "part"]
        assert len(parts) == (2 if use_mode == 3 else 3)
        np.testing.assert_allclose(np.sum(parts, axis=0), plot.current.y, rtol=1e-9,
                                   atol=1e-9 * np.abs(plot.current.y).max())
        # The curve is the model's M_z at κ = 0 (the pure-slip cut).
        fresh = session.tyre.evaluate(Fz=session.point.Fz, kappa=0.0, alpha=plot.x * DEG,
                                      gamma=gamma * DEG, Vx=session.point.Vx,
                                      use_mode=use_mode)
        np.testing.assert_allclose(plot.current.y, fresh["Mz"], rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("name", TYRES)
def test_the_fx0_slope_line_is_tangent_at_the_shifted_origin(name):
    session = Session.from_file(PRESETS / "tyres" / name)
    tyre = session.tyre
    for gamma, fz, alpha in _grid(session):
        session.set_point(gamma=gamma * DEG, Fz=fz, alpha=alpha * DEG, kappa=0.01)
        curves = session.curves(plots=("teach_Fx",))
        p, plot = curves.point, curves.plots["teach_Fx"]
        line = next(s for s in plot.series if s.label.startswith("slope at the shifted"))
        i, j = np.flatnonzero(np.isfinite(line.y))[[0, -1]]
        drawn = (line.y[j] - line.y[i]) / (plot.x[j] - plot.x[i])
        k0 = -p["SHx"]
        h = 1e-7
        fx = np.asarray(tyre.evaluate(Fz=fz, kappa=np.array([k0 - h, k0 + h]), alpha=0.0,
                                      gamma=gamma * DEG, Vx=session.point.Vx)["Fx"])
        assert drawn == pytest.approx((fx[1] - fx[0]) / (2 * h), rel=5e-3), (gamma, fz)
