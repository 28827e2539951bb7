"""The SWIFT 3-D view in headless Chromium: drawn, animated, scrubbed, without errors.

The explorer's default road is presets/roads/cleat_10x50mm.rdf (a 10 mm × 50 mm cleat
whose leading edge is at x = 1 m); the SWIFT tab runs 2 m from x = 0 at 10 m/s.
Screenshots go to tests/artifacts/ (swift_*.png).
"""

from __future__ import annotations

import io
import threading

import numpy as np
import pytest

from explorer.scene import poses as p
from tests.browser.conftest import (
    click,
    dismiss_notifications,
    new_page,
    number_box,
)
from tests.waiting import wait_until

CLEAT_START, CLEAT_LENGTH = 1.0, 0.05  # presets/roads/cleat_10x50mm.rdf


def _open_swift(page):
    """Open the SWIFT 3-D tab and its scene; returns the tab's SwiftPanel."""
    click(page, page.get_by_role("tab", name="SWIFT 3-D", exact=True).first)
    click(page, page.get_by_role("button", name="Open the 3-D view"))
    wait_until(lambda: page.view._swift_panel is not None, what="the SWIFT panel")
    panel = page.view._swift_panel
    assert panel is not None, "the SWIFT panel was not built"
    page.wait_for_function(
        "() => window.__viserMutable?.nodeRefFromName?.['/swift/wheel/belt/tread'] "
        "!== undefined", timeout=60_000)
    wait_until(lambda: panel._prepared is not None, 60, what="the first SWIFT run")
    assert panel._prepared is not None, "the first SWIFT run did not finish"
    # The scene looks washed out for its first seconds in software WebGL (viser.md).
    page.wait_for_timeout(5000)
    dismiss_notifications(page)
    return panel


def _wheel_x(page) -> float:
    return page.evaluate("() => window.__viserMutable.nodeRefFromName['/swift/wheel']"
                         ".position.x")


def _canvas_pixels(page, path) -> np.ndarray:
    from PIL import Image

    # generous: software WebGL on the large canvas renders slowly on a busy machine
    png = page.locator("canvas").first.screenshot(path=str(path), timeout=120_000)
    return np.asarray(Image.open(io.BytesIO(png)).convert("L"), dtype=float)


@pytest.fixture(scope="module")
def swift_page(chromium, explorer_app):
    """One tab with the SWIFT view open, shared by this module's tests (in order: they
    play, then pause and scrub, then re-simulate), as opening it takes a while."""
    page = new_page(chromium, explorer_app)
    panel = _open_swift(page)
    yield page, panel
    page.close()


def test_scene_is_drawn_and_plays(swift_page, artifacts_dir):
    page, panel = swift_page
    first = _canvas_pixels(page, artifacts_dir / "swift_playing_1.png")
    # Not blank: a flat canvas has no variance; the tyre, road and overlay give plenty.
    assert first.std() > 20.0
    x0 = _wheel_x(page)
    # Playing moves the wheel in the page: wait until it has rolled a few centimetres.
    wait_until(lambda: abs(_wheel_x(page) - x0) > 0.05 and panel.frames_sent > 10, 60,
               what="the wheel rolling 5 cm in the page while playing")
    second = _canvas_pixels(page, artifacts_dir / "swift_playing_2.png")
    assert first.shape == second.shape
    assert np.mean(np.abs(first - second)) > 0.5  # the wheel rolled, the camera followed
    assert _wheel_x(page) != x0
    assert panel.frames_sent > 10
    assert page.errors == []


def test_scrubbing_puts_the_wheel_on_the_cleat(swift_page, artifacts_dir):
    page, panel = swift_page
    page.get_by_role("button", name="Pause").click()
    wait_until(lambda: not panel._playing, 10, what="the playback to pause")
    assert not panel._playing
    on_cleat = CLEAT_START + CLEAT_LENGTH / 2
    box = number_box(page, "Position [m]")
    box.fill(f"{on_cleat:.3f}")
    box.press("Enter")
    page.wait_for_function(
        f"() => Math.abs(window.__viserMutable.nodeRefFromName['/swift/wheel'].position.x"
        f" - {on_cleat}) < 0.002", timeout=30_000)
    # On the cleat the effective plane is raised (w > 0) and the load is up.
    sample = panel._prepared.anim.sample(panel._t)
    assert sample["x"] == pytest.approx(on_cleat, abs=1e-3)
    assert sample["w"] > 0.002
    plane_z = page.evaluate(
        f"() => window.__viserMutable.nodeRefFromName['{p.PLANE}'].position.z")
    assert plane_z > 0.002
    page.wait_for_timeout(2500)
    page.screenshot(path=str(artifacts_dir / "swift_on_cleat.png"))
    assert page.errors == []


