"""The "SWIFT 3-D" tab: inputs, playback, plots and export for one browser tab.

Threads, and why:
- viser runs GUI callbacks in a thread pool; a changed input only *requests* a run.
  Runs go through ``explorer.session.LatestOnly`` in a background thread, so a dragged
  slider starts at most one more run after the current one and the GUI never waits.
- One playback thread per tab sends frames at ``FPS``. viser merges node updates
  (newest value wins), so a slow browser shows the newest pose, never a backlog.
- ``self._lock`` guards the current run, scene and playback position.

Closing the view (its button, or leaving the tab: explorer.panels.swift) keeps what the
user set up (:class:`KeptView`: the inputs, layers, position, the run and the earlier
runs' traces); the next panel of the tab starts from it, without running again when the
tyre and road are the ones of the kept run.
"""

from __future__ import annotations

import logging
import math
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import cast

import numpy as np
from viser import uplot

from explorer.markup import md_text
from explorer.scene import layers as ly
from explorer.scene import overlays as ov
from explorer.scene import plots
from explorer.scene import poses as p
from explorer.scene import recording as rec
from explorer.scene import scene as sc
from explorer.scene.road_upload import read_uploaded_road
from explorer.scene.runs import (
    Prepared,
    RunInputs,
    make_road,
    patch_half_length,
    prepare,
    run_notes,
    slow_motion_factors,
)
from explorer.server_guard import set_upload_cap
from explorer.session import MAX_UPLOAD_BYTES, LatestOnly
from models.errors import TyreFileError
from models.swift.readings import READINGS

log = logging.getLogger(__name__)

FPS = 40.0  # frames aimed at while playing (issue 6: ≥ 30 sent); the scene now has a large
# canvas, which software WebGL redraws on every update: 40, not 60, leaves the browser time
PLOT_HZ = 8.0  # plot cursors and the side view: enough to follow, light on the link
SLIDER_HZ = 8.0  # the position slider while playing
CAMERA_ECHO_GRACE = 1.5  # s after setting the camera in which browser reports are stale
ROAD_CHOICES = {"Cleat": "cleat", "Plank": "plank", "Step": "step"}
SESSION_ROAD = "File: "  # + the road file's name: the tab's road (File tab)


def readings_markdown() -> str:
    """The SWIFT readings the manual leaves open (models.swift.readings), for the UI.

    The manual gives no equations of motion and no formula for some effects; the user
    should see what this implementation chose and what it leaves out.
    """
    lines = [f"- **{name}**: {text}" for name, text in READINGS.items()]
    return "Where the manual is silent, this SWIFT-Tyre 1.0 reads it as:\n\n" + "\n".join(lines)


def _session_road_label(road) -> str:
    return SESSION_ROAD + Path(str(getattr(road, "name", "road"))).name


def notes_markdown(notes) -> str:
    """The run's own notes (guards that acted, the increment used, contact lost)."""
    notes = [str(n) for n in notes or ()]
    if not notes:
        return ""
    return "**This run:**\n\n" + "\n".join(f"- {n}" for n in notes)


def _axis(label: str, *, side: int = 3, scale: str | None = None, size: int = 52):
    axis: dict = {"label": label, "side": side, "size": size}
    if scale is not None:
        axis["scale"] = scale
    if side == 1:
        axis["grid"] = {"show": False}
    return axis


def _line(label: str, color: str, *, scale: str = "y", width: float = 1.6,
          dash: tuple[float, ...] | None = None, points: bool = False,
          span_gaps: bool = True) -> uplot.Series:
    series: dict = {"label": label, "stroke": color, "width": width, "scale": scale,
                    "spanGaps": span_gaps}
    if dash:
        series["dash"] = dash
    if points:
        series.update(width=0, points={"show": True, "size": 9, "fill": color,
                                       "stroke": color})
    else:
        series["points"] = {"show": False}
    return cast(uplot.Series, series)  # built as a plain dict (a TypedDict's keys)


CURSOR = _line("now", "rgba(0,0,0,0.55)", width=1.2, dash=(4, 3))
X_SERIES: uplot.Series = {"label": "x [m]"}
FZ_RGB, FX_RGB, FY_RGB, W_RGB = (31, 111, 208), (208, 48, 48), (30, 158, 60), (31, 111, 208)
UNUSED: uplot.Series = {"label": "", "show": False, "points": {"show": False}}


def _rgba(rgb: tuple[int, int, int], alpha: float) -> str:
    return f"rgba({rgb[0]},{rgb[1]},{rgb[2]},{alpha})"


def _previous_series(labels: list[str], quantities: tuple[tuple[str, tuple], ...]
                     ) -> list[uplot.Series]:
    """Faint lines of the previous runs (newest first), one per quantity, labelled with
    what differed; unused slots hidden."""
    out: list[uplot.Series] = []
    for k in range(ov.MAX_PREVIOUS):
        for name, rgb in quantities:
            if k < len(labels):
                out.append(_line(f"{name}: {labels[k]}", _rgba(rgb, ov.PREVIOUS_ALPHA[k]),
                                 width=1.2))
            else:
                out.append(UNUSED)
    return out


def road_series(labels: list[str]) -> tuple[uplot.Series, ...]:
    return (X_SERIES, _line("road [mm]", "#777777"),
            _line("w [mm]", "#1f6fd0", width=2.0), _line("β [°]", "#e08a00", scale="deg"),
            *_previous_series(labels, (("w", W_RGB),)), CURSOR)


