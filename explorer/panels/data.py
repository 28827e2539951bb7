"""The Data tab: measured data (upload or ``serve --data PATH``), its summary, the measured
points of the group nearest the operating point against the model at the measured inputs,
the residuals (measured − model) and the RMS / normalised RMS per channel.

The tab keeps its data set (per browser tab, like the Session's tyre); its charts follow
every redraw (``draw_text``): the model is evaluated at the measured inputs of the group on
screen (at most ``2 × SHOWN_POINTS`` of them, evenly taken; one evaluation), so tuning a λ
by eye has a score. The whole data set is scored once a drag stops (``ALL_DATA_DELAY``
without a redraw) when it has at most ``ALL_DATA_LIVE`` rows, else on "Score all data".
"""

from __future__ import annotations

import logging
import math
import threading
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from explorer.markup import md_code, md_text
from explorer.server_data import ServerData
from explorer.server_guard import set_upload_cap
from models.errors import TyreFileError

if TYPE_CHECKING:
    from explorer.panels.data_overlay import GroupOverlay
    from models.measured import MeasuredData, Sweeps
    from models.measured.sweeps import Group, Support

log = logging.getLogger(__name__)

DATA_UPLOAD_BYTES = 64 * 2**20   # the data upload's own cap (a .tir upload has 5 MiB)
SHOWN_POINTS = 1500              # measured points drawn per chart
ALL_DATA_LIVE = 200_000          # all-data RMS after each drag up to this many rows
ALL_DATA_DELAY = 0.4             # s without a redraw: the drag has stopped

# Chart choices: (label, measured x channel, x scale to the axis unit, axis label, y).
VIEWS = {
    "Fy – α": ("alpha", 180 / math.pi, "α [deg]", "Fy"),
    "Fx – κ": ("kappa", 1.0, "κ [-]", "Fx"),
    "Mz – α": ("alpha", 180 / math.pi, "α [deg]", "Mz"),
    "Mx – α": ("alpha", 180 / math.pi, "α [deg]", "Mx"),
}
_UNITS = {"Fx": "N", "Fy": "N", "Mx": "Nm", "My": "Nm", "Mz": "Nm"}


def _series(label: str, colour: str, *, dots: bool) -> dict:
    if dots:  # points only: no line between measured samples
        return {"label": label, "stroke": colour, "width": 0,
                "points": {"show": True, "size": 4, "fill": colour, "stroke": colour}}
    return {"label": label, "stroke": colour, "width": 2, "points": {"show": False}}


