"""The SWIFT tab in headless Chromium: the run's notes in the tab, the layer switches in the
2-D side view, and tab switches (leaving the tab closes the scene, coming back restores
it; a view the user closed stays closed). One tab shared by the module's tests, in order.
Screenshots go to tests/artifacts/ (swift_notes.png, swift_left_tab.png)."""

from __future__ import annotations

import pytest

from explorer.panels.swift import CLOSE_LABEL, OPEN_LABEL, TAB_LABEL
from explorer.scene import poses as p
from explorer.scene.runs import run_notes
from tests.browser.conftest import VIEWPORT, dismiss_notifications, new_page
from tests.browser.test_scene_gui import _open_swift
from tests.waiting import wait_until

HALF = VIEWPORT["width"] / 2
# The 3-D canvas's width (uPlot draws its charts on canvases too: those are left out)
CANVAS_WIDTH = ("() => Math.max(0, ...Array.from(document.querySelectorAll('canvas'))"
                ".filter(c => !c.closest('.u-wrap')).map(c => c.getBoundingClientRect().width))")
# Nodes of the SWIFT view drawn in the scene (the page's name → node map keeps stale
# entries: what is drawn is what hangs from the scene).
SWIFT_NODES_DRAWN = """() => {
    const m = window.__viserMutable;
    return Object.entries(m.nodeRefFromName).filter(([name, node]) => {
        if (!name.startsWith('/swift') || !node) return false;
        let o = node;
        while (o.parent) o = o.parent;
        return o === m.scene;
    }).length;
}"""
# The side view's two basic-function series (data[7], data[8]): how many points drawn
SIDE_FUNCTION_POINTS = """(id) => {
    const d = window.__viserTestpoints.uplots[id].chart.data;
    return [7, 8].map(k => Array.from(d[k]).filter(v => v !== null && Number.isFinite(v))
                                          .length).reduce((a, b) => a + b, 0);
}"""


def press(page, locator, timeout: float = 20_000) -> None:
    """A click as the browser delivers it (the large software-WebGL canvas makes
    Playwright's actionability checks slow; see test_scene_view.press)."""
    dismiss_notifications(page)
    locator.wait_for(state="attached", timeout=timeout)
    locator.dispatch_event("click")


def _tab(page, name: str):
    return page.get_by_role("tab", name=name, exact=True).first


def switch_to(page, name: str) -> None:
    """Click a tab with the mouse, as a user does (the dock's tabs switch on the pointer;
    Playwright's own click waits for the element to hold still over two animation frames,
    which the large software-WebGL canvas can keep it from doing for longer than a click)."""
    dismiss_notifications(page)
    tab = _tab(page, name)
    tab.wait_for(state="visible", timeout=30_000)
    box = tab.bounding_box()
    assert box is not None
    page.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.wait_for_function(
        "(t) => document.querySelector(`[role=tab][title=\"${t}\"]`)"
        "?.getAttribute('aria-selected') === 'true'", arg=name, timeout=30_000)


@pytest.fixture(scope="module")
def tab_page(chromium, explorer_app):
    page = new_page(chromium, explorer_app)
    page.closed_width = page.evaluate(CANVAS_WIDTH)  # the canvas before SWIFT is opened
    _open_swift(page)
    yield page
    page.close()


def test_the_runs_notes_are_in_the_tab(tab_page, artifacts_dir):
    """The default road (the 10 mm × 50 mm cleat) is shorter than twice the example tyre's
    ROAD_INCREMENT 0.1 m: the run samples it at 0.01 m, as the CLI does, and says so."""
    page = tab_page
    panel = page.view._swift_panel
    wait_until(lambda: panel._prepared is not None and not panel._runs.pending, 60,
               what="the first run")
    notes = run_notes(panel._prepared.run)
    assert panel._prepared.run.increment == 0.01
    line = next(n for n in notes if "sampled every 0.01 m" in n)
    shown = page.get_by_text("This run:").first
    shown.wait_for(timeout=60_000)
    page.get_by_text("sampled every 0.01 m", exact=False).first.wait_for(timeout=60_000)
    text = page.locator("body").inner_text()
    assert line in text  # the whole note, in the tab's words
    assert "the command line's --increment sets it" in text
    assert "road sampled every 0.01 m" in text  # the status line
    press(page, page.get_by_role("button", name="Pause"))
    wait_until(lambda: not panel._playing, 60, what="the view paused")
    page.screenshot(path=str(artifacts_dir / "swift_notes.png"), timeout=120_000)
    assert page.errors == []