def force_series(labels: list[str], mf: bool) -> tuple[uplot.Series, ...]:
    mf_series = ([_line("MF steady Fz", _rgba(FZ_RGB, 0.9), width=1.4, dash=(8, 4)),
                  _line("MF steady Fx", _rgba(FX_RGB, 0.9), width=1.4, dash=(8, 4)),
                  _line("MF steady Fy", _rgba(FY_RGB, 0.9), width=1.4, dash=(8, 4))]
                 if mf else [UNUSED] * 3)
    return (X_SERIES, _line("Fz [kN]", "#1f6fd0", width=2.0),
            _line("Fx [kN]", "#d03030", width=2.0), _line("Fy [kN]", "#1e9e3c", width=1.6),
            *_previous_series(labels, (("Fz", FZ_RGB), ("Fx", FX_RGB))), *mf_series, CURSOR)


# The controls a closed view keeps (attribute names of SwiftPanel), in the order they are
# given back: the axle mode before the height or load it shows.
KEPT_CONTROLS = ("road_kind", "height", "length", "start", "speed", "axle_mode",
                 "axle_height", "load", "inertia", "distance", "slip_angle", "camber",
                 "rate", "exaggeration", "follow")


@dataclass
class KeptView:
    """What a closed SWIFT view leaves for the next one of its tab (:meth:`SwiftPanel.keep`)."""

    values: dict[str, object]  # KEPT_CONTROLS → value
    height_touched: bool
    layers: dict[str, bool]
    playing: bool
    t: float
    camera_preset: str
    previous: ov.PreviousRuns
    prepared: Prepared | None
    history: dict[str, np.ndarray] | None
    mf: tuple[float, float, float] | None
    made_of: tuple[object, object] | None  # (tyre, road file) the run was made with
    seconds: float  # what the kept run took


