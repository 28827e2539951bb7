"""`serve --data PATH` in headless Chromium: the server is up before the file is read, the
Data tab of an open tab shows the read's progress bar, then the data's summary; a file
that cannot be read is said in the Data tab and the server keeps serving."""

from __future__ import annotations

import threading

import pytest

from explorer.server_data import ServerData
from tests.browser.conftest import _wait_for_new_view, click, dismiss_notifications
from tests.test_server_data import big_csv

pytest.importorskip("playwright.sync_api", reason="browser tests need playwright")


class Gate:
    """A listener subscribed after the tab: holds the read at its first part-way
    progress (the tab has heard it already) until the test lets it go."""

    def __init__(self) -> None:
        self.reached = threading.Event()
        self.release = threading.Event()

    def data_progress(self, fraction: float) -> None:
        if 0.0 < fraction < 1.0 and not self.reached.is_set():
            self.reached.set()
            self.release.wait(60)

    def data_read(self, source) -> None:
        self.release.set()


def _app(monkeypatch, path):
    """An app on ``path`` whose read waits for the test (ServerData.start deferred)."""
    from explorer.app import ExplorerApp

    start = ServerData.start
    monkeypatch.setattr(ServerData, "start", lambda self: self)
    app = ExplorerApp(host="127.0.0.1", port=0, verbose=False, data_path=path)
    return app, lambda: start(app.data)


def _open(chromium, app):
    before = set(app.views)
    page = chromium.new_page()
    page.errors = []
    page.on("pageerror", lambda e: page.errors.append(str(e)))
    page.goto(app.url)
    page.view = _wait_for_new_view(app, before)
    dismiss_notifications(page)
    click(page, page.get_by_role("tab", name="Data", exact=True).first)
    return page


def test_serve_data_shows_progress_then_the_summary(chromium, monkeypatch, tmp_path,
                                                    artifacts_dir):
    path, rows = big_csv(tmp_path)
    app, start_reading = _app(monkeypatch, path)
    try:
        page = _open(chromium, app)  # the server serves before the file is read
        panel = page.view.data_panel
        assert panel.read_progress.visible and panel.data is None
        page.get_by_text("the file given to").first.wait_for(timeout=30_000)
        gate = Gate()
        assert app.data.subscribe(gate)
        start_reading()
        assert gate.reached.wait(60)
        # held part-way: the bar shows a value between 0 and 100
        page.wait_for_function(
            "() => [...document.querySelectorAll('[role=progressbar]')].some(b => {"
            " const v = Number(b.getAttribute('aria-valuenow'));"
            " return b.offsetParent !== null && v > 0 && v < 100; })", timeout=30_000)
        page.screenshot(path=str(artifacts_dir / "serve-data-progress.png"), full_page=True)
        gate.release.set()
        page.get_by_text("Fits the data supports: pure-fx").locator("visible=true").first \
            .wait_for(timeout=120_000)
        assert len(panel.data) == rows and not panel.read_progress.visible
        page.get_by_text("Group on screen:").first.wait_for(timeout=30_000)
        # a tab opened after the read gets the data at once
        late = _open(chromium, app)
        assert late.view.data_panel.data is panel.data
        assert not late.view.data_panel.read_progress.visible
        page.screenshot(path=str(artifacts_dir / "serve-data-read.png"), full_page=True)
        assert page.errors == [] and late.errors == []
    finally:
        app.stop()


def test_serve_data_error_is_said_in_the_data_tab(chromium, monkeypatch, tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("SA,FY\ndeg,N\n1.0,200\nx,300\n" + "2.0,100\n" * 30)
    app, start_reading = _app(monkeypatch, bad)
    try:
        page = _open(chromium, app)
        start_reading()
        page.get_by_text("Could not read the data").first.wait_for(timeout=60_000)
        assert "bad.csv:4:" in page.view.data_panel.readout.content
        assert page.view.data_panel.data is None
        # the server keeps serving: another tab connects and builds its GUI
        other = _open(chromium, app)
        assert "bad.csv:4:" in other.view.data_panel.readout.content
    finally:
        app.stop()