class DataPanel:
    """The Data tab's controls, charts and text (built in the current container)."""

    def __init__(self, view, gui, *, initial=None) -> None:
        self.view = view
        self.session = view.session
        self.data: MeasuredData | None = None
        self.sweeps: Sweeps | None = None
        self.supports: list[Support] = []
        self._group = None
        self._sent: dict[int, tuple[dict, tuple]] = {}  # scales and axes sent, per chart
        self._timer: threading.Timer | None = None
        self._overlays: dict[tuple[int, str], GroupOverlay] = {}  # (group, chart) → rows
        self._all_inputs: tuple[np.ndarray, dict] | None = None  # every grouped row
        guard = view.guard
        self.upload = gui.add_upload_button(
            "Upload measured data", mime_type="*/*",
            hint=f"TYDEX .tdx, CSV/TSV or MATLAB .mat, at most {DATA_UPLOAD_BYTES // 2**20} "
                 "MiB (larger files: tyre-explorer serve --data PATH)")
        set_upload_cap(self.upload, DATA_UPLOAD_BYTES)  # refused while it arrives
        self.upload.on_upload(guard(self._on_upload))
        # Shown while a file is read: the readers report the fraction of rows parsed.
        self.read_status = gui.add_markdown("", visible=False)
        self.read_progress = gui.add_progress_bar(0.0, visible=False, color="teal")
        self.convention = gui.add_dropdown(
            "Sign convention", options=["iso", "sae", "adapted-sae"], initial_value="iso",
            hint="iso = TYDEX W-axis (the models' axes); SAE data is converted on reading")
        self.convention.on_update(guard(self._on_convention))
        self.chart_choice = gui.add_dropdown("Measured vs model", options=list(VIEWS),
                                             initial_value="Fy – α")
        self.chart_choice.on_update(guard(lambda _e: self.view.request_redraw()))
        self.snap = gui.add_checkbox(
            "Snap to groups", initial_value=False,
            hint="Keep the operating point's Fz and γ (and Vx) at the nearest steady-state "
                 "group of the data")
        self.snap.on_update(guard(self._on_snap))
        self.readout = gui.add_markdown("No measured data: upload a file.")
        x = np.array([0.0, 1.0])
        self.chart = gui.add_uplot(
            data=(x, x * np.nan, x * np.nan), title="measured (dots) and model",
            series=({"label": "x"}, _series("measured", "#9e9e9e", dots=True),
                    _series("model at the measured inputs", "#1565c0", dots=False)),
            scales={"x": {"time": False, "auto": True}, "y": {"auto": True}},
            axes=({"label": "α [deg]"}, {"label": "Fy [N]"}), aspect=2.0,
            legend={"live": False})
        self.residual_chart = gui.add_uplot(
            data=(x, x * np.nan), title="residual: measured − model",
            series=({"label": "x"}, _series("residual", "#c62828", dots=True)),
            scales={"x": {"time": False, "auto": True}, "y": {"auto": True}},
            axes=({"label": "α [deg]"}, {"label": "ΔFy [N]"}), aspect=2.6,
            legend={"live": False})
        score = gui.add_button("Score all data", hint="RMS per channel over every row")
        score.on_click(guard(self._on_score_all))
        self.all_md = gui.add_markdown("")
        self.summary_folder = gui.add_folder("Data summary: channels, groups, fits",
                                             expand_by_default=False)
        with self.summary_folder:
            self.summary_md = gui.add_markdown("")
        self._raw: tuple[bytes | Path, str] | None = None
        self._server: ServerData | None = None
        if isinstance(initial, ServerData):  # `serve --data PATH`, read in the background
            self._follow(initial)
        elif initial is not None:  # (path, MeasuredData) read already
            path, data = initial
            self._adopt(data, (Path(path), Path(path).name))

    # -- `serve --data PATH` ------------------------------------------------------------
    def _follow(self, source: ServerData) -> None:
        """Show the server's read of its data file: the bar while it runs (a tab opened
        part-way starts where it is), then the data or the error."""
        self._server = source
        if source.subscribe(self):
            with self.view.gui_lock:
                self.read_status.content = (f"Reading {md_text(source.name)} (the file "
                                            "given to `serve --data`) …")
                self.read_progress.value = round(100.0 * source.fraction, 1)
                self.read_status.visible = self.read_progress.visible = True
                self.readout.content = ("The measured data appears here once read; the "
                                        "rest of the explorer is usable meanwhile.")
        else:
            self._show_read(source)

    def data_progress(self, fraction: float) -> None:
        """The server's read has parsed ``fraction`` of the rows (its thread)."""
        with self.view.gui_lock:
            self.read_progress.value = round(100.0 * fraction, 1)
        self._flush()

    def data_read(self, source: ServerData) -> None:
        """The server's read has ended (its thread)."""
        self._show_read(source)
        self._flush()

    def _show_read(self, source: ServerData) -> None:
        with self.view.gui_lock:
            self.read_status.visible = self.read_progress.visible = False
        if source.error is not None:
            with self.view.gui_lock:
                self.readout.content = (f"**Could not read the data given to `serve "
                                        f"--data`:** {md_code(source.error)}\n\nUpload "
                                        "another file.")
            self.view.notify("Data not read", source.error, error=True)
            return
        if self.data is not None:
            return  # the user uploaded a file meanwhile: it stays
        self._adopt(source.data, (source.path, source.name))
        if self.data is not None and self.sweeps is not None:
            self.view.notify("Data loaded", f"{source.name}: {len(self.data)} rows, "
                             f"{len(self.sweeps.groups)} group(s)")

    # -- loading --------------------------------------------------------------------------
    def close(self) -> None:
        if self._timer is not None:
            self._timer.cancel()
        if self._server is not None:
            self._server.unsubscribe(self)

    def _on_upload(self, event) -> None:
        uploaded = event.target.value
        name = Path(str(uploaded.name or "data.csv")).name
        content = bytes(uploaded.content)
        if len(content) > DATA_UPLOAD_BYTES:
            raise TyreFileError(
                f"{len(content) / 2**20:.1f} MiB: a data upload is limited to "
                f"{DATA_UPLOAD_BYTES // 2**20} MiB (larger files: serve --data PATH)",
                file=name)
        self._read(content, name)  # sets data and sweeps, or raises
        if self.data is not None and self.sweeps is not None:
            self.view.notify("Data loaded", f"{name}: {len(self.data)} rows, "
                             f"{len(self.sweeps.groups)} group(s)")

    def _on_convention(self, _event) -> None:
        if self._raw is not None:
            self._read(*self._raw)

    def _read(self, content: bytes | Path, name: str) -> None:
        """Read ``content``; on a bad file the current data stays (the error is said)."""
        from models.measured import read_data

        bar = self.read_progress

        def progress(fraction: float) -> None:  # at most CHUNKS (20) calls per file
            with self.view.gui_lock:
                bar.value = round(100.0 * fraction, 1)
            self._flush()

        with self.view.gui_lock:
            self.read_status.content = f"Reading {md_text(name)} …"
            bar.value = 0.0
            self.read_status.visible = bar.visible = True
        self._flush()
        try:
            data = read_data(content, name=name, convention=self.convention.value,
                             progress=progress)
        finally:
            with self.view.gui_lock:
                self.read_status.visible = bar.visible = False
        self._adopt(data, (content, name))

    def _flush(self) -> None:
        try:
            self.view.client.flush()
        except Exception as err:  # the tab may be gone
            log.debug("not flushed: %s", err)

    def _adopt(self, data, raw) -> None:
        from models.measured import split_sweeps, supported_fits

        sweeps = split_sweeps(data)
        self.data, self.sweeps = data, sweeps
        self._overlays, self._all_inputs = {}, None
        self.supports = supported_fits(data, sweeps)
        self._raw = raw
        with self.view.gui_lock:
            self.summary_md.content = summary_markdown(data, sweeps, self.supports)
            self.all_md.content = ""
        fit_panel = getattr(self.view, "fit_panel", None)
        if fit_panel is not None:
            fit_panel.data_changed()
        self.view.request_redraw()

    def _on_snap(self, _event) -> None:
        if self.snap.value and (self.sweeps is None or not self.sweeps.groups):
            with self.view.gui_lock:
                self.snap.value = False
            raise ValueError("no measured data with steady-state groups to snap to")
        self._snap_point()

    def _snap_point(self) -> bool:
        """With the switch on: the point moved to the nearest group (True if it moved)."""
        if not self.snap.value or self.sweeps is None or not self.sweeps.groups:
            return False
        group = self._nearest()
        if group is None:  # (there are groups: not reached)
            return False
        p = self.session.point
        values = {"Fz": group.Fz, "gamma": group.gamma}
        if group.Vx is not None:
            values["Vx"] = group.Vx
        if all(abs(getattr(p, k) - v) <= 1e-9 * max(1.0, abs(v)) for k, v in values.items()):
            return False
        self.session.set_point(**values)
        with self.view.gui_lock:
            self.view.inputs.sync_sliders()
        self.view.request_redraw()
        return True

    def _on_score_all(self, _event) -> None:
        if self.data is None:
            raise ValueError("no measured data")
        with self.view.gui_lock:
            self.all_md.content = self._all_data_text(self.session.tyre)

    # -- drawing --------------------------------------------------------------------------
    def _nearest(self) -> Group | None:
        if self.data is None or self.sweeps is None:
            return None
        p = self.session.point
        return self.sweeps.nearest(p.Fz, p.gamma, None, p.Vx if "Vx" in self.data else None)

    def draw_text(self, state) -> None:
        """The group on screen against the present tyre (called after every redraw)."""
        if self.data is None or self.sweeps is None or not self.sweeps.groups:
            return
        if self._snap_point():
            return  # the redraw at the group's point draws this panel again
        group = self._nearest()
        if group is None:  # (there are groups: not reached)
            return
        view = VIEWS[self.chart_choice.value]
        x_key, _x_scale, x_label, channel = view
        overlay = self._overlay(group, self.chart_choice.value)
        text = [f"**Group on screen:** {group.describe()}"]
        if not overlay.shows:
            text.append(f"\nNo {channel} rows of {'α' if x_key == 'alpha' else 'κ'} sweeps "
                        "in this group.")
            self.readout.content = "\n".join(text)
            return
        # One evaluation per kind of rows at the group's prepared rows, asked only for
        # the channels compared there: the model at the measured inputs.
        scores = overlay.score(state.tyre)
        self._set(self.chart, (scores.x, scores.measured, scores.model), x_label,
                  f"{channel} [{_UNITS[channel]}]", np.r_[scores.measured, scores.model])
        self._set(self.residual_chart, (scores.x, scores.residual), x_label,
                  f"Δ{channel} [{_UNITS[channel]}]", scores.residual)
        text.append("\n| channel | points | RMS | RMS / peak |\n|---|---|---|---|")
        for name, (points, rms, nrms) in scores.rms.items():
            text.append(f"| {name} | {points} | {rms:.4g} {_UNITS[name]} | {nrms:.2%} |")
        self.readout.content = "\n".join(text)
        if len(self.data) <= ALL_DATA_LIVE:
            self._score_when_still(state.tyre)

    def _overlay(self, group: Group, choice: str) -> GroupOverlay:
        """The group's rows prepared for ``choice`` (built once per group and chart)."""
        from explorer.panels.data_overlay import GroupOverlay

        assert self.data is not None  # (a group comes from the data)
        key = (group.index, choice)
        cached = self._overlays.get(key)
        if cached is None:
            x_key, x_scale, _label, channel = VIEWS[choice]
            cached = GroupOverlay(self.data, group, channel, x_key, x_scale,
                                  evaluated_rows=2 * SHOWN_POINTS, shown_points=SHOWN_POINTS)
            if len(self._overlays) >= 64:  # many groups visited: start again
                self._overlays.clear()
            self._overlays[key] = cached
        return cached

    def _score_when_still(self, tyre) -> None:
        """All-data RMS once no redraw came for ALL_DATA_DELAY (the drag has stopped)."""
        if self._timer is not None:
            self._timer.cancel()
        self._timer = threading.Timer(ALL_DATA_DELAY, self._score_later, args=(tyre,))
        self._timer.daemon = True
        self._timer.start()

    def _score_later(self, tyre) -> None:
        try:
            text = self._all_data_text(tyre)
            with self.view.gui_lock:
                self.all_md.content = text
            self.view.client.flush()
        except Exception as err:  # the tab may be gone; never a traceback in the log
            log.debug("all-data score not shown: %s", err)

    def _set(self, chart, data, x_label: str, y_label: str, y: np.ndarray) -> None:
        """Data, axis labels and ranges of one chart (ranges and labels sent only when
        they change; uPlot keeps the scales it was given)."""
        x = data[0]
        finite = y[np.isfinite(y)]
        lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (-1.0, 1.0)
        pad = 0.05 * max(hi - lo, 1e-9)
        scales = {"x": {"time": False, "range": [float(x.min()), float(x.max())]},
                  "y": {"range": [lo - pad, hi + pad]}}
        axes = ({"label": x_label}, {"label": y_label})
        sent = self._sent.get(id(chart))
        if sent is None or sent[0] != scales:
            chart.scales = scales
        if sent is None or sent[1] != axes:
            chart.axes = axes
        self._sent[id(chart)] = (scales, axes)
        chart.data = data

    def _all_data_text(self, tyre) -> str:
        from explorer.panels.data_overlay import measured_inputs
        from models.fit.problem import evaluate

        d, sweeps = self.data, self.sweeps
        if d is None or sweeps is None:
            raise ValueError("no measured data")
        lines = ["**All data** (every row in a group):", "",
                 "| channel | RMS | RMS / peak |", "|---|---|---|"]
        if self._all_inputs is None:  # taken once per data set
            rows = np.flatnonzero(sweeps.labels >= 0)
            self._all_inputs = (rows, measured_inputs(d, rows))
        rows, inputs = self._all_inputs
        result = evaluate(tyre, inputs, 4, outputs=d.outputs)
        for name in d.outputs:
            res = d[name][rows] - np.asarray(result[name], dtype=float)
            rms = float(np.sqrt(np.mean(res ** 2)))
            peak = float(np.max(np.abs(d[name][rows]))) or math.nan
            lines.append(f"| {name} | {rms:.4g} {_UNITS[name]} | {rms / peak:.2%} |")
        return "\n".join(lines)


