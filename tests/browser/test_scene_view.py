"""The SWIFT 3-D view's layout, key and layers, camera presets, road upload, replay
download and closing, in headless Chromium (one tab shared by this module's tests, in
order; the last test closes the view). Screenshots go to tests/artifacts/ (swift_*.png).
"""

from __future__ import annotations

import io
import zipfile

import pytest

from explorer.scene import layers as ly
from tests.browser.conftest import (
    VIEWPORT,
    dismiss_notifications,
    new_page,
    number_box,
    page_barrier,
)
from tests.browser.test_scene_gui import _open_swift
from tests.conftest import ROOT
from tests.waiting import gui_settled, wait_until

ROADS = ROOT / "presets" / "roads"


@pytest.fixture(scope="module")
def view_page(chromium, explorer_app):
    page = new_page(chromium, explorer_app)
    panel = _open_swift(page)
    yield page, panel
    page.close()


def press(page, locator, timeout: float = 20_000) -> None:
    """A click as the browser delivers it to the element. With the large 3-D canvas in
    software WebGL, the page renders few frames a second, and Playwright's actionability
    checks (stable over two animation frames, scrolled into view) can take longer than a
    click; the event itself is the same."""
    dismiss_notifications(page)
    locator.wait_for(state="attached", timeout=timeout)
    locator.dispatch_event("click")


def _node_visible(page, name: str) -> bool:
    return page.evaluate(
        "(n) => { const r = window.__viserMutable.nodeRefFromName[n];"
        " return r === undefined ? null : r.visible; }", name)


def _canvas_width(page) -> float:
    return page.evaluate(
        "() => Math.max(...Array.from(document.querySelectorAll('canvas'))"
        ".map(c => c.getBoundingClientRect().width))")


def test_the_scene_gets_at_least_half_the_window(view_page, artifacts_dir):
    page, _ = view_page
    page.wait_for_function(
        f"() => Math.max(...Array.from(document.querySelectorAll('canvas'))"
        f".map(c => c.getBoundingClientRect().width)) >= {VIEWPORT['width'] / 2}",
        timeout=20_000)
    assert _canvas_width(page) >= VIEWPORT["width"] / 2
    page.screenshot(path=str(artifacts_dir / "swift_layout.png"), timeout=120_000)
    assert page.errors == []
    # The rest of the module works on a still picture: software WebGL on a large canvas
    # takes the browser's time while the wheel rolls.
    press(page, page.get_by_role("button", name="Pause"))
    wait_until(lambda: not view_page[1]._playing, what="not view_page[1]._playing")


def test_the_key_names_every_construction_element(view_page):
    page, _ = view_page
    rows = page.locator("table.swift-legend tr[data-layer]")
    rows.first.wait_for(timeout=10_000)
    assert rows.count() == len(ly.LAYERS)
    text = page.locator("table.swift-legend").inner_text()
    for name in ("Road", "Sampled road", "Basic functions", "Basic curve", "Follower points",
                 "Effective plane", "w and β labels", "Contact patch", "Springs",
                 "Force arrows"):
        assert name in text
        assert page.get_by_role("checkbox", name=name, exact=True).count() == 1