class SwiftPanel:
    """Everything SWIFT in one tab. Build it inside the tab's GUI container; ``kept``:
    what the tab's previous panel left (:class:`KeptView`), to start from."""

    def __init__(self, client, session, *, autoplay: bool = True,
                 kept: KeptView | None = None) -> None:
        self.client = client
        self.session = session
        self._lock = threading.RLock()
        self._prepared: Prepared | None = None
        self._scene: sc.SwiftScene | None = None
        self._t = 0.0
        self._playing = autoplay
        self._stop = threading.Event()
        self._wake = threading.Event()
        self._runs = LatestOnly()  # the newest inputs win; .pending: a newer run is due
        self._unrunnable: str | None = None  # why the last run was not possible (logged once)
        self._camera_set = False
        self._last_plot = 0.0
        self._last_slider = 0.0
        self._last_wheel_x: float | None = None
        self._look_ahead = 0.0  # look-at point ahead of the wheel centre [m]
        self._camera_pose = (np.zeros(3), np.zeros(3))  # (position, look_at) we last set
        self._camera_set_at = -math.inf
        self._camera_aspect = 1.0
        self._camera_preset = "side"  # or "closeup": what _set_camera frames
        self._layers = {layer.key: True for layer in ly.LAYERS}
        self._handles: list = []  # the panel's top-level GUI elements (for remove)
        self._previous = ov.PreviousRuns()
        self._overlay: dict[str, list[np.ndarray]] = {}
        self._series_labels: tuple | None = None
        self._history: dict[str, np.ndarray] = {}  # the run's plotted series (plots.history)
        self._mf: tuple[float, float, float] | None = None
        self._made_of: tuple[object, object] | None = None
        self.frames_sent = 0  # for the benchmark
        self.last_run_seconds = math.nan
        if kept is not None:
            self._layers.update(kept.layers)
            self._playing = kept.playing
            self._camera_preset = kept.camera_preset
            self._previous = kept.previous
        self._build_gui()
        if kept is not None:
            self._give_back(kept)
        self._unsubscribe = session.subscribe(lambda _s: self._on_session_change())
        self._thread = threading.Thread(target=self._playback_loop, daemon=True,
                                        name=f"swift-playback-{client.client_id}")
        self._thread.start()
        if not (kept is not None and self._resume(kept)):
            self.request_run()

    # -- GUI ----------------------------------------------------------------------------
    def _build_gui(self) -> None:
        gui = self.client.gui
        keep = self._handles.append
        self.status = gui.add_markdown("Simulating …")
        keep(self.status)
        # A full, striped (animated) bar while a run is under way.
        self.progress = gui.add_progress_bar(100.0, animated=True, visible=False)
        keep(self.progress)
        self.notes = gui.add_markdown("")
        keep(self.notes)

        with gui.add_folder("Key and layers") as folder:
            keep(folder)
            self.legend = gui.add_html(ly.legend_html())
            self.layer_boxes = {}
            for layer in ly.LAYERS:
                box = gui.add_checkbox(layer.label, initial_value=self._layers[layer.key],
                                       hint=f"Show or hide: {layer.meaning}")
                box.on_update(lambda e, key=layer.key: self._on_layer(key, e))
                self.layer_boxes[layer.key] = box

        with gui.add_folder("Playback") as folder:
            keep(folder)
            self.play_button = gui.add_button("Pause" if self._playing else "Play",
                                              hint="Play or pause the animation")
            self.play_button.on_click(lambda _e: self.set_playing(not self._playing))
            rates = slow_motion_factors()
            self.rate = gui.add_dropdown("Slow motion", tuple(rates), initial_value="1/20",
                                         hint="Playback speed as a fraction of real time")
            self.position = gui.add_slider("Position [m]", min=0.0, max=2.0, step=0.001,
                                           initial_value=0.0,
                                           hint="Wheel-centre position along the road")
            self.position.on_update(self._on_scrub)
            self.exaggeration = gui.add_slider(
                "Exaggeration ×", min=1.0, max=50.0, step=1.0, initial_value=5.0,
                hint="Belt displacements ρbx, ρbz, wind-up (and out-of-plane) drawn this "
                     "many times their size")
            self.exaggeration.on_update(lambda _e: self._redraw())
            self.follow = gui.add_checkbox("Camera follows wheel", initial_value=True)
            self.view_button = gui.add_button("Side view", hint="Reset the camera")
            self.view_button.on_click(lambda _e: self._set_camera("side"))
            self.closeup_button = gui.add_button(
                "Construction close-up",
                hint="From the side, close on the contact region: road, basic functions, "
                     "followers, effective plane and patch")
            self.closeup_button.on_click(lambda _e: self._set_camera("closeup"))

        with gui.add_folder("Road") as folder:
            keep(folder)
            options = list(ROAD_CHOICES)
            if self.session.road is not None:
                options.insert(0, _session_road_label(self.session.road))
            self.road_kind = gui.add_dropdown("Road", tuple(options),
                                              initial_value=options[0])
            self.height = gui.add_slider("Height [mm]", min=-50.0, max=50.0, step=1.0,
                                         initial_value=20.0,
                                         hint="Obstacle height (a step may go down)")
            self.length = gui.add_slider("Length [mm]", min=5.0, max=300.0, step=5.0,
                                         initial_value=50.0,
                                         hint="Cleat/plank length along the road")
            self.start = gui.add_slider("Position of obstacle [m]", min=0.3, max=1.7,
                                        step=0.05, initial_value=0.7)
            for handle in (self.road_kind, self.height, self.length, self.start):
                handle.on_update(self._on_input)
            self.road_upload = gui.add_upload_button(
                "Upload .rdf", mime_type="*/*",
                hint="A road file (TNO .rdf) of at most 5 MiB; it becomes the tab's road")
            set_upload_cap(self.road_upload, MAX_UPLOAD_BYTES)  # refused while it arrives
            self.road_upload.on_upload(self._on_road_upload)
            self._sync_road_controls()

        with gui.add_folder("Run") as folder:
            keep(folder)
            params = self.session.tyre.params
            fz0 = float(params.get("FNOMIN") or 4000.0)
            self.speed = gui.add_slider("Speed [m/s]", min=1.0, max=40.0, step=0.5,
                                        initial_value=10.0)
            self.axle_mode = gui.add_dropdown(
                "Axle", ("Fixed height", "Constant load"), initial_value="Fixed height",
                hint="Fixed height: the usual cleat test; constant load: the axle is "
                     "pressed down with the load through a soft suspension")
            r0 = float(params.get("UNLOADED_RADIUS") or 0.3)
            cz = float(params.get("VERTICAL_STIFFNESS") or 2e5)
            self.axle_height = gui.add_slider(
                "Axle height [mm]", min=round(1000 * (r0 - 3 * fz0 / cz)),
                max=round(1000 * r0), step=0.5, initial_value=round(1000 * (r0 - fz0 / cz), 1),
                hint="Until you move it: the height that carries FNOMIN in free rolling")
            self._height_touched = False
            self.load = gui.add_slider("Load [N]", min=round(0.2 * fz0), max=round(2.5 * fz0),
                                       step=50.0, initial_value=round(fz0), visible=False)
            self.inertia = gui.add_slider("Wheel inertia [kg m²]", min=0.1, max=5.0,
                                          step=0.05, initial_value=0.8,
                                          hint="Rim, hub and brake about the spin axis "
                                               "(the tyre's own I_AY part is added)")
            self.distance = gui.add_slider("Distance [m]", min=1.0, max=4.0, step=0.5,
                                           initial_value=2.0)
            self.slip_angle = gui.add_slider(
                "Slip angle [°]", min=-10.0, max=10.0, step=0.5, initial_value=0.0,
                hint="Side slip: lateral force Fy and the out-of-plane belt motion")
            self.camber = gui.add_slider("Camber [°]", min=-5.0, max=5.0, step=0.5,
                                         initial_value=0.0)
            for handle in (self.speed, self.axle_mode, self.axle_height, self.load,
                           self.inertia, self.distance, self.slip_angle, self.camber):
                handle.on_update(self._on_input)

        with gui.add_folder("Plots") as folder:
            keep(folder)
            self._build_plots()

        with gui.add_folder("Export", expand_by_default=False) as folder:
            keep(folder)
            self.csv_button = gui.add_button("Download CSV", hint="The run, every field, SI")
            self.csv_button.on_click(lambda e: self._download_csv())
            self.viser_button = gui.add_button(
                "Download .viser recording", hint="The passage over the obstacle, replayable "
                                                  "by viser's client")
            self.viser_button.on_click(lambda e: self._download_recording())
            self.save_button = gui.add_button(
                "Download replay page",
                hint="One zip: the .viser recording, a page that replays it and viser's "
                     "client; unzip and serve the folder with any static web server")
            self.save_button.on_click(lambda e: self._download_replay())
            self.export_note = gui.add_markdown("")

        with gui.add_folder("What this SWIFT assumes", expand_by_default=False) as folder:
            keep(folder)
            gui.add_markdown(readings_markdown())

    def _build_plots(self) -> None:
        gui = self.client.gui
        x = np.array([0.0, 1.0])
        z = np.zeros(2)
        x_scale = {"x": {"time": False, "auto": True}}
        self.plot_road = gui.add_uplot(
            (x, *[z] * (4 + ov.MAX_PREVIOUS)), road_series([]),
            title="Road height, effective height w and angle β",
            scales={**x_scale, "y": {"auto": True}, "deg": {"auto": True}},
            axes=(_axis("x [m]", side=2), _axis("mm"), _axis("°", side=1, scale="deg")),
            aspect=1.6)
        self.plot_forces = gui.add_uplot(
            (x, *[z] * (7 + 2 * ov.MAX_PREVIOUS)), force_series([], False),
            title="Forces on the tyre (faint: earlier runs; dashed: MF steady state on "
                  "the level stretches)", scales={**x_scale, "y": {"auto": True}},
            axes=(_axis("x [m]", side=2), _axis("kN")), aspect=1.6)
        self.plot_spin = gui.add_uplot(
            (x, z, z),
            (X_SERIES, _line("Δω [rad/s]", "#2a9d4a", width=2.0), CURSOR),
            title="Rim spin fluctuation Ω − Ω(0)", scales={**x_scale, "y": {"auto": True}},
            axes=(_axis("x [m]", side=2), _axis("rad/s")), aspect=1.6)
        even, odd = (ly.css(c) for c in ly.BASIC_FUNCTION_COLORS)
        self.plot_side = gui.add_uplot(
            (x, z, z, z, z, z, z, z, z),
            (X_SERIES, _line("road", "#555555", width=2.0),
             _line("sampled", ly.css(ly.SAMPLED_ROAD_COLOR), dash=(3, 3)),
             _line("basic curve", sc_color(sc.BASIC_CURVE_COLOR), width=2.0),
             _line("effective plane", sc_color(sc.PLANE_COLOR), width=3.0),
             _line("followers", sc_color(sc.FOLLOWER_COLOR), points=True),
             _line("tyre", "#222222", width=1.2),
             # one curve per step, alternating colours (as in 3-D); not spanned across
             # the gaps between steps (plots.side_view fills each within its range)
             _line("basic fn (steps 0, 2, …)", even, width=3.5, span_gaps=False),
             _line("basic fn (steps 1, 3, …)", odd, width=3.5, span_gaps=False)),
            title="Side view: road, basic functions and curve, followers, plane, tyre",
            scales={**x_scale, "y": {"auto": True}},
            axes=(_axis("from the wheel centre [m]", side=2), _axis("mm")), aspect=1.4)

    def _sync_road_controls(self) -> None:
        if hasattr(self, "axle_mode"):
            load_mode = self.axle_mode.value == "Constant load"
            self.load.visible = load_mode
            self.axle_height.visible = not load_mode
        kind = self.road_kind.value
        synthetic = not kind.startswith(SESSION_ROAD)
        self.height.visible = self.start.visible = synthetic
        self.length.visible = kind in ("Cleat", "Plank")

    # -- closing and opening again ---------------------------------------------------
    def keep(self) -> KeptView:
        """What the next panel of this tab starts from (taken before :meth:`remove`)."""
        with self._lock:
            values = {name: getattr(self, name).value for name in KEPT_CONTROLS}
            return KeptView(
                values=values, height_touched=self._height_touched, layers=dict(self._layers),
                playing=self._playing, t=self._t, camera_preset=self._camera_preset,
                previous=self._previous, prepared=self._prepared,
                history=self._history if self._prepared else None,
                mf=self._mf, made_of=self._made_of, seconds=self.last_run_seconds)

    def _give_back(self, kept: KeptView) -> None:
        """The kept controls' values (set from here: their callbacks ignore them)."""
        for name in KEPT_CONTROLS:
            handle, value = getattr(self, name), kept.values.get(name)
            if value is None:
                continue
            options = getattr(handle, "options", None)
            if options is not None and value not in options:
                continue  # e.g. the road file of the File tab has changed meanwhile
            minimum, maximum = getattr(handle, "min", None), getattr(handle, "max", None)
            if (minimum is not None and maximum is not None
                    and not minimum <= float(value) <= maximum):  # type: ignore[arg-type]
                continue  # another tyre's range
            handle.value = value
        self._height_touched = kept.height_touched
        self._sync_road_controls()
        self.play_button.label = "Pause" if self._playing else "Play"

    def _resume(self, kept: KeptView) -> bool:
        """Show the kept run again if it is still the run of these inputs on the tab's
        tyre and road (then no new run is made); False: a new run is needed (the kept
        one, if any, becomes an earlier run's trace)."""
        prepared = kept.prepared
        if prepared is None:
            return False
        same = (kept.made_of is not None and kept.made_of[0] is self.session.tyre
                and kept.made_of[1] is self.session.road and prepared.inputs == self.inputs())
        if not same:
            if kept.history is not None:
                self._previous.push(ov.Trace.of(prepared, kept.history))
            return False
        self.last_run_seconds = kept.seconds
        self._install(prepared, kept.mf, made_of=kept.made_of)
        with self._lock:
            self._t = min(max(kept.t, float(prepared.anim.t[0])), float(prepared.anim.t[-1]))
            self._show(self._t, plots_too=True)
        self.progress.visible = False
        self._describe(prepared)
        return True

    # -- inputs -> runs -----------------------------------------------------------------
    def inputs(self) -> RunInputs:
        kind = self.road_kind.value
        return RunInputs(
            road_kind="session" if kind.startswith(SESSION_ROAD) else ROAD_CHOICES[kind],
            obstacle_height=self.height.value / 1000.0,
            obstacle_length=self.length.value / 1000.0,
            obstacle_start=float(self.start.value), speed=float(self.speed.value),
            axle_mode="load" if self.axle_mode.value == "Constant load" else "height",
            axle_height=self.axle_height.value / 1000.0 if self._height_touched else None,
            load=float(self.load.value), wheel_inertia=float(self.inertia.value),
            slip_angle=math.radians(float(self.slip_angle.value)),
            camber=math.radians(float(self.camber.value)),
            distance=float(self.distance.value))

    def _on_input(self, event) -> None:
        if event.client is None:
            return  # set from Python, not by the user
        if event.target is self.axle_height:
            self._height_touched = True
        self._sync_road_controls()
        self.request_run()

    def _on_session_change(self) -> None:
        has_road = self.session.road is not None
        label = _session_road_label(self.session.road) if has_road else None
        options = ([label] if has_road else []) + list(ROAD_CHOICES)
        if tuple(options) != tuple(self.road_kind.options):
            was_file = self.road_kind.value.startswith(SESSION_ROAD)
            self.road_kind.options = tuple(options)
            if has_road and (was_file or self.road_kind.value not in options):
                self.road_kind.value = label  # a new road file is shown at once
            self._sync_road_controls()
        self.request_run()

    def request_run(self) -> None:
        """Re-simulate with the current inputs in the background (latest wins)."""
        if self._stop.is_set():
            return
        inputs = self.inputs()
        tyre, road = self.session.tyre, self.session.road
        self.progress.visible = True
        self.status.content = "Simulating …"
        threading.Thread(target=self._runs.submit, args=(lambda: self._run(tyre, road, inputs),),
                         daemon=True, name="swift-run").start()

    def _run(self, tyre, road_file, inputs: RunInputs) -> None:
        if self._stop.is_set():
            return
        started = time.perf_counter()
        try:
            road = make_road(inputs, road_file)
            prepared = prepare(tyre, road, inputs)
            mf = ov.mf_steady_state(tyre, prepared.run.data, speed=inputs.speed,
                                    slip_angle=inputs.slip_angle, camber=inputs.camber)
        except TyreFileError as exc:  # e.g. a tyre without rigid-ring data: said in the tab
            # Once per reason, not on every change while the tyre stays unrunnable.
            log_once = log.warning if str(exc) != self._unrunnable else log.debug
            log_once("SWIFT run not possible: %s", exc)
            self._unrunnable = str(exc)
            self.status.content = (f"**No SWIFT run:** {md_text(exc)}. The scene below is the last "
                                   "run's; load a SWIFT-Tyre file to run again.")
            self.progress.visible = False
            self.set_playing(False)
            return
        except Exception as exc:  # shown to the user; the previous run stays on screen
            log.exception("SWIFT run failed")
            self.status.content = f"**Run failed:** {md_text(exc)}"
            self.progress.visible = False
            return
        self._unrunnable = None
        self.last_run_seconds = time.perf_counter() - started
        if self._stop.is_set():
            return  # the tab closed while this ran
        self._install(prepared, mf, made_of=(tyre, road_file))
        if self._runs.pending:
            return  # a newer run follows at once: keep the indicator up
        self.progress.visible = False
        self._describe(prepared)

    def _describe(self, prepared: Prepared) -> None:
        """The run's status line and notes in the tab."""
        inputs = prepared.inputs
        self.notes.content = notes_markdown(run_notes(prepared.run))
        d = prepared.anim.data
        self.status.content = (
            f"**{md_text(prepared.road_name)}** at {inputs.speed:g} m/s, road sampled every "
            f"{prepared.run.increment:g} m — {len(d)} samples over "
            f"{prepared.anim.duration:.3f} s, simulated in {self.last_run_seconds:.2f} s. "
            f"Peak Fz {d['Fz'].max() / 1000:.2f} kN, Fx {d['Fx'].min() / 1000:+.2f} … "
            f"{d['Fx'].max() / 1000:+.2f} kN.")

    def _install(self, prepared: Prepared, mf: tuple[float, float, float] | None = None,
                 *, made_of: tuple[object, object] | None = None) -> None:
        """Make a finished run the current one: scene, plots, position range; ``mf``:
        the Magic Formula's steady state (Fz, Fx, Fy) at the run's start; ``made_of``:
        the (tyre, road file) it was run with."""
        with self._lock:
            if self._stop.is_set():
                return  # the view was closed meanwhile
            old = self._prepared
            self._prepared = prepared
            self._mf, self._made_of = mf, made_of
            scene = self._scene
            if scene is None or scene.dims != prepared.dims:
                if scene is not None:
                    scene.remove()
                scene = sc.SwiftScene(self.client.scene, prepared.dims, prepared.road_x,
                                      prepared.road_z, plane_length=prepared.plane_length)
                self._scene = scene
                for key, on in self._layers.items():
                    if not on:
                        scene.set_layer(key, False)
                scene.set_basic_curves(*prepared.overview())
            else:
                if (old is None or not np.array_equal(old.road_x, prepared.road_x)
                        or not np.array_equal(old.road_z, prepared.road_z)):
                    scene.set_road(prepared.road_x, prepared.road_z)
                scene.set_basic_curves(*prepared.overview())
                scene.set_plane_length(prepared.plane_length)
            anim = prepared.anim
            # Keep the wheel where it was along the road, if the new run gets there.
            x_now = None if old is None else old.anim.sample(self._t)["x"]
            if x_now is not None and anim.x[0] <= x_now <= anim.x[-1]:
                self._t = anim.time_at_distance(x_now)
            else:
                self._t = float(anim.t[0])
            if old is not None:
                self._previous.push(ov.Trace.of(old, self._history))
            self._history = plots.history(anim)
            self._set_overlays(prepared, mf)
            self._set_plot_ranges(prepared)
            rig = getattr(prepared.run, "rig", None)
            if rig is not None and prepared.inputs.axle_mode == "height":
                self.axle_height.value = round(1000.0 * float(rig.height), 1)
            self.position.min = float(np.floor(anim.x[0] * 100) / 100)
            self.position.max = float(np.ceil(anim.x[-1] * 100) / 100)
            self._show(self._t, plots_too=True)
            if not self._camera_set:
                self._set_camera()
        self._wake.set()

    # -- playback ----------------------------------------------------------------------
    def set_playing(self, playing: bool) -> None:
        self._playing = playing
        self.play_button.label = "Pause" if playing else "Play"
        if playing:
            self._wake.set()

    def _on_scrub(self, event) -> None:
        if event.client is None:
            return
        with self._lock:
            if self._prepared is None:
                return
            if self._playing:
                self.set_playing(False)
            self._t = self._prepared.anim.time_at_distance(float(self.position.value))
            self._show(self._t, plots_too=True, echo_position=False)

    def _redraw(self) -> None:
        with self._lock:
            if self._prepared is not None:
                self._show(self._t, plots_too=True)

    def show_time(self, t: float) -> None:
        """Jump to time t of the run (pauses nothing; used by tests and the scrubber)."""
        with self._lock:
            self._t = t
            self._show(t, plots_too=True)

    def _playback_loop(self) -> None:
        period = 1.0 / FPS
        last = time.perf_counter()
        while not self._stop.is_set():
            if self._prepared is not None and (not self._camera_set
                                               or self._canvas_reshaped()):
                self._set_camera()
            if not self._playing or self._prepared is None:
                self._wake.wait(0.25 if self._camera_set else 0.05)
                self._wake.clear()
                last = time.perf_counter()
                continue
            now = time.perf_counter()
            try:
                with self._lock:
                    prepared = self._prepared
                    anim = prepared.anim
                    rate = slow_motion_factors().get(self.rate.value, 0.05)
                    self._t += (now - last) * rate
                    if self._t > anim.t[-1]:
                        self._t = float(anim.t[0])  # loop
                    self._show(self._t)
            except Exception:  # the tab went away, or a handle was removed under us
                if self._stop.is_set():
                    return
                log.exception("SWIFT playback frame failed")
                time.sleep(0.5)
            last = now
            delay = period - (time.perf_counter() - now)
            if delay > 0:
                self._stop.wait(delay)

    def _show(self, t: float, *, plots_too: bool = False, echo_position: bool = True) -> None:
        """Draw instant t (caller holds the lock)."""
        prepared, scene = self._prepared, self._scene
        if prepared is None or scene is None:
            return
        sample, construction, state = prepared.frame(t, float(self.exaggeration.value))
        with self.client.atomic():
            scene.update(state, half_length=patch_half_length(sample))
            self._follow(sample)
        self.frames_sent += 1
        now = time.perf_counter()
        if echo_position and (plots_too or now - self._last_slider > 1.0 / SLIDER_HZ):
            self._last_slider = now
            self.position.value = round(sample["x"], 3)
        if plots_too or now - self._last_plot > 1.0 / PLOT_HZ:
            self._last_plot = now
            self._update_plots(prepared, sample, construction, state)

    def _follow(self, sample: p.Sample) -> None:
        """Keep the look-at point on the wheel, and the user's orbit (direction and
        distance, position − look_at) as it is: that offset does not change when the
        camera is translated, so a camera report arriving late cannot make it drift."""
        x = sample["x"]
        last, self._last_wheel_x = self._last_wheel_x, x
        if not self.follow.value or last is None or not self._camera_set or abs(x - last) < 1e-6:
            return
        camera = self.client.camera
        if time.perf_counter() - self._camera_set_at < CAMERA_ECHO_GRACE:
            # The browser may still report the camera it had before ours arrived.
            look_at, offset = self._camera_pose[1], self._camera_pose[0] - self._camera_pose[1]
        else:
            look_at = np.asarray(camera.look_at, dtype=float)
            offset = np.asarray(camera.position, dtype=float) - look_at
        target = np.array([x + self._look_ahead, look_at[1], look_at[2]])
        camera.position = target + offset
        camera.look_at = target

    def _camera_known(self) -> bool:
        """Whether the browser has reported its camera (setting it earlier goes wrong)."""
        try:
            return self.client.camera.update_timestamp > 0.0
        except AssertionError:
            return False

    def _canvas_reshaped(self) -> bool:
        """The canvas changed shape (a panel docked or resized) since the view was set:
        the framing depends on it, so the side view is set again."""
        if not self._camera_known():
            return False
        aspect = self.client.camera.aspect
        return abs(aspect / self._camera_aspect - 1.0) > 0.15

    def _set_camera(self, preset: str | None = None) -> None:
        """Frame the preset view ("side": the whole tyre; "closeup": the construction)."""
        if preset is not None:
            self._camera_preset = preset
        if not self._camera_known():
            return  # the playback loop tries again
        with self._lock:
            prepared = self._prepared
            if prepared is None:
                return
            s = prepared.anim.sample(self._t)
            aspect = self.client.camera.aspect
            self._camera_aspect = aspect
            if self._camera_preset == "closeup":
                position, look_at = sc.closeup_camera(
                    prepared.dims, s["x"] + s["rho_bx"], float(s["w"]),
                    prepared.plane_length, aspect=aspect)
            else:
                position, look_at = sc.side_view_camera(prepared.dims, s["x"], s.axle_z,
                                                        aspect=aspect)
            self._last_wheel_x = s["x"]
            self._look_ahead = float(look_at[0] - s["x"])
        camera = self.client.camera
        camera.fov = sc.CAMERA_FOV
        camera.up_direction = (0.0, 0.0, 1.0)
        camera.position = position
        camera.look_at = look_at
        self._camera_pose = (np.asarray(position), np.asarray(look_at))
        self._camera_set_at = time.perf_counter()
        self._camera_set = True

    def _set_overlays(self, prepared: Prepared, mf) -> None:
        """The previous runs on this run's grid, and the MF steady state on the level
        stretches; the series' labels say what each earlier run differed in."""
        h = self._history
        current = ov.Trace.of(prepared, h)
        previous = list(self._previous)
        labels = [ov.difference(trace, current) for trace in previous]
        on_grid = [trace.on(h["x"]) for trace in previous]
        blank = np.full(h["x"].shape, np.nan)
        pad = ov.MAX_PREVIOUS - len(previous)
        self._overlay["w"] = [g["w_mm"] for g in on_grid] + [blank] * pad
        self._overlay["forces"] = [v for g in on_grid for v in (g["Fz_kN"], g["Fx_kN"])] + (
            [blank, blank] * pad)
        level = h["level"]
        self._overlay["mf"] = ([np.where(level, value / 1000.0, np.nan) for value in mf]
                               if mf is not None else [blank] * 3)
        key = (tuple(labels), mf is not None)
        if key != self._series_labels:
            self._series_labels = key
            self.plot_road.series = road_series(labels)
            self.plot_forces.series = force_series(labels, mf is not None)

    def _set_plot_ranges(self, prepared: Prepared) -> None:
        """Fixed y ranges per run. uPlot's auto-range cannot skip the NaN gaps of the
        cursor and side-view series (it takes min/max over them and gets NaN)."""
        h = self._history
        # Static x ranges: viser keeps a chart's relative x zoom across data updates,
        # which drifts when the data's x range changes; a fixed range is left alone.
        x_run = {"time": False, "range": (float(h["x"][0]), float(h["x"][-1]))}
        r0 = prepared.dims.unloaded_radius
        x_side = {"time": False, "range": (-r0, r0)}
        self._ranges = {
            "road": plots.padded_range(h["road_mm"], h["w_mm"], *self._overlay["w"]),
            "forces": plots.padded_range(h["Fz_kN"], h["Fx_kN"], h["Fy_kN"],
                                         *self._overlay["forces"]),
            "spin": plots.padded_range(h["domega"]),
        }
        z = 1000.0 * prepared.road_z
        span = float(np.ptp(z))
        self._side_top = float(z.max()) + max(8.0, 0.8 * span)
        self._ranges["side"] = (float(z.min()) - max(3.0, 0.15 * span), self._side_top)
        for plot, key, x_scale, extra in (
                (self.plot_road, "road", x_run, {"deg": {"auto": True}}),
                (self.plot_forces, "forces", x_run, {}),
                (self.plot_spin, "spin", x_run, {}),
                (self.plot_side, "side", x_side, {})):
            plot.scales = {"x": x_scale, "y": {"auto": False, "range": self._ranges[key]},
                           **extra}

    def _update_plots(self, prepared: Prepared, sample: p.Sample,
                      construction: p.ConstructionView, state: p.FrameState) -> None:
        h, x, r = self._history, sample["x"], self._ranges
        o = self._overlay
        self.plot_road.data = plots.with_cursor(
            h["x"], [h["road_mm"], h["w_mm"], h["beta_deg"], *o["w"]], x, *r["road"])
        self.plot_forces.data = plots.with_cursor(
            h["x"], [h["Fz_kN"], h["Fx_kN"], h["Fy_kN"], *o["forces"], *o["mf"]], x,
            *r["forces"])
        self.plot_spin.data = plots.with_cursor(h["x"], [h["domega"]], x, *r["spin"])
        # True to scale here (no exaggeration): the belt centre is axle + ρ.
        belt = (sample["x"] + sample["rho_bx"], sample.axle_z + sample["rho_bz"])
        hidden = [key for key, on in self._layers.items() if not on]  # as in 3-D
        self.plot_side.data = plots.side_view(construction, belt,
                                              prepared.dims.unloaded_radius,
                                              top=self._side_top / 1000.0, origin=sample["x"],
                                              hidden=hidden)

    # -- export ------------------------------------------------------------------------
    def _current(self) -> Prepared | None:
        with self._lock:
            prepared = self._prepared
        if prepared is None:
            self.client.add_notification("Nothing to export", "No run has finished yet.",
                                         color="yellow", auto_close_seconds=4.0)
        return prepared

    def _download_csv(self) -> None:
        prepared = self._current()
        if prepared is None:
            return
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "swift_run.csv"
            prepared.run.to_csv(path)
            content = path.read_bytes()
        name = rec.safe_name(f"swift_{prepared.road_name}_{prepared.inputs.speed:g}mps")
        self.client.send_file_download(f"{name}.csv", content, save_immediately=True)

    def _recording(self, prepared: Prepared) -> bytes:
        rate = slow_motion_factors().get(self.rate.value, 0.05)
        self.export_note.content = "Recording …"
        data = rec.record(prepared, exaggeration=float(self.exaggeration.value), rate=rate)
        return data

    def _download_recording(self) -> None:
        prepared = self._current()
        if prepared is None:
            return
        data = self._recording(prepared)
        name = rec.safe_name(f"swift_{prepared.road_name}")
        self.client.send_file_download(f"{name}.viser", data, save_immediately=True)
        self.export_note.content = (
            f"`{name}.viser` ({len(data) / 1e6:.2f} MB). Replay it with **Save replay "
            "page**, or open viser's client with `?playbackPath=` pointing at it.")

    def _download_replay(self) -> None:
        """The recording and the page that replays it, as one zip sent to the browser
        (nothing is written on the server)."""
        prepared = self._current()
        if prepared is None:
            return
        rate = slow_motion_factors().get(self.rate.value, 0.05)
        data = self._recording(prepared)
        name = rec.safe_name(f"swift_{prepared.road_name}_{prepared.inputs.speed:g}mps")
        files = rec.replay_files(prepared, name, exaggeration=float(self.exaggeration.value),
                                 rate=rate, recording=data)
        archive = rec.replay_zip(files, name)
        self.client.send_file_download(f"{name}.zip", archive, save_immediately=True)
        self.export_note.content = (
            f"`{name}.zip` ({len(archive) / 1e6:.2f} MB): unzip it, serve the folder with "
            f"any static server, e.g. `python -m http.server -d {name}`, then open "
            f"`http://localhost:8000/{name}.html`.")

    # -- layers and roads ----------------------------------------------------------------
    def _on_layer(self, key: str, event) -> None:
        on = bool(event.target.value)
        with self._lock:
            self._layers[key] = on
            if self._scene is not None:
                self._scene.set_layer(key, on)
            if key in plots.SIDE_VIEW_LAYERS and self._prepared is not None:
                self._show(self._t, plots_too=True)  # the side view too, also when paused

    def _on_road_upload(self, event) -> None:
        """A road from the browser: read (size cap, then the reader) and made the tab's
        road; a bad file is one notification and the current road and run stay."""
        uploaded = event.target.value
        try:
            road = read_uploaded_road(uploaded.content, uploaded.name)
        except TyreFileError as exc:
            self.client.add_notification("Road not loaded", str(exc), color="red",
                                         auto_close_seconds=None)
            return
        except Exception as exc:  # not expected from the reader: said, and the road kept
            log.warning("road upload failed: %s: %s", type(exc).__name__, exc)
            self.client.add_notification(
                "Road not loaded", f"{Path(str(uploaded.name)).name}: {exc}", color="red",
                auto_close_seconds=None)
            return
        self.session.set_road(road)  # the panel follows (_on_session_change)
        self.client.add_notification("Road loaded", f"{road.name}: it is the tab's road now",
                                     color="blue", auto_close_seconds=2.5)

    # -- lifetime ----------------------------------------------------------------------
    def remove(self) -> None:
        """Stop, and take the panel's GUI and its 3-D scene off the page (the view is
        closed: nothing of it stays in the middle of the page)."""
        self.close()
        with self._lock:
            scene, self._scene = self._scene, None
            self._prepared = None
        if scene is not None:
            scene.remove()
        for handle in self._handles:
            try:
                handle.remove()
            except Exception:
                log.debug("removing a SWIFT GUI element failed", exc_info=True)
        self._handles.clear()

    def close(self) -> None:
        """Stop the playback thread and drop the subscription (on tab disconnect)."""
        self._stop.set()
        self._wake.set()
        try:
            self._unsubscribe()
        except Exception:
            log.debug("unsubscribe failed", exc_info=True)


def sc_color(rgb: tuple[int, int, int]) -> str:
    return "#{:02x}{:02x}{:02x}".format(*rgb)
