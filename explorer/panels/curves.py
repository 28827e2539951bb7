"""The Plots tab: the view buttons, the charts of every view and the teaching text.

The view on screen is chosen on the server (explorer.plot_views), so a redraw computes
and sends its charts only; each chart's aspect comes from explorer.plot_specs.
"""

from __future__ import annotations

from explorer.compute import combined_mode, pressure_of
from explorer.export import filename, plot_csv, plot_png
from explorer.overlay import MeasuredOverlay
from explorer.panels.layout import CONTROL_WIDTH, PLOT_WIDTH
from explorer.panels.playground import PlaygroundPanel
from explorer.panels.sensitivity import SensitivityPanel
from explorer.plot_specs import PLOT_SPECS
from explorer.plot_views import DEFAULT_VIEW, VIEWS, PlotViews, button_labels
from explorer.plots import Charts
from explorer.teaching import fx_mz_markdown, teaching_parts
from explorer.teaching_pressure import pressure_markdown
from explorer.weighting_view import weighting_parts

PNG, CSV, FULL, BACK = "PNG", "CSV", "Full window", "Back to the view"
FULL_WIDTH = PLOT_WIDTH + CONTROL_WIDTH - 40  # px: the control panel minimised
FULL_ASPECT = 1.75  # a single chart filling the widened panel at 900 px height


