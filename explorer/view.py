"""The GUI of one browser tab: controls on the left, plots on the right, one Session.

Layout (1400×900 and up): the control panel is docked left (operating point, model,
scaling factors, parameter editor); a plot panel docked right holds the tabs Plots |
File | SWIFT 3-D. The Plots tab chooses its view (Forces, Moments, Combined, Camber &
load, Teaching) with buttons the server hears (explorer.plot_views), so each redraw
computes and sends the charts on screen only.

Every callback goes through :meth:`TabView.guard`: events that Python itself caused
(``event.client is None``: a value set from here) are ignored, and whatever a callback
raises becomes a notification in that tab, never a traceback in the log.

Where the redraw runs (one place: :meth:`TabView.request_redraw`): on viser's event
loop, the thread that reads the browser's messages and writes the plot data. The slider
callbacks run there too (``guard(..., on_loop=True)``: cheap state changes), so a slider
event is drawn and sent without passing through viser's thread pool; other callbacks
(uploads, model switches: slow) stay in the pool and only schedule the redraw. A redraw
requested while one is already scheduled is not scheduled again, so however many events
arrive, the next redraw draws the newest state once (no backlog). A redraw sends the
plot data first and leaves the text (readout, teaching, file info) to the loop's next
turn, so the socket gets the curves before the text is built. Measured with
tests/bench/gui_latency.py: handing each event to the pool and the data back to the
loop cost as much as the redraw itself on this 2-core machine (GIL hand-offs, thread
wake-ups).
"""

from __future__ import annotations

import asyncio
import functools
import importlib.util
import logging
import math
import threading
import time
from collections.abc import Callable
from pathlib import Path

from explorer.compute import CAMBER_FAMILY_DEG, CAMBER_FAMILY_WIDE_DEG, LOAD_FAMILY
from explorer.controls import TyreControls
from explorer.plot_views import DEFAULT_VIEW, VIEWS, PlotViews, button_labels
from explorer.plots import Charts
from explorer.session import MAX_UPLOAD_BYTES, Session
from explorer.teaching import fmt, teaching_markdown
from models.errors import TyreFileError
from models.schema import ModelKind, find

log = logging.getLogger(__name__)

CONTROL_WIDTH = 430  # px, the docked control panel
PLOT_WIDTH = 950  # px, the docked plot panel (the rest of a 1400 px window)
PLOT_WIDTH_WITH_SCENE = 560  # px, when the SWIFT 3-D scene needs the canvas
PAIR_ASPECT = 2.65  # two charts of this aspect fill the plot panel at 900 px height
TRIPLE_ASPECT = 4.2
CHART_ASPECTS = {  # width / height of each chart, by the view it is in (plot_views.VIEWS)
    "Fy_alpha": PAIR_ASPECT, "Fx_kappa": PAIR_ASPECT,
    "Mz_alpha": 3.3, "Mx_alpha": 4.6, "My_Vx": 4.6,
    "Fy_Fx": 1.3, "Gxa_alpha": TRIPLE_ASPECT, "Gyk_kappa": TRIPLE_ASPECT,
    "Fy_gamma": PAIR_ASPECT, "Re_Fz": PAIR_ASPECT,
    "teach_Fy": 2.1, "teach_t": TRIPLE_ASPECT,
}

USE_MODES = {  # dropdown label -> steady-state USE_MODE (Table 18); None: the file's
    "4: combined slip": 4,
    "3: all, not combined": 3,
    "2: Fy, Mx, Mz only": 2,
    "1: Fx, My only": 1,
    "0: Fz only": 0,
    "−4: combined, mirrored": -4,
    "−3: not combined, mirrored": -3,
    "−2: lateral only, mirrored": -2,
}
SLIDERS = (  # name, label, unit, hint
    ("alpha", "α (deg)", "deg", "Slip angle α (10); ISO: α > 0 gives Fy < 0"),
    ("kappa", "κ (–)", "", "Longitudinal slip κ (9); κ > 0 drives"),
    ("gamma", "γ (deg)", "deg", "Camber (inclination) angle γ"),
    ("Fz", "Fz (N)", "N", "Vertical load Fz"),
    ("Vx", "Vx (m/s)", "m/s", "Forward speed Vx (rolling resistance (84))"),
)
ANGLES = ("alpha", "gamma")