def test_a_layer_switch_hides_it_in_the_side_view_too(tab_page):
    page = tab_page
    panel = page.view._swift_panel
    uuid = panel.plot_side._impl.uuid
    # on the cleat, where both steps' basic functions are under the tyre
    panel.show_time(panel._prepared.anim.time_at_distance(1.0))
    page.wait_for_function(f"(id) => ({SIDE_FUNCTION_POINTS})(id) > 10", arg=uuid,
                           timeout=30_000)
    box = page.get_by_role("checkbox", name="Basic functions", exact=True)
    press(page, box)
    page.wait_for_function(f"(id) => ({SIDE_FUNCTION_POINTS})(id) === 0", arg=uuid,
                           timeout=30_000)
    page.wait_for_function(
        "(n) => window.__viserMutable.nodeRefFromName[n]?.visible === false",
        arg=p.BASIC_FUNCTIONS, timeout=30_000)
    press(page, box)
    page.wait_for_function(f"(id) => ({SIDE_FUNCTION_POINTS})(id) > 10", arg=uuid,
                           timeout=30_000)
    assert page.errors == []


def test_leaving_the_tab_closes_the_scene_and_coming_back_restores_it(tab_page,
                                                                      artifacts_dir):
    page = tab_page
    view = page.view
    panel = view._swift_panel
    page.wait_for_function(f"() => ({CANVAS_WIDTH})() >= {HALF}", timeout=30_000)
    assert page.evaluate(SWIFT_NODES_DRAWN) > 10
    # what the user set up: a layer off (clicked), an exaggeration (set from here: typing
    # into a number box can take the starved renderer longer than any timeout while the
    # large software-WebGL canvas redraws; test_scene_view types into them), a position
    press(page, page.get_by_role("checkbox", name="Springs", exact=True))
    wait_until(lambda: not panel._layers["springs"], 60, what="the springs off")
    panel.exaggeration.value = 12.0
    prepared, t = panel._prepared, panel._t
    assert not panel._playing

    switch_to(page, "Plots")
    # the scene is gone from the page, and the canvas band with it (the layout of the
    # curves: controls docked again, the canvas as before the view was opened)
    page.wait_for_function(f"() => ({SWIFT_NODES_DRAWN})() === 0", timeout=120_000)
    page.wait_for_function(f"() => ({CANVAS_WIDTH})() <= {page.closed_width + 2}",
                           timeout=60_000)
    wait_until(lambda: view._swift_panel is None, 60, what="the view closed")
    assert panel._stop.is_set()  # its playback thread stopped
    assert page.evaluate(CANVAS_WIDTH) < HALF
    assert _tab(page, "Inputs").is_visible()  # the control panel is back
    page.screenshot(path=str(artifacts_dir / "swift_left_tab.png"), timeout=120_000)

    switch_to(page, TAB_LABEL)
    page.wait_for_function(f"() => ({SWIFT_NODES_DRAWN})() > 10", timeout=120_000)
    page.wait_for_function(f"() => ({CANVAS_WIDTH})() >= {HALF}", timeout=60_000)
    wait_until(lambda: view._swift_panel is not None, 60, what="the view open again")
    again = view._swift_panel
    assert again is not panel
    # as it was left: the same run (not simulated again), position, layers, exaggeration
    assert again._prepared is prepared
    assert again._t == pytest.approx(t)
    assert not again._layers["springs"] and not again._scene.layer_on("springs")
    assert again.exaggeration.value == 12.0 and not again._playing
    page.wait_for_function(
        "(n) => window.__viserMutable.nodeRefFromName[n]?.visible === false",
        arg=p.SPRING, timeout=30_000)
    assert page.get_by_role("button", name=CLOSE_LABEL).is_visible()
    assert page.errors == []


def test_a_view_the_user_closed_stays_closed_until_opened(tab_page):
    page = tab_page
    view = page.view
    press(page, page.get_by_role("button", name=CLOSE_LABEL))
    page.wait_for_function(f"() => ({SWIFT_NODES_DRAWN})() === 0", timeout=120_000)
    wait_until(lambda: view._swift_panel is None, 60, what="the view closed")
    switch_to(page, "File")
    switch_to(page, TAB_LABEL)
    page.get_by_role("button", name=OPEN_LABEL).wait_for(timeout=30_000)
    # A negative: nothing may open it for a while (the hook would click within 0.1 s).
    page.wait_for_timeout(1500)
    assert view._swift_panel is None and page.evaluate(SWIFT_NODES_DRAWN) == 0
    # Open gives back what the closed view kept
    prepared = view.swift.kept.prepared
    press(page, page.get_by_role("button", name=OPEN_LABEL))
    page.wait_for_function(f"() => ({SWIFT_NODES_DRAWN})() > 10", timeout=120_000)
    wait_until(lambda: view._swift_panel is not None, 60, what="the view open again")
    assert view._swift_panel._prepared is prepared
    assert page.errors == []
