"""The SWIFT 3-D tab: why there is no scene, or the button that builds it (on demand:
the scene slows the plots while on screen) and the switch that makes room for it."""

from __future__ import annotations

import importlib.util
import logging

from explorer.panels.layout import PLOT_WIDTH, PLOT_WIDTH_WITH_SCENE
from models.schema import ModelKind

log = logging.getLogger(__name__)


class SwiftTab:
    """The SWIFT 3-D tab's controls; the scene itself is explorer.scene.panel."""

    def __init__(self, view, gui, tab, plot_panel) -> None:
        self.view = view
        self.session = view.session
        self.tab = tab
        self.plot_panel = plot_panel
        self.scene_panel = None  # explorer.scene.panel.SwiftPanel, once opened
        self._available = importlib.util.find_spec("explorer.scene.panel") is not None
        self.note = gui.add_markdown("")
        self.open_button = gui.add_button(
            "Open the 3-D view", visible=False,
            hint="Builds the SWIFT scene and narrows the plots")
        self.open_button.on_click(view.guard(self._on_open))
        self.wide = gui.add_checkbox(
            "Room for the 3-D scene", initial_value=False, visible=False,
            hint="Narrow the plot panel so the 3-D canvas beside it is large")
        self.wide.on_update(view.guard(self._on_room))
        self.refresh()

    def refresh(self) -> None:
        s = self.session
        is_swift = s.detected_model == ModelKind.SWIFT10
        if not self._available:
            self.note.content = "The SWIFT 3-D view is not installed."
        elif not is_swift:
            self.note.content = (
                "SWIFT needs a SWIFT-Tyre file (PROPERTY_FILE_FORMAT = 'SWIFT-TYRE'); "
                f"**{s.baseline.document.name}** is {s.detected_model}.")
        elif self.scene_panel is None:
            self.note.content = (
                "SWIFT-Tyre 1.0 rigid ring over the road of the File tab. The 3-D scene "
                "is built when opened (it slows the plots while on screen).")
        else:
            self.note.content = ""
        self.open_button.visible = self._available and is_swift and self.scene_panel is None
        self.wide.visible = self.scene_panel is not None

    def _on_open(self, _event) -> None:
        from explorer.scene.panel import SwiftPanel

        with self.view.gui_lock:
            if self.scene_panel is None:
                with self.tab:
                    self.scene_panel = SwiftPanel(self.view.client, self.session)
                self.plot_panel.set_width(PLOT_WIDTH_WITH_SCENE)
                self.wide.value = True
            self.refresh()

    def _on_room(self, event) -> None:
        self.plot_panel.set_width(PLOT_WIDTH_WITH_SCENE if event.target.value else PLOT_WIDTH)

    def close(self) -> None:
        """Stop what runs on the tab's behalf (the SWIFT playback thread)."""
        panel = self.scene_panel
        if panel is not None and hasattr(panel, "close"):
            try:
                panel.close()
            except Exception as err:
                log.debug("closing the SWIFT panel failed: %s", err)
