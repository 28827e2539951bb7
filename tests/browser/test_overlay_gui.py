"""The measured dots on the main charts and the comparison B on every view, in headless
Chromium: upload the synthetic data set, find the dots series on the Fy–α chart (the
group nearest the operating point, drawn first, as points), and see them follow the group
when the load moves."""

from __future__ import annotations

import numpy as np
import pytest

from tests.browser.conftest import click, uplot_data
from tests.browser.test_curves_gui import _open_tab, _open_view
from tests.conftest import PRESETS
from tests.waiting import wait_until

expect = pytest.importorskip("playwright.sync_api", reason="browser tests need playwright").expect

DATA = PRESETS / "data" / "synthetic_205_60R15.csv"


def _labels(page, uuid: str) -> list[str]:
    return page.evaluate(
        "(id) => window.__viserTestpoints.uplots[id].chart.series.map(s => s.label)", uuid)


def _wait_for_label(page, uuid: str, prefix: str, timeout=60_000) -> None:
    page.wait_for_function(
        "([id, p]) => { const c = window.__viserTestpoints?.uplots?.[id]?.chart;"
        " return !!c && c.series.some(s => String(s.label).startsWith(p)); }",
        arg=[uuid, prefix], timeout=timeout)


def _upload_data(page) -> None:
    _open_tab(page, "Data")
    button = page.get_by_role("button", name="Upload measured data", exact=True).first
    page.locator(f"[id='file_upload_{button.get_attribute('id')}']").set_input_files(str(DATA))
    page.get_by_text("Group on screen:").first.wait_for(timeout=60_000)


def test_measured_dots_are_drawn_on_the_fy_alpha_chart(open_page, artifacts_dir):
    page = open_page()
    view = page.view
    uuid = view.charts.charts["Fy_alpha"].uuid
    assert not any(str(s).startswith("measured") for s in _labels(page, uuid))  # no data yet
    _upload_data(page)
    _open_view(page, "Forces")
    _wait_for_label(page, uuid, "measured (group ")
    labels = _labels(page, uuid)
    assert labels[1].startswith("measured (group ")  # first after x: behind the curves
    style = page.evaluate(
        "(id) => { const u = window.__viserTestpoints.uplots[id].chart, s = u.series[1];"
        " const show = s.points.show;"  # uPlot keeps it as a function of (chart, index)
        " return [s.width, typeof show === 'function' ? show(u, 1) : show]; }", uuid)
    assert style[0] == 0 and style[1] is True  # points only
    data = [np.asarray(a, dtype=float) for a in uplot_data(page, uuid)]
    x, dots = data[0], data[1]
    shown = np.isfinite(dots)
    assert 100 < shown.sum() <= 400 and np.all(np.diff(x) >= 0.0)
    # the dots are the Data tab's group's measured (α, Fy): |Fy| of a few kN over ±12°
    group = view.data_panel.sweeps.nearest(view.session.point.Fz, view.session.point.gamma,
                                           None, view.session.point.Vx)
    assert labels[1].startswith(f"measured (group {group.index + 1}:")
    assert x[shown].min() <= -11.0 and x[shown].max() >= 11.0
    assert np.nanmax(np.abs(dots)) > 0.5 * group.Fz
    # the current curve is drawn at the grid's x with the values the session computes
    plot = view.session.curves(plots=("Fy_alpha",)).plots["Fy_alpha"]
    current = labels.index("Fy")
    np.testing.assert_array_equal(x[~shown], plot.x)
    np.testing.assert_array_equal(data[current][~shown], plot.current.y)
    page.screenshot(path=str(artifacts_dir / "overlay-forces.png"))
    _open_view(page, "Moments")
    for key in ("Mz_alpha", "Mx_alpha"):
        _wait_for_label(page, view.charts.charts[key].uuid, "measured (group ")
    page.screenshot(path=str(artifacts_dir / "overlay-moments.png"))
    _open_view(page, "Friction")
    friction = view.charts.charts["Fy_Fx"].uuid
    _wait_for_label(page, friction, "measured (group ")
    page.screenshot(path=str(artifacts_dir / "overlay-friction.png"))
    # another load: the dots follow the group
    _open_view(page, "Forces")
    far = max(view.data_panel.sweeps.groups, key=lambda g: g.Fz)
    with view.gui_lock:
        view.session.set_point(Fz=far.Fz, gamma=far.gamma)
        view.inputs.sync_sliders()
    view.request_redraw()
    _wait_for_label(page, uuid, f"measured (group {far.index + 1}:")
    assert page.errors == []


def _series_of(page, uuid: str, n: int) -> None:
    page.wait_for_function(
        "([id, n]) => window.__viserTestpoints?.uplots?.[id]?.chart?.data.length === n",
        arg=[uuid, n], timeout=30_000)


def test_b_is_drawn_on_the_transient_and_sensitivity_views(open_page, artifacts_dir):
    page = open_page()
    view = page.view
    session = view.session
    with view.gui_lock:
        session.edit("LSGAL", 1.6)  # B: a longer lateral lag and a lower peak
        session.edit("LMUY", 0.85)
    _open_tab(page, "File")
    click(page, page.get_by_role("button", name="Freeze current as B"))
    wait_until(lambda: session.comparison is not None, what="the comparison tyre B")
    label = session.comparison_label
    with view.gui_lock:
        session.edit("LSGAL", 1.0)
        session.edit("LMUY", 1.0)
    view.request_redraw()
    # Transient: B's own step response, on the plot's distance grid
    _open_view(page, "Transient")
    uuid = view.charts.charts["tr_Fy"].uuid
    expected = session.curves(plots=("tr_Fy",)).plots["tr_Fy"]
    _series_of(page, uuid, len(expected.series) + 1)
    _wait_for_label(page, uuid, label)
    labels = _labels(page, uuid)
    page.wait_for_function(
        "([id, n]) => window.__viserTestpoints.uplots[id].chart.data[0].length === n",
        arg=[uuid, len(expected.x)], timeout=30_000)
    drawn = np.asarray(uplot_data(page, uuid)[labels.index(label)], dtype=float)
    np.testing.assert_array_equal(drawn, expected.series_named(label).y)
    expect(page.locator(".u-legend").filter(has_text=label).first).to_be_visible()
    page.screenshot(path=str(artifacts_dir / "comparison-transient.png"))
    # Sensitivity: B's curve over the fan
    _open_view(page, "Sensitivity")
    uuid = view.charts.charts["sens"].uuid
    expected = session.curves(plots=("sens",)).plots["sens"]
    _series_of(page, uuid, len(expected.series) + 1)
    _wait_for_label(page, uuid, label)
    labels = _labels(page, uuid)
    drawn = np.asarray(uplot_data(page, uuid)[labels.index(label)], dtype=float)
    np.testing.assert_array_equal(drawn, expected.series_named(label).y)
    page.screenshot(path=str(artifacts_dir / "comparison-sensitivity.png"))
    # Playground: no tyre, so no B; its title says so
    _open_view(page, "Playground")
    expect(page.get_by_text("B not drawn (the playground has no tyre)").first
           ).to_be_visible(timeout=30_000)
    page.screenshot(path=str(artifacts_dir / "comparison-playground.png"))
    assert page.errors == []