@pytest.mark.parametrize("layer", ["basic_functions", "forces", "road", "plane"])
def test_each_layer_switches_off_and_on(view_page, layer):
    page, panel = view_page
    entry = next(x for x in ly.LAYERS if x.key == layer)
    node = entry.nodes[0]
    page.wait_for_function(
        "(n) => window.__viserMutable.nodeRefFromName[n]?.visible === true", arg=node,
        timeout=20_000)
    box = page.get_by_role("checkbox", name=entry.label, exact=True)
    press(page, box)
    page.wait_for_function(
        "(n) => window.__viserMutable.nodeRefFromName[n]?.visible === false", arg=node,
        timeout=20_000)
    assert not panel._scene.layer_on(layer)
    # A new frame (here: a jump along the run) does not switch it back on.
    panel.show_time(float(panel._prepared.anim.t[len(panel._prepared.anim.t) // 2]))
    page_barrier(page)  # the new frame has reached the page
    assert _node_visible(page, node) is False
    press(page, box)
    page.wait_for_function(
        "(n) => window.__viserMutable.nodeRefFromName[n]?.visible === true", arg=node,
        timeout=20_000)
    assert page.errors == []


def test_construction_close_up(view_page, artifacts_dir):
    page, panel = view_page
    assert not panel._playing
    far = panel.client.camera.position[1]
    press(page, page.get_by_role("button", name="Construction close-up"))
    wait_until(lambda: panel._camera_preset == "closeup",
               what="panel._camera_preset == 'closeup'")
    # The browser reports the new camera: much nearer the sidewall, looking at the
    # contact under the belt centre.
    s = panel._prepared.anim.sample(panel._t)
    camera = panel.client.camera
    wait_until(lambda: abs(camera.position[1]) < 0.6 * abs(far)
               and abs(camera.look_at[0] - (s["x"] + s["rho_bx"])) < 0.01, 30,
               what=f"the close-up camera at the contact (x = {s['x'] + s['rho_bx']:.3f} m)")
    page.wait_for_timeout(2500)
    page.screenshot(path=str(artifacts_dir / "swift_closeup.png"), timeout=120_000)
    press(page, page.get_by_role("button", name="Side view"))
    wait_until(lambda: panel._camera_preset == "side", what="panel._camera_preset == 'side'")
    assert page.errors == []


def _upload_input(page):
    """The file input of the SWIFT tab's "Upload .rdf" button (the File tab's .tir upload
    is not in the page while that tab is closed)."""
    page.get_by_role("button", name="Upload .rdf").wait_for(state="attached", timeout=10_000)
    inputs = page.locator("input[type=file]")
    assert inputs.count() == 1
    return inputs.first


def test_a_bad_road_is_refused_and_the_run_kept(view_page, tmp_path):
    page, panel = view_page
    dismiss_notifications(page)
    prepared, road = panel._prepared, panel.session.road
    bad = tmp_path / "broken_road.rdf"
    bad.write_text("[MODEL]\nROAD_TYPE = 'poly_line'\n[PARAMETERS]\n[XZ_DATA]\n"
                   "0.0 0.0\n1.0 abc\n", encoding="utf-8")
    _upload_input(page).set_input_files(str(bad))
    notice = page.locator(".mantine-Notification-root").filter(has_text="broken_road.rdf:")
    notice.first.wait_for(timeout=120_000)
    assert notice.count() == 1
    text = notice.first.inner_text()
    assert "Road not loaded" in text
    import re
    assert re.search(r"broken_road\.rdf:\d+: ", text), text
    gui_settled(page.view)  # the refusal's callback has ended
    assert panel._prepared is prepared and panel.session.road is road
    dismiss_notifications(page)
    # Above the cap: refused before it is read, the same way.
    big = tmp_path / "huge.rdf"
    big.write_bytes(b"[MODEL]\n" + b" " * (5 * 2**20 + 10))
    _upload_input(page).set_input_files(str(big))
    # The server guard refuses it while it arrives (set_upload_cap on the button): one
    # notice naming file and cap, and never viser's "uploaded successfully".
    notice = page.locator(".mantine-Notification-root").filter(has_text="huge.rdf: ")
    notice.first.wait_for(timeout=120_000)
    text = notice.first.inner_text()
    assert "Upload refused" in text and "accepts at most 5.0 MiB" in text, text
    assert page.locator(".mantine-Notification-root").filter(
        has_text="uploaded successfully").count() == 0
    assert panel._prepared is prepared and panel.session.road is road
    dismiss_notifications(page)
    assert page.errors == []


def test_a_good_road_becomes_the_run(view_page):
    page, panel = view_page
    _upload_input(page).set_input_files(str(ROADS / "cleat_20x50mm.rdf"))
    page.locator(".mantine-Notification-root").filter(has_text="Road loaded").first.wait_for(
        timeout=120_000)
    wait_until(lambda: panel._prepared is not None
               and panel._prepared.road_name.endswith("cleat_20x50mm.rdf")
               and not panel._runs.pending, 60, what="the run on cleat_20x50mm.rdf")
    assert panel.road_kind.value.endswith("cleat_20x50mm.rdf")
    assert max(panel._prepared.road_z) == pytest.approx(0.02)
    dismiss_notifications(page)
    assert page.errors == []


def test_replay_page_arrives_as_one_zip(view_page, tmp_path):
    page, _ = view_page
    export = page.get_by_text("Export", exact=True).first
    if not page.get_by_role("button", name="Download replay page").is_visible():
        press(page, export)
    with page.expect_download(timeout=120_000) as info:
        press(page, page.get_by_role("button", name="Download replay page"))
    path = tmp_path / info.value.suggested_filename
    info.value.save_as(path)
    assert path.suffix == ".zip"
    with zipfile.ZipFile(io.BytesIO(path.read_bytes())) as archive:
        names = archive.namelist()
        recording = next(n for n in names if n.endswith(".viser"))
        page_name = next(n for n in names if n.endswith(".html") and "viewer" not in n)
        assert any(n.endswith("/viewer.html") for n in names)
        assert archive.read(recording)[8:12] == b"\x28\xb5\x2f\xfd"  # zstd frame
        html = archive.read(page_name).decode()
        assert f"playbackPath={recording.split('/')[-1]}" in html
    # Nothing written on the server's side.
    assert not (ROOT / "static" / "recordings" / recording.split("/")[-1]).exists()
    assert page.errors == []


def test_the_wheel_is_drawn_steered_and_cambered(view_page):
    import math

    import numpy as np

    from explorer.scene import poses as p

    page, panel = view_page
    for label, value in (("Slip angle [°]", "4"), ("Camber [°]", "-2")):
        box = number_box(page, label)
        box.fill(value)
        box.press("Enter")
    wait_until(lambda: panel._prepared is not None
               and panel._prepared.inputs.slip_angle == pytest.approx(math.radians(4))
               and panel._prepared.inputs.camber == pytest.approx(math.radians(-2))
               and not panel._runs.pending, 90, what="the run at α = 4°, γ = -2°")
    expected = p.wheel_orientation(math.radians(4.0), math.radians(-2.0))
    page.wait_for_function(
        """(q) => { const o = window.__viserMutable.nodeRefFromName['/swift/wheel'];
                    if (!o) return false;
                    const w = o.quaternion;
                    const d = Math.abs(w.w * q[0] + w.x * q[1] + w.y * q[2] + w.z * q[3]);
                    return d > 1 - 1e-6; }""", arg=list(map(float, expected)), timeout=60_000)
    # and the run it draws has the lateral force of that slip angle (α > 0: Fy < 0)
    assert np.mean(panel._prepared.run.data["Fy"]) < -500.0
    assert page.errors == []


def test_closing_the_view_leaves_no_scene(view_page, artifacts_dir):
    page, panel = view_page
    view = page.view
    press(page, page.get_by_role("button", name="Close the 3-D view"))
    # No node of the view is left in the drawn scene graph (the page's name → node map
    # keeps stale entries: what is drawn is what hangs from the scene).
    page.wait_for_function(
        """() => {
            const m = window.__viserMutable;
            return Object.entries(m.nodeRefFromName).every(([name, node]) => {
                if (!name.startsWith('/swift') || !node) return true;
                let o = node;
                while (o.parent) o = o.parent;
                return o !== m.scene;
            });
        }""", timeout=120_000)
    assert view._swift_panel is None
    assert panel._stop.is_set()
    assert page.get_by_role("button", name="Open the 3-D view").is_visible()
    page.wait_for_timeout(1000)
    page.screenshot(path=str(artifacts_dir / "swift_closed.png"), timeout=120_000)
    assert page.errors == []
