"""The Combined view's weighting construction in the page, and the layout at 1400×900:
the blank band between the docked panels is no wider than viser's minimum 3-D canvas
(and neutral: nothing drawn in it), and a view's table and plots are seen together."""

from __future__ import annotations

import math

import numpy as np
import pytest
from PIL import Image

from explorer.teaching import fmt
from explorer.weighting_view import CURVATURE, FLOOR, NO_E, TOP, weighting_of
from tests.browser.conftest import uplot_data, wait_for_uplot_change
from tests.browser.test_curves_gui import _chart, _open_view
from tests.waiting import gui_settled, wait_until

expect = pytest.importorskip("playwright.sync_api", reason="browser tests need playwright").expect

MIN_CANVAS_PX = 120  # viser's client keeps at least this much 3-D canvas between docks
SHADOW_PX = 16  # the two panels' drop shadows fade into the band (8 px each)
BAND_LIMIT = MIN_CANVAS_PX + SHADOW_PX


def _same(page_series, expected) -> None:
    got = np.asarray([math.nan if v is None else v for v in page_series], dtype=float)
    np.testing.assert_allclose(got, np.asarray(expected, dtype=float), rtol=1e-12,
                               equal_nan=True)


def test_the_weighting_construction_is_drawn_with_the_text_numbers(open_page):
    page = open_page()
    view = page.view
    view.session.set_point(kappa=0.06, alpha=math.radians(2.0))
    _open_view(page, "Combined")
    curves = view.session.curves(plots=("Gxa_alpha", "Gyk_kappa"))
    for key in ("Gxa_alpha", "Gyk_kappa"):
        uuid = _chart(page, key)
        page.wait_for_function("(id) => !!window.__viserTestpoints?.uplots?.[id]", arg=uuid,
                               timeout=15_000)
        plot = curves.plots[key]
        labels = [s.label for s in plot.series]
        assert {FLOOR, CURVATURE, NO_E, TOP} <= set(labels)
        wait_until(lambda uuid=uuid, plot=plot: len(uplot_data(page, uuid)[0]) == len(plot.x)
                   and uplot_data(page, uuid)[0][0] == plot.x[0],
                   what=f"the page to draw {key} on the session's grid")
        data = uplot_data(page, uuid)
        if len(data) != len(plot.series) + 1:
            data = wait_for_uplot_change(page, uuid, data)
        assert len(data) == len(plot.series) + 1
        _same(data[0], plot.x)
        for s, drawn in zip(plot.series, data[1:], strict=True):
            _same(drawn, s.y)
        # The numbers of the table are those drawn: the floor and the top.
        w = weighting_of(curves.point, key)
        assert plot.series_named(FLOOR).y[0] == w.floor
        row = page.locator("tr").filter(
            has_text="G" + ("xα" if key == "Gxa_alpha" else "yκ")).first
        expect(row).to_contain_text(fmt(w.floor), timeout=15_000)
        expect(row).to_contain_text(fmt(w.top) + " at", timeout=15_000)
        expect(row).to_contain_text(fmt(w.B))
    # Table and both plots are on screen without scrolling.
    viewport = page.viewport_size["height"]
    table = page.get_by_text("floor cos(Cπ/2)/G", exact=False).first
    assert table.bounding_box()["y"] + table.bounding_box()["height"] < viewport
    overs = page.locator(".u-over").filter(visible=True)
    assert overs.count() == 2
    for i in range(2):
        box = overs.nth(i).bounding_box()
        assert box["y"] + box["height"] <= viewport, box
    assert page.errors == []


