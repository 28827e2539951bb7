"""The Sensitivity view's controls: which parameter fans which plot, and "what moves".

The fan is a plot of the batch of views (explorer.sensitivity.fan_plot, drawn when the
view is on screen); the table is ranked on demand (a button: it evaluates the tyre once
per parameter, too slow for every slider step), at the point it names.
"""

from __future__ import annotations

from explorer.compute import CURVE_PLOTS
from explorer.sensitivity import FAN_PLOTS, what_moves, what_moves_markdown
from explorer.teaching import point_text
from models.schema import scaling_factors

RANK_LAMBDAS, RANK_ALL = "Rank the λ", "Rank every parameter"


class SensitivityPanel:
    """Parameter and plot choice (above the fan) and the table (below it)."""

    def __init__(self, view) -> None:
        self.view = view
        self.session = view.session

    def build_controls(self, gui) -> list:
        s = self.session.settings
        self.parameter = gui.add_dropdown("Parameter", options=self._keys(),
                                          initial_value=s.sensitivity_key, visible=False,
                                          hint="A λ or any coefficient of the file")
        self.parameter.on_update(self.view.guard(self._on_choice))
        titles = {CURVE_PLOTS[k].title: k for k in FAN_PLOTS}
        self._plots = titles
        self.plot = gui.add_dropdown("Fan of", options=list(titles),
                                     initial_value=CURVE_PLOTS[s.sensitivity_plot].title,
                                     visible=False)
        self.plot.on_update(self.view.guard(self._on_choice))
        return [self.parameter, self.plot]

    def build_table(self, gui) -> list:
        self.rank = gui.add_button_group("What moves", (RANK_LAMBDAS, RANK_ALL),
                                         visible=False)
        self.rank.on_click(self.view.guard(self._on_rank))
        self.table = gui.add_markdown(
            "Rank the parameters by what a +10 % step moves at the operating point.",
            visible=False)
        return [self.rank, self.table]

    def _keys(self) -> list[str]:
        tyre = self.session.tyre
        lambdas = [spec.key for spec in scaling_factors(self.session.model)]
        others = sorted(k for k, v in tyre.params.items()
                        if isinstance(v, float | int) and k not in lambdas)
        return lambdas + others

    def refresh(self) -> None:
        """A new tyre or model: its parameters (the choice kept where it still exists)."""
        keys = self._keys()
        current = self.parameter.value
        self.parameter.options = keys
        self.parameter.value = current if current in keys else keys[0]
        self.session.set_settings(sensitivity_key=self.parameter.value)

    def _on_choice(self, _event) -> None:
        key = str(self.parameter.value)
        if key not in self.session.tyre.params:
            raise ValueError(f"{key}: not a parameter of this tyre")
        self.session.set_settings(sensitivity_key=key,
                                  sensitivity_plot=self._plots[str(self.plot.value)])
        self.view.request_redraw()

    def _on_rank(self, event) -> None:
        s = self.session.snapshot()
        keys = ([spec.key for spec in scaling_factors(s.tyre.model)]
                if event.target.value == RANK_LAMBDAS else self._keys())
        self.table.content = f"Ranking {len(keys)} parameters …"
        rows = what_moves(s.tyre, s.point, s.settings, keys)
        self.table.content = what_moves_markdown(rows, point_text(s))
