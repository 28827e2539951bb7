"""The GUI of one browser tab: controls on the left, plots on the right, one Session.

Layout (1400×900 and up): the control panel is docked left (operating point, model,
scaling factors, parameter editor); a plot panel docked right holds the tabs Plots |
File | SWIFT 3-D. The Plots tab chooses its view (Forces, Moments, Combined, Camber &
load, Teaching) with buttons the server hears (explorer.plot_views), so each redraw
computes and sends the charts on screen only.

TabView is the wiring: each part of the tab is a panel of explorer.panels, built on
the Session and refreshed from its state (see that package's docstring); TabView owns
what they share (the guard, notifications, the redraw and its scheduling).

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
import logging
import threading
import time
from collections.abc import Callable
from pathlib import Path

from explorer.compute import PLOT_KEYS
from explorer.panels.comparison import ComparisonPanel
from explorer.panels.curves import CurvesPanel
from explorer.panels.data import DataPanel
from explorer.panels.file import FilePanel
from explorer.panels.fit import FitPanel
from explorer.panels.history import HistoryPanel
from explorer.panels.inputs import InputsPanel
from explorer.panels.layout import CONTROL_WIDTH, PLOT_WIDTH
from explorer.panels.persistence import TabKeyPanel, TabStore
from explorer.panels.summary import SummaryPanel
from explorer.panels.swift import TAB_LABEL, SwiftTab
from explorer.panels.tyre import TyreControls
from explorer.session import EditsLockedError, Session
from explorer.teaching import point_text
from models.errors import TyreFileError

log = logging.getLogger(__name__)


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
                 roads: dict[str, Path], timings: Timings | None = None,
                 loop: asyncio.AbstractEventLoop | None = None,
                 store: TabStore | None = None, data=None) -> None:
        self.client = client
        self.initial_data = data  # `serve --data`: its explorer.server_data.ServerData, or None
        self.session = session
        self.presets = presets
        self.roads = roads
        self.timings = timings
        self.store = store
        self.tab_key: TabKeyPanel | None = None
        self.gui_lock = threading.RLock()  # GUI structure changes and redraws
        self._event_time = 0.0
        # viser's event loop (ViserServer.get_event_loop(); without it the redraw runs in
        # the session's redraw thread)
        self._loop = loop
        self._redraw_lock = threading.Lock()
        self._redraw_pending = False
        self._last_tyre = None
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

    # -- the panels ----------------------------------------------------------------------
    def _build_controls(self, gui) -> None:
        self.summary = SummaryPanel(self, gui)
        self.history = HistoryPanel(self, gui)
        tabs = gui.add_tab_group()
        with tabs.add_tab("Inputs"):
            self.inputs = InputsPanel(self, gui)
        self.tyre_controls = TyreControls(self, tabs.add_tab("Scaling λ"),
                                          tabs.add_tab("Parameters"))
        if self.store is not None:  # edits survive a reload (explorer.panels.persistence)
            self.tab_key = TabKeyPanel(self, gui, self.store)

    def _build_plots(self, gui) -> None:
        plots = self.session.curves(plots=PLOT_KEYS).plots
        self.plot_panel = gui.add_panel()
        # One tab of plots whose view the server chooses (see explorer.plot_views); views
        # of two or three plots each, so a view's curves are seen at once at 1400×900.
        with self.plot_panel.add_tab("Plots"):
            self.curves_panel = CurvesPanel(self, gui, plots)
        with self.plot_panel.add_tab("File"):
            self.file_panel = FilePanel(self, gui)
            self.comparison = ComparisonPanel(self, gui)
        with self.plot_panel.add_tab("Data"):
            self.data_panel = DataPanel(self, gui, initial=self.initial_data)
            self.fit_panel = FitPanel(self, gui, self.data_panel)
            self.fit_panel.data_changed()
        swift_tab = self.plot_panel.add_tab(TAB_LABEL)
        with swift_tab:
            self.swift = SwiftTab(self, gui, swift_tab, self.plot_panel)

    @property
    def charts(self):
        """The charts by plot key (explorer.plots.Charts)."""
        return self.curves_panel.charts

    @property
    def views(self):
        """The plot views (explorer.plot_views.PlotViews)."""
        return self.curves_panel.views

    @property
    def _swift_panel(self):
        """The SWIFT 3-D scene panel once opened, else None (tests, benchmarks)."""
        return self.swift.scene_panel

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
            except EditsLockedError as err:  # a fit runs: the controls show its values again
                self.notify("Not applied", str(err), error=True)
                self.edits_changed()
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

    def tyre_changed(self, *, rebuild: bool) -> None:
        """A new tyre or model: controls that depend on it are rebuilt."""
        with self.gui_lock, self.client.atomic():
            if rebuild:
                self.tyre_controls.build()
            self.inputs.refresh()
            self.curves_panel.sensitivity.refresh()
            self.swift.refresh()
        self.request_redraw()

    def edits_changed(self) -> None:
        """The edit set changed from outside the λ and parameter controls (undo, redo):
        they show the session's values again, and the plots follow."""
        with self.gui_lock, self.client.atomic():
            self.tyre_controls.set_lambda_values()
            self.tyre_controls.show_selected_param()
        self.request_redraw()

    def restore(self, session: Session, view_name: str) -> None:
        """A reloaded tab: take the state it left and show it in every control."""
        from explorer.panels.inputs import USE_MODES

        self.session.adopt(session)
        s = self.session
        settings = s.settings
        self.tyre_changed(rebuild=True)  # λ, parameters, model, sliders, sensitivity keys
        with self.gui_lock, self.client.atomic():
            inputs = self.inputs
            inputs.beyond.value, inputs.limits.value = settings.beyond, settings.limits
            inputs.load_family.value = settings.load_family
            inputs.camber_family.value = settings.camber_family
            label = next((k for k, v in USE_MODES.items() if v == settings.use_mode), None)
            if label is not None:
                inputs.use_mode.value = label
            name = Path(s.baseline.document.name).name
            self.file_panel.show_loaded(name, uploaded=name not in self.presets)
            self.comparison.refresh()
            self.curves_panel.restore(settings)
            self.views.select(view_name)
        s.set_settings(sensitivity_key=settings.sensitivity_key,
                       sensitivity_plot=settings.sensitivity_plot)  # refresh() reset them
        self.request_redraw()
        self.notify("Restored", f"{name}: {len(s.edits())} edit(s), the operating point "
                    "and the view of this tab before the reload")

    def close(self) -> None:
        """The tab is gone: stop what runs on its behalf (SWIFT playback, a fit) and
        keep its state under its key (a reload gets it back)."""
        self.swift.close()
        self.fit_panel.close()
        self.data_panel.close()
        if self.tab_key is not None:
            self.tab_key.close()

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
        panel = self.curves_panel
        # The edited tyre's curves first: the baseline and comparison (B) may follow (they
        # are those of the previous point, as long as its sweeps are the same; see
        # Session.curves), so a slider moved with B on costs one evaluation here.
        curves = self.session.curves(state, plots=panel.plots, follow=True)
        computed = time.perf_counter()
        with self.gui_lock, self.client.atomic():
            switched = panel.update(curves)
            if switched and curves.complete:  # a new view: with its data and text
                self._draw_text(state, curves)
        self.client.flush()
        if self.timings is not None:
            self.timings.add(event_time, start, computed, time.perf_counter(),
                             time.thread_time() - cpu_start)
        if not curves.complete:  # the complete set next, then the text
            if self._loop is not None and _running_loop() is self._loop:
                self._loop.call_soon(self._render_complete, state)
            else:
                self._render_complete(state)
            return
        if switched:
            return
        # On the event loop, the text waits for the loop's next turn, so that the plot
        # data just flushed is written to the socket first.
        if self._loop is not None and _running_loop() is self._loop:
            self._loop.call_soon(self._render_text, state, curves)
        else:
            self._render_text(state, curves)

    def _render_complete(self, state) -> None:
        """After a fast redraw (complete=False): the baseline and comparison for the
        point too, then the text, unless a newer change is drawn anyway."""
        try:
            if self.session.snapshot().version != state.version:
                return  # a newer redraw is coming (it completes itself)
            curves = self.session.curves(state, plots=self.curves_panel.plots)
            with self.gui_lock, self.client.atomic():
                self.curves_panel.update(curves)
                self._draw_text(state, curves)
            self.client.flush()
        except Exception as err:  # e.g. the tab closed meanwhile
            log.error("redraw failed: %s: %s", type(err).__name__, err)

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
        new_tyre = state.tyre is not self._last_tyre
        self.summary.draw_text(state, curves, new_tyre=new_tyre)
        self.curves_panel.draw_text(curves, point_text(state), state.tyre.params)
        self.history.draw_text()
        self.data_panel.draw_text(state)
        if new_tyre:
            self._last_tyre = state.tyre
            self.file_panel.draw_text(state)
