"""The SWIFT 3-D tab: why there is no scene, or the button that builds it (on demand:
the scene slows the plots while on screen) and the one that closes it. While it is open
the scene gets the screen (the control panel folds to its rail, the plots narrow); closed,
nothing of it stays in the middle of the page."""

from __future__ import annotations

import importlib.util
import logging
from typing import TYPE_CHECKING

from explorer.markup import md_text
from explorer.panels.layout import PLOT_WIDTH, PLOT_WIDTH_WITH_SCENE
from models.schema import ModelKind

if TYPE_CHECKING:
    from explorer.scene.panel import SwiftPanel

log = logging.getLogger(__name__)


class SwiftTab:
    """The SWIFT 3-D tab's controls; the scene itself is explorer.scene.panel."""

    def __init__(self, view, gui, tab, plot_panel) -> None:
        self.view = view
        self.session = view.session
        self.tab = tab
        self.plot_panel = plot_panel
        self.scene_panel: SwiftPanel | None = None  # once opened
        self._available = importlib.util.find_spec("explorer.scene.panel") is not None
        self.note = gui.add_markdown("")
        self.open_button = gui.add_button(
            "Open the 3-D view", visible=False,
            hint="Builds the SWIFT scene; the control panel folds away and the plots narrow "
                 "so the scene gets the screen")
        self.open_button.on_click(view.guard(self._on_open))
        self.close_button = gui.add_button(
            "Close the 3-D view", visible=False,
            hint="Removes the scene and gives the controls and plots their room back")
        self.close_button.on_click(view.guard(self._on_close))
        self.refresh()

    def refresh(self) -> None:
        s = self.session
        is_swift = s.detected_model == ModelKind.SWIFT10
        if not self._available:
            self.note.content = "The SWIFT 3-D view is not installed."
        elif not is_swift:
            self.note.content = (
                "SWIFT needs a SWIFT-Tyre file (PROPERTY_FILE_FORMAT = 'SWIFT-TYRE'); "
                f"**{md_text(s.baseline.document.name)}** is {s.detected_model}.")
        elif self.scene_panel is None:
            self.note.content = (
                "SWIFT-Tyre 1.0 rigid ring over the road of the File tab. The 3-D scene "
                "is built when opened (it slows the plots while on screen).")
        else:
            self.note.content = ""
        self.open_button.visible = self._available and is_swift and self.scene_panel is None
        self.close_button.visible = self.scene_panel is not None

    def _on_open(self, _event) -> None:
        from explorer.scene.panel import SwiftPanel

        with self.view.gui_lock:
            if self.scene_panel is None:
                with self.tab:
                    self.scene_panel = SwiftPanel(self.view.client, self.session)
                # The scene gets the screen: controls folded to their rail, plots narrow.
                self.view.client.gui.main_panel.minimize()
                self.plot_panel.set_width(PLOT_WIDTH_WITH_SCENE)
            self.refresh()

    def _on_close(self, _event) -> None:
        with self.view.gui_lock:
            panel, self.scene_panel = self.scene_panel, None
            if panel is not None:
                panel.remove()
            self.view.client.gui.main_panel.expand()
            self.plot_panel.set_width(PLOT_WIDTH)
            self.refresh()

    def close(self) -> None:
        """Stop what runs on the tab's behalf (the SWIFT playback thread)."""
        panel = self.scene_panel
        if panel is not None and hasattr(panel, "close"):
            try:
                panel.close()
            except Exception as err:
                log.debug("closing the SWIFT panel failed: %s", err)
