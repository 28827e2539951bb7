"""An MF-Tyre 6.1 file in the explorer, in headless Chromium: it loads as MF-Tyre 6.1, the
pressure slider moves the curves, the pressure family draws, turn slip has its switch and
φt box, and the teaching view shows the pressure factors (screenshots in tests/artifacts).
Skips with the reason when ../shared/tyre-files/tir6 is absent."""

from __future__ import annotations

import numpy as np
import pytest

from tests.browser.conftest import (
    click,
    labelled,
    slider_thumb,
    uplot_data,
    wait_for_uplot_change,
)
from tests.browser.test_curves_gui import CURRENT, _chart, _open_view
from tests.conftest import SHARED
from tests.waiting import wait_until

MF61_FILE = SHARED / "tyre-files" / "tir6" / "mfeval_mf61_example_pressure_turnslip_crlf.tir"


@pytest.fixture(scope="module")
def explorer_app():
    if not MF61_FILE.exists():
        pytest.skip(f"MF 6.x example file not available: {MF61_FILE}")
    from explorer.app import ExplorerApp

    app = ExplorerApp(MF61_FILE, host="127.0.0.1", port=0, verbose=False)
    try:
        yield app
    finally:
        app.stop()


def test_a_6x_file_loads_as_its_model_with_a_pressure_slider(open_page, artifacts_dir):
    page = open_page()
    view = page.view
    assert view.session.model == "MF-Tyre 6.1"
    assert labelled(page, "Model").input_value() == "MF-Tyre 6.1"
    assert list(view.inputs.model_dropdown.options) == ["MF-Tyre 6.1", "MF-Tyre 6.2",
                                                        "MF-Tyre 5.2"]
    thumb = slider_thumb(page, "p (kPa)")
    assert thumb.get_attribute("aria-valuenow") == "260"  # INFLPRES
    assert page.get_by_text("Turn slip", exact=True).first.is_visible()
    page.screenshot(path=artifacts_dir / "gui_mf61.png")
    assert page.errors == []


def test_moving_the_pressure_slider_changes_the_curves(open_page):
    page = open_page()
    uuid = _chart(page, "Fy_alpha")
    before = uplot_data(page, uuid)
    thumb = slider_thumb(page, "p (kPa)")
    thumb.focus()
    for _ in range(20):  # 20 × 1 kPa
        thumb.press("ArrowRight")
    page.wait_for_function("(t) => t.getAttribute('aria-valuenow') === '280'",
                           arg=thumb.element_handle())
    wait_until(lambda: page.view.session.point.p == 280e3,
               what="page.view.session.point.p == 280e3")
    # What the page draws is the session's curve at 280 kPa (wait for the last step's)...
    expected = page.view.session.curves().plots["Fy_alpha"].current.y
    wait_for_uplot_change(page, uuid, before)
    wait_until(lambda: np.allclose(
        np.asarray(uplot_data(page, uuid)[CURRENT], dtype=float), expected, rtol=1e-12),
        what="the page to draw the session's Fy(α) at 280 kPa")
    # ...which is the model at that pressure, and not the curve at INFLPRES it replaced.
    tyre = page.view.session.tyre
    alpha = np.radians(np.asarray(before[0], dtype=float))
    point = page.view.session.point
    np.testing.assert_allclose(expected, tyre.evaluate(point.Fz, point.kappa, alpha,
                                                       point.gamma, point.Vx, p=280e3).Fy,
                               rtol=1e-12, atol=1e-9)
    assert not np.allclose(np.asarray(before[CURRENT], dtype=float), expected)
    assert page.errors == []


def test_pressure_family_and_turn_slip_controls(open_page, artifacts_dir):
    page = open_page()
    uuid = _chart(page, "Fy_alpha")
    before = uplot_data(page, uuid)
    click(page, page.get_by_text("Pressure family", exact=True).first)
    wait_until(lambda: page.view.session.settings.pressure_family,
               what="page.view.session.settings.pressure_family")
    after = wait_for_uplot_change(page, uuid, before)
    assert len(after) == len(before) + 3  # PRESMIN, INFLPRES, PRESMAX
    click(page, page.get_by_text("Turn slip", exact=True).first)
    wait_until(lambda: page.view.session.settings.turn_slip,
               what="page.view.session.settings.turn_slip")
    phit = labelled(page, "φt (1/m)")
    phit.wait_for(state="visible", timeout=15_000)
    phit.fill("0.05")
    phit.press("Enter")
    wait_until(lambda: page.view.session.point.phit == 0.05,
               what="page.view.session.point.phit == 0.05")
    page.screenshot(path=artifacts_dir / "gui_mf61_families.png")
    assert page.errors == []


def test_teaching_view_shows_the_pressure_factors(open_page, artifacts_dir):
    page = open_page()
    _open_view(page, "Teaching")
    page.get_by_text("Inflation pressure").first.wait_for(timeout=15_000)
    assert page.get_by_text("(4.E23)").first.is_visible()
    page.screenshot(path=artifacts_dir / "gui_mf61_teaching.png", full_page=True)
    assert page.errors == []


def test_switching_to_a_model_without_pressure_hides_its_controls(open_page):
    page = open_page()
    view = page.view
    click(page, labelled(page, "Model"))
    option = page.get_by_role("option", name="MF-Tyre 5.2", exact=True)
    option.wait_for(timeout=15_000)
    click(page, option)
    wait_until(lambda: view.session.model == "MF-Tyre 5.2",
               what="view.session.model == 'MF-Tyre 5.2'")
    label = page.locator("label").filter(has_text="p (kPa)").first
    label.wait_for(state="hidden", timeout=15_000)
    assert not page.get_by_text("Turn slip", exact=True).first.is_visible()
    assert not page.get_by_text("Pressure family", exact=True).first.is_visible()
    assert page.errors == []


def test_scaling_tab_has_the_6x_groups(open_page, artifacts_dir):
    from tests.browser.test_curves_gui import _open_tab

    page = open_page()
    _open_tab(page, "Scaling λ")
    turn = [s.key for s in page.view.session.spec.scaling_factors() if s.group == "turn slip"]
    folder = page.get_by_text(f"Turn slip ({len(turn)})", exact=True).first
    folder.wait_for(timeout=15_000)
    click(page, folder)
    page.locator("label").filter(has_text=turn[0]).first.wait_for(timeout=15_000)
    page.screenshot(path=artifacts_dir / "gui_mf61_scaling.png")
    assert page.errors == []