def _widest_blank_band(path, top: int, bottom: int) -> tuple[int, int]:
    """(width, first column) of the widest run of columns that are plain background
    (white, give or take the shadows' last shades) from ``top`` to ``bottom``."""
    pixels = np.asarray(Image.open(path).convert("RGB"), dtype=int)[top:bottom]
    blank = (pixels.min(axis=(0, 2)) >= 240) & (np.ptp(pixels, axis=(0, 2)) <= 15)
    best, start, run_start = 0, 0, None
    for x, b in enumerate([*blank, False]):
        if b and run_start is None:
            run_start = x
        elif not b and run_start is not None:
            if x - run_start > best:
                best, start = x - run_start, run_start
            run_start = None
    return best, start


@pytest.mark.parametrize("view_name", ["Forces", "Teaching"])
def test_the_blank_band_between_the_panels_is_the_canvas_minimum(open_page, artifacts_dir,
                                                                 view_name):
    page = open_page()
    _open_view(page, view_name)
    page.wait_for_timeout(500)
    path = artifacts_dir / f"layout_band_{view_name.lower()}.png"
    page.screenshot(path=path)
    viewport = page.viewport_size
    assert (viewport["width"], viewport["height"]) == (1400, 900)
    width, start = _widest_blank_band(path, 60, 880)
    # viser keeps ≥ MIN_CANVAS_PX of canvas between docked panels: the band is that,
    # neutral (white like the panels, no grid, no axes), and nothing wider.
    assert MIN_CANVAS_PX - SHADOW_PX <= width <= BAND_LIMIT, (width, start)
    assert 300 <= start <= 600, start  # between the control panel and the plots
    assert page.errors == []


def _settle(page, view) -> None:
    """Let the server's redraw and text reach the page (wait on its state, then paint)."""
    view.request_redraw()
    gui_settled(view)
    page.wait_for_timeout(1200)  # paint (a screenshot, not an assertion, waits on it)


def test_readme_screenshots_of_the_views(open_page, artifacts_dir):
    """The README's screenshots (static/screenshot-*.png are copies of these): each view
    at a point where its construction shows, taken from the running app."""
    from pathlib import Path

    from tests.conftest import PRESETS

    page = open_page()
    view = page.view
    s = view.session

    def shoot(name: str, view_name: str) -> None:
        _open_view(page, view_name)
        _settle(page, view)
        page.screenshot(path=artifacts_dir / f"readme-{name}.png")

    # Curves: two edits frozen as B, one more edit on A, at α = 4°, κ = 0.03.
    with view.gui_lock:
        s.set_point(alpha=math.radians(4.0), kappa=0.03)
        view.inputs.sync_sliders()
    s.edit_many({"LMUY": 0.85, "LKY": 1.1})
    s.freeze_comparison()
    s.edit("LMUY", 0.95)
    view.comparison.refresh()
    view.edits_changed()
    shoot("curves", "Forces")
    shoot("fxmz", "Fx0 & Mz")
    shoot("friction", "Friction")
    shoot("transient", "Transient")
    shoot("sensitivity", "Sensitivity")
    shoot("playground", "Playground")
    # Weighting: the MF-Tyre 6.1 example (its E_xα, E_yκ are not 0, unlike the presets').
    s.clear_comparison()
    mf61 = Path(__file__).resolve().parents[3] / "shared" / "tyre-files" / "tir6" / \
        "mfeval_mf61_example_pressure_turnslip_crlf.tir"
    if mf61.exists():
        s.load_path(mf61)
        view.tyre_changed(rebuild=True)
        view.comparison.refresh()
        with view.gui_lock:
            s.set_point(alpha=math.radians(4.0), kappa=0.05)
            view.inputs.sync_sliders()
    shoot("weighting", "Combined")
    # Teaching: MF-MCTyre at γ = 40°, where the camber phase moves the slope.
    s.load_path(Path(PRESETS) / "tyres" / "mfmc_120_70R17_front.tir")
    view.tyre_changed(rebuild=True)
    view.comparison.refresh()
    with view.gui_lock:
        s.set_point(gamma=math.radians(40.0), alpha=0.0, kappa=0.0)
        view.inputs.sync_sliders()
    shoot("teaching", "Teaching")
    assert page.errors == []
