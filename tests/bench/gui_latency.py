"""GUI latency of the explorer in headless Chromium (a plain script; `make bench` runs it).

Over 50 slider changes each (arrow key on a focused slider thumb, one change at a time):
- server: from the callback's start to the plot data flushed to the websocket, read from
  the app's own timestamps (``ExplorerApp.timings``), the app running in a process of its
  own as in use;
  the wall time includes waiting for a core and the GIL, so the CPU time of the redraw
  thread is printed too (what the redraw costs on an idle machine);
- viser's hand-offs on either side of that span, from probes in the app's process: from
  the event loop starting on the browser's message to the callback running, and from
  the data flushed to its message window written to the socket (``send`` returned; it
  includes viser's encoding and compression and any wait for the socket to drain);
- end to end: from the key press (a capturing ``keydown`` listener in the page) to the
  first animation frame in which every chart of the visible view draws new data (a
  ``requestAnimationFrame`` loop in the page, started by the key press and stopped by
  the redraw, watches each uPlot chart's data).

Targets on this machine (issue 4): server ≤ 5 ms at p95, end to end ≤ 150 ms at p95,
for the operating-point slider (Fz) with the default curves. The λ slider (LMUY) and the
load + camber families, a comparison tyre (B) and the Sensitivity view's fan are measured
too and reported against the same targets (the fan may take the browser's budget).

``gui_latency.py --mf6x [TYRE6.tir]``: only issue 12's case, an MF-Tyre 6.x file (default
the MF 6.1 example) with the pressure family on, next to the 5.2 default tyre
(:func:`_run_mf6x_next_to_mf52`).

``gui_latency.py --b-and-fan [TYRE.tir]``: only issue 14's cases (comparison tyre B and
the sensitivity fan: :func:`_run_b_and_fan`).

``gui_latency.py [TYRE.tir ...]``: the tyres to load (default: the explorer's default
tyre, then the MF-Tyre 6.1 example of ../shared/tyre-files/tir6 when it is there, issue
12); for a model with inflation pressure the pressure slider and the pressure family are
measured too.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from tests.browser.conftest import (  # noqa: E402
    CHROMIUM,
    dismiss_notifications,
    launch_chromium,
    slider_thumb,
)

CHANGES = 50
SERVER_TARGET_MS = 5.0
E2E_TARGET_MS = 150.0

WATCH_JS = """
(ids) => {
  // From each key press on, a requestAnimationFrame loop watches each uPlot chart's data
  // until every chart draws new data, then stops: no loop runs between changes (a loop
  // of its own would keep the browser producing frames, taking CPU from the server).
  const w = window;
  w.__bench = {keyTimes: [], drawTimes: []};
  const charts = () => ids.map(id => w.__viserTestpoints.uplots[id]?.chart);
  document.addEventListener('keydown', () => {
    w.__bench.keyTimes.push(performance.now());
    const last = charts().map(c => c && c.data);
    const changed = new Set();
    const frame = () => {
      charts().forEach((c, i) => { if (c && c.data !== last[i]) changed.add(i); });
      if (changed.size === ids.length) w.__bench.drawTimes.push(performance.now());
      else requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }, true);
}
"""


# The explorer runs in its own process, as `tyre-explorer serve` does (in this process the
# benchmark's own Playwright client would compete with it for the GIL). It answers on
# stdin: "charts" → {plot key: chart uuid} of the first tab, "timings" → its records.
SERVER = """
import json, sys, time
import viser._gui_api
import websockets.asyncio.server

# Probes of viser's own hand-offs (benchmark only): when the event loop starts handling a
# GUI update from the browser, and when it has written a message window to the socket.
received, written = [], []
_handle = viser._gui_api.GuiApi._handle_gui_updates
async def _probe_handle(self, client_id, message):
    received.append(time.perf_counter())
    return await _handle(self, client_id, message)
viser._gui_api.GuiApi._handle_gui_updates = _probe_handle
_send = websockets.asyncio.server.ServerConnection.send
async def _probe_send(self, message, *args, **kwargs):
    result = await _send(self, message, *args, **kwargs)
    written.append(time.perf_counter())
    return result
websockets.asyncio.server.ServerConnection.send = _probe_send

from explorer.app import DEFAULT_TYRE, ExplorerApp
app = ExplorerApp(sys.argv[1] if len(sys.argv) > 1 else DEFAULT_TYRE, port=0, verbose=False)
print(json.dumps({"url": app.url}), flush=True)
for line in sys.stdin:
    command = line.strip()
    if command == "charts":
        view = app.wait_for_tab()
        print(json.dumps({k: c.uuid for k, c in view.charts.charts.items()}), flush=True)
    elif command == "timings":
        print(json.dumps(app.timings.snapshot()), flush=True)
    elif command == "probes":
        print(json.dumps([received, written]), flush=True)
    elif command == "compare":  # a comparison tyre (B) drawn on every plot
        view = app.wait_for_tab()
        path = app.presets["mf52_205_60R15_car.tir"]
        view.session.load_comparison(path.read_bytes(), path.name)
        view.comparison.refresh()
        view.request_redraw()
        print(json.dumps({"ok": True}), flush=True)

    elif command == "quit":
        break
app.stop()
"""


class Server:
    def __init__(self, tyre: Path | None = None) -> None:
        self.process = subprocess.Popen(
            [sys.executable, "-c", SERVER, *([str(tyre)] if tyre else [])], cwd=ROOT,
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        self.url = self._read_json()["url"]

    def _read_json(self):
        while True:
            line = self.process.stdout.readline()
            if not line:
                raise RuntimeError("the explorer process ended")
            if line.startswith(("{", "[")):
                return json.loads(line)

    def ask(self, command: str):
        self.process.stdin.write(command + "\n")
        self.process.stdin.flush()
        return self._read_json()

    def close(self) -> None:
        if self.process.poll() is None:
            self.process.stdin.write("quit\n")
            self.process.stdin.flush()
            try:
                self.process.wait(10)
            except subprocess.TimeoutExpired:
                self.process.kill()


def _percentiles(values) -> tuple[float, float]:
    a = np.asarray(values, dtype=float)
    return float(np.percentile(a, 50)), float(np.percentile(a, 95))


def _measure(page, server, label: str, charts: list[str], *, key: str = "ArrowRight"):
    uuids = server.ask("charts")
    page.evaluate(WATCH_JS, [uuids[k] for k in charts])
    thumb = slider_thumb(page, label)
    thumb.focus()
    start = len(server.ask("timings"))
    e2e = []
    for _ in range(CHANGES):
        n_draw = page.evaluate("() => window.__bench.drawTimes.length")
        page.keyboard.press(key)  # one slider step per change
        page.wait_for_function(f"() => window.__bench.drawTimes.length > {n_draw}",
                               timeout=10_000)
        key_t = page.evaluate("() => window.__bench.keyTimes.at(-1)")
        draw_t = page.evaluate("() => window.__bench.drawTimes.at(-1)")
        e2e.append(draw_t - key_t)
        time.sleep(0.06)  # the browser sends at most one GUI update per 50 ms
    records = np.asarray(server.ask("timings")[start:]) * 1e3
    event, begin, computed, sent, cpu = records.T
    parts = {"waiting for the redraw": begin - event, "curves computed": computed - begin,
             "sending to viser": sent - computed, "CPU time of the redraw": cpu}
    received, written = (np.asarray(p) * 1e3 for p in server.ask("probes"))
    # viser's hand-offs around the measured span: browser message handled on the event
    # loop → callback running in the thread pool; data flushed → written to the socket.
    inbound = [e - received[received <= e].max() for e in event if (received <= e).any()]
    outbound = [written[written >= t].min() - t for t in sent if (written >= t).any()]
    handled = [s - received[received <= e].max() for e, s in zip(event, sent, strict=True)
               if (received <= e).any()]
    handoffs = {"event loop → callback": inbound, "flush → socket written": outbound,
                "browser message handled → data sent": handled}
    return sent - event, e2e, parts, handoffs


def _report(name: str, server, e2e, parts, handoffs) -> None:
    s50, s95 = _percentiles(server)
    e50, e95 = _percentiles(e2e)
    print(f"{name}")
    print(f"  server  event → data sent : p50 {s50:6.2f} ms  p95 {s95:6.2f} ms  "
          f"(target ≤ {SERVER_TARGET_MS:.0f} ms p95: {s95 / SERVER_TARGET_MS:.2f}× target, "
          f"{len(server)} redraws)")
    print("    of which " + ", ".join(
        f"{k} p50 {_percentiles(v)[0]:.2f} / p95 {_percentiles(v)[1]:.2f} ms"
        for k, v in parts.items()))
    print("    viser's hand-offs outside it: " + ", ".join(
        f"{k} p50 {_percentiles(v)[0]:.2f} / p95 {_percentiles(v)[1]:.2f} ms"
        for k, v in handoffs.items() if v))
    print(f"  browser key → redrawn    : p50 {e50:6.1f} ms  p95 {e95:6.1f} ms  "
          f"(target ≤ {E2E_TARGET_MS:.0f} ms p95: {e95 / E2E_TARGET_MS:.2f}× target, "
          f"{len(e2e)} changes)")


MF61_EXAMPLE = ROOT.parent / "shared" / "tyre-files" / "tir6" / \
    "mfeval_mf61_example_pressure_turnslip_crlf.tir"


def _run(tyre: Path | None) -> None:
    """Every measurement with ``tyre`` loaded (None: the explorer's default tyre)."""
    from playwright.sync_api import sync_playwright

    server = Server(tyre)
    try:
        with sync_playwright() as p:
            context, page = _open(p, server)
            forces = ["Fy_alpha", "Fx_kappa"]
            name = tyre.name if tyre else "the default tyre"
            print(f"GUI latency with {name}, {CHANGES} slider changes each, headless "
                  "Chromium (software WebGL), view 'Forces' (Fy–α and Fx–κ on screen); "
                  f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores\n")
            _report("Fz slider (operating point), default curves",
                    *_measure(page, server, "Fz (N)", forces))
            pressure = page.get_by_text("p (kPa)", exact=True).first
            has_pressure = pressure.count() > 0 and pressure.is_visible()
            if has_pressure:
                _report("p slider (inflation pressure), default curves",
                        *_measure(page, server, "p (kPa)", forces))
            page.get_by_role("tab", name="Scaling λ", exact=True).first.click()
            time.sleep(0.5)
            # λμy moves Fy only (α = 0: Fx does not see it), so only Fy–α is redrawn.
            _report("LMUY slider (scaling factor: Tyre.with_params + curves)",
                    *_measure(page, server, "λμy (LMUY)", ["Fy_alpha"], key="ArrowLeft"))
            page.get_by_role("tab", name="Inputs", exact=True).first.click()
            time.sleep(0.3)
            page.get_by_text("Load family").first.click()
            page.get_by_text("Camber family").first.click()
            time.sleep(1.0)
            _report("Fz slider with load and camber families on",
                    *_measure(page, server, "Fz (N)", forces, key="ArrowLeft"))
            if has_pressure:
                page.get_by_text("Pressure family").first.click()
                time.sleep(1.0)
                _report("p slider with load, camber and pressure families on",
                        *_measure(page, server, "p (kPa)", forces, key="ArrowLeft"))
                page.get_by_text("Pressure family").first.click()
            page.get_by_text("Load family").first.click()
            page.get_by_text("Camber family").first.click()
            server.ask("compare")
            time.sleep(1.0)
            _report("Fz slider with a comparison tyre (B) on every plot",
                    *_measure(page, server, "Fz (N)", forces))
            page.get_by_role("button", name="Sensitivity", exact=True).first.click()
            time.sleep(1.5)
            print("(the Sensitivity view: the fan is five evaluations of edited tyres; "
                  "the issue lets it follow within the browser budget)")
            _report("Fz slider on the Sensitivity view (fan of Fy–α for LMUY)",
                    *_measure(page, server, "Fz (N)", ["sens"], key="ArrowLeft"))
            context.close()
    finally:
        server.close()
    print()


def _run_b_and_fan(tyre: Path | None) -> None:
    """Issue 14's cases: a comparison tyre (B) on every plot and the Sensitivity view's
    fan, for the main curves (Fz and λμy sliders on the Forces view: server ≤ 5 ms p95,
    browser ≤ 150 ms p95) and for the fan itself (it may take the browser's budget). The
    fan is a plot of its own view: computed only while that view is on screen, so on the
    Forces view it costs the main curves nothing."""
    from playwright.sync_api import sync_playwright

    server = Server(tyre)
    try:
        with sync_playwright() as p:
            context, page = _open(p, server)
            forces = ["Fy_alpha", "Fx_kappa"]
            name = tyre.name if tyre else "the default tyre"
            print(f"GUI latency with a comparison tyre (B) and the sensitivity fan, {name}, "
                  f"{CHANGES} slider changes each; load average {os.getloadavg()[0]:.1f} on "
                  f"{os.cpu_count()} cores\n")
            server.ask("compare")
            time.sleep(1.0)
            # The fan was on screen once (its view opened and left): it is not computed
            # again for the main curves.
            page.get_by_role("button", name="Sensitivity", exact=True).first.click()
            time.sleep(1.5)
            page.get_by_role("button", name="Forces", exact=True).first.click()
            time.sleep(1.0)
            _report("B + fan: Fz slider, main curves (Forces view, B drawn)",
                    *_measure(page, server, "Fz (N)", forces))
            page.get_by_role("tab", name="Scaling λ", exact=True).first.click()
            time.sleep(0.5)
            _report("B + fan: LMUY slider, main curves (Forces view, B drawn)",
                    *_measure(page, server, "λμy (LMUY)", ["Fy_alpha"], key="ArrowLeft"))
            page.get_by_role("button", name="Sensitivity", exact=True).first.click()
            time.sleep(1.5)
            _report("B + fan: LMUY slider on the Sensitivity view (the fan follows)",
                    *_measure(page, server, "λμy (LMUY)", ["sens"], key="ArrowRight"))
            page.get_by_role("tab", name="Inputs", exact=True).first.click()
            time.sleep(0.5)
            _report("B + fan: Fz slider on the Sensitivity view (the fan follows)",
                    *_measure(page, server, "Fz (N)", ["sens"], key="ArrowLeft"))
            context.close()
    finally:
        server.close()
    print()


def _open(p, server):
    """A page on ``server``'s explorer, its first charts drawn."""
    context = launch_chromium(p, tempfile.mkdtemp(prefix="dte-bench-"))
    page = context.new_page()
    page.goto(server.url)
    page.wait_for_function(
        "() => Object.keys(window.__viserTestpoints?.uplots ?? {}).length >= 2",
        timeout=30_000)
    time.sleep(1.0)
    dismiss_notifications(page)
    return context, page


def _run_mf6x_next_to_mf52(mf6x_tyre: Path = MF61_EXAMPLE) -> None:
    """Issue 12's GUI targets with an MF-Tyre 6.x file loaded, next to the default 5.2
    tyre in the same run: the Fz slider with the default curves for both, then for the
    6.x file the Fz and p sliders with the pressure family on (three pressures of every
    curve). A summary says each case's p95 against the targets."""
    from playwright.sync_api import sync_playwright

    forces = ["Fy_alpha", "Fx_kappa"]
    rows: list[tuple[str, float, float, float]] = []

    def case(title: str, page, server, label: str, key: str = "ArrowRight") -> None:
        measured = _measure(page, server, label, forces, key=key)
        _report(title, *measured)
        rows.append((title, _percentiles(measured[0])[1], _percentiles(measured[1])[1],
                     _percentiles(measured[2]["CPU time of the redraw"])[0]))

    print(f"GUI latency, MF-Tyre 6.x ({mf6x_tyre.name}) next to MF-Tyre 5.2 (the default "
          f"tyre), {CHANGES} slider changes each, view 'Forces'; load average "
          f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores\n")
    for tyre in (None, mf6x_tyre):
        server = Server(tyre)
        try:
            with sync_playwright() as p:
                context, page = _open(p, server)
                name = "MF 5.2 (default tyre)" if tyre is None else "MF 6.x"
                case(f"{name}: Fz slider, default curves", page, server, "Fz (N)")
                if tyre is not None:
                    page.get_by_text("Pressure family").first.click()
                    time.sleep(1.0)
                    case(f"{name}: Fz slider, pressure family on", page, server, "Fz (N)",
                         "ArrowLeft")
                    case(f"{name}: p slider, pressure family on", page, server, "p (kPa)")
                context.close()
        finally:
            server.close()
    print(f"\nsummary (targets: server ≤ {SERVER_TARGET_MS:g} ms p95, browser ≤ "
          f"{E2E_TARGET_MS:g} ms p95; load average {os.getloadavg()[0]:.1f}):")
    for title, s95, e95, cpu50 in rows:
        verdict = ("met" if s95 <= SERVER_TARGET_MS and e95 <= E2E_TARGET_MS else "MISSED")
        print(f"  {title:40s} server p95 {s95:6.2f} ms, browser p95 {e95:6.1f} ms, "
              f"redraw CPU p50 {cpu50:5.2f} ms: {verdict}")


def main() -> int:
    if not CHROMIUM.exists():
        print(f"skipped: {CHROMIUM} is absent (make chromium)")
        return 0
    if sys.argv[1:2] == ["--mf6x"]:  # only issue 12's 6.x case (and 5.2 beside it)
        _run_mf6x_next_to_mf52(*(Path(a) for a in sys.argv[2:3]))
        return 0
    if sys.argv[1:2] == ["--b-and-fan"]:  # issue 14's cases only
        _run_b_and_fan(Path(sys.argv[2]) if len(sys.argv) > 2 else None)
        return 0
    tyres: list[Path | None] = [Path(a) for a in sys.argv[1:]]
    if not tyres:
        tyres = [None]
        if MF61_EXAMPLE.exists():
            tyres.append(MF61_EXAMPLE)
        else:
            print(f"(MF 6.x run skipped: {MF61_EXAMPLE} is absent)")
    for tyre in tyres:
        _run(tyre)
    _run_b_and_fan(tyres[0])
    return 0


if __name__ == "__main__":
    sys.exit(main())