class CurvesPanel:
    """The charts and view buttons of the Plots tab (built in the current container)."""

    def __init__(self, view, gui, plots) -> None:
        self.view = view
        self.charts = Charts()
        self.overlay = MeasuredOverlay()  # the Data tab's measured dots on the charts
        self._last_teaching: tuple[str, str] = ("", "")
        self.view_buttons = gui.add_button_group("View", button_labels(DEFAULT_VIEW))
        self.view_buttons.on_click(view.guard(self._on_view, on_loop=True))
        first = plots[VIEWS[DEFAULT_VIEW][0]].title
        # Folded by default: the charts keep the height the view was laid out for.
        with gui.add_folder("Export · full window", expand_by_default=False):
            self.export_chart = gui.add_dropdown(
                "Chart", options=[first], initial_value=first,
                hint="The chart of this view that the buttons below export or enlarge")
            self.export_buttons = gui.add_button_group("Save · enlarge", (PNG, CSV, FULL))
        self.export_buttons.on_click(view.guard(self._on_export))
        self.single: str | None = None  # the plot key shown alone (full-window mode)
        self.teaching = gui.add_markdown("", visible=False)
        members: dict[str, list] = {name: [] for name in VIEWS}
        members["Teaching"].append(self.teaching)
        self.fx_mz = gui.add_markdown("", visible=False)
        members["Fx0 & Mz"].append(self.fx_mz)
        self._last_fx_mz = ""
        self.weighting = gui.add_markdown("", visible=False)
        members["Combined"].append(self.weighting)
        self._last_weighting: tuple[str, str] = ("", "")
        # Controls of a view above its charts, tables below (hidden with their view).
        self.sensitivity = SensitivityPanel(view)
        members["Sensitivity"] += self.sensitivity.build_controls(gui)
        self.playground = PlaygroundPanel(view)
        members["Playground"] += self.playground.build_controls(gui)
        for name, keys in VIEWS.items():
            for key in keys:
                chart = self.charts.add(gui, plots[key], aspect=PLOT_SPECS[key].aspect,
                                        visible=name == DEFAULT_VIEW)
                members[name].append(chart.handle)
                if key == "teach_Fy":  # the rest of the teaching text below its plot
                    self.teaching_below = gui.add_markdown("", visible=False)
                    members[name].append(self.teaching_below)
                if key == "Gyk_kappa":  # what the weighting coefficients do, below
                    self.weighting_below = gui.add_markdown("", visible=False)
                    members[name].append(self.weighting_below)
        members["Sensitivity"] += self.sensitivity.build_table(gui)
        members["Playground"] += self.playground.build_text(gui)
        self.views = PlotViews(members, DEFAULT_VIEW)
        self.views.apply()
        self.export_chart.options = [plots[k].title for k in self.views.plots]
        self.export_chart.value = plots[self.views.plots[0]].title

    def restore(self, settings) -> None:
        """The playground's and the sensitivity's controls from restored settings."""
        for name, value in zip(("B", "C", "D", "E", "SH", "SV"), settings.playground,
                               strict=True):
            self.playground.sliders[name].value = value
        if settings.sensitivity_key in self.sensitivity.parameter.options:
            self.sensitivity.parameter.value = settings.sensitivity_key
        titles = {k: t for t, k in self.sensitivity._plots.items()}
        self.sensitivity.plot.value = titles[settings.sensitivity_plot]

    def _on_view(self, event) -> None:
        if self.views.select(str(event.target.value)):
            if self.single is not None:
                self._leave_single()
            self.view.request_redraw()  # the redraw shows the view with its new data

    # -- exports and the single-chart mode -----------------------------------------------
    def _titles_now(self) -> dict[str, str]:
        plots = self.view.session.curves(plots=self.views.plots).plots
        return {plots[key].title: key for key in self.views.plots}

    def _chosen(self) -> str:
        titles = self._titles_now()
        key = titles.get(self.export_chart.value)
        return key if key is not None else self.views.plots[0]

    def _on_export(self, event) -> None:
        action = str(event.target.value)
        key = self._chosen()
        if action in (PNG, CSV):
            plot = self.with_measured(self.view.session.curves(plots=(key,)).plots)[key]
            chart = self.charts.charts[key]
            if action == PNG:
                data, name = plot_png(plot, chart.y_range), filename(plot, "png")
            else:
                data, name = plot_csv(plot), filename(plot, "csv")
            self.view.client.send_file_download(name, data, save_immediately=True)
        elif action == FULL:
            self._enter_single(key)
        else:
            self._leave_single()

    def _enter_single(self, key: str) -> None:
        with self.view.gui_lock, self.view.client.atomic():
            self.single = key
            shown = self.charts.charts[key].handle
            for handle in self.views.members[self.views.current]:  # text, controls too
                handle.visible = handle is shown
            self.charts.charts[key].handle.aspect = FULL_ASPECT
            self.export_buttons.options = (PNG, CSV, BACK)
            self.view.client.gui.main_panel.minimize()
            self.view.plot_panel.set_width(FULL_WIDTH)

    def _leave_single(self) -> None:
        key, self.single = self.single, None
        with self.view.gui_lock, self.view.client.atomic():
            if key is not None:
                self.charts.charts[key].handle.aspect = PLOT_SPECS[key].aspect
            self.views.show_all()
            self.export_buttons.options = (PNG, CSV, FULL)
            self.view.client.gui.main_panel.expand()
            self.view.plot_panel.set_width(PLOT_WIDTH)

    @property
    def plots(self) -> tuple[str, ...]:
        """The plot keys on screen (what a redraw computes)."""
        return self.views.plots

    def update(self, curves) -> bool:
        """Send the curves; show a newly chosen view. True if the view switched (the
        caller then draws the text in the same batch). GUI lock held, batched."""
        self.charts.update(self.with_measured(curves.plots))
        switched = self.views.pending
        if switched:
            self.views.apply()
            self.view_buttons.options = button_labels(self.views.current)
            titles = list(self._titles_of(curves))
            self.export_chart.options = titles
            self.export_chart.value = titles[0]
        return switched

    def with_measured(self, plots):
        """The plots with the measured dots of the Data tab's group nearest the point
        (explorer.overlay; the dots are taken again only when that group changes)."""
        panel = getattr(self.view, "data_panel", None)  # built after this panel
        data = getattr(panel, "data", None)
        if panel is None or data is None:
            return plots
        session = self.view.session
        p = session.point
        pressure = p.p
        if pressure is None:  # INFLPRES of a model that takes pressure, else none
            nominal = pressure_of(session.tyre, p)
            pressure = None if nominal is None else nominal.now
        dots = self.overlay.dots(data, panel.sweeps, Fz=p.Fz, gamma=p.gamma,
                                 pressure=pressure, Vx=p.Vx)
        return self.overlay.apply(plots, dots) if dots else plots

    def _titles_of(self, curves) -> dict[str, str]:
        return {curves.plots[key].title: key for key in self.views.plots
                if key in curves.plots}

    def draw_text(self, curves, point_text: str, params=None) -> None:
        """The teaching texts (``params``: the tyre's, for MF 6.x's pressure factors)."""
        if "teach_Fx" in curves.plots:  # the "Fx0 & Mz" view
            s = self.view.session.snapshot()
            text = fx_mz_markdown(curves.point, point_text, combined_mode(s.tyre, s.settings))
            if text != self._last_fx_mz:
                self.fx_mz.content = text
                self._last_fx_mz = text
        if "Gxa_alpha" in curves.plots:  # the Combined view: G_xα, G_yκ taught
            s = self.view.session.snapshot()
            parts = weighting_parts(curves.point, point_text,
                                    combined_mode(s.tyre, s.settings))
            if parts != self._last_weighting:
                self.weighting.content, self.weighting_below.content = parts
                self._last_weighting = parts
        if "teach_Fy" in curves.plots:  # the Teaching view (its point has every value)
            parts = teaching_parts(curves.point, point_text)
            pressure = pressure_markdown(curves.point, params) if params is not None else ""
            if pressure:  # after the coefficient table the factors enter
                parts = (f"{parts[0]}\n\n{pressure}", parts[1])
            if parts != self._last_teaching:
                self.teaching.content, self.teaching_below.content = parts
                self._last_teaching = parts
