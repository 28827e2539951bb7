"""The Data and Fit panels in headless Chromium: upload measured data, see the measured
dots and residuals of the group nearest the operating point, run a fit, cancel one,
restore the pre-fit state."""

from __future__ import annotations

import numpy as np
import pytest

from tests.browser.conftest import click, dismiss_notifications, labelled, uplot_data
from tests.conftest import PRESETS
from tests.waiting import wait_until

expect = pytest.importorskip("playwright.sync_api", reason="browser tests need playwright").expect

DATA = PRESETS / "data" / "synthetic_205_60R15.csv"


def _open_tab(page, name: str) -> None:
    click(page, page.get_by_role("tab", name=name, exact=True).first)


def _upload_input(page, label: str):
    button = page.get_by_role("button", name=label, exact=True).first
    return page.locator(f"[id='file_upload_{button.get_attribute('id')}']")


def _button(page, name: str):
    return page.get_by_role("button", name=name, exact=True).first


def _held_until_cancelled(monkeypatch) -> None:
    """Fits in this test wait at their first progress report until Cancel is pressed
    (a fit of these data takes well under a second: without this, it could end before
    the click that cancels it)."""
    from explorer.panels import fit as fit_module

    original = fit_module.fit_as_one_step

    def held(*args, progress, cancel, **kwargs):
        def wait_then_report(p):
            cancel.wait(60)
            progress(p)

        return original(*args, progress=wait_then_report, cancel=cancel, **kwargs)

    monkeypatch.setattr(fit_module, "fit_as_one_step", held)


def test_upload_data_fit_and_cancel(open_page, artifacts_dir, monkeypatch):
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
    # (not "All data": that also matches the "Score all data" button, always there)
    page.get_by_text("(every row in a group)").first.wait_for(timeout=30_000)
    assert "| Fy |" in panel.all_md.content
    page.screenshot(path=str(artifacts_dir / "data-tab.png"), full_page=True)

    # the switch snaps the operating point to the nearest group (here γ = 0, Fz ≈ 4 kN)
    click(page, page.get_by_label("Snap to groups"))
    wait_until(lambda: abs(view.session.point.Fz - group.Fz) <= 1e-6,
               what=f"the point snapped to the group's Fz = {group.Fz:g} N")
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
    # the checklist follows: one box per coefficient of the mode's set, all ticked
    fit_panel = view.fit_panel
    expect(page.get_by_label("PVY4", exact=True)).to_be_checked(timeout=10_000)
    assert list(fit_panel.checks)[:2] == ["PCY1", "PDY1"] and "PVY4" in fit_panel.checks
    assert all(handle.value for handle in fit_panel.checks.values())
    assert page.get_by_label("LMUY", exact=True).locator("visible=true").count() == 0
    # the user narrows: PVY4 off, and an extra key typed in
    click(page, page.get_by_label("PVY4", exact=True))
    expect(page.get_by_label("PVY4", exact=True)).not_to_be_checked(timeout=10_000)
    labelled(page, "Other keys").fill("LMUY")
    labelled(page, "Other keys").press("Enter")
    wait_until(lambda: fit_panel.other_keys.value == "LMUY", what="'Other keys' = LMUY")
    keys = fit_panel.selected_keys()
    assert "PVY4" not in keys and keys[0] == "PCY1" and keys[-1] == "LMUY"
    page.screenshot(path=str(artifacts_dir / "fit-panel-checklist.png"), full_page=True)
    _held_until_cancelled(monkeypatch)
    click(page, _button(page, "Fit"))
    page.get_by_text("Fitting").first.wait_for(timeout=30_000)
    assert "PVY4" not in fit_panel.status.content and "LMUY" in fit_panel.status.content
    click(page, _button(page, "Cancel fit"))
    page.get_by_text("cancelled").first.wait_for(timeout=120_000)
    assert "cancelled" in view.fit_panel.status.content
    assert "best values reached are kept" in view.fit_panel.status.content
    page.screenshot(path=str(artifacts_dir / "data-fit-cancelled.png"), full_page=True)
    # another mode: a fresh checklist of its coefficients, all ticked again
    click(page, labelled(page, "Fit mode"))  # a Mantine combobox: open it, pick the option
    click(page, page.get_by_role("option", name="pure-fx", exact=True).first)
    expect(page.get_by_label("PCX1", exact=True)).to_be_checked(timeout=10_000)
    assert page.get_by_label("PCY1", exact=True).count() == 0
    assert "PCY1" not in fit_panel.checks and all(h.value for h in fit_panel.checks.values())
    # the user's ticks stay through edits, and the list is rebuilt for another file
    click(page, page.get_by_label("PCX1", exact=True))
    expect(page.get_by_label("PCX1", exact=True)).not_to_be_checked(timeout=10_000)
    view.session.edit("LMUX", 0.9)
    assert not fit_panel.checks["PCX1"].value
    view.session.load_path(PRESETS / "tyres" / "mf52_205_60R15_car.tir")
    expect(page.get_by_label("PCX1", exact=True)).to_be_checked(timeout=10_000)
    assert page.errors == []


def test_a_large_data_file_shows_read_progress(open_page, tmp_path):
    """A file of more than CHUNKED_ROWS rows: the Data tab's bar rises while it is read
    (every value the browser's progress bars take is recorded), then hides."""
    from models.measured.chunks import CHUNKED_ROWS

    lines = DATA.read_text().splitlines()
    start = next(i for i, t in enumerate(lines) if t.startswith("ET,")) + 2
    copies = CHUNKED_ROWS // (len(lines) - start) + 2
    big = tmp_path / "big.csv"
    big.write_text("\n".join(lines[:start] + lines[start:] * copies) + "\n")
    rows = (len(lines) - start) * copies
    page = open_page()
    _open_tab(page, "Data")
    page.evaluate("""() => {
        window.__barValues = [];
        const seen = (bar) => window.__barValues.push(
            Number(bar.getAttribute('aria-valuenow')));
        new MutationObserver((records) => { for (const r of records) {
            const bar = r.target.closest?.('[role=progressbar]');
            if (bar) seen(bar);
            for (const node of r.addedNodes) {
                if (node.querySelectorAll) node.querySelectorAll('[role=progressbar]')
                    .forEach(seen);
            }
        } }).observe(document.body, {subtree: true, childList: true, attributes: true,
                                     attributeFilter: ['aria-valuenow', 'style']});
    }""")
    _upload_input(page, "Upload measured data").set_input_files(str(big))
    page.get_by_text("Fits the data supports: pure-fx").locator("visible=true").first.wait_for(
        timeout=120_000)
    assert len(page.view.data_panel.data) == rows
    values = page.evaluate("() => window.__barValues")
    assert any(0 < v < 100 for v in values), values  # seen part-way
    assert not page.view.data_panel.read_progress.visible
    assert page.errors == []