def summary_markdown(data, sweeps, supports) -> str:
    from models.measured.channels import CHANNELS

    lines = [f"### {md_text(data.name)}",
             f"{len(data)} rows" + (f", {data.dropped_nan} with missing values dropped"
                                    if data.dropped_nan else "")
             + f" · convention **{data.convention}** · {len(sweeps.groups)} steady-state "
               "group(s)" + (f", {sweeps.transitional} rows between levels"
                             if sweeps.transitional else ""),
             "", "| channel | from | range (SI) |", "|---|---|---|"]
    for key, values in data.channels.items():
        source = data.source_units.get(key, "assumed" if key in data.assumed else "")
        lines.append(f"| {key} ({CHANNELS[key].description}) | {md_text(source)} | "
                     f"{float(np.min(values)):.4g} … {float(np.max(values)):.4g} "
                     f"{CHANNELS[key].si_unit} |")
    lines += ["", "**Fits the data supports:**", ""]
    for s in supports:
        lines.append(f"- `{s.mode}`: {'**yes**' if s.supported else 'no'} — {s.reason}")
    lines += ["", "**Groups:**", ""]
    lines += [f"{g.index + 1}. {g.describe()}" for g in sweeps.groups[:30]]
    if len(sweeps.groups) > 30:
        lines.append(f"- … and {len(sweeps.groups) - 30} more")
    if data.warnings:
        lines += ["", "**Notes on reading the file:**", ""]
        lines += [f"- {md_code(w)}" for w in data.warnings[:20]]
    return "\n".join(lines)
