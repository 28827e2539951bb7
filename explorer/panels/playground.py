"""The Playground view's six sliders (B, C, D, E, SH, SV) and its text.

The "previous" curve is the setting before the present drag: a change of another
slider, or of the same one after a pause, makes the present setting the previous one.
"""

from __future__ import annotations

import functools
import time

from explorer.playground import DEFAULT, NAMES, RANGES, check, playground_markdown

PAUSE = 1.0  # s between two changes of one slider that start a new "previous"


class PlaygroundPanel:
    def __init__(self, view) -> None:
        self.view = view
        self.session = view.session
        self._last: tuple[str, float] | None = None
        self._previous = None

    def build_controls(self, gui) -> list:
        self.sliders = {}
        values = self.session.settings.playground
        for name, value in zip(NAMES, values, strict=True):
            lo, hi, step = RANGES[name]
            handle = gui.add_slider(f"{name} (playground)", min=lo, max=hi, step=step,
                                    initial_value=value, visible=False)
            handle.on_update(self.view.guard(functools.partial(self._on_slider, name),
                                             on_loop=True))
            self.sliders[name] = handle
        self.reset = gui.add_button("Reset the playground", visible=False)
        self.reset.on_click(self.view.guard(self._on_reset))
        return [*self.sliders.values(), self.reset]

    def build_text(self, gui) -> list:
        self.text = gui.add_markdown(playground_markdown(self.session.settings.playground),
                                     visible=False)
        return [self.text]

    def _set(self, values, previous) -> None:
        values = check(values)
        self.session.set_settings(playground=values, playground_previous=previous)
        self.text.content = playground_markdown(values)
        self.view.request_redraw()

    def _on_slider(self, name: str, event) -> None:
        now = self.session.settings.playground
        values = list(now)
        values[NAMES.index(name)] = float(event.target.value)
        t = time.monotonic()
        if self._last is None or self._last[0] != name or t - self._last[1] > PAUSE:
            self._previous = now  # a new drag: what it starts from is "previous"
        self._last = (name, t)
        self._set(values, self._previous)

    def _on_reset(self, _event) -> None:
        previous = self.session.settings.playground
        with self.view.gui_lock:
            for name, value in zip(NAMES, DEFAULT, strict=True):
                self.sliders[name].value = value
        self._last = None
        self._set(DEFAULT, previous)
