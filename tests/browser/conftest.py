"""Fixtures for browser tests: headless Debian Chromium driving a live viser server.

General on purpose (the SWIFT 3-D tests use them too):

- ``chromium`` (session): a Playwright persistent context on /usr/bin/chromium with the
  flags of ../shared/notes/viser.md; skips with the reason when Chromium or Playwright
  is missing (no browser is ever downloaded);
- ``explorer_app`` (module): an :class:`explorer.app.ExplorerApp` on a free port of
  127.0.0.1, in this process (viser serves from its own threads), stopped afterwards;
- ``open_page`` (function): ``open_page(url=None) -> Page`` opens a new tab (a new
  session on the server), waits until it is connected and its GUI is built, and records
  console errors and page errors in ``page.errors``; the tabs are closed afterwards;
- helpers: :func:`labelled`, :func:`slider_thumb`, :func:`number_box`, :func:`uplot_data`,
  :func:`wait_for_uplot_change`, :func:`dismiss_notifications`.
"""

from __future__ import annotations

import contextlib
import re
import shutil
import tempfile
import time
import uuid
from pathlib import Path

import pytest

from tests.waiting import gui_settled, wait_until

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]
VIEWPORT = {"width": 1400, "height": 900}


def pytest_collection_modifyitems(items):
    for item in items:
        if "tests/browser/" in str(item.fspath).replace("\\", "/"):
            item.add_marker(pytest.mark.browser)


def launch_chromium(playwright, profile: str, **options):
    """Debian's Chromium, headless, with the project's flags and window (tests, benches)."""
    return playwright.chromium.launch_persistent_context(
        profile, executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS,
        viewport=VIEWPORT, **options)


@pytest.fixture(scope="session")
def chromium():
    if not CHROMIUM.exists():
        pytest.skip(f"browser tests need Debian's Chromium: {CHROMIUM} is absent "
                    "(make chromium)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("browser tests need playwright (pip install -e '.[test]')")
    profile = tempfile.mkdtemp(prefix="dte-chromium-")
    with sync_playwright() as p:
        context = launch_chromium(p, profile, accept_downloads=True)
        try:
            yield context
        finally:
            context.close()
            shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture(scope="module")
def explorer_app():
    from explorer.app import ExplorerApp

    app = ExplorerApp(host="127.0.0.1", port=0, verbose=False)
    try:
        yield app
    finally:
        app.stop()


def new_page(chromium, explorer_app, url: str | None = None, *, wait_for_view: bool = True):
    """A new tab on the explorer that collects console errors in ``page.errors``; with
    ``wait_for_view``, once its charts are drawn, with ``page.view`` its TabView."""
    before = set(explorer_app.views)
    page = chromium.new_page()
    page.errors = []
    page.on("console", lambda m: page.errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: page.errors.append(str(e)))
    page.goto(url or explorer_app.url)
    if wait_for_view:
        page.view = _wait_for_new_view(explorer_app, before)
        page.wait_for_function(
            "() => Object.keys(window.__viserTestpoints?.uplots ?? {}).length > 0",
            timeout=30_000)
        dismiss_notifications(page)
    return page


@pytest.fixture
def open_page(chromium, explorer_app):
    pages = []

    def _open(url: str | None = None, *, wait_for_view: bool = True):
        page = new_page(chromium, explorer_app, url, wait_for_view=wait_for_view)
        pages.append(page)
        return page

    yield _open
    for page in pages:
        page.close()


def _wait_for_new_view(app, before: set, timeout: float = 30.0):
    """The TabView of the tab that just connected (a page reports 'connected' before
    the server lists it, ../shared/notes/viser.md)."""
    new = wait_until(lambda: set(app.views) - before, timeout, what="the tab's GUI (TabView)")
    return app.views[new.pop()]


def _exact(text: str) -> re.Pattern:
    return re.compile(rf"^\s*{re.escape(text)}\s*$")


def labelled(page, label: str):
    """The input in the row of the viser label ``label`` (text and number inputs).

    viser 1.1.1 renders ``<label for=UUID>`` but gives a text input a generated id, so
    the input is found in the label's row (label → p → div → row) instead.
    """
    row = page.locator("label").filter(has_text=_exact(label)).first.locator("xpath=../../..")
    return row.locator("input, textarea").first


def slider_thumb(page, label: str):
    """The thumb (role=slider, with aria-valuenow) of the slider labelled ``label``."""
    target = page.locator("label").filter(has_text=_exact(label)).first.get_attribute("for")
    return page.locator(f"[id='{target}']").get_by_role("slider")


def number_box(page, label: str):
    """The number box beside the slider labelled ``label`` (accepts ``fill``)."""
    target = page.locator("label").filter(has_text=_exact(label)).first.get_attribute("for")
    return page.locator(f"[id='{target}']").locator("xpath=..").locator(
        "input.mantine-NumberInput-input")


def uplot_data(page, uuid: str) -> list[list[float]]:
    """The data arrays (x first) the page's uPlot chart ``uuid`` is drawing."""
    return page.evaluate(
        "(id) => window.__viserTestpoints.uplots[id].chart.data.map(a => Array.from(a))",
        uuid)


def wait_for_uplot_change(page, uuid: str, before: list[list[float]], timeout=15_000):
    """Wait until chart ``uuid`` draws data other than ``before``; returns the new data."""
    page.wait_for_function(
        """([id, old]) => {
            const tp = window.__viserTestpoints?.uplots?.[id];
            if (!tp) return false;
            const d = tp.chart.data;
            if (d.length !== old.length) return true;
            for (let s = 0; s < d.length; s++) {
                if (d[s].length !== old[s].length) return true;
                for (let i = 0; i < d[s].length; i++) {
                    const a = d[s][i], b = old[s][i];
                    if (!(a === b || (Number.isNaN(a) && Number.isNaN(b)))) return true;
                }
            }
            return false;
        }""", arg=[uuid, before], timeout=timeout)
    return uplot_data(page, uuid)


def click(page, locator, *, within: float = 30.0) -> None:
    """Click ``locator`` even while a notification covers it: viser shows them over the
    top-left of the panels (the software-WebGL notice can appear at any moment in the
    first seconds), and a covered element waits out Playwright's whole timeout."""
    deadline = time.monotonic() + within
    while True:
        dismiss_notifications(page)
        try:
            locator.click(timeout=2000)
            return
        except Exception:
            if time.monotonic() > deadline:
                raise


def page_barrier(page, timeout: float = 30_000) -> None:
    """Return once the page has handled every message the server sent it so far: the tab's
    server side is settled (``gui_settled``), then the server sends a notification with a
    fresh token; viser delivers one client's messages in order, so once the page shows the
    token, everything sent before it (plot data, scene nodes) has been applied. For checks
    that something did NOT change, instead of a fixed wait."""
    gui_settled(page.view)
    token = f"barrier {uuid.uuid4().hex[:12]}"
    handle = page.view.client.add_notification(token, "", auto_close_seconds=None)
    page.locator(".mantine-Notification-root").filter(has_text=token).first.wait_for(
        timeout=timeout)
    handle.remove()


def dismiss_notifications(page) -> None:
    """Close notifications (e.g. 'Software WebGL rendering detected') that cover controls."""
    for button in page.locator(".mantine-Notification-root button").all():
        with contextlib.suppress(Exception):  # it may close by itself meanwhile
            button.click(timeout=300)
