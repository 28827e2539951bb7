"""SWIFT 3-D view: frames sent while playing, and re-simulation after an input change.

A plain script (`make bench` runs it). Targets (issue 6):
- ≥ 30 frames per second sent from the server while the animation plays, measured in
  the tab's playback thread (frames drawn onto the scene nodes and flushed to the
  websocket) with a headless Chromium tab connected to the explorer;
- re-simulation of a 2 m run at 10 m/s < 0.5 s: the time from an input change to the
  new run on screen (simulation, effective road, scene and plots), and the simulation
  alone, each the median of several runs.
"""

from __future__ import annotations

import statistics
import tempfile
import time

from _timing import TYRES

from explorer.scene.runs import RunInputs, make_road, prepare, simulate
from models import load_tyre

TYRE = TYRES / "swift_205_60R15_manual.tir"
FPS_TARGET = 30.0
RESIM_TARGET_S = 0.5
REPEATS = 5
WINDOW_S = 5.0


def line(name: str, value: float, unit: str, target: float, *, higher_better: bool) -> None:
    ratio = value / target if higher_better else target / value
    verdict = "ok" if ratio >= 1.0 else "MISSED"
    sign = "≥" if higher_better else "<"
    print(f"{name:<46} {value:9.3f} {unit:<4} target {sign} {target:g} {unit}  "
          f"ratio {ratio:5.2f}  {verdict}")


def bench_simulation() -> None:
    tyre = load_tyre(TYRE)
    inputs = RunInputs(speed=10.0, distance=2.0)  # 20 × 50 mm cleat at 0.7 m
    road = make_road(inputs)
    simulate(tyre, road, inputs)  # warm-up (imports, caches)
    sim, full = [], []
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        simulate(tyre, road, inputs)
        sim.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        prepare(tyre, road, inputs)
        full.append(time.perf_counter() - t0)
    line("simulate, 2 m at 10 m/s (median)", statistics.median(sim), "s", RESIM_TARGET_S,
         higher_better=False)
    line("simulate + effective road + setup (median)", statistics.median(full), "s",
         RESIM_TARGET_S, higher_better=False)


def bench_browser() -> None:
    from explorer.app import ExplorerApp
    from tests.browser.conftest import (
        CHROMIUM,
        _wait_for_new_view,
        dismiss_notifications,
        launch_chromium,
    )

    if not CHROMIUM.exists():
        print(f"frames per second: skipped ({CHROMIUM} is absent)")
        return
    from playwright.sync_api import sync_playwright

    app = ExplorerApp(host="127.0.0.1", port=0, verbose=False)
    try:
        with sync_playwright() as pw:
            ctx = launch_chromium(pw, tempfile.mkdtemp(prefix="dte-bench-"))
            page = ctx.new_page()
            before = set(app.views)
            page.goto(app.url)
            view = _wait_for_new_view(app, before)
            dismiss_notifications(page)
            page.get_by_role("tab", name="SWIFT 3-D", exact=True).first.click()
            page.get_by_role("button", name="Open the 3-D view").click()
            deadline = time.monotonic() + 60
            while (view._swift_panel is None or view._swift_panel._prepared is None) \
                    and time.monotonic() < deadline:
                time.sleep(0.05)
            panel = view._swift_panel
            time.sleep(2.0)  # settle: first frames, camera

            # Frames sent while playing, over a window.
            n0, t0 = panel.frames_sent, time.perf_counter()
            time.sleep(WINDOW_S)
            fps = (panel.frames_sent - n0) / (time.perf_counter() - t0)
            line("frames sent while playing", fps, "fps", FPS_TARGET, higher_better=True)

            # Input change → new run installed (scene, plots), in the background.
            times = []
            for speed in (12.0, 10.0, 12.0, 10.0, 12.0):
                old = panel._prepared
                panel.speed.value = speed  # from Python: no callback, so request it
                t0 = time.perf_counter()
                panel.request_run()
                while panel._prepared is old and time.perf_counter() - t0 < 30:
                    time.sleep(0.002)
                times.append(time.perf_counter() - t0)
            line("input change → new run on screen (median)", statistics.median(times), "s",
                 RESIM_TARGET_S, higher_better=False)
            ctx.close()
    finally:
        app.stop()


if __name__ == "__main__":
    bench_simulation()
    bench_browser()
