"""The Data and Fit panels in headless Chromium: upload measured data, see the measured
dots and residuals of the group nearest the operating point, run a fit, cancel one,
restore the pre-fit state."""

from __future__ import annotations

import re
import time

import numpy as np
import pytest

from tests.browser.conftest import click, dismiss_notifications, labelled, uplot_data
from tests.conftest import PRESETS

expect = pytest.importorskip("playwright.sync_api", reason="browser tests need playwright").expect

DATA = PRESETS / "data" / "synthetic_205_60R15.csv"


def _open_tab(page, name: str) -> None:
    click(page, page.get_by_role("tab", name=name, exact=True).first)


def _upload_input(page, label: str):
    button = page.get_by_role("button", name=label, exact=True).first
    return page.locator(f"[id='file_upload_{button.get_attribute('id')}']")


def _button(page, name: str):
    return page.get_by_role("button", name=name, exact=True).first


def test_upload_data_fit_and_cancel(open_page, artifacts_dir):
    page = open_page()
    view = page.view
    _open_tab(page, "Data")
    _upload_input(page, "Upload measured data").set_input_files(str(DATA))
    page.get_by_text("Fits the data supports: pure-fx").locator("visible=true").first.wait_for(
        timeout=60_000)
    panel = view.data_panel
    assert len(panel.data) == 6923 and len(panel.sweeps.groups) == 12
    page.get_by_text("Group on screen:").first.wait_for(timeout=30_000)
    # the measured dots of the nearest group and the model at the same inputs
    uuid = panel.chart._impl.uuid
    page.wait_for_function(
        "(id) => { const d = window.__viserTestpoints?.uplots?.[id]?.chart?.data;"
        " return d && d[0].length > 100; }", arg=uuid, timeout=30_000)
    x, measured, model = (np.asarray(a, dtype=float) for a in uplot_data(page, uuid))
    group = panel._nearest()
    assert abs(group.Fz - view.session.point.Fz) < 2500
    assert np.all(np.diff(x) >= 0) and np.nanmax(np.abs(measured)) > 1000
    assert np.all(np.isfinite(model))
    # the whole data set is scored once the redraws stop
    page.get_by_text("All data").first.wait_for(timeout=30_000)
    assert "| Fy |" in panel.all_md.content
    page.screenshot(path=str(artifacts_dir / "data-tab.png"), full_page=True)

    # the switch snaps the operating point to the nearest group (here γ = 0, Fz ≈ 4 kN)
    click(page, page.get_by_label("Snap to groups"))
    deadline = time.monotonic() + 30
    while abs(view.session.point.Fz - group.Fz) > 1e-6 and time.monotonic() < deadline:
        time.sleep(0.05)
    assert view.session.point.Fz == pytest.approx(group.Fz, abs=1e-6)
    assert view.session.point.gamma == pytest.approx(group.gamma, abs=1e-12)
    click(page, page.get_by_label("Snap to groups"))  # off again

    # a λ-only fit (the default): runs in the background, ends converged, curves follow
    dismiss_notifications(page)
    click(page, _button(page, "Fit"))
    page.get_by_text("Fit pure-fy: converged").first.wait_for(timeout=120_000)
    lmuy = view.session.tyre.params["LMUY"]
    assert abs(lmuy - 0.976) < 0.02  # the data's tyre: μy 0.92·1.05/0.99 of the preset's
    page.screenshot(path=str(artifacts_dir / "data-fit-done.png"), full_page=True)
    # restore the pre-fit state in one click
    click(page, _button(page, "Restore pre-fit state"))
    page.get_by_text("Restored the edits").first.wait_for(timeout=30_000)
    assert view.session.edits() == []

    # a coefficient fit, cancelled while it runs
    click(page, page.get_by_label("λ only"))
    expect(page.get_by_label("λ only")).not_to_be_checked(timeout=10_000)
    # the parameter list follows: the mode's coefficients
    expect(labelled(page, "Parameters")).to_have_value(
        re.compile(r"^PCY1,PDY1,.*PVY4"), timeout=10_000)
    click(page, _button(page, "Fit"))
    page.get_by_text("Fitting").first.wait_for(timeout=30_000)
    click(page, _button(page, "Cancel fit"))
    page.get_by_text("cancelled").first.wait_for(timeout=120_000)
    assert "cancelled" in view.fit_panel.status.content
    page.screenshot(path=str(artifacts_dir / "data-fit-cancelled.png"), full_page=True)
    assert page.errors == []
