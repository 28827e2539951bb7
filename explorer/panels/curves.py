"""The Plots tab: the view buttons, the charts of every view and the teaching text.

The view on screen is chosen on the server (explorer.plot_views), so a redraw computes
and sends its charts only; each chart's aspect comes from explorer.plot_specs.
"""

from __future__ import annotations

from explorer.plot_specs import PLOT_SPECS
from explorer.plot_views import DEFAULT_VIEW, VIEWS, PlotViews, button_labels
from explorer.plots import Charts
from explorer.teaching import teaching_markdown
from explorer.teaching_pressure import pressure_markdown


class CurvesPanel:
    """The charts and view buttons of the Plots tab (built in the current container)."""

    def __init__(self, view, gui, plots) -> None:
        self.view = view
        self.charts = Charts()
        self._last_teaching = ""
        self.view_buttons = gui.add_button_group("View", button_labels(DEFAULT_VIEW))
        self.view_buttons.on_click(view.guard(self._on_view, on_loop=True))
        self.teaching = gui.add_markdown("", visible=False)
        members: dict[str, list] = {name: [] for name in VIEWS}
        members["Teaching"].append(self.teaching)
        for name, keys in VIEWS.items():
            for key in keys:
                chart = self.charts.add(gui, plots[key], aspect=PLOT_SPECS[key].aspect,
                                        visible=name == DEFAULT_VIEW)
                members[name].append(chart.handle)
        self.views = PlotViews(members, DEFAULT_VIEW)
        self.views.apply()

    def _on_view(self, event) -> None:
        if self.views.select(str(event.target.value)):
            self.view.request_redraw()  # the redraw shows the view with its new data

    @property
    def plots(self) -> tuple[str, ...]:
        """The plot keys on screen (what a redraw computes)."""
        return self.views.plots

    def update(self, curves) -> bool:
        """Send the curves; show a newly chosen view. True if the view switched (the
        caller then draws the text in the same batch). GUI lock held, batched."""
        self.charts.update(curves.plots)
        switched = self.views.pending
        if switched:
            self.views.apply()
            self.view_buttons.options = button_labels(self.views.current)
        return switched

    def draw_text(self, curves, point_text: str, params=None) -> None:
        """The teaching text (``params``: the tyre's, for the pressure factors)."""
        if "teach_Fy" in curves.plots:  # the Teaching view (its point has every value)
            pressure = pressure_markdown(curves.point, params) if params is not None else ""
            text = teaching_markdown(curves.point, point_text, pressure)
            if text != self._last_teaching:
                self.teaching.content = text
                self._last_teaching = text
