"""The explorer in headless Chromium: page load, live curves, λ edits, upload, download.

Each test opens its own tab, so it has its own session on the server (issue 4: tabs do
not share state). Plot values are read from the page's own uPlot charts.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from explorer.plot_views import SHORT
from models import load_tyre
from tests.browser.conftest import (
    click,
    dismiss_notifications,
    labelled,
    number_box,
    page_barrier,
    slider_thumb,
    uplot_data,
    wait_for_uplot_change,
)
from tests.conftest import MANUAL_TYRE, PRESETS
from tests.waiting import wait_until

expect = pytest.importorskip("playwright.sync_api", reason="browser tests need playwright").expect

# Series of a simple chart: x, "as loaded", families…, current, operating point.
CURRENT, BASELINE = -2, 1


def _fy_peak(data, series: int = CURRENT) -> float:
    """max |Fy| of one series (default: the current tyre's) of the Fy–α chart."""
    return float(np.nanmax(np.abs(np.asarray(data[series], dtype=float))))


def _chart(page, key: str) -> str:
    return page.view.charts.charts[key].uuid


def _open_tab(page, name: str) -> None:
    click(page, page.get_by_role("tab", name=name, exact=True).first)


def _view_button(page, name: str):
    """The button of view ``name`` (its label may be shorter: plot_views.SHORT; the
    selected view's is marked "● ")."""
    label = SHORT.get(name, name)
    return page.get_by_role("button", name=re.compile(rf"^(● )?{re.escape(label)}$")).first


def _open_view(page, name: str) -> None:
    """Choose a plot view in the Plots tab; wait until the server has shown it."""
    _open_tab(page, "Plots")
    click(page, _view_button(page, name))
    expect(_view_button(page, name)).to_have_text(f"● {SHORT.get(name, name)}",
                                                  timeout=10_000)


def _set_number(page, label: str, value: str) -> None:
    box = number_box(page, label)
    box.fill(value)
    box.press("Enter")


def test_page_loads_without_console_errors(open_page, artifacts_dir):
    page = open_page()
    page.wait_for_function(
        "() => Object.keys(window.__viserTestpoints.uplots).length >= 2", timeout=30_000)
    page.wait_for_timeout(500)
    assert page.errors == []
    assert page.get_by_text("swift_205_60R15_manual.tir").first.is_visible()
    page.screenshot(path=artifacts_dir / "gui_curves.png")


def test_fz_slider_changes_the_plotted_fy_peak(open_page):
    page = open_page()
    uuid = _chart(page, "Fy_alpha")
    before = uplot_data(page, uuid)
    thumb = slider_thumb(page, "Fz (N)")
    thumb.focus()
    for _ in range(20):  # 20 × 10 N steps
        thumb.press("ArrowRight")
    page.wait_for_function("(t) => t.getAttribute('aria-valuenow') === '4200'",
                           arg=thumb.element_handle())
    wait_until(lambda: page.view.session.point.Fz == 4200.0,
               what="page.view.session.point.Fz == 4200.0")
    assert page.view.session.point.Fz == 4200.0
    # What the page draws is what the session computes for that point (the page may
    # first show an intermediate step of the 20: wait for the last one's curve).
    expected = page.view.session.curves().plots["Fy_alpha"].current.y
    wait_for_uplot_change(page, uuid, before)

    def drawn() -> list[list[float]] | None:
        data = uplot_data(page, uuid)
        return data if np.allclose(np.asarray(data[CURRENT], dtype=float), expected,
                                   rtol=1e-12) else None

    after = wait_until(drawn, 15, what="the page to draw the session's Fy(α) at 4200 N")
    np.testing.assert_allclose(np.asarray(after[CURRENT], dtype=float), expected, rtol=1e-12)
    # The peak follows the load: D_y = μ_y·F_z (33) with μ_y falling with load (34),
    # PDY2 = 0.14522 > 0 with PDY1 < 0, so |D_y| grows less than F_z.
    ratio = _fy_peak(after) / _fy_peak(before)
    assert 1.0 < ratio < 4200.0 / 4000.0
    assert page.errors == []


def test_lmuy_changes_the_peak_by_its_ratio(open_page):
    page = open_page()
    uuid = _chart(page, "Fy_alpha")
    before = uplot_data(page, uuid)
    _open_tab(page, "Scaling λ")
    _set_number(page, "λμy (LMUY)", "0.8")
    after = wait_for_uplot_change(page, uuid, before)
    # LVY = 0 in the file: S_Vy = 0 at γ = 0 (39); the peak is |D_y| ∝ λμy (34).
    assert _fy_peak(after) / _fy_peak(before) == pytest.approx(0.8, rel=2e-4)
    # The dashed baseline (the file as loaded) keeps the old peak.
    assert _fy_peak(after, BASELINE) == pytest.approx(_fy_peak(before), rel=1e-12)
    assert page.view.session.edits() == [("LMUY", 1.0, 0.8)]
    # Reset all λ: the curve is the file's again, and so is the slider.
    page.get_by_role("button", name="Reset all λ").click()
    restored = wait_for_uplot_change(page, uuid, after)
    assert _fy_peak(restored) == pytest.approx(_fy_peak(before), rel=1e-12)
    assert page.view.session.edits() == []
    expect(number_box(page, "λμy (LMUY)")).to_have_value("1")
    assert page.errors == []


def test_plot_views_compute_and_send_only_the_charts_on_screen(open_page, artifacts_dir):
    page = open_page()
    view = page.view
    fy_chart = view.charts.charts["Fy_alpha"]
    fy = fy_chart.uuid
    fy_before = uplot_data(page, fy)
    _open_view(page, "Moments")
    assert view.views.current == "Moments"
    expect(page.locator(".uplot").filter(has_text="Aligning moment Mz–α")).to_be_visible()
    # A hidden view's charts leave the page (viser draws only the visible ones).
    expect(page.locator(".uplot").filter(has_text="Lateral force Fy–α")).to_have_count(0)
    page.screenshot(path=artifacts_dir / "gui_view_moments.png")
    mz = _chart(page, "Mz_alpha")
    mz_before = uplot_data(page, mz)
    sent_fy = fy_chart._sent
    _set_number(page, "Fz (N)", "5000")
    mz_after = wait_for_uplot_change(page, mz, mz_before)
    expected = view.session.curves(plots=("Mz_alpha",)).plots["Mz_alpha"].current.y
    np.testing.assert_allclose(np.asarray(mz_after[CURRENT], dtype=float), expected,
                               rtol=1e-12)
    # The hidden Fy–α chart was neither computed nor sent ...
    assert fy_chart._sent is sent_fy
    # ... and catches up, at the new load, when its view is shown again.
    _open_view(page, "Forces")
    page.wait_for_function("(id) => window.__viserTestpoints.uplots[id] !== undefined",
                           arg=fy, timeout=10_000)
    fy_after = wait_for_uplot_change(page, fy, fy_before)
    expected = view.session.curves(plots=("Fy_alpha",)).plots["Fy_alpha"].current.y
    np.testing.assert_allclose(np.asarray(fy_after[CURRENT], dtype=float), expected,
                               rtol=1e-12)
    expect(_view_button(page, "Moments")).to_have_text("Moments")
    # The teaching text comes with its view, for the point as it is now (Fz = 5000 N).
    _open_view(page, "Teaching")
    expect(page.get_by_text("Magic Formula at α").first).to_contain_text("Fz = 5000 N")
    assert page.errors == []


def test_tabs_have_their_own_sessions(open_page):
    first = open_page()
    second = open_page()
    _open_tab(first, "Scaling λ")
    uuid = _chart(first, "Fy_alpha")
    before = uplot_data(first, uuid)
    _set_number(first, "λμy (LMUY)", "0.5")
    wait_for_uplot_change(first, uuid, before)
    assert first.view.session.tyre.params["LMUY"] == 0.5
    assert second.view.session.tyre.params["LMUY"] == 1.0
    assert uplot_data(second, _chart(second, "Fy_alpha")) == before


def test_upload_a_preset_then_a_broken_file(open_page, tmp_path):
    page = open_page()
    uuid = _chart(page, "Fy_alpha")
    before = uplot_data(page, uuid)
    _open_tab(page, "File")
    upload = page.locator("input[type=file]").first
    upload.set_input_files(str(PRESETS / "tyres" / "mfmc_120_70R17_front.tir"))
    # Case-sensitive, with the file's name: a plain "Loaded" would also match viser's own
    # "File uploaded successfully", which comes before the server has applied the file.
    loaded = page.locator(".mantine-Notification-root").filter(
        has_text=re.compile(r"Loaded.*mfmc_120_70R17_front\.tir"))
    loaded.first.wait_for(timeout=15_000)
    session = page.view.session
    assert session.tyre.document.name == "mfmc_120_70R17_front.tir"
    assert page.get_by_text("mfmc_120_70R17_front.tir").first.is_visible()
    _open_tab(page, "Plots")  # charts of a hidden tab are not drawn
    after = wait_for_uplot_change(page, uuid, before)
    expected = session.curves().plots["Fy_alpha"].current.y
    np.testing.assert_allclose(np.asarray(after[CURRENT], dtype=float), expected, rtol=1e-12)
    dismiss_notifications(page)
    _open_tab(page, "File")

    broken = tmp_path / "broken.tir"
    broken.write_bytes(MANUAL_TYRE.read_bytes().replace(b"[LATERAL_COEFFICIENTS]",
                                                        b"[LATERAL_COEFFICIENTS"))
    upload.set_input_files(str(broken))
    notice = page.locator(".mantine-Notification-root").filter(has_text="broken.tir:")
    notice.first.wait_for(timeout=15_000)
    assert "malformed section header" in notice.first.inner_text()
    # The tyre, and therefore the plot, stay as they were.
    assert session.tyre.document.name == "mfmc_120_70R17_front.tir"
    _open_tab(page, "Plots")
    page_barrier(page)  # whatever the server sent has arrived: nothing may have changed
    np.testing.assert_array_equal(uplot_data(page, uuid), after)
    assert page.errors == []


def test_downloaded_tir_reloads_to_the_edited_values(open_page, tmp_path):
    page = open_page()
    uuid = _chart(page, "Fy_alpha")
    before = uplot_data(page, uuid)
    _open_tab(page, "Scaling λ")
    _set_number(page, "λKy (LKY)", "1.25")
    edited = wait_for_uplot_change(page, uuid, before)
    # Any other parameter through the searchable editor: PKY1 (36).
    _open_tab(page, "Parameters")
    search = labelled(page, "Search")
    search.fill("PKY1")
    search.press("Enter")
    page.get_by_text("Maximum value of stiffness").first.wait_for(timeout=10_000)
    value = labelled(page, "Value (SI)")
    value.fill("-16.5")
    value.press("Enter")
    page.get_by_role("button", name="Apply value").click()
    wait_for_uplot_change(page, uuid, edited)
    _open_tab(page, "File")
    page.get_by_text("PKY1").first.wait_for(timeout=10_000)  # the edits table
    with page.expect_download(timeout=15_000) as info:
        page.get_by_role("button", name="Download edited .tir").click()
    download = info.value
    assert download.suggested_filename == "swift_205_60R15_manual_edited.tir"
    path = tmp_path / download.suggested_filename
    download.save_as(path)
    reloaded = load_tyre(path)
    assert reloaded.params["LKY"] == 1.25 and reloaded.params["PKY1"] == -16.5
    original = load_tyre(MANUAL_TYRE)
    changed = {k for k in original.params if reloaded.params[k] != original.params[k]}
    assert changed == {"LKY", "PKY1"}
    assert page.errors == []


def test_screenshots_of_the_main_views(open_page, artifacts_dir):
    """The views at α = 4°, κ = 0.05 with a λμy edit (so the dashed baseline shows)."""
    page = open_page()
    _set_number(page, "α (deg)", "4")
    _set_number(page, "κ (–)", "0.05")
    page.get_by_text("Load family").first.click()
    _open_tab(page, "Scaling λ")
    _set_number(page, "λμy (LMUY)", "0.85")
    session = page.view.session
    # The server applies the edits on its own event loop: wait for them, not a fixed time.
    wait_until(lambda: session.edits() == [("LMUY", 1.0, 0.85)],
               what="session.edits() == [('LMUY', 1.0, 0.85)]")
    page.wait_for_timeout(800)
    assert math.degrees(session.point.alpha) == pytest.approx(4.0)
    assert session.settings.load_family and session.edits() == [("LMUY", 1.0, 0.85)]
    page.screenshot(path=artifacts_dir / "gui_scaling.png")
    _open_tab(page, "Inputs")
    page.wait_for_timeout(800)
    page.screenshot(path=artifacts_dir / "gui_forces.png")
    for view in ("Moments", "Combined", "Camber & load", "Teaching"):
        _open_view(page, view)
        page.wait_for_timeout(700)
        page.screenshot(path=artifacts_dir / f"gui_{view.split()[0].lower()}.png")
    _open_tab(page, "File")
    page.wait_for_timeout(700)
    page.screenshot(path=artifacts_dir / "gui_file.png")
    _open_tab(page, "Parameters")
    page.wait_for_timeout(500)
    page.screenshot(path=artifacts_dir / "gui_parameters.png")
    assert page.errors == []


def test_a_typed_lambda_is_kept_exactly_in_the_export(open_page, tmp_path):
    page = open_page()
    session = page.view.session
    _open_tab(page, "Scaling λ")
    field = labelled(page, "LMUY =")
    field.fill("0.8123456789")  # the slider box would round this to 0.81
    wait_until(lambda: session.edits() == [("LMUY", 1.0, 0.8123456789)],
               what="session.edits() == [('LMUY', 1.0, 0.8123456789)]")
    assert session.tyre.params["LMUY"] == 0.8123456789
    # Outside the slider's 0…2: taken as typed, the slider at its end, said in the tab.
    field.fill("2.5")
    wait_until(lambda: session.tyre.params["LMUY"] == 2.5,
               what="session.tyre.params['LMUY'] == 2.5")
    page.get_by_text("outside the usual range").first.wait_for(timeout=10_000)
    expect(number_box(page, "λμy (LMUY)")).to_have_value("2")
    # A value the model cannot take is refused, with the reason; nothing changes.
    lfzo = labelled(page, "LFZO =")
    lfzo.fill("0")
    page.get_by_text("LFZO = 0 refused").first.wait_for(timeout=10_000)
    assert session.tyre.params["LFZO"] == 1.0 and [k for k, *_ in session.edits()] == ["LMUY"]
    field.fill("0.8123456789")
    wait_until(lambda: session.tyre.params["LMUY"] == 0.8123456789,
               what="session.tyre.params['LMUY'] == 0.8123456789")
    _open_tab(page, "File")
    with page.expect_download(timeout=15_000) as info:
        click(page, page.get_by_role("button", name="Download edited .tir"))
    path = tmp_path / info.value.suggested_filename
    info.value.save_as(path)
    text = path.read_text()
    assert re.search(r"^LMUY\s*=\s*0\.8123456789\b", text, re.M), "the typed digits"
    assert load_tyre(path).params["LMUY"] == 0.8123456789
    assert page.errors == []


def test_undo_redo_by_button_and_keys(open_page):
    page = open_page()
    session = page.view.session
    uuid = _chart(page, "Fy_alpha")
    before = uplot_data(page, uuid)
    _open_tab(page, "Scaling λ")
    _set_number(page, "λμy (LMUY)", "0.8")
    edited = wait_for_uplot_change(page, uuid, before)
    click(page, page.get_by_role("button", name="Undo (1)"))
    restored = wait_for_uplot_change(page, uuid, edited)
    assert session.edits() == []
    np.testing.assert_array_equal(restored, before)
    expect(number_box(page, "λμy (LMUY)")).to_have_value("1")
    expect(labelled(page, "LMUY =")).to_have_value("1.0")
    # Ctrl+Shift+Z redoes, Ctrl+Z undoes (outside a text field).
    page.locator("body").click(position={"x": 700, "y": 880})
    page.keyboard.press("Control+Shift+Z")
    wait_until(lambda: session.edits() == [("LMUY", 1.0, 0.8)],
               what="session.edits() == [('LMUY', 1.0, 0.8)]")
    expect(number_box(page, "λμy (LMUY)")).to_have_value("0.8")
    page.keyboard.press("Control+z")
    wait_until(lambda: session.edits() == [], what="session.edits() == []")
    assert page.errors == []


def test_loading_a_preset_over_edits_asks_first(open_page):
    page = open_page()
    session = page.view.session
    _open_tab(page, "Scaling λ")
    _set_number(page, "λμy (LMUY)", "0.8")
    wait_until(lambda: session.edits() == [("LMUY", 1.0, 0.8)],
               what="session.edits() == [('LMUY', 1.0, 0.8)]")
    _open_tab(page, "File")
    click(page, page.get_by_role("button", name="Load preset"))
    page.get_by_text("Discard 1 edit?").first.wait_for(timeout=10_000)
    click(page, page.get_by_role("button", name="Cancel: keep the edits"))
    expect(page.get_by_text("Discard 1 edit?")).to_have_count(0, timeout=10_000)
    assert session.edits() == [("LMUY", 1.0, 0.8)]
    click(page, page.get_by_role("button", name="Load preset"))
    click(page, page.get_by_role("button", name="Load it, discard the edits"))
    wait_until(lambda: session.edits() == [],
               what="session.edits() == []")
    # An upload is named in the preset dropdown as what is loaded.
    page.locator("input[type=file]").first.set_input_files(
        str(PRESETS / "tyres" / "mfmc_120_70R17_front.tir"))
    wait_until(lambda: session.tyre.document.name == "mfmc_120_70R17_front.tir",
               what="session.tyre.document.name == 'mfmc_120_70R17_front.tir'")
    expect(labelled(page, "Preset tyre")).to_have_value(
        "mfmc_120_70R17_front.tir (uploaded)", timeout=10_000)
    assert page.errors == []


def test_a_comparison_is_drawn_with_its_legend_and_difference(open_page):
    page = open_page()
    session = page.view.session
    uuid = _chart(page, "Fy_alpha")
    before = uplot_data(page, uuid)
    _open_tab(page, "Scaling λ")
    _set_number(page, "λμy (LMUY)", "0.8")
    edited = wait_for_uplot_change(page, uuid, before)
    _open_tab(page, "File")
    click(page, page.get_by_role("button", name="Freeze current as B"))
    wait_until(lambda: session.comparison is not None, what="session.comparison is not None")
    _open_tab(page, "Plots")
    drawn = wait_for_uplot_change(page, uuid, edited)
    assert len(drawn) == len(edited) + 1  # one more series: B
    label = session.comparison_label
    expected = session.curves(plots=("Fy_alpha",)).plots["Fy_alpha"].series_named(label).y
    np.testing.assert_array_equal(np.asarray(drawn[2], dtype=float), expected)
    expect(page.locator(".u-legend").first).to_contain_text("B: swift_205_60R15_manual.tir")
    expect(page.get_by_text("A − B").first).to_be_visible()
    assert page.errors == []


def test_a_chart_exports_as_png_and_csv_and_fills_the_window(open_page, tmp_path):
    import csv

    page = open_page()
    session = page.view.session
    _open_view(page, "Forces")
    click(page, page.get_by_text("Export · full window", exact=True))
    plot = session.curves(plots=("Fy_alpha",)).plots["Fy_alpha"]
    with page.expect_download(timeout=30_000) as info:
        click(page, page.get_by_role("button", name="CSV", exact=True))
    assert info.value.suggested_filename == "Fy_alpha.csv"
    path = tmp_path / "Fy_alpha.csv"
    info.value.save_as(path)
    rows = list(csv.reader(path.open(encoding="utf-8")))
    assert rows[0] == ["α [deg]", "as loaded [N]", "Fy [N]", "operating point [N]"]
    x = np.array([float(r[0]) for r in rows[1:]])
    fy = np.array([float(r[2]) for r in rows[1:]])
    np.testing.assert_array_equal(x, plot.x)
    np.testing.assert_array_equal(fy, plot.current.y)
    with page.expect_download(timeout=60_000) as info:
        click(page, page.get_by_role("button", name="PNG", exact=True))
    png = tmp_path / info.value.suggested_filename
    info.value.save_as(png)
    head = png.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
    assert (width, height) == (1500, 840)
    # Full window: the chart alone, the other chart of the view hidden, then back.
    fx = page.view.charts.charts["Fx_kappa"].handle
    click(page, page.get_by_role("button", name="Full window", exact=True))
    wait_until(lambda: not fx.visible, what="not fx.visible")
    expect(page.get_by_role("button", name="Back to the view")).to_be_visible(timeout=10_000)
    click(page, page.get_by_role("button", name="Back to the view"))
    wait_until(lambda: fx.visible, what="fx.visible")
    assert page.errors == []


def test_the_transient_view_draws_the_step_responses(open_page):
    page = open_page()
    view = page.view
    _open_view(page, "Transient")
    uuid = _chart(page, "tr_Fy")
    expected = view.session.curves(plots=("tr_Fy",)).plots["tr_Fy"]
    page.wait_for_function(
        "([id, n]) => window.__viserTestpoints?.uplots?.[id]?.chart.data[0].length === n",
        arg=[uuid, len(expected.x)], timeout=30_000)
    data = uplot_data(page, uuid)
    np.testing.assert_allclose(np.asarray(data[2], dtype=float), expected.current.y, rtol=1e-12)
    expect(page.get_by_text(re.compile(r"σα = \d+ mm")).first).to_be_visible(timeout=10_000)
    assert page.errors == []


def test_the_sensitivity_view_draws_the_fan_and_ranks_what_moves(open_page):
    page = open_page()
    view = page.view
    _open_view(page, "Sensitivity")
    uuid = _chart(page, "sens")
    expected = view.session.curves(plots=("sens",)).plots["sens"]
    page.wait_for_function(
        "([id, n]) => window.__viserTestpoints?.uplots?.[id]?.chart.data.length === n",
        arg=[uuid, len(expected.series) + 1], timeout=30_000)
    expect(page.locator(".u-legend").filter(has_text="LMUY = 1.25 (+25 %)").first
           ).to_be_visible(timeout=10_000)
    click(page, page.get_by_role("button", name="Rank the λ"))
    expect(page.get_by_text("parameters ranked").first).to_be_visible(timeout=30_000)
    assert page.errors == []


def test_the_playground_redraws_from_its_sliders_without_a_tyre(open_page):
    page = open_page()
    view = page.view
    _open_view(page, "Playground")
    uuid = _chart(page, "play")
    page.wait_for_function(
        "(id) => window.__viserTestpoints?.uplots?.[id]?.chart.data[0].length === 401",
        arg=uuid, timeout=30_000)
    before = uplot_data(page, uuid)
    _set_number(page, "C (playground)", "1.3")
    after = wait_for_uplot_change(page, uuid, before)
    assert view.session.settings.playground[1] == 1.3
    assert view.session.edits() == []  # the tyre is untouched
    from explorer.playground import curve

    np.testing.assert_allclose(np.asarray(after[2], dtype=float),
                               curve(view.session.settings.playground), rtol=1e-12)
    np.testing.assert_allclose(np.asarray(after[1], dtype=float),  # "previous"
                               np.asarray(before[2], dtype=float), rtol=1e-12)
    assert page.errors == []


def test_hovering_a_chart_shows_no_nan_and_no_stray_marker(open_page):
    page = open_page()
    _open_view(page, "Forces")
    over = page.locator(".u-over").first
    box = over.bounding_box()
    page.mouse.move(box["x"] + 0.3 * box["width"], box["y"] + 0.5 * box["height"])
    page.wait_for_timeout(300)  # a hover has no server event to wait on
    legend = page.locator(".u-legend").first.inner_text()
    assert "NaN" not in legend and "operating point" in legend
    # No hover point anywhere (uPlot would put the marker's outside the plot area).
    visible = page.evaluate("""() => Array.from(document.querySelectorAll('.u-cursor-pt'))
        .filter(e => getComputedStyle(e).display !== 'none' && e.offsetWidth > 0).length""")
    assert visible == 0
    assert page.errors == []


def test_the_teaching_table_and_its_plot_are_seen_together(open_page):
    page = open_page()
    _open_view(page, "Teaching")
    table = page.get_by_text("K = B·C·D", exact=True).first
    table.wait_for(timeout=15_000)
    uuid = _chart(page, "teach_Fy")
    page.wait_for_function("(id) => !!window.__viserTestpoints?.uplots?.[id]", arg=uuid)
    title = page.get_by_text(re.compile(r"^Magic Formula \(12\) for Fy0")).first
    expect(title).to_be_visible(timeout=15_000)
    viewport = page.viewport_size["height"]
    assert table.bounding_box()["y"] + table.bounding_box()["height"] < viewport
    plot_box = page.locator(".u-over").filter(visible=True).first.bounding_box()  # Fy0's
    assert plot_box["y"] + plot_box["height"] <= viewport, plot_box
    assert page.errors == []


def test_a_reload_brings_back_the_tabs_edits_point_and_view(open_page, explorer_app):
    page = open_page()
    first = page.view
    wait_until(lambda: first.tab_key.key is not None, what="first.tab_key.key is not None")
    key = first.tab_key.key
    # The key's carrier is hidden by the page's handler (it is no control of the user's).
    expect(page.locator("label").filter(has_text=re.compile(r"^\s*Tab key\s*$"))).to_be_hidden(
        timeout=10_000)
    _open_tab(page, "Scaling λ")
    labelled(page, "LMUY =").fill("0.8123456789")
    wait_until(lambda: first.session.edits() == [("LMUY", 1.0, 0.8123456789)],
               what="first.session.edits() == [('LMUY', 1.0, 0.8123456789)]")
    first.session.set_point(alpha=math.radians(3.0))
    _open_view(page, "Teaching")
    before = set(explorer_app.views)
    page.reload()
    from tests.browser.conftest import _wait_for_new_view

    second = _wait_for_new_view(explorer_app, before)
    assert second is not first
    wait_until(lambda: second.tab_key is not None and second.tab_key.key == key,
               what="second.tab_key is not None and second.tab_key.key == key")
    wait_until(lambda: second.session.edits() == [("LMUY", 1.0, 0.8123456789)],
               what="second.session.edits() == [('LMUY', 1.0, 0.8123456789)]")
    assert second.session.point.alpha == pytest.approx(math.radians(3.0))
    wait_until(lambda: second.views.current == "Teaching",
               what="second.views.current == 'Teaching'")
    expect(_view_button(page, "Teaching")).to_have_text("● Teaching", timeout=15_000)
    _open_tab(page, "Scaling λ")
    expect(labelled(page, "LMUY =")).to_have_value("0.8123456789", timeout=15_000)
    assert second.session.undo() and second.session.edits() == []  # the history came too
    # Another tab has its own key and its own state.
    other = open_page()
    wait_until(lambda: other.view.tab_key.key is not None,
               what="other.view.tab_key.key is not None")
    assert other.view.tab_key.key != key and other.view.session.edits() == []
    assert page.errors == [] and other.errors == []
