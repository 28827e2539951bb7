"""The SWIFT 3-D tab: why there is no scene, or the button that builds it (on demand:
the scene slows the plots while on screen) and the one that closes it. While it is open
the scene gets the screen (the control panel folds to its rail, the plots narrow); closed,
nothing of it stays in the middle of the page.

Leaving the tab closes the view, coming back opens it again. viser switches its tabs in
the browser and tells the server nothing, so one small handler in the page (:data:`TAB_HOOK`,
put in with ``add_html`` as the undo keys' handler is, explorer.panels.history: an image's
``onerror``, since viser's HTML element runs no ``<script>``) watches this tab's
``aria-selected`` and clicks this tab's own buttons, so a tab switch is the same event as a
click: leaving the tab with the view open clicks "Close the 3-D view"; coming back to it
clicks "Open the 3-D view", only if leaving had closed it (a view the user closed stays
closed, its Open button offered). Coming back restores the view as it was left, not a
fresh one: closing keeps the inputs, layers, position and run (explorer.scene.panel.
KeptView), and the run is shown again without simulating when the tyre and road are
unchanged — a user who looks at the curves for a moment expects to find the SWIFT view
they left, and a closed view costs the plots nothing.
"""

from __future__ import annotations

import importlib.util
import logging
from typing import TYPE_CHECKING

from explorer.markup import md_text
from explorer.panels.layout import PLOT_WIDTH, PLOT_WIDTH_WITH_SCENE
from models.schema import ModelKind

if TYPE_CHECKING:  # the scene is imported when the view is opened
    from explorer.scene.panel import KeptView, SwiftPanel

log = logging.getLogger(__name__)

TAB_LABEL = "SWIFT 3-D"
OPEN_LABEL = "Open the 3-D view"
CLOSE_LABEL = "Close the 3-D view"

# Installed once per page (a rebuilt GUI would add it again: the flag stops that). The
# tab is found by its title; its pane stays mounted (hidden) once visited, so its Close
# button can be clicked after the switch — also when it appears later (a view still
# opening as the user left); each Close button once (it is a new element when the view
# opens again). Open appears once the server has closed the view: it is waited for
# (at most 10 s).
TAB_HOOK = f"""<img alt="" src="data:," style="display:none" onerror="
if (!window.__dteSwiftTab) {{
  window.__dteSwiftTab = true;
  var shown = null, closedByLeaving = false, clicked = null, wait = null;
  function button(name) {{
    return Array.from(document.querySelectorAll('button')).find(function (b) {{
      return b.textContent.trim() === name; }});
  }}
  function check() {{
    var tab = document.querySelector('[role=tab][title=&quot;{TAB_LABEL}&quot;]');
    if (!tab) return;
    var now = tab.getAttribute('aria-selected') === 'true';
    if (!now) {{
      var close = button('{CLOSE_LABEL}');
      if (close && close !== clicked) {{
        clicked = close; closedByLeaving = true; close.click(); }}
    }}
    if (now === shown) return;
    shown = now;
    clearInterval(wait);
    if (now && closedByLeaving) {{
      var tries = 0;
      wait = setInterval(function () {{
        var open = button('{OPEN_LABEL}');
        if (open) {{ closedByLeaving = false; open.click(); }}
        if (open || ++tries > 100) clearInterval(wait);
      }}, 100);
    }}
  }}
  new MutationObserver(check).observe(document.body, {{subtree: true, childList: true,
    attributes: true, attributeFilter: ['aria-selected']}});
  check();
}}">"""


class SwiftTab:
    """The SWIFT 3-D tab's controls; the scene itself is explorer.scene.panel."""

    def __init__(self, view, gui, tab, plot_panel) -> None:
        self.view = view
        self.session = view.session
        self.tab = tab
        self.plot_panel = plot_panel
        self.scene_panel: SwiftPanel | None = None  # once opened
        self.kept: KeptView | None = None  # what the last closed view left
        self._available = importlib.util.find_spec("explorer.scene.panel") is not None
        self.note = gui.add_markdown("")
        self.open_button = gui.add_button(
            OPEN_LABEL, visible=False,
            hint="Builds the SWIFT scene; the control panel folds away and the plots narrow "
                 "so the scene gets the screen")
        self.open_button.on_click(view.guard(self._on_open))
        self.close_button = gui.add_button(
            CLOSE_LABEL, visible=False,
            hint="Removes the scene and gives the controls and plots their room back "
                 "(also on leaving the tab; the inputs and the run are kept for Open)")
        self.close_button.on_click(view.guard(self._on_close))
        self.hook = gui.add_html(TAB_HOOK)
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
                    self.scene_panel = SwiftPanel(self.view.client, self.session,
                                                  kept=self.kept)
                # The scene gets the screen: controls folded to their rail, plots narrow.
                self.view.client.gui.main_panel.minimize()
                self.plot_panel.set_width(PLOT_WIDTH_WITH_SCENE)
            self.refresh()

    def _on_close(self, _event) -> None:
        with self.view.gui_lock:
            panel, self.scene_panel = self.scene_panel, None
            if panel is not None:
                self.kept = panel.keep()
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
