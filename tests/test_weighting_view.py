"""The Combined view's weighting functions G_xα–α and G_yκ–κ with their construction
(explorer.weighting_view): the drawn G is the model's (hand identities), the construction
lines are what their labels say, and the text's numbers are the plotted ones."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from explorer.compute import DEG, OperatingPoint, Settings, compute_curves
from explorer.teaching import fmt
from explorer.weighting_view import (
    CURVATURE,
    FLOOR,
    NO_E,
    TOP,
    Weighting,
    weighting_markdown,
    weighting_of,
)
from models import load_tyre

ROOT = Path(__file__).resolve().parents[1]
PRESETS = ROOT / "presets" / "tyres"
TIR6 = ROOT.parent / "shared" / "tyre-files" / "tir6"
PLOTS = ("Gxa_alpha", "Gyk_kappa")


def _tyres() -> list:
    files = sorted(PRESETS.glob("*.tir"))
    if TIR6.is_dir():
        files += sorted(TIR6.glob("*.tir"))[:2]
    return files


def _ids(path: Path) -> str:
    return path.stem


@pytest.fixture(scope="module", params=_tyres(), ids=_ids)
def tyre(request):
    return load_tyre(request.param)


def test_the_models_are_covered():
    models = {load_tyre(f).model for f in _tyres()}
    assert {"MF-Tyre 5.2", "MF-MCTyre 1.1"} <= models, models
    if not TIR6.is_dir():
        pytest.skip(f"MF-Tyre 6.x files not found at {TIR6} (../shared absent)")
    assert {"MF-Tyre 6.1", "MF-Tyre 6.2"} <= models, models


def _curves(tyre, point: OperatingPoint):
    return compute_curves(tyre, tyre, point, Settings(use_mode=4 if tyre.spec.steady_use_mode(
        4) == 4 else None), plots=PLOTS)


def _point(tyre, **kw) -> OperatingPoint:
    fz0 = float(tyre.params["FNOMIN"])
    return OperatingPoint(Fz=kw.pop("Fz", fz0), **kw)


@pytest.mark.parametrize("kappa, alpha_deg, gamma_deg", [(0.0, 0.0, 0.0), (0.05, 3.0, 0.0),
                                                         (-0.08, -5.0, 2.0), (0.1, 6.0, -3.0)])
def test_drawn_g_is_the_model_ratio_and_one_at_zero_slip(tyre, kappa, alpha_deg, gamma_deg):
    """G_xα along α equals F_x/F_x0 of the model at the same inputs, G_yκ along κ equals
    (F_y − S_Vyκ)/F_y0; at κ = 0 (G_yκ) and α = 0 (G_xα) the drawn G is exactly 1."""
    # The point at zero of the other slip puts that zero into each plot's grid.
    pt = _point(tyre, kappa=0.0, alpha=0.0, gamma=gamma_deg * DEG)
    curves = _curves(tyre, pt)
    for key in PLOTS:
        plot = curves.plots[key]
        marker = plot.series_named("operating point").y
        i = int(np.flatnonzero(np.isfinite(marker))[0])
        assert plot.x[i] == 0.0
        assert plot.current.y[i] == pytest.approx(1.0, abs=1e-12), key
    point = _point(tyre, kappa=kappa, alpha=alpha_deg * DEG, gamma=gamma_deg * DEG)
    curves = _curves(tyre, point)
    gx = curves.plots["Gxa_alpha"]
    alpha = gx.x * DEG
    r = tyre.evaluate(point.Fz, kappa, alpha, point.gamma, point.Vx, use_mode=4)
    ok = np.abs(r["Fx0"]) > 1e-6 * float(np.max(np.abs(r["Fx0"])))
    if kappa != 0.0:
        assert ok.all()
        np.testing.assert_allclose(gx.current.y[ok], (r["Fx"] / r["Fx0"])[ok], rtol=1e-12)
    gy = curves.plots["Gyk_kappa"]
    r = tyre.evaluate(point.Fz, gy.x, point.alpha, point.gamma, point.Vx, use_mode=4)
    ok = np.abs(r["Fy0"]) > 1e-6 * float(np.max(np.abs(r["Fy0"]))) if alpha_deg else \
        np.zeros(len(gy.x), bool)
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = (r["Fy"] - r["SVyk"]) / r["Fy0"]
    np.testing.assert_allclose(gy.current.y[ok], ratio[ok], rtol=1e-12)


@pytest.mark.parametrize("key", PLOTS)
def test_construction_lines_are_what_they_say(tyre, key):
    point = _point(tyre, kappa=0.04, alpha=4.0 * DEG)
    curves = _curves(tyre, point)
    plot, pt = curves.plots[key], curves.point
    w = weighting_of(pt, key)
    assert w is not None
    G = plot.current.y
    # The hand formula of (64) / (75) from the point's B, C, E, S_H: the model's curve.
    x_s = (plot.x * DEG if key == "Gxa_alpha" else plot.x) + w.SH
    bx = w.B * x_s
    hand = np.cos(w.C * np.arctan(bx - w.E * (bx - np.arctan(bx)))) / math.cos(
        w.C * math.atan(w.B * w.SH - w.E * (w.B * w.SH - math.atan(w.B * w.SH))))
    np.testing.assert_allclose(G, hand, rtol=1e-11, atol=1e-14)
    # Floor: far out G tends to cos(C·π/2)/G0 (evaluate the hand formula at 1e6/B).
    floor = plot.series_named(FLOOR).y
    assert np.all(floor == w.floor)
    far = w.value(np.array([1e7 / abs(w.B)]))[0]
    assert far == pytest.approx(w.floor, abs=1e-5)
    # Top: at x = 0 (X = −SH), G = 1/G0 and the slope is zero.
    assert w.value(np.array([0.0]))[0] == pytest.approx(w.top, rel=1e-15)
    top = plot.series_named(TOP).y
    (j,) = np.flatnonzero(np.isfinite(top))
    assert top[j] == w.top
    scale = 1.0 / DEG if key == "Gxa_alpha" else 1.0
    assert abs(plot.x[j] - w.top_x * scale) <= np.max(np.diff(plot.x)) / 2 + 1e-12
    # Curvature: the parabola is G's second-order Taylor polynomial at the top.
    h = 1e-3 / abs(w.B * w.C)
    second = (w.value(np.array([h]))[0] - 2 * w.top + w.value(np.array([-h]))[0]) / h**2
    assert second == pytest.approx(w.curvature, rel=1e-4)
    par = plot.series_named(CURVATURE).y
    near = np.isfinite(par) & (np.abs(w.B * w.C * x_s) < 0.05)
    assert near.any()
    np.testing.assert_allclose(par[near], G[near], rtol=1e-5)
    # E = 0: the same function without E (equal to the curve where E is 0).
    no_e = plot.series_named(NO_E).y
    np.testing.assert_allclose(no_e, Weighting(w.B, w.C, 0.0, w.SH).value(x_s), rtol=1e-12)


def test_e_zero_guide_coincides_with_the_curve_when_e_is_zero():
    t = load_tyre(PRESETS / "mf52_205_60R15_car.tir").with_params(REX1=0.0, REX2=0.0,
                                                                  REY1=0.0, REY2=0.0)
    curves = _curves(t, _point(t, kappa=0.05, alpha=3 * DEG))
    for key in PLOTS:
        plot = curves.plots[key]
        np.testing.assert_allclose(plot.series_named(NO_E).y, plot.current.y, rtol=1e-12)


def test_b_narrows_and_c_sets_the_floor():
    base = load_tyre(PRESETS / "mf52_205_60R15_car.tir")
    point = _point(base, kappa=0.0, alpha=0.0)
    w0 = weighting_of(_curves(base, point).point, "Gxa_alpha")
    wide = weighting_of(_curves(base.with_params(LXAL=0.5), point).point, "Gxa_alpha")
    assert pytest.approx(0.5 * w0.B, rel=1e-12) == wide.B
    # curvature −(B·C)²/G0: a quarter at half the B (G0 moves with B·S_H too)
    assert wide.curvature * wide.G0 == pytest.approx(0.25 * w0.curvature * w0.G0, rel=1e-12)
    c1 = weighting_of(_curves(base.with_params(RCX1=1.0), point).point, "Gxa_alpha")
    assert c1.floor == pytest.approx(0.0, abs=1e-12)


def _text_numbers(text: str, row: str) -> list[str]:
    line = next(l for l in text.splitlines() if l.startswith(f"| **{row}"))
    return [c.strip() for c in line.strip("|").split("|")]


def test_text_numbers_are_the_plotted_ones(tyre):
    point = _point(tyre, kappa=0.06, alpha=-4.0 * DEG, gamma=1.0 * DEG)
    curves = _curves(tyre, point)
    text = weighting_markdown(curves.point, "here", combined=True)
    for key, row in (("Gxa_alpha", "G<sub>xα</sub>"), ("Gyk_kappa", "G<sub>yκ</sub>")):
        plot, w = curves.plots[key], weighting_of(curves.point, key)
        cells = _text_numbers(text, row)
        assert cells[1:5] == [fmt(w.B), fmt(w.C), fmt(w.E), fmt(w.SH)]
        top = plot.series_named(TOP).y
        assert cells[5].startswith(fmt(float(np.nanmax(top))) + " at ")
        assert cells[7] == fmt(float(plot.series_named(FLOOR).y[0]))
        assert re.sub("/rad²", "", cells[6]) == fmt(w.curvature)
        marker = plot.series_named("operating point").y
        assert cells[8] == fmt(float(marker[np.isfinite(marker)][0]))  # G at the point


def test_equation_numbers_follow_the_model():
    mc = load_tyre(next(PRESETS.glob("mfmc*.tir")))
    text = weighting_markdown(_curves(mc, _point(mc)).point, "here", combined=True)
    assert "(158)–(166)" in text and "(167)–(177)" in text and "(56)" not in text
    car = load_tyre(PRESETS / "mf52_205_60R15_car.tir")
    text = weighting_markdown(_curves(car, _point(car)).point, "here", combined=False)
    assert "(56)–(64)" in text and "no combined slip" in text
    if TIR6.is_dir():
        six = load_tyre(sorted(TIR6.glob("*.tir"))[0])
        text = weighting_markdown(_curves(six, _point(six)).point, "here", combined=True)
        assert "(4.E50)–(4.E57)" in text