def _running_loop() -> asyncio.AbstractEventLoop | None:
    try:
        return asyncio.get_running_loop()
    except RuntimeError:
        return None


class Timings:
    """Server-side timestamps per redraw, for the latency benchmark (perf_counter s)."""

    def __init__(self, keep: int = 2000) -> None:
        self._lock = threading.Lock()
        # (event, redraw start, curves computed, data sent, CPU seconds of the redraw)
        self.records: list[tuple[float, float, float, float, float]] = []
        self._keep = keep

    def add(self, event: float, start: float, computed: float, sent: float,
            cpu: float) -> None:
        with self._lock:
            self.records.append((event, start, computed, sent, cpu))
            del self.records[: max(len(self.records) - self._keep, 0)]

    def snapshot(self) -> list[tuple[float, float, float, float, float]]:
        with self._lock:
            return list(self.records)


class TabView:
    """Builds and drives the GUI of one client (browser tab) around its own Session."""

    def __init__(self, client, session: Session, *, presets: dict[str, Path],
                 roads: dict[str, Path], timings: Timings | None = None) -> None:
        self.client = client
        self.session = session
        self.presets = presets
        self.roads = roads
        self.timings = timings
        self.gui_lock = threading.RLock()  # GUI structure changes and redraws
        self._event_time = 0.0
        # viser's event loop (a private attribute of viser 1.1.1's GuiApi; without it the
        # redraw runs in the calling thread, as before)
        self._loop: asyncio.AbstractEventLoop | None = getattr(client.gui, "_event_loop", None)
        self._redraw_lock = threading.Lock()
        self._redraw_pending = False
        self._last_tyre = None
        self._last_teaching = ""
        self._swift_panel = None
        self.charts = Charts()
        gui = client.gui
        with client.atomic():
            gui.configure_theme(control_width="large", show_share_button=False,
                                brand_color=(21, 101, 192), show_logo=False)
            gui.set_panel_label("Delft-Tyre Explorer")
            self._build_controls(gui)
            self._build_plots(gui)
            # Controls left, plots right: set_width sets a docked *region's* width, so the
            # two panels need regions of their own; viser keeps ≥ 120 px of 3-D canvas
            # between them (the SWIFT view widens it when opened).
            gui.main_panel.dock_left()
            gui.main_panel.set_width(CONTROL_WIDTH)
            self.plot_panel.dock_right()
            self.plot_panel.set_width(PLOT_WIDTH)
        self.request_redraw()

    # -- callbacks -----------------------------------------------------------------------
    def guard(self, fn: Callable, *, user_only: bool = True, on_loop: bool = False
              ) -> Callable:
        """Run a callback safely: notify instead of raising (see module docstring).

        ``on_loop``: run it on viser's event loop (an ``async`` callback for viser), for
        quick callbacks whose redraw should not wait for a thread hand-off.
        """

        def run(event) -> None:
            if user_only and getattr(event, "client", None) is None:
                return  # a value set from Python, not by the user
            self._event_time = time.perf_counter()
            try:
                fn(event)
            except TyreFileError as err:
                self.notify("Not applied", str(err), error=True)
            except (ValueError, TypeError, OverflowError) as err:
                self.notify("Not applied", str(err), error=True)
            except Exception as err:  # keep the server alive and the log clean
                log.error("%s failed: %s: %s", getattr(fn, "__name__", "callback"),
                          type(err).__name__, err)
                self.notify("Something went wrong", f"{type(err).__name__}: {err}", error=True)

        if on_loop and self._loop is not None:
            @functools.wraps(fn)
            async def on_loop_wrapper(event) -> None:
                run(event)

            return on_loop_wrapper
        return functools.wraps(fn)(run)

    def notify(self, title: str, body: str, *, error: bool = False) -> None:
        try:
            self.client.add_notification(
                title, body, color="red" if error else "blue",
                auto_close_seconds=None if error else 2.5)
        except Exception as err:  # the tab may be gone
            log.debug("notification failed: %s", err)

    def request_redraw(self) -> None:
        """Recompute and send every plot, on viser's event loop (see module docstring)."""
        loop = self._loop
        if loop is None:
            self.session.redraw.submit(self._render)
            return
        with self._redraw_lock:
            if self._redraw_pending:
                return  # the scheduled redraw will draw this change too
            self._redraw_pending = True
        try:
            if _running_loop() is loop:
                loop.call_soon(self._scheduled_redraw)
            else:
                loop.call_soon_threadsafe(self._scheduled_redraw)
        except RuntimeError:  # the loop is closed: the server is stopping
            with self._redraw_lock:
                self._redraw_pending = False

    def _scheduled_redraw(self) -> None:
        with self._redraw_lock:
            self._redraw_pending = False  # before the snapshot: later changes reschedule
        self.session.redraw.submit(self._render)

    # -- layout: controls ----------------------------------------------------------------
    def _build_controls(self, gui) -> None:
        self.header = gui.add_markdown("")
        self.readout = gui.add_markdown("")
        tabs = gui.add_tab_group()
        with tabs.add_tab("Inputs"):
            self._build_inputs(gui)
        self.tyre_controls = TyreControls(self, tabs.add_tab("Scaling λ"),
                                          tabs.add_tab("Parameters"))

    def _build_inputs(self, gui) -> None:
        s = self.session
        ranges = s.ranges()
        self.sliders = {}
        with gui.add_folder("Operating point"):
            for name, label, _unit, hint in SLIDERS:
                r = ranges[name]
                value = r.clamp(self._point_value(name))
                handle = gui.add_slider(label, min=r.lo, max=r.hi, step=r.step,
                                        initial_value=value, hint=hint)
                handle.on_update(self.guard(functools.partial(self._on_slider, name),
                                            on_loop=True))
                self.sliders[name] = handle
            self.beyond = gui.add_checkbox(
                "Beyond validity", initial_value=False,
                hint="Let the sliders go beyond the file's validity range (×1.5)")
            self.beyond.on_update(self.guard(self._on_beyond))
            self.limits = gui.add_checkbox(
                "Clip to validity", initial_value=True,
                hint="Clip κ, α, γ, Fz to the file's validity range before the formulas "
                     "(the manual's 'extreme input values'); off: extrapolate")
            self.limits.on_update(self.guard(self._on_limits))
            reset = gui.add_button("Straight running at Fz0", icon=None,
                                   hint="α = κ = γ = 0, Fz = FNOMIN, Vx = LONGVL")
            reset.on_click(self.guard(self._on_point_reset))
        with gui.add_folder("Model"):
            self.model_dropdown = gui.add_dropdown(
                "Model", options=s.model_labels(), initial_value=s.spec.label,
                hint="The file's model is detected; the models offered are those its "
                     "parameters may be evaluated as, which are not interchangeable")
            self.model_dropdown.on_update(self.guard(self._on_model))
            self.use_mode = gui.add_dropdown(
                "USE_MODE", options=[self._file_mode_label(), *USE_MODES],
                initial_value=self._file_mode_label(),
                hint="Table 18: which outputs, combined or not; negative mirrors the tyre")
            self.use_mode.on_update(self.guard(self._on_use_mode))
        with gui.add_folder("Families"):
            self.load_family = gui.add_checkbox(
                "Load family", initial_value=False,
                hint="Curves at " + ", ".join(f"{f:g}" for f in LOAD_FAMILY) + " × FNOMIN")
            self.load_family.on_update(self.guard(self._on_family))
            self.camber_family = gui.add_checkbox(
                "Camber family", initial_value=False,
                hint="Curves at γ = " + ", ".join(f"{g:+g}°" for g in CAMBER_FAMILY_DEG)
                     + " (" + ", ".join(f"{g:+g}°" for g in CAMBER_FAMILY_WIDE_DEG)
                     + " when the file's camber range reaches ±30°: motorcycle tyres)")
            self.camber_family.on_update(self.guard(self._on_family))
            gui.add_markdown("Drawn on Fy–α, Fx–κ, Mz–α, Mx–α and (loads) Fy–γ: the views "
                             "Forces, Moments and Camber & load.")
        gui.add_markdown(
            "<small>Plots: **solid** the tyre with its edits, **dashed** the file as "
            "loaded, **red dot** this operating point; families in colour. Axes of "
            "TYDEX W / ISO: α > 0 gives F<sub>y</sub> < 0, κ > 0 drives.</small>")

    def _file_mode_label(self) -> str:
        mode = self.session.tyre.use_mode
        steady = abs(mode) % 10 * (-1 if mode < 0 else 1)
        return f"file: {mode} → {steady}"

    # -- layout: plots -------------------------------------------------------------------
    def _build_plots(self, gui) -> None:
        curves = self.session.curves()
        plots = curves.plots
        panel = gui.add_panel()
        self.plot_panel = panel
        # Tabs of two or three plots each, so a tab's curves are seen at once at 1400×900.
        # One tab of plots whose view the server chooses (see explorer.plot_views); views
        # of two or three plots each, so a view's curves are seen at once at 1400×900.
        with panel.add_tab("Plots"):
            self.view_buttons = gui.add_button_group("View", button_labels(DEFAULT_VIEW))
            self.view_buttons.on_click(self.guard(self._on_view, on_loop=True))
            self.teaching = gui.add_markdown("", visible=False)
            members: dict[str, list] = {name: [] for name in VIEWS}
            members["Teaching"].append(self.teaching)
            for name, keys in VIEWS.items():
                for key in keys:
                    chart = self.charts.add(gui, plots[key], aspect=CHART_ASPECTS[key],
                                            visible=name == DEFAULT_VIEW)
                    members[name].append(chart.handle)
            self.views = PlotViews(members, DEFAULT_VIEW)
            self.views.apply()
        with panel.add_tab("File"):
            self._build_file_tab(gui)
        self.swift_tab = panel.add_tab("SWIFT 3-D")
        with self.swift_tab:
            self._build_swift_tab(gui)

    def _build_file_tab(self, gui) -> None:
        self.file_info = gui.add_markdown("")
        names = list(self.presets) or ["(no presets)"]
        current = Path(self.session.baseline.document.name).name
        self.preset = gui.add_dropdown("Preset tyre", options=names,
                                       initial_value=current if current in names else names[0])
        load = gui.add_button("Load preset")
        load.on_click(self.guard(self._on_load_preset))
        self.upload = gui.add_upload_button(
            "Upload .tir", mime_type="*/*",
            hint=f"A .tir file of at most {MAX_UPLOAD_BYTES // 2**20} MiB")
        self.upload.on_upload(self.guard(self._on_upload))
        download = gui.add_button("Download edited .tir",
                                  hint="The loaded file with only the edited values changed")
        download.on_click(self.guard(self._on_download))
        if self.roads:
            road_names = list(self.roads)
            road = self.session.road
            current_road = next((n for n, p in self.roads.items()
                                 if road is not None and Path(road.name).name == p.name),
                                road_names[0])
            self.road_dropdown = gui.add_dropdown("Road (SWIFT)", options=road_names,
                                                  initial_value=current_road)
            self.road_dropdown.on_update(self.guard(self._on_road))
        self.edits_md = gui.add_markdown("")

    def _build_swift_tab(self, gui) -> None:
        available = importlib.util.find_spec("explorer.scene.panel") is not None
        self.swift_note = gui.add_markdown("")
        self.swift_open = gui.add_button("Open the 3-D view", visible=False,
                                         hint="Builds the SWIFT scene and narrows the plots")
        self.swift_open.on_click(self.guard(self._on_swift_open))
        self.swift_wide = gui.add_checkbox(
            "Room for the 3-D scene", initial_value=False, visible=False,
            hint="Narrow the plot panel so the 3-D canvas beside it is large")
        self.swift_wide.on_update(self.guard(self._on_swift_room))
        self._swift_available = available
        self._update_swift_tab()

    def _update_swift_tab(self) -> None:
        is_swift = self.session.detected_model == ModelKind.SWIFT10
        if not self._swift_available:
            self.swift_note.content = "The SWIFT 3-D view is not installed."
        elif not is_swift:
            self.swift_note.content = (
                "SWIFT needs a SWIFT-Tyre file (PROPERTY_FILE_FORMAT = 'SWIFT-TYRE'); "
                f"**{self.session.baseline.document.name}** is {self.session.detected_model}.")
        elif self._swift_panel is None:
            self.swift_note.content = (
                "SWIFT-Tyre 1.0 rigid ring over the road of the File tab. The 3-D scene "
                "is built when opened (it slows the plots while on screen).")
        else:
            self.swift_note.content = ""
        self.swift_open.visible = (self._swift_available and is_swift
                                   and self._swift_panel is None)
        self.swift_wide.visible = self._swift_panel is not None

    # -- operating point -----------------------------------------------------------------
    def _point_value(self, name: str) -> float:
        value = getattr(self.session.point, name)
        return math.degrees(value) if name in ANGLES else value

    def _on_slider(self, name: str, event) -> None:
        r = self.session.ranges()[name]
        value = float(event.target.value)
        if not math.isfinite(value):
            raise ValueError(f"{name}: {value} is not a number")
        value = r.clamp(value)
        self.session.set_point(**{name: math.radians(value) if name in ANGLES else value})
        self.request_redraw()

    def _sync_sliders(self) -> None:
        """Slider ranges and values from the session (after beyond/limits/new tyre)."""
        ranges = self.session.ranges()
        point = {}
        for name, handle in self.sliders.items():
            r = ranges[name]
            value = r.clamp(self._point_value(name))
            handle.min, handle.max, handle.step = r.lo, r.hi, r.step
            handle.value = value
            point[name] = math.radians(value) if name in ANGLES else value
        self.session.set_point(**point)

    def _on_beyond(self, event) -> None:
        self.session.set_settings(beyond=bool(event.target.value))
        with self.gui_lock:
            self._sync_sliders()
        self.request_redraw()

    def _on_limits(self, event) -> None:
        self.session.set_settings(limits=bool(event.target.value))
        self.request_redraw()

    def _on_point_reset(self, _event) -> None:
        from explorer.session import default_point

        p = default_point(self.session.tyre)
        self.session.set_point(Fz=p.Fz, Vx=p.Vx, alpha=0.0, kappa=0.0, gamma=0.0)
        with self.gui_lock:
            self._sync_sliders()
        self.request_redraw()

    def _on_model(self, event) -> None:
        try:
            self.session.set_model(event.target.value)
        except Exception:
            self.model_dropdown.value = self.session.spec.label  # show what is evaluated
            raise
        self._tyre_changed(rebuild=True)
        tyre = self.session.tyre
        defaults = [w for w in tyre.warnings if "take their defaults" in w]
        note = ("" if tyre.model == self.session.detected_model else
                f"The file is {self.session.detected_model}: its parameters are not "
                "interchangeable with this model's. ")
        self.notify(f"Evaluated as {tyre.model}",
                    note + (f"{len(defaults)} section(s) with keys taking schema defaults "
                            "(File tab)." if defaults else ""))

    def _on_use_mode(self, event) -> None:
        self.session.set_settings(use_mode=USE_MODES.get(event.target.value))
        self.request_redraw()

    def _on_view(self, event) -> None:
        if self.views.select(str(event.target.value)):
            self.request_redraw()  # the redraw shows the view with its new data

    def _on_family(self, _event) -> None:
        self.session.set_settings(load_family=bool(self.load_family.value),
                                  camber_family=bool(self.camber_family.value))
        self.request_redraw()

    # -- file ----------------------------------------------------------------------------
    def _on_load_preset(self, _event) -> None:
        path = self.presets.get(self.preset.value)
        if path is None:
            raise ValueError("no preset chosen")
        warnings = self.session.load_path(path)
        self._tyre_changed(rebuild=True)
        self.notify("Loaded", f"{path.name}: {self.session.model}"
                    + (f", {len(warnings)} warning(s) (File tab)" if warnings else ""))

    def _on_upload(self, event) -> None:
        uploaded = event.target.value
        name = Path(str(uploaded.name or "upload.tir")).name
        warnings = self.session.load(bytes(uploaded.content), name)
        self._tyre_changed(rebuild=True)
        self.notify("Loaded", f"{name}: {self.session.model}"
                    + (f", {len(warnings)} warning(s) (File tab)" if warnings else ""))

    def _on_download(self, _event) -> None:
        self.client.send_file_download(self.session.export_name(), self.session.export(),
                                       save_immediately=True)

    def _on_road(self, event) -> None:
        from models.rdf import read_rdf

        path = self.roads.get(event.target.value)
        if path is None:
            raise ValueError("no road chosen")
        self.session.set_road(read_rdf(path))

    def _on_swift_open(self, _event) -> None:
        from explorer.scene.panel import SwiftPanel

        with self.gui_lock:
            if self._swift_panel is None:
                with self.swift_tab:
                    self._swift_panel = SwiftPanel(self.client, self.session)
                self.plot_panel.set_width(PLOT_WIDTH_WITH_SCENE)
                self.swift_wide.value = True
            self._update_swift_tab()

    def _on_swift_room(self, event) -> None:
        self.plot_panel.set_width(PLOT_WIDTH_WITH_SCENE if event.target.value else PLOT_WIDTH)

    def close(self) -> None:
        """The tab is gone: stop what runs on its behalf (the SWIFT playback thread)."""
        panel = self._swift_panel
        if panel is not None and hasattr(panel, "close"):
            try:
                panel.close()
            except Exception as err:
                log.debug("closing the SWIFT panel failed: %s", err)

    def _tyre_changed(self, *, rebuild: bool) -> None:
        """A new tyre or model: controls that depend on it are rebuilt."""
        with self.gui_lock, self.client.atomic():
            if rebuild:
                self.tyre_controls.build()
            self.model_dropdown.options = self.session.model_labels()
            self.model_dropdown.value = self.session.spec.label
            self.use_mode.options = [self._file_mode_label(), *USE_MODES]
            if self.session.settings.use_mode is None:
                self.use_mode.value = self._file_mode_label()
            self._sync_sliders()
            self._update_swift_tab()
        self.request_redraw()

    # -- drawing -------------------------------------------------------------------------
    def _render(self) -> None:
        try:
            self._draw()
        except Exception as err:  # e.g. the tab closed mid-redraw
            log.error("redraw failed: %s: %s", type(err).__name__, err)
            self.notify("Plots not updated", f"{type(err).__name__}: {err}", error=True)

    def _draw(self) -> None:
        """Compute the view's curves and send them; the text follows (see _draw_text)."""
        cpu_start = time.thread_time()  # a slow clock here (~50 µs): read outside the span
        start = time.perf_counter()
        event_time = self._event_time or start
        state = self.session.snapshot()
        views = self.views
        curves = self.session.curves(state, plots=views.plots)
        computed = time.perf_counter()
        switched = views.pending
        with self.gui_lock, self.client.atomic():
            self.charts.update(curves.plots)
            if switched:  # a new view: shown together with its fresh data and text
                views.apply()
                self.view_buttons.options = button_labels(views.current)
                self._draw_text(state, curves)
        self.client.flush()
        if self.timings is not None:
            self.timings.add(event_time, start, computed, time.perf_counter(),
                             time.thread_time() - cpu_start)
        if switched:
            return
        # On the event loop, the text waits for the loop's next turn, so that the plot
        # data just flushed is written to the socket first.
        if self._loop is not None and _running_loop() is self._loop:
            self._loop.call_soon(self._render_text, state, curves)
        else:
            self._render_text(state, curves)

    def _render_text(self, state, curves) -> None:
        try:
            with self.gui_lock, self.client.atomic():
                self._draw_text(state, curves)
            self.client.flush()
        except Exception as err:  # e.g. the tab closed meanwhile
            log.error("text update failed: %s: %s", type(err).__name__, err)

    def _draw_text(self, state, curves) -> None:
        """The readout, the teaching text and, for a new tyre, the header and file info
        (the caller holds the GUI lock and batches the messages)."""
        self.readout.content = self._readout(state, curves)
        if "teach_Fy" in curves.plots:  # the Teaching view (its point has every value)
            text = teaching_markdown(curves.point, self._point_text(state))
            if text != self._last_teaching:
                self.teaching.content = text
                self._last_teaching = text
        if state.tyre is not self._last_tyre:
            self._last_tyre = state.tyre
            self.header.content = self._header(state)
            self.file_info.content = self._file_info(state)
            self.edits_md.content = self._edits_table()

    def _point_text(self, state) -> str:
        p = state.point
        return (f"α = {math.degrees(p.alpha):.2f}°, κ = {p.kappa:.3f}, "
                f"γ = {math.degrees(p.gamma):.2f}°, Fz = {p.Fz:.0f} N, Vx = {p.Vx:.1f} m/s")

    def _header(self, state) -> str:
        tyre = state.tyre
        n = len(tyre.edits)
        edits = f" · **{n} edit{'s' if n != 1 else ''}**" if n else ""
        return (f"**{tyre.document.name}**  \n{tyre.model} · FNOMIN "
                f"{fmt(tyre.params.get('FNOMIN', math.nan))} N · R0 "
                f"{fmt(tyre.params.get('UNLOADED_RADIUS', math.nan) * 1000.0)} mm{edits}")

    def _readout(self, state, curves) -> str:
        p = curves.point
        cells = " | ".join(f"{fmt(p.get(k, math.nan), 4)}" for k in ("Fx", "Fy", "Mz", "Mx",
                                                                     "My"))
        table = ("| Fx (N) | Fy (N) | Mz (N·m) | Mx (N·m) | My (N·m) |\n"
                 "|---|---|---|---|---|\n| " + cells + " |")
        clipped = [name for name, on in curves.clipped.items() if on]
        if clipped:
            what = {"kappa": "κ", "alpha": "α", "gamma": "γ", "Fz_high": "Fz > FZMAX",
                    "Fz_low": "Fz < FZMIN", "lift_off": "lift-off (Fz ≤ 0)"}
            note = ("\n\n⚠ **Clipped to the validity range:** "
                    + ", ".join(what.get(c, c) for c in clipped))
        elif not state.settings.limits:
            note = "\n\nValidity limits off: extrapolating."
        else:
            note = ""
        return table + note

    def _file_info(self, state) -> str:
        tyre = state.tyre
        lines = [f"### {tyre.document.name}",
                 f"Detected model **{self.session.detected_model}**, evaluated as "
                 f"**{tyre.model}** · USE_MODE {tyre.use_mode} · FNOMIN "
                 f"{fmt(tyre.params.get('FNOMIN', math.nan))} N · R0 "
                 f"{fmt(tyre.params.get('UNLOADED_RADIUS', math.nan))} m"]
        warnings = tyre.warnings
        if warnings:
            lines.append(f"\n**{len(warnings)} note(s) on reading the file:**\n")
            lines += [f"- `{w}`" for w in warnings[:30]]
            if len(warnings) > 30:
                lines.append(f"- … and {len(warnings) - 30} more")
        return "\n".join(lines)

    def _edits_table(self) -> str:
        edits = self.session.edits()
        if not edits:
            return "**Edits:** none — the download is the file as loaded, byte for byte."
        rows = ["**Edits** (SI; the download changes only these values):", "",
                "| key | symbol | as loaded | now |", "|---|---|---|---|"]
        for key, old, new in edits:
            spec = find(key)
            rows.append(f"| `{key}` | {spec.symbol if spec else ''} | {fmt(old, 6)} | "
                        f"**{fmt(new, 6)}** |")
        return "\n".join(rows)