def test_changing_speed_resimulates_without_freezing(swift_page):
    page, panel = swift_page
    first = panel._prepared
    # Hold the background run until the browser has shown the indicator: a real run
    # can finish before the browser paints, which would make this test a race.
    release = threading.Event()
    real_run = panel._run

    def held_run(*args):
        release.wait(timeout=30)
        real_run(*args)

    panel._run = held_run
    try:
        box = number_box(page, "Speed [m/s]")
        box.fill("15")
        box.press("Enter")
        # The progress bar shows while the run goes on in the background ...
        page.wait_for_selector(".mantine-Progress-root", state="attached", timeout=10_000)
        # ... and the GUI stays live meanwhile: the server still answers the browser.
        assert panel._prepared is first
        assert page.evaluate("() => 1 + 1") == 2
    finally:
        release.set()
        panel._run = real_run
    wait_until(lambda: "15 m/s" in panel.status.content, 60, what="the run at 15 m/s")
    # ... and the new run replaces the old one.
    assert panel._prepared is not first
    assert panel._prepared.inputs.speed == 15.0
    assert panel._prepared.anim.duration == pytest.approx(2.0 / 15.0, abs=2e-3)
    assert not panel.progress.visible
    page.wait_for_selector(".mantine-Progress-root", state="detached", timeout=60_000)
    assert page.errors == []


def test_committed_replay_page_plays_from_a_static_server(chromium, artifacts_dir):
    """static/recordings/: viser's client replays the .viser file with no explorer."""
    import functools
    import http.server
    import threading

    from tests.conftest import ROOT

    folder = ROOT / "static" / "recordings"
    pages = sorted(folder.glob("*.html"))
    pages = [q for q in pages if q.name != "viewer.html"]
    assert pages, f"no replay page in {folder}"
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(folder))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    page = chromium.new_page()
    errors: list[str] = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    try:
        page.goto(f"http://127.0.0.1:{httpd.server_address[1]}/{pages[0].name}")
        page.frame_locator("iframe").locator("canvas").first.wait_for(timeout=180_000)
        page.wait_for_timeout(5000)  # past the washed-out first seconds (viser.md)
        frame = page.frames[1]
        frame.wait_for_function(
            "() => window.__viserMutable?.nodeRefFromName?.['/swift/wheel'] !== undefined",
            timeout=120_000)
        x0 = frame.evaluate(
            "() => window.__viserMutable.nodeRefFromName['/swift/wheel'].position.x")
        page.screenshot(path=str(artifacts_dir / "swift_replay.png"), timeout=120_000)
        # The recording plays: the wheel rolls on.
        frame.wait_for_function(
            "(x0) => window.__viserMutable.nodeRefFromName['/swift/wheel'].position.x "
            "!== x0", arg=x0, timeout=60_000)
    finally:
        page.close()
        httpd.shutdown()
    # The only miss is the browser's own request for /favicon.ico.
    assert [e for e in errors if "404" not in e] == []


def test_csv_download(swift_page, tmp_path):
    page, panel = swift_page
    page.get_by_text("Export", exact=True).first.click()  # the folder starts collapsed
    with page.expect_download(timeout=30_000) as info:
        page.get_by_role("button", name="Download CSV").click()
    path = tmp_path / info.value.suggested_filename
    info.value.save_as(path)
    lines = path.read_text().splitlines()
    header = next(line for line in lines if not line.startswith("#"))
    assert header.split(",")[:3] == ["t", "x", "road_z"]
    rows = [line for line in lines if line[:1].isdigit() or line[:1] == "-"]
    assert len(rows) == len(panel._prepared.run.data)
    assert path.suffix == ".csv"
    assert page.errors == []
